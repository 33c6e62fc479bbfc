#include "mien/pixels/frame_interpolation.hpp"

#include <algorithm>
#include <cmath>

#include "mien/base/error.hpp"
#include "mien/image/warp.hpp"

namespace mien {
namespace {

// The field's displacement at a point (image coordinates), bilinear, clamped to its bounds.
Eigen::Vector2f flow_at(const FlowField& field, double x, double y) {
  const Rect& b = field.bounds;
  const double fx = std::clamp(x - 0.5, double(b.x), double(b.x + b.width - 1));
  const double fy = std::clamp(y - 0.5, double(b.y), double(b.y + b.height - 1));
  const int x0 = static_cast<int>(std::floor(fx)), y0 = static_cast<int>(std::floor(fy));
  const int x1 = std::min(x0 + 1, b.x + b.width - 1), y1 = std::min(y0 + 1, b.y + b.height - 1);
  const float wx = static_cast<float>(fx - x0), wy = static_cast<float>(fy - y0);
  return (1 - wy) * ((1 - wx) * field.at(x0, y0) + wx * field.at(x1, y0)) +
         wy * ((1 - wx) * field.at(x0, y1) + wx * field.at(x1, y1));
}

// How far the flow from a point and the flow back from where it lands disagree, in pixels.
double round_trip_error(const FlowField& there, const FlowField& back, double x, double y) {
  const Eigen::Vector2f d = flow_at(there, x, y);
  return (d + flow_at(back, x + d.x(), y + d.y())).norm();
}

// All channels of `view` at a point, eight at a time (sample_bicubic's most).
void sample_all(const ConstImageView& view, double x, double y, float* out) {
  for (int c = 0; c < view.channels; c += 8) {
    ConstImageView part = view;
    part.data = view.data + c;
    sample_bicubic(part, x, y, std::min(8, view.channels - c), out + c);
  }
}

}  // namespace

FrameInterpolationPlan plan_frame_interpolation(const ConstImageView& before,
                                                const ConstImageView& after, DisPreset preset) {
  const Rect common = intersect(before.bounds, after.bounds);
  if (is_empty(common)) throw Error({}, "frame interpolation: the two frames share no pixels");
  return {background_flow(before, after, common, preset),
          background_flow(after, before, common, preset)};
}

void render_interpolated_frame(const ConstImageView& before, const ConstImageView& after,
                               double after_weight, const FrameInterpolationPlan& plan,
                               const ImageView& out, const Rect& roi) {
  if (!(after_weight >= 0 && after_weight <= 1))
    throw Error({}, "frame interpolation: the weight of the frame after must be from 0 to 1");
  if (before.channels != after.channels || out.channels != before.channels)
    throw Error({}, "frame interpolation: the frames and the output differ in channels");
  if (!contains(plan.forward.bounds, roi) || !contains(out.bounds, roi))
    throw Error({}, "frame interpolation: the region lies outside the frames' common pixels");
  const int channels = before.channels;
  const double f = after_weight;
  if (f == 0 || f == 1) {
    const ConstImageView& whole = f == 0 ? before : after;
    for (int y = roi.y; y < roi.y + roi.height; ++y)
      std::copy_n(whole.pixel(roi.x, y), static_cast<size_t>(roi.width) * channels,
                  out.pixel(roi.x, y));
    return;
  }
  std::vector<float> from_before(static_cast<size_t>(channels)),
      from_after(static_cast<size_t>(channels));
  for (int y = roi.y; y < roi.y + roi.height; ++y)
    for (int x = roi.x; x < roi.x + roi.width; ++x) {
      const Eigen::Vector2f forward = plan.forward.at(x, y), backward = plan.backward.at(x, y);
      const Eigen::Vector2f to_before =
          static_cast<float>(-(1 - f) * f) * forward + static_cast<float>(f * f) * backward;
      const Eigen::Vector2f to_after = static_cast<float>((1 - f) * (1 - f)) * forward -
                                       static_cast<float>(f * (1 - f)) * backward;
      const double bx = x + 0.5 + to_before.x(), by = y + 0.5 + to_before.y();
      const double ax = x + 0.5 + to_after.x(), ay = y + 0.5 + to_after.y();
      sample_all(before, bx, by, from_before.data());
      sample_all(after, ax, ay, from_after.data());
      // Visibility: a point whose flow to the other frame and back returns home is seen in both.
      const double e0 = round_trip_error(plan.forward, plan.backward, bx, by) / kConsistencyPx;
      const double e1 = round_trip_error(plan.backward, plan.forward, ax, ay) / kConsistencyPx;
      double w0 = (1 - f) * std::exp(-e0 * e0), w1 = f * std::exp(-e1 * e1);
      if (w0 + w1 < 1e-6) w0 = 1 - f, w1 = f;  // seen in neither: plain mix
      const double total = w0 + w1;
      float* pixel = out.pixel(x, y);
      for (int c = 0; c < channels; ++c)
        pixel[c] = static_cast<float>((w0 * from_before[c] + w1 * from_after[c]) / total);
    }
}

}  // namespace mien
