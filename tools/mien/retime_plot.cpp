#include "retime_plot.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "canvas.hpp"
#include "mien/edit/dtw.hpp"
#include "mien/pixels/edit_frames.hpp"

namespace mien::cli {
namespace {

constexpr int kPanel = 480;

// A tick spacing of 1, 2 or 5 × 10^k that puts at most about `count` ticks on `span`.
double tick_step(double span, int count) {
  const double raw = std::max(1e-12, span / count);
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0})
    if (m * power >= raw) return m * power;
  return 10 * power;
}

void label(cv::Mat& canvas, const std::string& text, cv::Point at, double size = 0.4,
           cv::Scalar colour = {60, 60, 60}) {
  cv::putText(canvas, text, at, cv::FONT_HERSHEY_SIMPLEX, size, colour, 1, cv::LINE_AA);
}

std::string number(double v, int decimals) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  return text;
}

// The frames the edits change: from the first edit's first frame to the last one's last
// (an edit without a range, or an identity edit, covers the shot).
std::pair<int, int> edited_range(const EditSpec& spec, const FitSidecar& fit) {
  int first = fit.last_frame, last = fit.first_frame;
  for (const ExpressionEdit& edit : spec.edits) {
    first = std::min(first, edit.first_frame.value_or(fit.first_frame));
    last = std::max(last, edit.last_frame.value_or(fit.last_frame));
  }
  return {first, last};
}

}  // namespace

void write_retime_plot(const std::string& path, const FaceModel& model, const FitSidecar& fit,
                       const RetimeSidecar& retime, const EditSpec& spec, const FitSidecar* refit) {
  cv::Mat canvas(kPanel, 2 * kPanel, CV_8UC3, cv::Scalar(255, 255, 255));
  // What to measure: the components the magnitude edits name; with none, the smile.
  std::vector<std::string> names;
  for (const ExpressionEdit& edit : spec.edits)
    for (const std::string& name : edit.components)
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  std::string what;
  for (const std::string& name : names) what += (what.empty() ? "" : "+") + name;
  if (names.empty()) {
    names = {"mouthSmile_L", "mouthSmile_R"};
    what = "smile (whole beta edited)";
  }
  const auto [edit_first, edit_last] = edited_range(spec, fit);
  const int first = std::max(fit.first_frame, edit_first - kRetimePlotMargin),
            last = std::min(fit.last_frame, edit_last + kRetimePlotMargin);
  const int n = last - first + 1;
  const auto source_beta = [&](int frame) -> const Eigen::VectorXd& {
    return fit.frames[static_cast<size_t>(frame - fit.first_frame)].beta;
  };
  const auto retimed = [&](int frame) -> const RetimeFrame& {
    return retime.frames[static_cast<size_t>(frame - fit.first_frame)];
  };

  // Left: strength of the source (green), the target (blue) and the retimed faces (red).
  std::vector<double> src(n), tgt(n), used(n), check;
  for (int i = 0; i < n; ++i) {
    src[i] = expression_strength(model, source_beta(first + i), names);
    tgt[i] = expression_strength(model, retimed(first + i).target_beta, names);
    used[i] = expression_strength(model, source_face(fit, retimed(first + i)).beta, names);
  }
  // The re-fit of the edited frames, where it holds the frame (else the target's value, drawn
  // over it).
  if (refit)
    for (int i = 0; i < n; ++i) {
      const int frame = first + i;
      const FitFrame* refitted = refit->find(frame);
      check.push_back(refitted ? expression_strength(model, refitted->beta, names)
                               : tgt[static_cast<size_t>(i)]);
    }
  double lo = std::min({*std::min_element(src.begin(), src.end()),
                        *std::min_element(tgt.begin(), tgt.end()),
                        *std::min_element(used.begin(), used.end())});
  double hi = std::max({*std::max_element(src.begin(), src.end()),
                        *std::max_element(tgt.begin(), tgt.end()),
                        *std::max_element(used.begin(), used.end())});
  if (!check.empty()) {
    lo = std::min(lo, *std::min_element(check.begin(), check.end()));
    hi = std::max(hi, *std::max_element(check.begin(), check.end()));
  }
  if (hi - lo < 1e-9) hi = lo + 1;
  const int left = 60, right = kPanel - 20, top = 60, bottom = kPanel - 60;
  auto at = [&](double frame, double v) {
    return cv::Point(left + static_cast<int>((right - left) * (frame - first) / std::max(1, n - 1)),
                     bottom - static_cast<int>((bottom - top) * (v - lo) / (hi - lo)));
  };
  cv::rectangle(canvas, {left, top}, {right, bottom}, {180, 180, 180});
  const double frame_step = tick_step(n, 5);
  for (double f = std::ceil(first / frame_step) * frame_step; f <= last; f += frame_step) {
    const cv::Point p = at(f, lo);
    cv::line(canvas, p, p + cv::Point(0, 5), {120, 120, 120});
    label(canvas, std::to_string(static_cast<int>(f)), p + cv::Point(-14, 20));
  }
  const double value_step = tick_step(hi - lo, 5);
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(value_step))));
  for (double v = std::ceil(lo / value_step) * value_step; v <= hi + 1e-12; v += value_step) {
    const cv::Point p = at(first, v);
    cv::line(canvas, p, p - cv::Point(5, 0), {120, 120, 120});
    label(canvas, number(v, decimals), p + cv::Point(-50, 4));
  }
  if (edit_first > first || edit_last < last)  // the edited range's ends, dashed by gaps
    for (const int f : {edit_first, edit_last})
      for (int y = top; y < bottom; y += 8)
        cv::line(canvas, {at(f, lo).x, y}, {at(f, lo).x, std::min(bottom, y + 4)}, {170, 170, 170});
  std::vector<std::pair<const std::vector<double>*, cv::Scalar>> curves = {
      {&src, {0, 160, 0}}, {&tgt, {200, 60, 0}}, {&used, {0, 0, 220}}};
  if (!check.empty()) curves.push_back({&check, {160, 0, 160}});
  for (const auto& [curve, colour] : curves)
    for (int i = 1; i < n; ++i)
      cv::line(canvas, at(first + i - 1, (*curve)[i - 1]), at(first + i, (*curve)[i]), colour, 2,
               cv::LINE_AA);
  label(canvas, "strength: " + what, {12, 22}, 0.5, {0, 0, 0});
  label(canvas, "source beta_t", {12, 44}, 0.45, {0, 160, 0});
  label(canvas, "target beta'_t", {130, 44}, 0.45, {200, 60, 0});
  label(canvas, "retimed beta_s(t)", {255, 44}, 0.45, {0, 0, 220});
  if (!check.empty()) label(canvas, "re-fit", {410, 44}, 0.45, {160, 0, 160});
  label(canvas, "output frame t", {left + (right - left) / 2 - 50, kPanel - 15}, 0.45);

  // Right: the distance matrix (dark = close) over the same frames, output frames down, the
  // source frames across (as far as the map reaches), and the map.
  int source_first = first, source_last = last;
  for (int f = first; f <= last; ++f) {
    source_first = std::min(source_first, retimed(f).source_before());
    source_last = std::max(source_last, static_cast<int>(std::ceil(retimed(f).source_position)));
  }
  const int m = source_last - source_first + 1;
  std::vector<Eigen::VectorXd> target, source;
  for (int f = first; f <= last; ++f) target.push_back(retimed(f).target_beta);
  for (int f = source_first; f <= source_last; ++f) source.push_back(source_beta(f));
  const Eigen::MatrixXd d = distance_matrix(target, source);
  const double dmax = std::max(1e-12, d.maxCoeff());
  const int size = kPanel - 120, mleft = kPanel + 70, mtop = 60;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const double v = d(std::min(n - 1, y * n / size), std::min(m - 1, x * m / size)) / dmax;
      const unsigned char g = static_cast<unsigned char>(255 * std::sqrt(v));
      canvas.at<cv::Vec3b>(mtop + y, mleft + x) = cv::Vec3b(g, g, g);
    }
  auto cell = [&](double source_position, int frame) {
    return cv::Point(mleft + static_cast<int>((source_position - source_first + 0.5) * size / m),
                     mtop + static_cast<int>((frame - first + 0.5) * size / n));
  };
  for (int f = first + 1; f <= last; ++f)
    cv::line(canvas, cell(retimed(f - 1).source_position, f - 1), cell(retimed(f).source_position, f),
             {0, 0, 230}, 2, cv::LINE_AA);
  const double source_step = tick_step(m, 4);
  for (double f = std::ceil(source_first / source_step) * source_step; f <= source_last;
       f += source_step) {
    const cv::Point p(cell(static_cast<int>(f), first).x, mtop + size);
    cv::line(canvas, p, p + cv::Point(0, 5), {120, 120, 120});
    label(canvas, std::to_string(static_cast<int>(f)), p + cv::Point(-14, 20));
  }
  for (double f = std::ceil(first / frame_step) * frame_step; f <= last; f += frame_step) {
    const cv::Point p(mleft, cell(source_first, static_cast<int>(f)).y);
    cv::line(canvas, p, p - cv::Point(5, 0), {120, 120, 120});
    label(canvas, std::to_string(static_cast<int>(f)), p + cv::Point(-45, 4));
  }
  label(canvas, "source position s(t) over ||beta'_t - beta_j||", {mleft - 40, 22}, 0.5, {0, 0, 0});
  label(canvas, "output frame t (down), source frame j (across)", {mleft - 40, 44}, 0.42);
  label(canvas, "source frame j", {mleft + size / 2 - 50, kPanel - 15}, 0.45);

  write_canvas(path, canvas);
}

}  // namespace mien::cli
