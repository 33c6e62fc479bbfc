// mien seq convert's core: a video clip as EXR frames with the data script's colour handling.
// franck's frames must come out bit-identical to scripts/fetch-data.sh's; a clip made here
// with ffmpeg (BT.709 tags, a non-square sample aspect) checks the matrix and the aspect.
#include "clip_import.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "mien/base/error.hpp"
#include "mien/image/image.hpp"
#include "test_support.hpp"

namespace mien {
namespace {

using ::testing::HasSubstr;

TEST(ClipImportTest, FranckFramesAreBitIdenticalToTheDataScripts) {
  const std::string clip = (test::data_cache() / "footage/franck.webm").string();
  const ClipInfo info = probe_clip(clip);
  EXPECT_EQ(info.width, 360);
  EXPECT_EQ(info.height, 288);
  EXPECT_EQ(info.frame_count, 4998);
  EXPECT_EQ(info.matrix, "bt601");  // untagged VP8 at 288 lines
  EXPECT_EQ(info.range, "tv");
  EXPECT_FALSE(info.matrix_tagged);
  EXPECT_DOUBLE_EQ(info.pixel_aspect, 1.0);
  ASSERT_TRUE(info.frames_per_second);
  EXPECT_EQ(info.frames_per_second->numerator, 25);  // ffprobe's avg_frame_rate, 25/1
  EXPECT_EQ(info.frames_per_second->denominator, 1);
  test::TempDir dir;
  const FrameSequence out((dir / "franck.####.exr").string());
  int calls = 0;
  convert_clip(clip, info, out, 3, 4, [&](const ProgressStep& step) {
    EXPECT_EQ(step.total, 2);
    EXPECT_EQ(step.done, ++calls);
    return true;
  });
  EXPECT_FALSE(std::filesystem::exists(out.path(2)));  // frames before the range are skipped
  for (int frame : {3, 4}) {
    const Image mine = read_image(out.path(frame));
    const Image script = read_image(test::footage_frame("franck", frame).string());
    EXPECT_EQ(mine.file_pixel_type, PixelType::half);
    // The stream's rate in every frame's header, as in the data script's.
    ASSERT_TRUE(mine.frames_per_second) << "frame " << frame;
    EXPECT_EQ(mine.frames_per_second->numerator, 25);
    EXPECT_EQ(mine.frames_per_second->denominator, 1);
    ASSERT_TRUE(script.frames_per_second) << "frame " << frame;
    EXPECT_EQ(script.frames_per_second->numerator, 25);
    EXPECT_EQ(script.frames_per_second->denominator, 1);
    EXPECT_EQ(mine.channels, script.channels);
    ASSERT_EQ(mine.pixels.size(), script.pixels.size());
    size_t differing = 0;
    for (size_t i = 0; i < mine.pixels.size(); ++i) differing += mine.pixels[i] != script.pixels[i];
    EXPECT_EQ(differing, 0u) << "frame " << frame;
  }
}

// A 64×48 clip of pure red, encoded losslessly (FFV1) with BT.709 limited-range tags and a
// sample aspect of 10:11.
std::string red_bt709_clip(const test::TempDir& dir) {
  const std::string clip = (dir / "red.mkv").string();
  const std::string command =
      "ffmpeg -v error -nostdin -f lavfi -i color=c=red:s=64x48:r=25:d=0.12 -vf "
      "setsar=10/11,scale=out_color_matrix=bt709:out_range=tv,format=yuv420p -colorspace bt709 "
      "-color_primaries bt709 -color_trc bt709 -color_range tv -c:v ffv1 '" +
      clip + "'";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return clip;
}

TEST(ClipImportTest, StreamTagsChooseTheMatrixAndPixelAspectReachesTheHeader) {
  test::TempDir dir;
  const std::string clip = red_bt709_clip(dir);
  const ClipInfo info = probe_clip(clip);
  EXPECT_EQ(info.frame_count, 3);
  EXPECT_EQ(info.matrix, "bt709");
  EXPECT_TRUE(info.matrix_tagged);
  EXPECT_EQ(info.range, "tv");
  EXPECT_NEAR(info.pixel_aspect, 10.0 / 11.0, 1e-12);
  const FrameSequence out((dir / "red.####.exr").string());
  convert_clip(clip, info, out, 1, 3);
  const Image red = read_image(out.path(2));
  EXPECT_NEAR(red.pixel_aspect, 10.0 / 11.0, 1e-6);
  EXPECT_NEAR(read_image_header(out.path(1)).pixel_aspect, 10.0 / 11.0, 1e-6);
  // Linear red: 1, 0, 0, alpha 1. The 8-bit limited-range round trip through ffmpeg's
  // swscale costs red up to 4 codes (measured: 251 of 255, linear 0.965).
  EXPECT_NEAR(red.at(32, 24, 0), 1.0f, 0.04f);
  EXPECT_NEAR(red.at(32, 24, 1), 0.0f, 0.01f);
  EXPECT_NEAR(red.at(32, 24, 2), 0.0f, 0.01f);
  EXPECT_EQ(red.at(32, 24, 3), 1.0f);
  // Read with BT.601's matrix instead, red would come out at R 0.82: the matrix matters.
  ClipInfo wrong = info;
  wrong.matrix = "bt601";
  const FrameSequence misread((dir / "misread.####.exr").string());
  convert_clip(clip, wrong, misread, 1, 1);
  EXPECT_LT(read_image(misread.path(1)).at(32, 24, 0), 0.9f);
}

TEST(ClipImportTest, BadClipsAndRangesAreClearErrors) {
  test::TempDir dir;
  const std::string missing = (dir / "missing.mp4").string();
  try {
    probe_clip(missing);
    FAIL() << "a missing clip was accepted";
  } catch (const Error& error) {
    EXPECT_EQ(error.context().file, missing);
    EXPECT_THAT(error.message(), HasSubstr("ffprobe cannot read this clip"));
  }
  const std::string text = (dir / "notes.mov").string();
  std::ofstream(text) << "not a video";
  EXPECT_THROW(probe_clip(text), Error);

  const std::string clip = red_bt709_clip(dir);
  const ClipInfo info = probe_clip(clip);
  const FrameSequence out((dir / "red.####.exr").string());
  try {
    convert_clip(clip, info, out, 2, 9);
    FAIL() << "a range past the clip's end was accepted";
  } catch (const Error& error) {
    EXPECT_THAT(error.message(), HasSubstr("frames 2-9 asked for; the clip has 3 (1-3)"));
  }
  EXPECT_FALSE(std::filesystem::exists(out.path(2)));  // refused before decoding

  // Without ffmpeg on PATH.
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  setenv("PATH", dir.path().c_str(), 1);
  try {
    probe_clip(clip);
    ADD_FAILURE() << "ran without ffprobe";
  } catch (const Error& error) {
    EXPECT_THAT(error.message(), HasSubstr("ffprobe is not on PATH"));
  }
  setenv("PATH", path.c_str(), 1);
}

}  // namespace
}  // namespace mien
