#include "retime_plot.hpp"

#include <opencv2/imgproc.hpp>

#include "canvas.hpp"

#include <algorithm>

#include "mien/dtw.hpp"
#include "mien/expression_edit.hpp"

namespace mien::cli {
namespace {

constexpr int kPanel = 480;

// The smile strength: 0 at the neutral, 1 at the model's full smile.
double smile_strength(const FaceModel& model, const Eigen::VectorXd& beta) {
  return expression_strength(model, beta, {"mouthSmile_L", "mouthSmile_R"});
}

}  // namespace

void write_retime_plot(const std::string& path, const FaceModel& model, const FitSidecar& fit,
                       const RetimeSidecar& retime) {
  cv::Mat canvas(kPanel, 2 * kPanel, CV_8UC3, cv::Scalar(255, 255, 255));
  std::vector<Eigen::VectorXd> source, target;
  for (const FitFrame& f : fit.frames) source.push_back(f.beta);
  for (const RetimeFrame& f : retime.frames) target.push_back(f.target_beta);
  const int n = static_cast<int>(source.size());

  // Left: smile strength of the source (green), the target (blue) and the retimed faces (red).
  std::vector<double> src(n), tgt(n), used(n);
  for (int t = 0; t < n; ++t) {
    src[t] = smile_strength(model, source[t]);
    tgt[t] = smile_strength(model, target[t]);
  }
  for (int t = 0; t < n; ++t) used[t] = src[retime.frames[t].source_frame - fit.first_frame];
  double lo = std::min(
      {*std::min_element(src.begin(), src.end()), *std::min_element(tgt.begin(), tgt.end())});
  double hi = std::max(
      {*std::max_element(src.begin(), src.end()), *std::max_element(tgt.begin(), tgt.end())});
  if (hi - lo < 1e-9) hi = lo + 1;
  auto at = [&](int t, double v) {
    return cv::Point(40 + (kPanel - 60) * t / std::max(1, n - 1),
                     kPanel - 50 - static_cast<int>((kPanel - 110) * (v - lo) / (hi - lo)));
  };
  const std::vector<std::pair<const std::vector<double>*, cv::Scalar>> curves = {
      {&src, {0, 160, 0}}, {&tgt, {200, 60, 0}}, {&used, {0, 0, 220}}};
  for (const auto& [curve, colour] : curves)
    for (int t = 1; t < n; ++t)
      cv::line(canvas, at(t - 1, (*curve)[t - 1]), at(t, (*curve)[t]), colour, 2, cv::LINE_AA);
  cv::putText(canvas, "smile strength per frame", {12, 24}, cv::FONT_HERSHEY_SIMPLEX, 0.55,
              {0, 0, 0}, 1, cv::LINE_AA);
  cv::putText(canvas, "source beta", {12, 46}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 160, 0}, 1,
              cv::LINE_AA);
  cv::putText(canvas, "target beta'", {120, 46}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {200, 60, 0}, 1,
              cv::LINE_AA);
  cv::putText(canvas, "retimed (source at map(t))", {235, 46}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
              {0, 0, 220}, 1, cv::LINE_AA);

  // Right: the distance matrix (dark = close), target frames down, source frames across, and the
  // map.
  const Eigen::MatrixXd d = distance_matrix(target, source);
  const double dmax = std::max(1e-12, d.maxCoeff());
  const int size = kPanel - 70, left = kPanel + 40, top = 40;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const double v = d(std::min(n - 1, y * n / size), std::min(n - 1, x * n / size)) / dmax;
      const unsigned char g = static_cast<unsigned char>(255 * std::sqrt(v));
      canvas.at<cv::Vec3b>(top + y, left + x) = cv::Vec3b(g, g, g);
    }
  for (int t = 1; t < n; ++t) {
    auto p = [&](int i) {
      return cv::Point(left + (retime.frames[i].source_frame - fit.first_frame) * size / n,
                       top + i * size / n);
    };
    cv::line(canvas, p(t - 1), p(t), {0, 0, 230}, 2, cv::LINE_AA);
  }
  cv::putText(canvas, "DTW map over ||beta'_t - beta_j||", {left, 24}, cv::FONT_HERSHEY_SIMPLEX,
              0.55, {0, 0, 0}, 1, cv::LINE_AA);
  cv::putText(canvas, "source frame j ->", {left, top + size + 22}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
              {60, 60, 60}, 1, cv::LINE_AA);

  write_canvas(path, canvas);
}

}  // namespace mien::cli
