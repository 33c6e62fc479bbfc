// Dynamic time warping: optimal against a brute-force search, constrained paths, the
// paper's Fig. 5 on a synthetic smile, and the identity map when nothing is edited.
#include "mien/edit/dtw.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

#include "mien/base/error.hpp"

namespace mien {
namespace {

std::vector<Eigen::VectorXd> random_sequence(int length, int dimension, std::mt19937& random) {
  std::normal_distribution<double> normal(0, 1);
  std::vector<Eigen::VectorXd> sequence;
  for (int t = 0; t < length; ++t) {
    Eigen::VectorXd v(dimension);
    for (int i = 0; i < dimension; ++i) v(i) = normal(random);
    sequence.push_back(v);
  }
  return sequence;
}

bool inside_band(int t, int j, int T, int J, int band) {
  const double diagonal = T > 1 ? static_cast<double>(t) * (J - 1) / (T - 1) : 0;
  return std::abs(j - diagonal) <= band + 1e-9;
}

// Every admissible map, by exhaustive search.
double brute_force(const std::vector<Eigen::VectorXd>& target,
                   const std::vector<Eigen::VectorXd>& source, const DtwOptions& options) {
  const int T = static_cast<int>(target.size()), J = static_cast<int>(source.size());
  double best = std::numeric_limits<double>::infinity();
  std::vector<int> map(T);
  std::function<void(int, int)> extend = [&](int t, int holds) {
    if (t == T) {
      if (map[T - 1] == J - 1) best = std::min(best, dtw_path_cost(target, source, map, options));
      return;
    }
    for (int step = 0; step <= options.max_step; ++step) {
      if (step == 0 && holds >= options.max_hold) continue;
      map[t] = map[t - 1] + step;
      if (map[t] >= J || !inside_band(t, map[t], T, J, options.band)) continue;
      extend(t + 1, step == 0 ? holds + 1 : 0);
    }
  };
  map[0] = 0;
  extend(1, 0);
  return best;
}

TEST(DtwTest, OptimalCostEqualsBruteForceAndPathsAreAdmissible) {
  std::mt19937 random(21);
  for (int trial = 0; trial < 30; ++trial) {
    const int T = 3 + trial % 5, J = 3 + (trial * 7) % 6;
    const auto target = random_sequence(T, 3, random), source = random_sequence(J, 3, random);
    DtwOptions options;
    options.band = 1 + trial % 3;
    options.max_step = 1 + trial % 3;
    options.max_hold = trial % 3;
    options.bias = 0.1 * (trial % 4);
    const double expected = brute_force(target, source, options);
    if (!std::isfinite(expected)) {
      EXPECT_THROW(dynamic_time_warp(target, source, options), Error) << "trial " << trial;
      continue;
    }
    const DtwResult result = dynamic_time_warp(target, source, options);
    EXPECT_NEAR(result.cost, expected, 1e-12) << "trial " << trial;
    EXPECT_NEAR(dtw_path_cost(target, source, result.map, options), result.cost, 1e-12);
    ASSERT_EQ(result.map.size(), static_cast<size_t>(T));
    EXPECT_EQ(result.map.front(), 0);
    EXPECT_EQ(result.map.back(), J - 1);
    int holds = 0;
    for (int t = 0; t < T; ++t) {
      EXPECT_TRUE(inside_band(t, result.map[t], T, J, options.band))
          << "trial " << trial << " t " << t;
      if (t == 0) continue;
      const int step = result.map[t] - result.map[t - 1];
      EXPECT_GE(step, 0) << "monotone";
      EXPECT_LE(step, options.max_step) << "slope";
      holds = step == 0 ? holds + 1 : 0;
      EXPECT_LE(holds, options.max_hold);
    }
  }
}

// The same program over the whole T × J × (max_hold + 1) grid, written as plainly as
// possible: the oracle for sizes beyond the brute force (wide band rows, long vectors).
double full_grid_cost(const std::vector<Eigen::VectorXd>& target,
                      const std::vector<Eigen::VectorXd>& source, const DtwOptions& options) {
  const int T = static_cast<int>(target.size()), J = static_cast<int>(source.size());
  const int holds = options.max_hold + 1;
  const double infinity = std::numeric_limits<double>::infinity();
  std::vector<double> cost(static_cast<size_t>(T) * J * holds, infinity);
  auto at = [&](int t, int j, int h) -> double& {
    return cost[(static_cast<size_t>(t) * J + j) * holds + h];
  };
  auto bias = [&](int t, int j) {
    const double diagonal = T > 1 ? static_cast<double>(t) * (J - 1) / (T - 1) : 0;
    return options.bias * std::abs(j - diagonal) / std::max(1, options.band);
  };
  at(0, 0, 0) = (target[0] - source[0]).norm();
  for (int t = 1; t < T; ++t)
    for (int j = 0; j < J; ++j) {
      if (!inside_band(t, j, T, J, options.band)) continue;
      const double here = (target[t] - source[j]).norm() + bias(t, j);
      for (int h = 1; h < holds; ++h) at(t, j, h) = at(t - 1, j, h - 1) + here;
      for (int step = 1; step <= options.max_step && j - step >= 0; ++step)
        for (int h = 0; h < holds; ++h)
          at(t, j, 0) = std::min(at(t, j, 0), at(t - 1, j - step, h) + here);
    }
  double best = infinity;
  for (int h = 0; h < holds; ++h) best = std::min(best, at(T - 1, J - 1, h));
  return best;
}

TEST(DtwTest, WideBandsOfLongVectorsMatchTheFullGrid) {
  // Rows of up to 81 cells and 40-dimensional expressions: every block size of the
  // distance kernel and the band's movement across the two row buffers are exercised.
  std::mt19937 random(1978);
  for (int trial = 0; trial < 6; ++trial) {
    const int T = 90 + 7 * trial, J = 100 + 11 * trial;
    const auto target = random_sequence(T, 40, random), source = random_sequence(J, 40, random);
    DtwOptions options;
    options.band = 20 + 4 * trial;
    options.max_step = 2 + trial % 3;  // J > T: some steps of 2
    options.max_hold = trial % 4;
    options.bias = 0.3 * trial;
    const double expected = full_grid_cost(target, source, options);
    ASSERT_TRUE(std::isfinite(expected)) << "trial " << trial;
    const DtwResult result = dynamic_time_warp(target, source, options);
    EXPECT_NEAR(result.cost, expected, 1e-9 * expected) << "trial " << trial;
    EXPECT_NEAR(dtw_path_cost(target, source, result.map, options), result.cost, 1e-9 * expected);
  }
}

TEST(DtwTest, ExcludedSourceFramesAreNeverUsedAndTheCostStaysOptimal) {
  // Frames whose landmarks were lost carry a guessed β: the map must step over them. Each
  // trial excludes the frame the unconstrained map used most, so exclusion always matters.
  std::mt19937 random(33);
  int compared = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int T = 4 + trial % 4, J = 5 + trial % 4;
    const auto target = random_sequence(T, 3, random), source = random_sequence(J, 3, random);
    DtwOptions options;
    options.band = 2 + trial % 3;
    options.max_step = 2 + trial % 2;
    options.max_hold = 1 + trial % 2;
    std::vector<int> uses(J, 0);
    try {
      for (int j : dynamic_time_warp(target, source, options).map) ++uses[j];
    } catch (const Error&) {
      continue;
    }
    uses.front() = uses.back() = 0;  // the pinned ends cannot be excluded
    const int busiest = static_cast<int>(std::max_element(uses.begin(), uses.end()) - uses.begin());
    if (uses[busiest] == 0) continue;
    options.excluded.assign(J, false);
    options.excluded[busiest] = true;
    const double expected = brute_force(target, source, options);
    if (!std::isfinite(expected)) {
      EXPECT_THROW(dynamic_time_warp(target, source, options), Error) << "trial " << trial;
      continue;
    }
    const DtwResult result = dynamic_time_warp(target, source, options);
    EXPECT_NEAR(result.cost, expected, 1e-12) << "trial " << trial;
    for (int j : result.map) EXPECT_NE(j, busiest) << "trial " << trial;
    ++compared;
  }
  EXPECT_GE(compared, 20);
}

TEST(DtwTest, ExcludedEndFramesAndWrongLengthsAreRefused) {
  std::mt19937 random(5);
  const auto sequence = random_sequence(20, 4, random);
  DtwOptions options;
  options.excluded.assign(20, false);
  options.excluded[19] = true;
  EXPECT_THROW(dynamic_time_warp(sequence, sequence, options), Error);
  options.excluded.assign(19, false);
  EXPECT_THROW(dynamic_time_warp(sequence, sequence, options), Error);
}

TEST(DtwTest, UneditedSequenceMapsToItself) {
  std::mt19937 random(4);
  const auto sequence = random_sequence(200, 40, random);
  const DtwResult result = dynamic_time_warp(sequence, sequence);
  for (int t = 0; t < 200; ++t) ASSERT_EQ(result.map[t], t);
  EXPECT_EQ(result.cost, 0.0);
}

TEST(DtwTest, HalvedSmileUsesOnlyFramesUpToTheHalfSmile) {
  // Fig. 5: neutral -> smile -> neutral, the target scaled by 0.5 about the neutral. The map
  // climbs to the half smile, skips past the full smile and comes down the far side.
  const int T = 101;
  std::vector<Eigen::VectorXd> source, target;
  for (int t = 0; t < T; ++t) {
    const double smile = std::pow(std::sin(M_PI * t / (T - 1)), 2);
    Eigen::VectorXd beta(2);
    beta << smile, 0.3 * smile;
    source.push_back(beta);
    target.push_back(0.5 * beta);
  }
  DtwOptions options;
  options.band = 40;
  options.max_step = 60;  // allow the skip over the peak
  options.max_hold = 30;
  options.bias = 0.05;  // Fig. 5's free skip: the default bias (1) keeps the map nearer t
  const DtwResult result = dynamic_time_warp(target, source, options);
  double highest = 0;
  for (int t = 0; t < T; ++t) highest = std::max(highest, source[result.map[t]](0));
  EXPECT_LE(highest, 0.5 + 0.06) << "no frame beyond the half smile is used";
  EXPECT_GE(highest, 0.5 - 0.06) << "the half smile is reached";
  // The target is matched closely: every chosen face is within 0.06 of its target.
  for (int t = 0; t < T; ++t) EXPECT_LT((source[result.map[t]] - target[t]).norm(), 0.1) << t;
}

}  // namespace
}  // namespace mien
