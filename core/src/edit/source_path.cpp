#include "mien/edit/source_path.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "mien/base/error.hpp"

namespace mien {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

void check_range(double value, double low, double high, const char* field, const char* range) {
  if (!std::isfinite(value) || value < low || value > high)
    throw Error({{}, {}, field}, std::string("must be ") + range);
}

}  // namespace

void SourcePathOptions::validate() const {
  if (band < 0 || band > 100000) throw Error({{}, {}, "band"}, "must be from 0 to 100000 frames");
  check_range(min_speed, 0, 1, "min_speed", "from 0 to 1 (source frames per output frame)");
  check_range(max_speed, 1, 100, "max_speed", "from 1 to 100 (source frames per output frame)");
  check_range(max_acceleration, 1.0 / kSubdivisions, 100, "max_acceleration",
              "from 0.25 to 100 (change of speed per output frame)");
  check_range(bias, 0, 1e6, "bias", "from 0 to 1e6");
  check_range(speed_cost, 0, 1e6, "speed_cost", "from 0 to 1e6");
}

SourcePath smooth_source_path(const std::vector<Eigen::VectorXd>& target,
                              const std::vector<Eigen::VectorXd>& source,
                              const FlowReaches& reaches, const SourcePathOptions& options) {
  options.validate();
  const int frames = static_cast<int>(target.size());
  if (frames == 0 || source.size() != target.size())
    throw Error({}, "smooth_source_path: one target and one source per frame");
  if (!options.excluded.empty() && options.excluded.size() != source.size())
    throw Error({{}, {}, "excluded"}, "needs one entry per source frame");
  const int q = kSubdivisions;
  // The grid: offsets d = p − t·q from the diagonal (p = s·q), speeds v in 1/q frames per frame.
  const int reach = std::min(options.band, frames - 1) * q;
  const int offsets = 2 * reach + 1;
  const int slowest = static_cast<int>(std::lround(options.min_speed * q));
  const int fastest = static_cast<int>(std::lround(options.max_speed * q));
  const int speeds = std::max(1, fastest - slowest + 1);
  // A change of speed beyond the whole range of speeds means nothing; 127 keeps the path's
  // steps (0 .. 2 · accel) in a byte.
  const int accel =
      std::min({static_cast<int>(std::lround(options.max_acceleration * q)), speeds - 1, 127});
  const int last_position = (frames - 1) * q;
  // One byte per (t, position, speed): refused beyond 4 GiB, naming what to shorten.
  const double bytes = static_cast<double>(frames) * offsets * speeds;
  if (bytes > 4.0 * (1 << 30))
    throw Error({{}, {}, "band"}, "the smooth retime of " + std::to_string(frames) +
                                      " frames with a band of " + std::to_string(options.band) +
                                      " frames and " + std::to_string(speeds) + " speeds needs " +
                                      std::to_string(static_cast<long long>(bytes / (1 << 20))) +
                                      " MiB: shorten the band or the shot");
  const auto excluded = [&](int frame) {
    return !options.excluded.empty() && options.excluded[frame];
  };

  // Source vectors side by side, and the cost of showing position p at output frame t.
  const Eigen::Index dims = target.front().size();
  Eigen::MatrixXd src(dims, frames);
  for (int j = 0; j < frames; ++j) src.col(j) = source[j];
  std::vector<double> cell(static_cast<size_t>(offsets));
  const auto fill_cells = [&](int t) {
    for (int di = 0; di < offsets; ++di) {
      const int d = di - reach, p = t * q + d;
      double& c = cell[static_cast<size_t>(di)];
      if (p < 0 || p > last_position) {
        c = kInfinity;
        continue;
      }
      const int k = p / q, f = p % q;
      const double w = static_cast<double>(f) / q;
      const bool reached = reaches(t, k, w);
      if (d == 0 && reached) {
        c = 0;  // the flow from frame t reaches its target
        continue;
      }
      if (excluded(k) || (f > 0 && excluded(k + 1))) {
        c = kInfinity;
        continue;
      }
      const double leaving =
          options.band > 0 ? options.bias * std::abs(d) / (static_cast<double>(q) * options.band)
                           : 0;
      if (reached) {
        c = leaving;
        continue;
      }
      const double distance = f == 0
                                  ? (target[t] - src.col(k)).norm()
                                  : (target[t] - (1 - w) * src.col(k) - w * src.col(k + 1)).norm();
      c = distance + leaving;
    }
  };
  const auto speed_cost = [&](int v) { return options.speed_cost * std::abs(v - q) / q; };

  std::vector<double> previous(static_cast<size_t>(offsets) * speeds, kInfinity),
      current(previous.size());
  // back[t][di][vi]: the previous speed's index minus this one's, plus accel (0 .. 2·accel).
  std::vector<uint8_t> back(static_cast<size_t>(frames) * offsets * speeds, 0);
  // An end frame the flow reaches from itself shows itself; an end it does not reach is free
  // (within the band and the shot): pinned, the path would have to rush to it, the very pop
  // this avoids.
  const bool pinned_start = reaches(0, 0, 0), pinned_end = reaches(frames - 1, frames - 1, 0);
  fill_cells(0);
  for (int di = 0; di < offsets; ++di)
    if (!pinned_start || di == reach)
      for (int vi = 0; vi < speeds; ++vi)
        previous[static_cast<size_t>(di) * speeds + vi] = cell[di];
  for (int t = 1; t < frames; ++t) {
    fill_cells(t);
    std::fill(current.begin(), current.end(), kInfinity);
    uint8_t* back_t = back.data() + static_cast<size_t>(t) * offsets * speeds;
    for (int di = 0; di < offsets; ++di) {
      if (cell[di] == kInfinity) continue;
      for (int vi = 0; vi < speeds; ++vi) {
        const int v = slowest + vi;
        const int from = di - v + q;  // the offset one frame earlier
        if (from < 0 || from >= offsets) continue;
        const double* row = previous.data() + static_cast<size_t>(from) * speeds;
        double best = kInfinity;
        int best_step = 0;
        for (int step = -accel; step <= accel; ++step) {
          const int ui = vi + step;
          if (ui < 0 || ui >= speeds || !(row[ui] < best)) continue;
          best = row[ui];
          best_step = step;
        }
        if (best == kInfinity) continue;
        current[static_cast<size_t>(di) * speeds + vi] = best + cell[di] + speed_cost(v);
        back_t[static_cast<size_t>(di) * speeds + vi] = static_cast<uint8_t>(best_step + accel);
      }
    }
    std::swap(previous, current);
  }
  int state = -1, di = reach, vi = 0;
  double cost = kInfinity;
  for (int d = pinned_end ? reach : 0; d < (pinned_end ? reach + 1 : offsets); ++d)
    for (int v = 0; v < speeds; ++v)
      if (previous[static_cast<size_t>(d) * speeds + v] < cost)
        cost = previous[static_cast<size_t>(d) * speeds + v], state = 0, di = d, vi = v;
  if (state < 0)
    throw Error({},
                "no smooth source path within the limits (band " + std::to_string(options.band) +
                    " frames, speeds " + std::to_string(options.min_speed) + " to " +
                    std::to_string(options.max_speed) + ", excluded frames it cannot step over)");
  SourcePath path;
  path.cost = cost;
  path.position.assign(static_cast<size_t>(frames), 0);
  for (int t = frames - 1; t >= 0; --t) {
    path.position[static_cast<size_t>(t)] = static_cast<double>(t * q + di - reach) / q;
    if (t == 0) break;
    const int step = back[(static_cast<size_t>(t) * offsets + di) * speeds + vi] - accel;
    di = di - (slowest + vi) + q;
    vi += step;
  }
  return path;
}

}  // namespace mien
