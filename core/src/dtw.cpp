#include "mien/dtw.hpp"

#include <cmath>
#include <limits>

#include "mien/error.hpp"

namespace mien {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct Band {
  int source_length, target_length, width;
  double diagonal(int t) const {
    return target_length > 1 ? static_cast<double>(t) * (source_length - 1) / (target_length - 1)
                             : 0.0;
  }
  int first(int t) const {
    return std::max(0, static_cast<int>(std::ceil(diagonal(t) - width - 1e-9)));
  }
  int last(int t) const {
    return std::min(source_length - 1, static_cast<int>(std::floor(diagonal(t) + width + 1e-9)));
  }
};

double local_cost(const std::vector<Eigen::VectorXd>& target,
                  const std::vector<Eigen::VectorXd>& source, const Band& band,
                  const DtwOptions& options, int t, int j) {
  return (target[t] - source[j]).norm() +
         options.bias * std::abs(j - band.diagonal(t)) / std::max(1, band.width);
}

}  // namespace

Eigen::MatrixXd distance_matrix(const std::vector<Eigen::VectorXd>& target,
                                const std::vector<Eigen::VectorXd>& source) {
  Eigen::MatrixXd d(static_cast<Eigen::Index>(target.size()),
                    static_cast<Eigen::Index>(source.size()));
  for (size_t i = 0; i < target.size(); ++i)
    for (size_t j = 0; j < source.size(); ++j)
      d(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          (target[i] - source[j]).norm();
  return d;
}

double dtw_path_cost(const std::vector<Eigen::VectorXd>& target,
                     const std::vector<Eigen::VectorXd>& source, const std::vector<int>& map,
                     const DtwOptions& options) {
  const Band band{static_cast<int>(source.size()), static_cast<int>(target.size()), options.band};
  double cost = 0;
  for (size_t t = 0; t < map.size(); ++t)
    cost += local_cost(target, source, band, options, static_cast<int>(t), map[t]);
  return cost;
}

DtwResult dynamic_time_warp(const std::vector<Eigen::VectorXd>& target,
                            const std::vector<Eigen::VectorXd>& source, const DtwOptions& options) {
  const int T = static_cast<int>(target.size()), J = static_cast<int>(source.size());
  if (T == 0 || J == 0) throw Error({{}, {}, "dtw"}, "needs non-empty target and source sequences");
  if (options.band < 0 || options.max_step < 1 || options.max_hold < 0)
    throw Error({{}, {}, "dtw"}, "band must be >= 0, max_step >= 1, max_hold >= 0");
  const Band band{J, T, options.band};
  const int holds =
      options.max_hold + 1;  // state: how many times the current j repeats (0..max_hold)
  // Rows of the band only: row t covers j in [first(t), last(t)].
  // Computed once per row: first(t) and last(t) cost a division and a rounding each.
  std::vector<int> row_first(T), row_last(T), offset(T + 1, 0);
  for (int t = 0; t < T; ++t) {
    row_first[t] = band.first(t);
    row_last[t] = band.last(t);
    offset[t + 1] = offset[t] + std::max(0, row_last[t] - row_first[t] + 1);
  }
  std::vector<double> cost(static_cast<size_t>(offset[T]) * holds, kInfinity);
  std::vector<int> from(cost.size(), -1);  // index of the predecessor state
  auto index = [&](int t, int j, int h) {
    return (static_cast<size_t>(offset[t]) + (j - row_first[t])) * holds + h;
  };

  if (row_first[0] != 0) throw Error({{}, {}, "dtw"}, "the band excludes the first frame");
  // The sequences as contiguous columns, so that a band row's distances are one
  // vectorised expression rather than a walk over separately allocated vectors.
  const Eigen::Index dimension = source.front().size();
  Eigen::MatrixXd source_columns(dimension, J);
  for (int j = 0; j < J; ++j) source_columns.col(j) = source[j];
  Eigen::VectorXd row_cost;
  auto band_row_cost = [&](int t) {
    const int first = row_first[t], width = row_last[t] - first + 1;
    row_cost.resize(width);
    for (int k = 0; k < width; ++k)
      row_cost(k) = (source_columns.col(first + k) - target[t]).norm();
    const double diagonal = band.diagonal(t), bias = options.bias / std::max(1, band.width);
    for (int k = 0; k < width; ++k) row_cost(k) += bias * std::abs(first + k - diagonal);
  };
  band_row_cost(0);
  cost[index(0, 0, 0)] = row_cost(0);
  // Per cell of the previous row: the cheapest of its repeat states, so that an advance
  // looks at one state per predecessor cell instead of max_hold + 1.
  std::vector<double> best_previous, best_here;
  std::vector<size_t> best_previous_state, best_here_state;
  auto summarise_row = [&](int t, std::vector<double>& best, std::vector<size_t>& state) {
    const int width = row_last[t] - row_first[t] + 1;
    best.resize(width);
    state.resize(width);
    for (int k = 0; k < width; ++k) {
      const size_t base = (static_cast<size_t>(offset[t]) + k) * holds;  // the cell's repeat states
      best[k] = cost[base];
      state[k] = base;
      for (int h = 1; h < holds; ++h)
        if (cost[base + h] < best[k]) best[k] = cost[base + h], state[k] = base + h;
    }
  };
  summarise_row(0, best_previous, best_previous_state);
  for (int t = 1; t < T; ++t) {
    band_row_cost(t);
    const int previous_first = row_first[t - 1], previous_last = row_last[t - 1];
    for (int j = row_first[t]; j <= row_last[t]; ++j) {
      const double here = row_cost(j - row_first[t]);
      const size_t cell = index(t, j, 0);
      // Hold: the same j as frame t−1, one more repeat.
      if (j >= previous_first && j <= previous_last) {
        const size_t previous_cell = index(t - 1, j, 0);
        for (int h = 1; h < holds; ++h)
          if (cost[previous_cell + h - 1] + here < cost[cell + h])
            cost[cell + h] = cost[previous_cell + h - 1] + here,
                        from[cell + h] = static_cast<int>(previous_cell + h - 1);
      }
      // Advance by 1..max_step from the best repeat state of the cell it comes from.
      for (int step = 1; step <= options.max_step; ++step) {
        const int i = j - step;
        if (i < previous_first) break;
        if (i > previous_last) continue;
        const double candidate = best_previous[i - previous_first] + here;
        if (candidate < cost[cell])
          cost[cell] = candidate,
          from[cell] = static_cast<int>(best_previous_state[i - previous_first]);
      }
    }
    summarise_row(t, best_here, best_here_state);
    std::swap(best_previous, best_here);
    std::swap(best_previous_state, best_here_state);
  }
  if (row_last[T - 1] != J - 1) throw Error({{}, {}, "dtw"}, "the band excludes the last frame");
  size_t best = 0;
  double best_cost = kInfinity;
  for (int h = 0; h < holds; ++h)
    if (cost[index(T - 1, J - 1, h)] < best_cost)
      best_cost = cost[index(T - 1, J - 1, h)], best = index(T - 1, J - 1, h);
  if (!std::isfinite(best_cost))
    throw Error({{}, {}, "dtw"}, "no map reaches the last frame within the band and step limits (" +
                                     std::to_string(T) + " target frames, " + std::to_string(J) +
                                     " source frames)");
  DtwResult result;
  result.cost = best_cost;
  result.map.assign(T, 0);
  size_t state = best;
  for (int t = T - 1; t >= 0; --t) {
    const size_t cell = state / holds;
    result.map[t] = static_cast<int>(cell - offset[t]) + row_first[t];
    if (t > 0) state = static_cast<size_t>(from[state]);
  }
  return result;
}

}  // namespace mien
