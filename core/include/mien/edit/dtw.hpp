// Dynamic time warping of a target expression sequence β'_t onto a shot's expressions β_j
// (§4, Fig. 5; Sakoe & Chiba 1978): for every output frame t a source frame j = map(t), so
// that the chosen faces are close to the targets and play in order.
//
// The map is monotone with steps map(t+1) − map(t) in [0, max_step] (a slope constraint:
// 0 holds a frame, at most max_hold times in a row; above 1 skips frames), stays inside a
// Sakoe–Chiba band |j − t·(J−1)/(T−1)| ≤ band, and starts and ends on the sequences' ends.
// Its cost is Σ_t ‖β'_t − β_map(t)‖₂ + bias · |map(t) − t'| / band, t' = t on the source's
// time scale: the bias prefers source frames near t (§5.4: copying from a close
// neighbourhood works best). Time O(T × band × (max_step + max_hold)); memory 2 bytes per
// band cell (the path) plus two rows of DP state.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace mien {

// Defaults chosen on franck and cap12 (docs/retime.md, the trade-off table), in frames: at
// 25 fps a source frame shows at most 12 frames in a row (0.48 s) and the map never jumps
// more than 6 frames (0.24 s) at once; the rest of an edit is left to the expression flow.
struct DtwOptions {
  int band = 50;     // frames either side of the diagonal
  int max_step = 6;  // largest forward step of the map (slope limit)
  int max_hold = 11;  // most consecutive repeats of one source frame (shown 12 times)
  double bias = 1;    // cost of being a whole band away from the diagonal, in β units
  // Source frames the map must never use (e.g. frames whose landmarks were lost: their β is
  // a guess). Empty: every frame may be used; else one entry per source frame.
  std::vector<bool> excluded;

  // Throws mien::Error naming the option: band 0 to 100000 frames, max_step 1 to 100, max_hold
  // 0 to 100, bias 0 to 1e6 and finite. dynamic_time_warp calls it.
  void validate() const;
};

struct DtwResult {
  std::vector<int> map;  // map[t] = source index j
  double cost = 0;
};

// Throws mien::Error when no path satisfies the constraints (band too narrow for the
// lengths, steps too short to reach the end or to pass the excluded frames, or an excluded
// first or last source frame, where the map is pinned).
DtwResult dynamic_time_warp(const std::vector<Eigen::VectorXd>& target,
                            const std::vector<Eigen::VectorXd>& source,
                            const DtwOptions& options = {});

// D(i, j) = ‖β'_i − β_j‖₂ over whole sequences (T × J), for figures such as Fig. 5.
Eigen::MatrixXd distance_matrix(const std::vector<Eigen::VectorXd>& target,
                                const std::vector<Eigen::VectorXd>& source);

// The cost of a given map under the same terms (for tests and reports).
double dtw_path_cost(const std::vector<Eigen::VectorXd>& target,
                     const std::vector<Eigen::VectorXd>& source, const std::vector<int>& map,
                     const DtwOptions& options);

}  // namespace mien
