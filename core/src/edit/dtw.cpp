#include "mien/edit/dtw.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "mien/base/error.hpp"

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

bool is_excluded(const DtwOptions& options, int j) {
  return !options.excluded.empty() && options.excluded[static_cast<size_t>(j)];
}

double local_cost(const std::vector<Eigen::VectorXd>& target,
                  const std::vector<Eigen::VectorXd>& source, const Band& band,
                  const DtwOptions& options, int t, int j) {
  if (is_excluded(options, j)) return kInfinity;
  return (target[t] - source[j]).norm() +
         options.bias * std::abs(j - band.diagonal(t)) / std::max(1, band.width);
}

using Choice = std::uint16_t;  // per cell: step · holds + repeat state of the cell advanced from

// The local costs of one band row, out[k] = ‖β'_t − β_{first+k}‖₂ + bias · |first + k − diagonal|
// for k < width, with `source` pointing at frame `first` of J × dimension column-major
// storage (each dimension contiguous over frames).
// Blocks of 8 frames keep their sums in registers over all dimensions. The function is
// compiled for AVX-512, AVX2 and baseline x86-64 and the loader picks what the CPU has: the
// distances are most of the DTW's time, and farm machines differ. Not under ThreadSanitizer
// (GCC's -fsanitize=thread): the clones' resolver runs while the loader relocates the
// program, before TSan's runtime is set up, and its instrumented entry crashed every `mien`
// command with SIGSEGV before main.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__SANITIZE_THREAD__)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
void band_costs(const double* source, Eigen::Index length, Eigen::Index dimension,
                const double* target, int first, int width, double diagonal, double bias,
                double* out) {
  typedef double Block __attribute__((vector_size(64)));  // 8 frames
  constexpr int kBlock = 8;
  // An unaligned load (by reference: returning a vector type would change the ABI).
  auto load = [](Block& block, const double* p) { std::memcpy(&block, p, sizeof block); };
  int k = 0;
  // Four blocks at a time: four independent sums hide the latency of the multiply-adds.
  for (; k + 4 * kBlock <= width; k += 4 * kBlock) {
    Block sum[4] = {};
    for (Eigen::Index d = 0; d < dimension; ++d) {
      const double* column = source + d * length + k;
      for (int b = 0; b < 4; ++b) {
        Block column_block;
        load(column_block, column + b * kBlock);
        const Block difference = column_block - target[d];
        sum[b] += difference * difference;
      }
    }
    std::memcpy(out + k, sum, sizeof sum);
  }
  for (; k + kBlock <= width; k += kBlock) {
    Block sum = {};
    for (Eigen::Index d = 0; d < dimension; ++d) {
      Block column_block;
      load(column_block, source + d * length + k);
      const Block difference = column_block - target[d];
      sum += difference * difference;
    }
    std::memcpy(out + k, &sum, sizeof sum);
  }
  for (; k < width; ++k) {
    double sum = 0;
    for (Eigen::Index d = 0; d < dimension; ++d) {
      const double difference = source[d * length + k] - target[d];
      sum += difference * difference;
    }
    out[k] = sum;
  }
  // Vectorised: edit/dtw.cpp is built with -fno-math-errno (sqrt of a sum of squares never fails).
  for (k = 0; k < width; ++k) out[k] = std::sqrt(out[k]) + bias * std::abs(first + k - diagonal);
}

// Local costs of one band row: ‖β'_t − β_j‖₂ plus the bias toward the diagonal. The source
// is stored once with each expression dimension contiguous over j, as band_costs reads it.
class BandRowDistances {
 public:
  BandRowDistances(const std::vector<Eigen::VectorXd>& source, const Band& band, double bias,
                   const std::vector<bool>& excluded)
      : band_(band), bias_per_frame_(bias / std::max(1, band.width)) {
    for (size_t j = 0; j < excluded.size(); ++j)
      if (excluded[j]) excluded_.push_back(static_cast<int>(j));
    by_dimension_.resize(static_cast<Eigen::Index>(source.size()), source.front().size());
    for (size_t j = 0; j < source.size(); ++j)
      by_dimension_.row(static_cast<Eigen::Index>(j)) = source[j].transpose();
  }
  // Row t's cells j = first .. first + width − 1 (the caller has the band's limits).
  void row(const Eigen::VectorXd& target, int t, int first, int width, Eigen::ArrayXd& out) const {
    const Eigen::Index length = by_dimension_.rows(), dimension = by_dimension_.cols();
    const double* source = by_dimension_.data() + first;
    band_costs(source, length, dimension, target.data(), first, width, band_.diagonal(t),
               bias_per_frame_, out.data());
    // An excluded frame costs infinity: no finite path passes through it.
    for (auto j = std::lower_bound(excluded_.begin(), excluded_.end(), first);
         j != excluded_.end() && *j < first + width; ++j)
      out(*j - first) = kInfinity;
  }

 private:
  Band band_;
  double bias_per_frame_;
  std::vector<int> excluded_;     // ascending source frames
  Eigen::MatrixXd by_dimension_;  // J × dimension
};

// The DP's state after one frame t, indexed by source frame j: cost(h)[j] of reaching j in
// repeat state h, best[j] and best_state[j] the cheapest state (what an advance out of j
// starts from). Infinite outside the row's band. Arrays begin `padding` cells before j = 0,
// so that j − step needs no bounds check. States are doubles so that the row kernel's
// compare-and-select runs in one vector width.
struct DtwRow {
  DtwRow(int holds, int length, int padding)
      : storage(static_cast<size_t>(holds + 2) * (length + padding), kInfinity),
        stride(length + padding),
        padding(padding),
        holds(holds) {}
  double* cost(int h) { return storage.data() + static_cast<size_t>(h) * stride + padding; }
  double* best() { return cost(holds); }
  double* best_state() { return cost(holds + 1); }
  // Sets cells [begin, end) of every array back to infinity (no longer in the band).
  void clear(int begin, int end) {
    for (int a = 0; a < holds + 2; ++a) std::fill(cost(a) + begin, cost(a) + end, kInfinity);
  }
  std::vector<double> storage;
  int stride, padding, holds;
};

// One frame of the DP: the row of cells j = first .. first + width − 1 from the previous
// row, given each cell's local cost `here`. Writes, per cell, the code of the advance that
// reached its state 0 (step · holds + repeat state it left). Plain loops over contiguous
// cells, compiled per instruction set like band_costs (and not under TSan either).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__SANITIZE_THREAD__)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
void dtw_row(DtwRow& previous, DtwRow& current, const double* here, int first, int width,
             int steps, Choice* advance) {
  const int holds = current.holds;
  // Hold: state h of j comes from state h − 1 of the same j.
  for (int h = 1; h < holds; ++h) {
    const double* from = previous.cost(h - 1) + first;
    double* to = current.cost(h) + first;
    for (int k = 0; k < width; ++k) to[k] = from[k] + here[k];
  }
  // Advance by 1..max_step from the cheapest state of the cell it leaves; ties go to the
  // shortest step. `code` lives in best_state until the summary below.
  const double *best_from = previous.best() + first, *state_from = previous.best_state() + first;
  double *to = current.cost(0) + first, *code = current.best_state() + first;
  for (int k = 0; k < width; ++k) {
    to[k] = best_from[k - 1];
    code[k] = holds + state_from[k - 1];
  }
  for (int step = 2; step <= steps; ++step) {
    const double step_code = step * holds;  // a double: the loop stays in one vector width
    for (int k = 0; k < width; ++k) {
      const double candidate = best_from[k - step];
      const bool cheaper = candidate < to[k];
      code[k] = cheaper ? step_code + state_from[k - step] : code[k];
      to[k] = cheaper ? candidate : to[k];
    }
  }
  for (int k = 0; k < width; ++k) {
    to[k] += here[k];
    advance[k] = static_cast<Choice>(code[k]);
  }
  // The cheapest state per cell; ties go to the fewest repeats.
  double *best = current.best() + first, *state = current.best_state() + first;
  std::copy_n(to, width, best);
  std::fill_n(state, width, 0.0);
  for (int h = 1; h < holds; ++h) {
    const double* cost = current.cost(h) + first;
    const double repeats = h;
    for (int k = 0; k < width; ++k) {
      const bool cheaper = cost[k] < best[k];
      state[k] = cheaper ? repeats : state[k];
      best[k] = cheaper ? cost[k] : best[k];
    }
  }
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

void DtwOptions::validate() const {
  const auto check = [](double value, double low, double high, const char* name) {
    if (!std::isfinite(value) || value < low || value > high)
      throw Error({{}, {}, name}, "is " + std::to_string(value) + ": must be from " +
                                      std::to_string(low) + " to " + std::to_string(high));
  };
  check(band, 0, 100000, "band");  // 0: the identity map
  check(max_step, 1, 100, "max_step");
  check(max_hold, 0, 100, "max_hold");
  check(bias, 0, 1e6, "bias");
}

DtwResult dynamic_time_warp(const std::vector<Eigen::VectorXd>& target,
                            const std::vector<Eigen::VectorXd>& source, const DtwOptions& options) {
  options.validate();
  const int T = static_cast<int>(target.size()), J = static_cast<int>(source.size());
  if (T == 0 || J == 0) throw Error({{}, {}, "dtw"}, "needs non-empty target and source sequences");
  if (options.band < 0 || options.max_step < 1 || options.max_hold < 0)
    throw Error({{}, {}, "dtw"}, "band must be >= 0, max_step >= 1, max_hold >= 0");
  for (const auto* sequence : {&target, &source})
    for (const Eigen::VectorXd& v : *sequence)
      if (v.size() != source.front().size())
        throw Error({{}, {}, "dtw"}, "target and source expressions differ in length (" +
                                         std::to_string(v.size()) + " and " +
                                         std::to_string(source.front().size()) + ")");
  if (!options.excluded.empty() && options.excluded.size() != source.size())
    throw Error({{}, {}, "dtw"}, "excluded has " + std::to_string(options.excluded.size()) +
                                     " entries for " + std::to_string(source.size()) +
                                     " source frames");
  for (const int end : {0, static_cast<int>(source.size()) - 1})
    if (is_excluded(options, end))
      throw Error({{}, {}, "dtw"}, "source frame " + std::to_string(end) +
                                       " is excluded, but the map starts and ends on the source's "
                                       "first and last frames");
  const int holds = options.max_hold + 1;  // state: how often the current j repeats (0..max_hold)
  const int steps = options.max_step;
  if ((steps + 1) * holds > std::numeric_limits<Choice>::max())
    throw Error({{}, {}, "dtw"}, "max_step and max_hold too large (at most " +
                                     std::to_string(std::numeric_limits<Choice>::max()) +
                                     " step and repeat combinations)");
  const Band band{J, T, options.band};
  std::vector<int> row_first(T), row_last(T), offset(T + 1, 0);
  for (int t = 0; t < T; ++t) {
    row_first[t] = band.first(t);
    row_last[t] = band.last(t);
    offset[t + 1] = offset[t] + std::max(0, row_last[t] - row_first[t] + 1);
  }
  if (row_first[0] != 0) throw Error({{}, {}, "dtw"}, "the band excludes the first frame");
  if (row_last[T - 1] != J - 1) throw Error({{}, {}, "dtw"}, "the band excludes the last frame");
  int widest = 0;
  for (int t = 0; t < T; ++t) widest = std::max(widest, row_last[t] - row_first[t] + 1);

  const BandRowDistances distances(source, band, options.bias, options.excluded);
  // Only two rows of costs live at a time; the path is recovered from one small code per
  // cell: which advance (and from which repeat state) reached its state 0. A repeat state
  // h > 0 always comes from state h − 1 of the same j one frame earlier, so it needs none.
  std::vector<Choice> advance(static_cast<size_t>(offset[T]), 0);
  DtwRow previous(holds, J, steps), current(holds, J, steps);
  Eigen::ArrayXd here(widest);

  distances.row(target[0], 0, 0, row_last[0] + 1, here);
  previous.cost(0)[0] = here(0);
  previous.best()[0] = here(0);
  previous.best_state()[0] = 0;
  for (int t = 1; t < T; ++t) {
    const int first = row_first[t], width = row_last[t] - first + 1;
    // `current` holds frame t − 2: cells left of this row are no longer in the band.
    if (t >= 2) current.clear(row_first[t - 2], first);
    distances.row(target[t], t, first, width, here);
    dtw_row(previous, current, here.data(), first, width, steps, advance.data() + offset[t]);
    std::swap(previous, current);
  }
  // `previous` now holds the last row; its last cell is j = J − 1.
  int state = 0;
  double best_cost = kInfinity;
  for (int h = 0; h < holds; ++h)
    if (previous.cost(h)[J - 1] < best_cost) best_cost = previous.cost(h)[J - 1], state = h;
  if (!std::isfinite(best_cost))
    throw Error({{}, {}, "dtw"}, "no map reaches the last frame within the band and step limits (" +
                                     std::to_string(T) + " target frames, " + std::to_string(J) +
                                     " source frames)");
  DtwResult result;
  result.cost = best_cost;
  result.map.assign(T, 0);
  int j = J - 1;
  for (int t = T - 1; t >= 0; --t) {
    result.map[t] = j;
    if (t == 0) break;
    if (state > 0) {
      --state;  // a hold: same j, one repeat fewer
    } else {
      const Choice choice = advance[static_cast<size_t>(offset[t]) + (j - row_first[t])];
      j -= choice / holds;
      state = choice % holds;
    }
  }
  return result;
}

}  // namespace mien
