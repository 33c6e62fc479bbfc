// Outputs that are inputs: the same file by another spelling, a symbolic link or a hard
// link is refused naming the output, as is one file given as two outputs; and a pts
// sequence is written by one run at a time (SequenceLock).
#include "mien/image/output_check.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <future>
#include <thread>

#include "mien/base/error.hpp"
#include "mien/image/sequence_lock.hpp"
#include "mien/sidecar/landmark_track.hpp"
#include "test_support.hpp"

namespace mien {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string refusal(const std::vector<std::string>& inputs,
                    const std::vector<std::string>& outputs) {
  try {
    check_outputs(inputs, outputs);
  } catch (const Error& error) {
    return error.context().file + ": " + error.message();
  }
  return "(accepted)";
}

TEST(OutputCheckTest, AnOutputThatIsAnInputByAnyNameIsRefused) {
  test::TempDir dir;
  const std::string track = (dir / "shot.landmarks.json").string();
  std::ofstream(track) << "{}";
  fs::create_symlink(track, dir / "alias.json");
  fs::create_hard_link(track, dir / "hard.json");
  const std::string model = (dir / "model.mienmodel").string();
  std::ofstream(model) << "m";

  EXPECT_THAT(refusal({track, model}, {track}), HasSubstr("is also an input"));
  const std::string other_spelling = (dir.path() / "." / "shot.landmarks.json").string();
  EXPECT_THAT(refusal({track}, {other_spelling}), HasSubstr("the same file as the input"));
  EXPECT_THAT(refusal({track}, {(dir / "alias.json").string()}),
              HasSubstr((dir / "alias.json").string() + ": is the same file as the input"));
  EXPECT_THAT(refusal({track}, {(dir / "hard.json").string()}), HasSubstr("the same file"));
  EXPECT_THAT(refusal({(dir / "alias.json").string()}, {track}), HasSubstr("the same file"));
  // The fit and its plot are two outputs: one name for both is refused too, existing or not.
  const std::string fit = (dir / "shot.fit.json").string();
  EXPECT_THAT(refusal({track}, {fit, fit}), HasSubstr("the same file as the output"));
  std::ofstream(fit) << "{}";
  EXPECT_THAT(refusal({track}, {fit, (dir / "." / "shot.fit.json").string()}),
              HasSubstr("the same file as the output"));
  // Distinct files pass; an input that does not exist is its reader's to report.
  EXPECT_EQ(refusal({track, model, (dir / "missing.json").string()}, {fit}), "(accepted)");
}

// Every frame of an output pattern over its range is compared with every input frame:
// `track --overlay` given the source pattern would overwrite the footage.
TEST(OutputCheckTest, OutputSequenceOverAnInputSequenceIsRefused) {
  test::TempDir dir;
  const FrameSequence source((dir / "plate.####.exr").string());
  for (int f = 1; f <= 5; ++f) std::ofstream(source.path(f)) << f;
  const std::vector<int> frames = source.discover();
  const FrameSequence same_files((dir / "plate.%04d.exr").string());
  EXPECT_THAT(refusal(sequence_paths(source, frames), sequence_paths(same_files, frames)),
              HasSubstr("plate.0001.exr: is also an input"));
  // Overlapping in one frame only is enough.
  const FrameSequence review((dir / "review.####.exr").string());
  fs::create_symlink(source.path(5), review.path(5));
  EXPECT_THAT(refusal(sequence_paths(source, frames), sequence_paths(review, frames)),
              HasSubstr("review.0005.exr"));
  EXPECT_EQ(refusal(sequence_paths(source, frames), sequence_paths(review, {1, 2, 3, 4})),
            "(accepted)");
}

LandmarkTrack track_of(double value, int frames) {
  LandmarkTrack track;
  track.image_width = 360;
  track.image_height = 288;
  for (int f = 1; f <= frames; ++f) {
    LandmarkFrame frame;
    frame.frame = f;
    frame.points = Eigen::Matrix2Xd::Constant(2, 68, value);
    track.frames.push_back(frame);
  }
  return track;
}

// Rule 5: a second writer of a sequence waits for the first to finish.
TEST(OutputCheckTest, SequenceWriterWaitsWhileAnotherHoldsThePatternsLock) {
  test::TempDir dir;
  const FrameSequence pts((dir / "shot.####.pts").string());
  auto lock = std::make_unique<SequenceLock>(FrameSequence((dir / "shot.%04d.pts").string()));
  auto writer = std::async(std::launch::async, [&] { write_pts_sequence(pts, track_of(7, 3)); });
  EXPECT_EQ(writer.wait_for(std::chrono::milliseconds(300)), std::future_status::timeout)
      << "wrote while another writer held the lock";
  EXPECT_FALSE(fs::exists(pts.path(1)));
  lock.reset();
  writer.get();
  EXPECT_TRUE(fs::exists(pts.path(3)));
  EXPECT_TRUE(fs::exists(SequenceLock::lock_path(pts)));
  EXPECT_EQ(SequenceLock::lock_path(pts), (dir / ".shot.####.pts.mien-lock").string());
}

// And two processes writing one sequence at once leave every frame of one run, never a mix
// (2 of 10 pairs mixed before the lock).
TEST(OutputCheckTest, ConcurrentSequenceWritersLeaveOneCompleteRun) {
  test::TempDir dir;
  const FrameSequence pts((dir / "shot.####.pts").string());
  for (int round = 0; round < 5; ++round) {
    std::vector<pid_t> children;
    for (double value : {100.0, 200.0}) {
      const pid_t child = fork();
      ASSERT_GE(child, 0);
      if (child == 0) {
        write_pts_sequence(pts, track_of(value, 40));
        _exit(0);
      }
      children.push_back(child);
    }
    for (pid_t child : children) {
      int status = 0;
      waitpid(child, &status, 0);
      ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    }
    const double first = read_pts(pts.path(1))(0, 0);
    for (int f = 2; f <= 40; ++f) ASSERT_EQ(read_pts(pts.path(f))(0, 0), first) << "frame " << f;
  }
}

}  // namespace
}  // namespace mien
