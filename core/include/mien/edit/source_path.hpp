// The source position s(t) of a retimed edit as a smooth motion (docs/retime.md): beyond the
// paper, whose DTW takes whole source frames and so holds and jumps, s is a real number that
// is monotone with bounded speed and acceleration — a peak crossing becomes a fast but
// continuous motion, a hold a slow motion, never a freeze or a cut.
//
// Dynamic programming over (t, position, speed), positions on a grid of 1/kSubdivisions of a
// frame. Showing position s at output frame t costs
//     bias · |s − t| / band                         where the flow from s reaches β'_t,
//     ‖β'_t − β(s)‖ + bias · |s − t| / band         where it does not,
// β(s) interpolated linearly between the two frames around s (as the rendered face is), plus
// speed_cost · |speed − 1| per frame: the time distortion itself (a face in slow motion, or
// hurried) is visible, so the map changes pace only for a real gain.
// So where the flow from frame t reaches, s = t costs nothing and leaving it costs the bias
// (the cost of leaving j = t: a whole band away costs `bias`, the distance of one whole named
// expression); where no source reaches, the map pays the paper's DTW distance.
// Time O(T · positions · speeds · accelerations); memory one byte per (t, position, speed).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

namespace mien {

constexpr int kSubdivisions = 4;  // positions per source frame: quarters

struct SourcePathOptions {
  int band = 50;                   // frames either side of s = t
  double min_speed = 0.25;         // source frames per output frame; above 0: no freeze
  double max_speed = 3;            // the largest step, source frames
  double max_acceleration = 0.25;  // change of speed per output frame
  double bias = 1;                 // cost of a whole band away from s = t, in β units
  double speed_cost = 0.5;         // cost per frame of playing at speed 0 or 2, in β units
  // Source frames the path must never show (frames whose landmarks were lost: their β is a
  // guess), except frame t itself where its own flow reaches: there the edit is the flow
  // alone, as it would be with no retime at all. Empty: none; else one per source frame.
  std::vector<bool> excluded;

  // Throws mien::Error naming the field: band 0 to 100000; speeds finite with
  // 0 <= min_speed <= 1 <= max_speed <= 100; max_acceleration from 1/kSubdivisions to 100;
  // bias and speed_cost 0 to 1e6; excluded empty or one per frame (checked by
  // smooth_source_path).
  void validate() const;
};

struct SourcePath {
  std::vector<double> position;  // s(t), multiples of 1 / kSubdivisions
  double cost = 0;
};

// Whether the flow from source position `before` + `after_weight` reaches the target of
// output frame t (FlowReachTable::reach).
using FlowReaches = std::function<bool(int t, int before, double after_weight)>;

// `target` and `source` have one vector per frame, as many of each (the retime maps a shot onto
// itself). Where the flow from the first (last) frame reaches its target the path starts
// (ends) on it; elsewhere that end is free inside the band.
// Throws mien::Error when no path satisfies the limits (excluded frames it cannot step over,
// a band too narrow for the speeds).
SourcePath smooth_source_path(const std::vector<Eigen::VectorXd>& target,
                              const std::vector<Eigen::VectorXd>& source,
                              const FlowReaches& reaches, const SourcePathOptions& options = {});

}  // namespace mien
