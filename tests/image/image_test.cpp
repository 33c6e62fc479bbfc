// EXR frames of the real footage through OpenImageIO: what the data script produced, and
// that a read -> write -> read cycle is lossless and atomic.
#include "mien/image/image.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <fstream>
#include <iterator>

#include "mien/base/error.hpp"
#include "test_support.hpp"

namespace mien {
namespace {

namespace fs = std::filesystem;

using test::file_bytes;

bool bit_identical(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

TEST(ImageTest, FranckFrameIsLinearHalfRgbaAtFullResolution) {
  const Image frame = read_image(test::footage_frame("franck", 1).string());
  EXPECT_EQ(frame.data_window, (Rect{0, 0, 360, 288}));
  EXPECT_EQ(frame.display_window, (Rect{0, 0, 360, 288}));
  EXPECT_EQ(frame.channels, (std::vector<std::string>{"R", "G", "B", "A"}));
  EXPECT_EQ(frame.file_pixel_type, PixelType::half);
  double sum_rgb = 0;
  for (int y = 0; y < 288; ++y)
    for (int x = 0; x < 360; ++x) {
      ASSERT_EQ(frame.at(x, y, 3), 1.0f) << "alpha at " << x << "," << y;
      for (int c = 0; c < 3; ++c) {
        ASSERT_GE(frame.at(x, y, c), 0.0f);
        ASSERT_LE(frame.at(x, y, c), 1.0f);
        sum_rgb += frame.at(x, y, c);
      }
    }
  // Linear, not sRGB-encoded: the sRGB curve maps a mid-grey code 0.5 to 0.214, so the mean
  // of a linear frame sits well below the mean of its 8-bit source (about 0.4 for franck).
  const double mean = sum_rgb / (360.0 * 288 * 3);
  EXPECT_GT(mean, 0.05);
  EXPECT_LT(mean, 0.35);
}

TEST(ImageTest, ExrRoundTripIsBitIdentical) {
  test::TempDir dir;
  const Image original = read_image(test::footage_frame("franck", 1).string());
  write_image((dir / "copy.exr").string(), original);
  const Image copy = read_image((dir / "copy.exr").string());
  EXPECT_EQ(copy.data_window, original.data_window);
  EXPECT_EQ(copy.display_window, original.display_window);
  EXPECT_EQ(copy.channels, original.channels);
  EXPECT_EQ(copy.file_pixel_type, PixelType::half);
  EXPECT_FLOAT_EQ(copy.pixel_aspect, 1.0f);
  EXPECT_TRUE(bit_identical(copy.pixels, original.pixels));
}

TEST(ImageTest, DataWindowOffsetAndPixelAspectSurviveRoundTrip) {
  test::TempDir dir;
  const Image frame = read_image(test::footage_frame("franck", 1).string());
  Image crop;
  crop.data_window = {100, 40, 120, 90};
  crop.display_window = frame.display_window;
  crop.channels = frame.channels;
  crop.pixel_aspect = 2.0f;
  crop.file_pixel_type = PixelType::float32;
  crop.pixels.resize(crop.value_count());
  for (int y = 0; y < 90; ++y)
    for (int x = 0; x < 120; ++x)
      for (int c = 0; c < 4; ++c) crop.at(x, y, c) = frame.at(100 + x, 40 + y, c);

  write_image((dir / "crop.exr").string(), crop);
  const Image back = read_image((dir / "crop.exr").string());
  EXPECT_EQ(back.data_window, (Rect{100, 40, 120, 90}));
  EXPECT_EQ(back.display_window, (Rect{0, 0, 360, 288}));
  EXPECT_FLOAT_EQ(back.pixel_aspect, 2.0f);
  EXPECT_EQ(back.file_pixel_type, PixelType::float32);
  EXPECT_TRUE(bit_identical(back.pixels, crop.pixels));
}

TEST(ImageTest, FailedWriteLeavesExistingFileIntactAndNoTemporary) {
  test::TempDir dir;
  const fs::path target = dir / "frame.exr";
  write_image(target.string(), read_image(test::footage_frame("franck", 1).string()));
  const std::string before = file_bytes(target);

  Image broken = read_image(target.string());
  broken.pixels.resize(10);  // does not match the data window: the write must refuse
  EXPECT_THROW(write_image(target.string(), broken), Error);

  EXPECT_EQ(file_bytes(target), before);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1)
      << "a temporary file was left behind";
}

// OIIO's PNG writer reports success on a full disk; every image is now encoded in memory
// and written by the checked atomic writer. A 4 KB file-size limit in a child process
// stands in for the full disk.
TEST(ImageTest, PngWriteThatRunsOutOfSpaceFailsAndLeavesThePreviousFile) {
  test::TempDir dir;
  const fs::path target = dir / "plot.png";
  Image image;
  image.data_window = image.display_window = {0, 0, 256, 256};
  image.channels = {"R", "G", "B"};
  image.file_pixel_type = PixelType::uint8;
  image.pixels.resize(image.value_count());
  uint32_t noise = 1;  // incompressible, so the PNG is far above 4 KB
  for (float& v : image.pixels) v = ((noise = noise * 1664525u + 1013904223u) >> 24) / 255.0f;
  write_image(target.string(), image);
  const std::string previous = file_bytes(target);
  ASSERT_GT(previous.size(), 8192u);

  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{4096, 4096};
    setrlimit(RLIMIT_FSIZE, &limit);
    for (float& v : image.pixels) v = 1.0f - v;
    try {
      write_image(target.string(), image);
      _exit(0);  // the write claimed success
    } catch (const Error& error) {
      _exit(error.context().file == target.string() ? 3 : 4);
    }
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3) << "0: the failed write was not reported; 4: wrong file named";
  EXPECT_EQ(file_bytes(target), previous);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1)
      << "a temporary file was left behind";
}

TEST(ImageTest, TruncatedExrIsRefusedNamingTheFile) {
  test::TempDir dir;
  const std::string bytes = file_bytes(test::footage_frame("franck", 1));
  const fs::path truncated = dir / "truncated.exr";
  std::ofstream(truncated, std::ios::binary).write(bytes.data(), bytes.size() / 2);
  try {
    read_image(truncated.string());
    FAIL() << "a truncated EXR was read without error";
  } catch (const Error& error) {
    EXPECT_EQ(error.context().file, truncated.string());
    EXPECT_NE(std::string(error.what()).find("truncated.exr"), std::string::npos);
  }
}

// A header announcing a data window far beyond the pixels stored: a real EXR written here,
// its dataWindow attribute rewritten to `width` x `height`, and zeros appended for the longer
// chunk table (so that the file opens and only the pixel read could fail).
std::string exr_announcing(int width, int height, const fs::path& path) {
  Image image;
  image.data_window = image.display_window = {0, 0, 4, 4};
  image.channels = {"Y"};
  image.file_pixel_type = PixelType::half;
  image.pixels.assign(16, 0.5f);
  write_image(path.string(), image);
  std::string bytes = file_bytes(path);
  const std::string attribute("dataWindow\0box2i\0", 17);
  const size_t at = bytes.find(attribute);
  EXPECT_NE(at, std::string::npos);
  const int32_t box[4] = {0, 0, width - 1, height - 1};             // xmin, ymin, xmax, ymax
  std::memcpy(&bytes[at + attribute.size() + 4], box, sizeof box);  // after the 4-byte size
  bytes.append((height + 15) / 16 * 8, '\0');
  std::ofstream(path, std::ios::binary)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path.string();
}

TEST(ImageTest, HugeDataWindowIsRefusedBeforeAllocatingNamingTheFile) {
  test::TempDir dir;
  // 100000 x 100000 used to end in std::bad_alloc, naming no file.
  const std::string huge = exr_announcing(100000, 100000, dir / "huge.exr");
  EXPECT_EQ(read_image_header(huge).data_window, (Rect{0, 0, 100000, 100000}));  // headers read
  try {
    read_image(huge);
    FAIL() << "a 100000 x 100000 data window was read";
  } catch (const Error& error) {
    EXPECT_EQ(error.context().file, huge);
    EXPECT_NE(std::string(error.what())
                  .find("the data window, 100000 x 100000 x 1 channels, is "
                        "larger than the 1073741824 values"),
              std::string::npos)
        << error.what();
  }
  // Within the bound the window is allocated, and the missing chunks are the file's fault.
  const std::string within = exr_announcing(64, 4096, dir / "within.exr");
  try {
    read_image(within);
    FAIL() << "a file without most of its chunks was read";
  } catch (const Error& error) {
    EXPECT_EQ(error.context().file, within);
    EXPECT_NE(std::string(error.what()).find("cannot read pixels"), std::string::npos)
        << error.what();
  }
}

TEST(ImageTest, MissingFileIsRefusedNamingTheFile) {
  EXPECT_THROW(
      {
        try {
          read_image("/nonexistent/shot.0001.exr");
        } catch (const Error& error) {
          EXPECT_EQ(error.context().file, "/nonexistent/shot.0001.exr");
          throw;
        }
      },
      Error);
}

}  // namespace
}  // namespace mien
