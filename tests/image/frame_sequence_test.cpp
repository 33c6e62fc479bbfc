// Frame-sequence patterns, ranges, discovery on disk with gaps, and headers across a sequence.
#include "mien/image/frame_sequence.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "mien/base/error.hpp"
#include "mien/image/image.hpp"
#include "test_support.hpp"

namespace mien {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

void touch(const std::filesystem::path& path) { std::ofstream(path) << "x"; }

Image small_image(int width, int height, std::vector<std::string> channels = {"R", "G", "B", "A"}) {
  Image image;
  image.data_window = image.display_window = {0, 0, width, height};
  image.channels = std::move(channels);
  image.file_pixel_type = PixelType::half;
  image.pixels.assign(image.value_count(), 0.25f);
  return image;
}

TEST(FrameSequenceTest, PatternsTdsTypeGiveTheSamePaths) {
  EXPECT_EQ(FrameSequence("/a/shot.####.exr").path(7), "/a/shot.0007.exr");
  EXPECT_EQ(FrameSequence("/a/shot.%04d.exr").path(1001), "/a/shot.1001.exr");
  EXPECT_EQ(FrameSequence("/a/shot.@@@@.exr").path(42), "/a/shot.0042.exr");
  EXPECT_EQ(FrameSequence("shot.#.exr").path(3),
            "shot.0003.exr");  // oiiotool: a lone # is 4 digits
  EXPECT_EQ(FrameSequence("shot.%d.exr").path(3), "shot.3.exr");
  EXPECT_EQ(FrameSequence("shot.##.exr").path(123), "shot.123.exr");  // wider than the padding
  EXPECT_EQ(FrameSequence("/a#b/shot.####.exr").path(1),
            "/a#b/shot.0001.exr");  // '#' in a folder is no token
  EXPECT_EQ(FrameSequence("shot.####.exr").padding(), 4);
}

TEST(FrameSequenceTest, PatternsWithoutOrWithTwoTokensAreRefused) {
  EXPECT_FALSE(FrameSequence::is_pattern("shot.0001.exr"));
  EXPECT_THROW(FrameSequence("shot.0001.exr"), Error);
  EXPECT_THROW(FrameSequence("shot.####.%04d.exr"), Error);
  // printf tokens, now read without std::regex: the same widths, and a width too long for
  // an int is no token (std::stoi threw std::out_of_range, not a mien::Error).
  EXPECT_EQ(FrameSequence("shot.%4d.exr").path(7), "shot.0007.exr");  // padded with 0s
  EXPECT_EQ(FrameSequence("shot.%004d.exr").padding(), 4);
  EXPECT_EQ(FrameSequence("shot.%0d.exr").padding(), 1);
  EXPECT_FALSE(FrameSequence::is_pattern("shot.%99999999999d.exr"));
  EXPECT_FALSE(FrameSequence::is_pattern("shot.%04x.exr"));
  EXPECT_FALSE(FrameSequence::is_pattern("100%"));
}

TEST(FrameSequenceTest, RangesParseAndBadRangesAreRefused) {
  EXPECT_THAT(parse_frame_range("1001-1004"), ElementsAre(1001, 1002, 1003, 1004));
  EXPECT_THAT(parse_frame_range("7"), ElementsAre(7));
  EXPECT_THAT(parse_frame_range("1-3,2-4,9"), ElementsAre(1, 2, 3, 4, 9));
  for (const char* bad : {"", "a-b", "10-1", "1-", "-5", "1,,2", "1-2-3"}) {
    EXPECT_THROW(parse_frame_range(bad), Error) << "'" << bad << "'";
  }
  EXPECT_EQ(format_frame_range({1, 2, 3, 7, 8, 10}), "1-3,7-8,10");
}

TEST(FrameSequenceTest, DiscoveryFindsFramesAndReportsGaps) {
  test::TempDir dir;
  for (int f : {1001, 1002, 1003, 1006, 1010}) touch(dir / ("shot." + std::to_string(f) + ".exr"));
  touch(dir / "shot.01004.exr");  // leading zero beyond the padding: another sequence
  touch(dir / "shot.105.exr");    // narrower than the padding
  touch(dir / "shot.1007.exr.tmp");
  touch(dir / "other.1008.exr");
  touch(dir / "shot.10x9.exr");
  const FrameSequence sequence((dir / "shot.####.exr").string());
  const auto frames = sequence.discover();
  EXPECT_THAT(frames, ElementsAre(1001, 1002, 1003, 1006, 1010));
  const auto gaps = find_gaps(frames);
  ASSERT_EQ(gaps.size(), 2u);
  EXPECT_EQ(gaps[0].first, 1004);
  EXPECT_EQ(gaps[0].last, 1005);
  EXPECT_EQ(gaps[1].first, 1007);
  EXPECT_EQ(gaps[1].last, 1009);
}

// Issue 15: `mien track shot.####.exr 1-5000` on a 300-frame shot worked through 300 frames
// before failing at frame 301; the whole range is checked first, naming the first gap.
TEST(FrameSequenceTest, RangePastTheLastFrameIsRefusedBeforeWork) {
  test::TempDir dir;
  for (int f = 1; f <= 3; ++f) touch(dir / ("shot.000" + std::to_string(f) + ".exr"));
  std::filesystem::create_directory(dir / "shot.0005.exr");  // a folder is not a frame
  const FrameSequence sequence((dir / "shot.####.exr").string());
  EXPECT_NO_THROW(require_frames_on_disk(sequence, {1, 2, 3}));
  try {
    require_frames_on_disk(sequence, parse_frame_range("2-6"));
    FAIL() << "a range past the last frame was accepted";
  } catch (const Error& error) {
    EXPECT_EQ(error.context().file, sequence.path(4));
    EXPECT_EQ(error.context().frame, 4);
    EXPECT_THAT(error.message(), HasSubstr("3 of the 5 frames asked for are missing (4-6)"));
    EXPECT_THAT(error.message(), HasSubstr("has frames 1-3"));
  }
  const FrameSequence empty((dir / "none.####.exr").string());
  EXPECT_THROW(
      {
        try {
          require_frames_on_disk(empty, {7});
        } catch (const Error& error) {
          EXPECT_THAT(error.message(), HasSubstr("has no frames"));
          throw;
        }
      },
      Error);
}

TEST(FrameSequenceTest, InspectionReportsDifferingAndUnreadableFrames) {
  test::TempDir dir;
  const FrameSequence sequence((dir / "shot.%04d.exr").string());
  write_image(sequence.path(1), small_image(8, 6));
  write_image(sequence.path(2), small_image(8, 6));
  write_image(sequence.path(3), small_image(8, 6, {"R", "G", "B", "A", "Z"}));  // an extra channel
  std::ofstream(sequence.path(4)) << "not an exr";
  const SequenceInfo info = inspect_sequence(sequence);
  EXPECT_THAT(info.frames, ElementsAre(1, 2, 3, 4));
  EXPECT_EQ(info.first.display_window, (Rect{0, 0, 8, 6}));
  EXPECT_EQ(info.first.format, "openexr");
  EXPECT_THAT(info.differing_frames, ElementsAre(3));
  ASSERT_EQ(info.unreadable.size(), 1u);
  EXPECT_THAT(info.unreadable[0], HasSubstr("shot.0004.exr"));
}

// `mien seq info --pixels`: a frame whose header reads but whose pixels are cut off is
// unreadable, and NaN or infinite values are counted per frame.
TEST(FrameSequenceTest, PixelInspectionReportsTruncatedFramesAndNonFiniteValues) {
  test::TempDir dir;
  const FrameSequence sequence((dir / "shot.%04d.exr").string());
  Image image = small_image(64, 48);
  image.file_pixel_type = PixelType::float32;
  for (size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = 0.001f * (i % 977);
  write_image(sequence.path(1), image);
  image.pixels[5] = std::nanf("");
  image.pixels[6] = -INFINITY;
  write_image(sequence.path(2), image);
  image.pixels[5] = image.pixels[6] = 0.5f;
  write_image(sequence.path(3), image);
  std::filesystem::resize_file(sequence.path(3), std::filesystem::file_size(sequence.path(3)) / 2);

  const SequenceInfo headers_only = inspect_sequence(sequence);
  EXPECT_TRUE(headers_only.unreadable.empty()) << "the header of the cut frame still reads";
  EXPECT_TRUE(headers_only.non_finite.empty());

  const SequenceInfo info = inspect_sequence(sequence, true);
  ASSERT_EQ(info.non_finite.size(), 1u);
  EXPECT_EQ(info.non_finite[0].frame, 2);
  EXPECT_EQ(info.non_finite[0].values, 2u);
  ASSERT_EQ(info.unreadable.size(), 1u);
  EXPECT_THAT(info.unreadable[0], HasSubstr("shot.0003.exr"));
}

TEST(FrameSequenceTest, ExtraChannelsAndFloatPixelsSurviveRoundTrip) {
  test::TempDir dir;
  Image image = small_image(5, 4, {"R", "G", "B", "A", "Z", "mask"});
  image.file_pixel_type = PixelType::float32;
  for (size_t i = 0; i < image.pixels.size(); ++i)
    image.pixels[i] = 0.001f * static_cast<float>(i) - 0.3f;
  write_image((dir / "extra.exr").string(), image);
  const Image back = read_image((dir / "extra.exr").string());
  EXPECT_EQ(back.channels, image.channels);
  EXPECT_EQ(back.file_pixel_type, PixelType::float32);
  EXPECT_EQ(back.pixels, image.pixels);
}

TEST(FrameSequenceTest, OtherFormatsOiioReadsAreAcceptedOnInput) {
  test::TempDir dir;
  Image image = small_image(16, 8, {"R", "G", "B"});
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 16; ++x)
      for (int c = 0; c < 3; ++c)  // smooth, so that JPEG's loss stays small
        image.at(x, y, c) =
            std::round(255.0f * (0.1f + 0.5f * x / 15.0f + 0.1f * y / 7.0f + 0.1f * c)) / 255.0f;
  for (const char* name : {"frame.png", "frame.tif", "frame.dpx", "frame.jpg"}) {
    image.file_pixel_type =
        std::string(name).find("dpx") != std::string::npos ? PixelType::uint16 : PixelType::uint8;
    write_image((dir / name).string(), image);
    const Image back = read_image((dir / name).string());
    EXPECT_EQ(back.display_window, (Rect{0, 0, 16, 8})) << name;
    ASSERT_GE(back.channel_count(), 3) << name;
    const double tolerance = std::string(name) == "frame.jpg" ? 0.05 : 1e-6;  // JPEG is lossy
    double worst = 0;
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 16; ++x)
        for (int c = 0; c < 3; ++c)
          worst = std::max(worst, double(std::abs(back.at(x, y, c) - image.at(x, y, c))));
    EXPECT_LE(worst, tolerance) << name;
  }
}

}  // namespace
}  // namespace mien
