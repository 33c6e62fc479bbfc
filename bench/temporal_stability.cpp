// Temporal stability of an edit (docs/blend.md, docs/retime.md): the frame-to-frame
// difference inside the face matte, of the edited sequence and of the source over the same
// pixels. Per pair of consecutive frames, the matte-weighted mean absolute difference; over
// the pairs, the mean and the 99th percentile (a pop is a rare large jump that the mean
// hides), each as the edit's over the source's, and the pair where the edit jumps most
// beyond the source.
//   temporal_stability SOURCE.####.exr EDITED.####.exr FLOW.####.exr FIRST-LAST
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "mien/base/error.hpp"
#include "mien/image/frame_sequence.hpp"
#include "mien/image/image.hpp"

namespace {

// The nearest-rank percentile of `values` (p in [0, 100]).
double percentile(std::vector<double> values, double p) {
  std::sort(values.begin(), values.end());
  const size_t rank = static_cast<size_t>(std::ceil(p / 100.0 * static_cast<double>(values.size())));
  return values[std::clamp<size_t>(rank, 1, values.size()) - 1];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: temporal_stability SOURCE.####.exr EDITED.####.exr FLOW.####.exr FIRST-LAST\n");
    return 2;
  }
  try {
    const mien::FrameSequence source(argv[1]), edited(argv[2]), flow(argv[3]);
    const std::vector<int> frames = mien::parse_frame_range(argv[4]);
    if (frames.size() < 2) throw mien::Error({{}, {}, "FIRST-LAST"}, "needs two frames or more");
    std::vector<double> source_pairs, edited_pairs;
    double source_sum = 0, edited_sum = 0, weight_sum = 0;
    mien::Image previous_source = mien::read_image(source.path(frames.front()));
    mien::Image previous_edited = mien::read_image(edited.path(frames.front()));
    for (size_t i = 1; i < frames.size(); ++i) {
      const mien::Image s = mien::read_image(source.path(frames[i])), e = mien::read_image(edited.path(frames[i]));
      const mien::Image m = mien::read_image(flow.path(frames[i]));
      double source_pair = 0, edited_pair = 0, weight = 0;
      for (int y = 0; y < s.data_window.height; ++y)
        for (int x = 0; x < s.data_window.width; ++x) {
          const double matte = m.at(x, y, 3);
          if (matte <= 0) continue;
          for (int c = 0; c < 3; ++c) {
            source_pair += matte * std::abs(s.at(x, y, c) - previous_source.at(x, y, c));
            edited_pair += matte * std::abs(e.at(x, y, c) - previous_edited.at(x, y, c));
          }
          weight += 3 * matte;
        }
      source_sum += source_pair, edited_sum += edited_pair, weight_sum += weight;
      source_pairs.push_back(weight > 0 ? source_pair / weight : 0);
      edited_pairs.push_back(weight > 0 ? edited_pair / weight : 0);
      previous_source = s;
      previous_edited = e;
    }
    size_t worst = 0;
    for (size_t i = 0; i < edited_pairs.size(); ++i)
      if (edited_pairs[i] - source_pairs[i] > edited_pairs[worst] - source_pairs[worst]) worst = i;
    const double p99_source = percentile(source_pairs, 99), p99_edited = percentile(edited_pairs, 99);
    std::printf("mean |frame-to-frame difference| in the face matte: source %.5f, edit %.5f (ratio %.3f)\n",
                source_sum / weight_sum, edited_sum / weight_sum, edited_sum / source_sum);
    std::printf("99th percentile over frame pairs: source %.5f, edit %.5f (ratio %.3f)\n", p99_source, p99_edited,
                p99_edited / p99_source);
    std::printf("largest jump beyond the source's: frames %d-%d, edit %.5f against source %.5f\n", frames[worst],
                frames[worst + 1], edited_pairs[worst], source_pairs[worst]);
    return 0;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "temporal_stability: error: %s\n", error.what());
    return 1;
  }
}
