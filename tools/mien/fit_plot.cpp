#include "fit_plot.hpp"

#include <opencv2/imgproc.hpp>

#include "canvas.hpp"

#include <algorithm>
#include <cmath>

#include "mien/review/trajectory_pca.hpp"

namespace mien::cli {
namespace {

constexpr int kPanel = 480;

cv::Scalar hue(double u) {  // blue -> red along the shot
  return cv::Scalar(255 * (1 - u), 60, 255 * u);
}

void draw_trajectory(cv::Mat& canvas, const FitResult& result) {
  std::vector<Eigen::VectorXd> beta;
  for (const FitFrame& frame : result.frames) beta.push_back(frame.beta);
  const Eigen::MatrixXd p = principal_coordinates(beta, 3);
  // A fixed oblique view of the three principal coordinates.
  const double yaw = 0.6, tilt = 0.4;
  Eigen::MatrixXd xy(p.rows(), 2);
  for (Eigen::Index t = 0; t < p.rows(); ++t) {
    const double x = std::cos(yaw) * p(t, 0) + std::sin(yaw) * p(t, 2);
    const double z = -std::sin(yaw) * p(t, 0) + std::cos(yaw) * p(t, 2);
    xy(t, 0) = x;
    xy(t, 1) = std::cos(tilt) * p(t, 1) + std::sin(tilt) * z;
  }
  const Eigen::Vector2d low = xy.colwise().minCoeff(), high = xy.colwise().maxCoeff();
  const double scale = 0.75 * kPanel / std::max(1e-12, (high - low).maxCoeff());
  const Eigen::Vector2d centre = 0.5 * (low + high);
  auto at = [&](Eigen::Index t) {
    return cv::Point(
        static_cast<int>(kPanel / 2 + scale * (xy(t, 0) - centre.x())),  // below the titles
        static_cast<int>(kPanel / 2 + 20 - scale * (xy(t, 1) - centre.y())));
  };
  for (Eigen::Index t = 1; t < xy.rows(); ++t)
    cv::line(canvas, at(t - 1), at(t), hue(static_cast<double>(t) / xy.rows()), 2, cv::LINE_AA);
  cv::circle(canvas, at(0), 5, hue(0), cv::FILLED);
  // Frame numbers at both ends, and the principal axes as seen from the same view.
  const auto frame_label = [&](Eigen::Index t) {
    cv::putText(canvas, "frame " + std::to_string(result.frames[static_cast<size_t>(t)].frame),
                at(t) + cv::Point(8, 4), cv::FONT_HERSHEY_SIMPLEX, 0.42,
                hue(static_cast<double>(t) / xy.rows()), 1, cv::LINE_AA);
  };
  if (xy.rows() > 0) frame_label(0), frame_label(xy.rows() - 1);
  const cv::Point origin(40, kPanel - 40);
  const double axes[3][2] = {{std::cos(yaw), -std::sin(tilt) * std::sin(yaw)},
                             {0, std::cos(tilt)},
                             {std::sin(yaw), std::sin(tilt) * std::cos(yaw)}};
  for (int k = 0; k < 3; ++k) {
    const cv::Point tip =
        origin + cv::Point(static_cast<int>(30 * axes[k][0]), -static_cast<int>(30 * axes[k][1]));
    cv::arrowedLine(canvas, origin, tip, {120, 120, 120}, 1, cv::LINE_AA, 0, 0.2);
    cv::putText(canvas, "PC" + std::to_string(k + 1), tip + cv::Point(2, -2),
                cv::FONT_HERSHEY_SIMPLEX, 0.38, {80, 80, 80}, 1, cv::LINE_AA);
  }
  cv::putText(canvas, "expression trajectory (PCA, 3D)", {12, 24}, cv::FONT_HERSHEY_SIMPLEX, 0.55,
              {0, 0, 0}, 1, cv::LINE_AA);
  cv::putText(canvas, "first frame blue, last red", {12, 46}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
              {60, 60, 60}, 1, cv::LINE_AA);
}

void draw_energies(cv::Mat& canvas, const FitResult& result) {
  const int left = kPanel + 60, right = 2 * kPanel - 20, top = 40, bottom = kPanel - 50;
  const std::vector<std::pair<const char*, double EnergyRecord::*>> series = {
      {"total", &EnergyRecord::total},
      {"fitting", &EnergyRecord::fitting},
      {"identity prior", &EnergyRecord::identity_prior},
      {"expression prior", &EnergyRecord::expression_prior},
      {"temporal", &EnergyRecord::temporal}};
  const cv::Scalar colours[] = {{0, 0, 0}, {200, 80, 0}, {0, 150, 0}, {0, 0, 200}, {160, 0, 160}};
  double lo = 1e300, hi = 1e-300;
  for (const auto& e : result.energies)
    for (const auto& s : series) {
      const double v = e.*(s.second);
      if (v > 0) lo = std::min(lo, v), hi = std::max(hi, v);
    }
  const double log_lo = std::floor(std::log10(lo)), log_hi = std::ceil(std::log10(hi));
  const size_t n = std::max<size_t>(2, result.energies.size());
  auto point = [&](size_t i, double v) {
    const double y = (std::log10(std::max(v, lo)) - log_lo) / std::max(1e-12, log_hi - log_lo);
    return cv::Point(left + static_cast<int>((right - left) * i / (n - 1)),
                     bottom - static_cast<int>((bottom - top) * y));
  };
  cv::rectangle(canvas, {left, top}, {right, bottom}, {180, 180, 180});
  for (double d = log_lo; d <= log_hi; ++d) {
    const cv::Point p = point(0, std::pow(10.0, d));
    cv::putText(canvas, "1e" + std::to_string(static_cast<int>(d)), {left - 50, p.y + 4},
                cv::FONT_HERSHEY_SIMPLEX, 0.4, {80, 80, 80}, 1, cv::LINE_AA);
  }
  for (size_t k = 0; k < series.size(); ++k) {
    for (size_t i = 1; i < result.energies.size(); ++i)
      cv::line(canvas, point(i - 1, result.energies[i - 1].*(series[k].second)),
               point(i, result.energies[i].*(series[k].second)), colours[k], 2, cv::LINE_AA);
    cv::putText(canvas, series[k].first, {right - 150, top + 18 + 18 * static_cast<int>(k)},
                cv::FONT_HERSHEY_SIMPLEX, 0.45, colours[k], 1, cv::LINE_AA);
  }
  // Ticks where each iteration begins, numbered (every other one when they crowd).
  const int stride = result.iterations > 12 ? 2 : 1;
  for (size_t i = 0; i < result.energies.size(); ++i) {
    const int iteration = result.energies[i].iteration;
    if (i > 0 && result.energies[i - 1].iteration == iteration) continue;
    const cv::Point p(point(i, lo).x, bottom);
    cv::line(canvas, p, p + cv::Point(0, 5), {120, 120, 120});
    if (iteration % stride == 0)
      cv::putText(canvas, std::to_string(iteration), p + cv::Point(-4, 18),
                  cv::FONT_HERSHEY_SIMPLEX, 0.38, {80, 80, 80}, 1, cv::LINE_AA);
  }
  cv::putText(canvas, "energy after every step (log scale; 0 drawn at the floor)", {left - 40, 24},
              cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0}, 1, cv::LINE_AA);
  cv::putText(canvas,
              "iteration (" + std::to_string(result.iterations) + " iterations, " +
                  std::to_string(result.energies.size()) + " steps)",
              {left + 60, bottom + 38}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {60, 60, 60}, 1,
              cv::LINE_AA);
}

}  // namespace

void write_fit_plot(const std::string& path, const FitResult& result) {
  cv::Mat canvas(kPanel, 2 * kPanel, CV_8UC3, cv::Scalar(255, 255, 255));
  draw_trajectory(canvas, result);
  draw_energies(canvas, result);
  write_canvas(path, canvas);
}

}  // namespace mien::cli
