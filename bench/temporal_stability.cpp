// Temporal stability of an edit (docs/blend.md): the mean absolute frame-to-frame difference
// inside the face matte, of the edited sequence and of the source over the same pixels.
// An edit that flickers moves more from frame to frame than the source does.
//   temporal_stability SOURCE.####.exr EDITED.####.exr FLOW.####.exr FIRST-LAST
#include <cmath>
#include <cstdio>

#include "mien/error.hpp"
#include "mien/frame_sequence.hpp"
#include "mien/image.hpp"

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: temporal_stability SOURCE.####.exr EDITED.####.exr FLOW.####.exr FIRST-LAST\n");
    return 2;
  }
  try {
    const mien::FrameSequence source(argv[1]), edited(argv[2]), flow(argv[3]);
    const std::vector<int> frames = mien::parse_frame_range(argv[4]);
    double source_sum = 0, edited_sum = 0, weight = 0;
    mien::Image previous_source = mien::read_image(source.path(frames.front()));
    mien::Image previous_edited = mien::read_image(edited.path(frames.front()));
    for (size_t i = 1; i < frames.size(); ++i) {
      const mien::Image s = mien::read_image(source.path(frames[i])), e = mien::read_image(edited.path(frames[i]));
      const mien::Image m = mien::read_image(flow.path(frames[i]));
      for (int y = 0; y < s.data_window.height; ++y)
        for (int x = 0; x < s.data_window.width; ++x) {
          const double matte = m.at(x, y, 3);
          if (matte <= 0) continue;
          for (int c = 0; c < 3; ++c) {
            source_sum += matte * std::abs(s.at(x, y, c) - previous_source.at(x, y, c));
            edited_sum += matte * std::abs(e.at(x, y, c) - previous_edited.at(x, y, c));
          }
          weight += 3 * matte;
        }
      previous_source = s;
      previous_edited = e;
    }
    std::printf("mean |frame-to-frame difference| in the face matte: source %.5f, edit %.5f (ratio %.3f)\n",
                source_sum / weight, edited_sum / weight, edited_sum / source_sum);
    return 0;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "temporal_stability: error: %s\n", error.what());
    return 1;
  }
}
