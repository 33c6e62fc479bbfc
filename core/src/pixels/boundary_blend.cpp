#include "mien/pixels/boundary_blend.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "mien/base/error.hpp"
#include "mien/image/warp.hpp"

namespace mien {
namespace {

// 1 at 0, 0 at 1, with zero slope at both ends.
float fade_out(float t) {
  if (t <= 0) return 1;
  if (t >= 1) return 0;
  return 1 - t * t * (3 - 2 * t);
}

Eigen::Vector2f face_displacement_at(const ConstImageView& flow, int x, int y) {
  const float* pixel = flow.pixel(x, y);
  return {pixel[0], pixel[1]};
}

// The affine map A (2 × 3) that best takes each face pixel's landing point in I_j by the mesh,
// m = p + F(p), to where the image flow finds it, b = p + B(p): Tukey-weighted least squares,
// reweighted a few times with the residuals' robust scale (at least half a pixel), over every
// other face pixel (matte ≥ 0.5). The identity when fewer than a fifth of the samples agree
// within the scale, or when A would move a face pixel by more than a tenth of the face's size:
// then the image flow is not to be trusted over the mesh.
Eigen::Matrix<double, 2, 3> align_face_to_image(const ConstImageView& flow, const FlowField& background,
                                                const Rect& work, double face_size) {
  const Eigen::Matrix<double, 2, 3> identity = Eigen::Matrix<double, 2, 3>::Identity();
  std::vector<Eigen::Vector2d> mesh, image;
  for (int y = work.y; y < work.y + work.height; y += 2)
    for (int x = work.x; x < work.x + work.width; x += 2) {
      const float* pixel = flow.pixel(x, y);
      if (!(pixel[3] >= 0.5f) || !std::isfinite(pixel[0]) || !std::isfinite(pixel[1])) continue;
      const Eigen::Vector2d p(x + 0.5, y + 0.5);
      mesh.push_back(p + Eigen::Vector2d(pixel[0], pixel[1]));
      image.push_back(p + background.at(x, y).cast<double>());
    }
  if (mesh.size() < 50) return identity;
  Eigen::Matrix<double, 2, 3> a = identity;
  std::vector<double> weight(mesh.size(), 1.0), residual(mesh.size());
  double scale = 0;
  for (int iteration = 0; iteration < 6; ++iteration) {
    Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
    Eigen::Matrix<double, 3, 2> right = Eigen::Matrix<double, 3, 2>::Zero();
    for (size_t i = 0; i < mesh.size(); ++i) {
      const Eigen::Vector3d m(mesh[i].x(), mesh[i].y(), 1);
      normal += weight[i] * m * m.transpose();
      right += weight[i] * m * image[i].transpose();
    }
    if (std::abs(normal.determinant()) < 1e-9) return identity;
    a = normal.ldlt().solve(right).transpose();
    for (size_t i = 0; i < mesh.size(); ++i)
      residual[i] = (a * Eigen::Vector3d(mesh[i].x(), mesh[i].y(), 1) - image[i]).norm();
    std::vector<double> sorted = residual;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
    scale = std::max(0.5, 1.4826 * sorted[sorted.size() / 2]);
    for (size_t i = 0; i < mesh.size(); ++i) {
      const double u = residual[i] / (4.685 * scale);
      weight[i] = u < 1 ? (1 - u * u) * (1 - u * u) : 0;
    }
  }
  size_t agreeing = 0;
  double farthest = 0;
  for (size_t i = 0; i < mesh.size(); ++i) {
    agreeing += residual[i] <= 2 * scale;
    farthest = std::max(farthest, (a * Eigen::Vector3d(mesh[i].x(), mesh[i].y(), 1) - mesh[i]).norm());
  }
  if (agreeing * 5 < mesh.size() || farthest > 0.1 * face_size || !a.allFinite()) return identity;
  return a;
}

// The face matte's bounding box (matte > 0) over the whole flow image, and the matte's sum
// (each value clamped to [0, 1], a non-finite one read as 0, added in scan order). The one pass
// over the whole frame in the plan, so it reads the matte channel directly: most of a frame is no
// face.
Rect face_box(const ConstImageView& flow, double& area) {
  const Rect& b = flow.bounds;
  int x0 = b.x + b.width, y0 = b.y + b.height, x1 = -1, y1 = -1;
  area = 0;
  for (int y = b.y; y < b.y + b.height; ++y) {
    const float* row = flow.pixel(b.x, y);
    for (int x = b.x; x < b.x + b.width; ++x) {
      const float matte = row[static_cast<size_t>(x - b.x) * flow.channels + 3];
      // Only a finite matte above 0 counts (NaN fails the first test, +inf the second).
      if (!(matte > 0) || !(matte <= std::numeric_limits<float>::max())) continue;
      area += std::min(matte, 1.0f);
      x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
    }
  }
  if (x1 < 0) return {0, 0, 0, 0};
  return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

// 0 on the face (a finite matte ≥ 0.5) and 255 elsewhere, over `work`.
cv::Mat outside_face(const ConstImageView& flow, const Rect& work) {
  cv::Mat outside(work.height, work.width, CV_8UC1, cv::Scalar(255));
  const Rect inside = intersect(work, flow.bounds);
  for (int y = inside.y; y < inside.y + inside.height; ++y) {
    const float* pixels = flow.pixel(inside.x, y);
    unsigned char* row = outside.ptr<unsigned char>(y - work.y) + (inside.x - work.x);
    for (int x = 0; x < inside.width; ++x) {
      const float matte = pixels[static_cast<size_t>(x) * flow.channels + 3];
      if (matte >= 0.5f && matte <= std::numeric_limits<float>::max()) row[x] = 0;
    }
  }
  return outside;
}

}  // namespace

Eigen::Vector2d BlendPlan::face_source_point(const ConstImageView& face_flow, int x, int y) const {
  Eigen::Vector2f map = face_displacement_at(face_flow, x, y);
  if (!map.allFinite()) map.setZero();
  const Eigen::Vector3d mesh(x + 0.5 + map.x(), y + 0.5 + map.y(), 1);
  return face_alignment * mesh;
}

float BlendPlan::face_weight(int x, int y) const {
  if (x < work.x || y < work.y || x >= work.x + work.width || y >= work.y + work.height) return 0;
  const float d = inside_distance[static_cast<size_t>(y - work.y) * work.width + (x - work.x)];
  return 1 - fade_out(static_cast<float>(d / std::max(1e-9, feather_px)));
}

bool BlendPlan::leaves_alone(int x, int y) const {
  if (x < work.x || y < work.y || x >= work.x + work.width || y >= work.y + work.height) return true;
  const size_t index = static_cast<size_t>(y - work.y) * work.width + (x - work.x);
  return inside_distance[index] <= 0 && correction[index].isZero(0);
}

const OptionTable<BoundaryBlendOptions>& boundary_blend_option_table() {
  using O = BoundaryBlendOptions;
  static const OptionTable<O> table = {
      choice_option<O>(
          "dis_preset", "dis", "Background flow",
          "DIS optical-flow preset of the background, from frame t to the retimed frame",
          &O::dis_preset, {DisPreset::ultrafast, DisPreset::fast, DisPreset::medium},
          dis_preset_name),
      choice_option<O>("mls_variant", "mls", "Boundary correction",
                       "Moving Least Squares variant of the boundary correction", &O::mls_variant,
                       {MlsVariant::affine, MlsVariant::similarity, MlsVariant::rigid},
                       mls_variant_name),
      real_option<O>("reach", "reach", "Correction reach", "x face size",
                     "frame t around the face is warped to meet it, fading out this far from the "
                     "face's outline",
                     &O::correction_reach, 0, 10, 0, 10),
      real_option<O>("feather", "feather", "Feather", "x face size",
                     "the face fades into its surroundings over this inside its outline",
                     &O::feather, 0.001, 10, 0.001, 10),
      integer_option<O>("grid", "grid", "MLS grid (px)", "px",
                        "MLS is exact every N pixels and bilinear between", &O::mls_grid_step, 1,
                        256),
  };
  return table;
}

void BoundaryBlendOptions::validate() const {
  validate_options(boundary_blend_option_table(), *this, "blend");
  if (max_control_points < 1)
    throw Error({{}, std::nullopt, "max_control_points"}, "blend: needs at least 1");
  if (warped_channels < 1 || warped_channels > 8)
    throw Error({{}, std::nullopt, "warped_channels"}, "blend: must be 1 to 8");
}

BlendPlan plan_boundary_blend(const BlendFrame& frame, const BoundaryBlendOptions& options,
                              const RowBands& bands) {
  if (frame.face_flow.channels < 4) throw Error({}, "blend: the face flow needs 4 channels (R, G, B, A)");
  options.validate();
  if (options.warped_channels > frame.target.channels ||
      options.warped_channels > frame.source.channels)
    throw Error({}, "blend: warped_channels must be 1 to 8 and no more than the frames hold");

  BlendPlan plan;
  double area = 0;
  const Rect face = face_box(frame.face_flow, area);
  if (is_empty(face)) return plan;  // no face in this frame: the output is I_t
  plan.face_size = std::sqrt(area);
  plan.reach_px = options.correction_reach * plan.face_size;
  plan.feather_px = std::max(1.5, options.feather * plan.face_size);  // at least a pixel's blend
  const int margin = static_cast<int>(std::ceil(plan.reach_px)) + 2;
  plan.work = intersect(intersect(Rect{face.x - margin, face.y - margin, face.width + 2 * margin,
                                       face.height + 2 * margin},
                                  frame.target.bounds),
                        frame.source.bounds);
  if (is_empty(plan.work)) return plan;
  const Rect& work = plan.work;

  // Distance to the face (matte >= 0.5), exact Euclidean.
  const cv::Mat outside = outside_face(frame.face_flow, work);
  cv::Mat distance;
  cv::distanceTransform(outside, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  plan.outside_distance.assign(distance.begin<float>(), distance.end<float>());
  // Inside: the distance to the nearest pixel outside the face. The work region's own border
  // counts as inside, so a face cut by the frame's edge is not feathered along that edge.
  cv::Mat inside;
  cv::bitwise_not(outside, inside);
  cv::Mat padded;
  cv::copyMakeBorder(inside, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(255));
  cv::distanceTransform(padded, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  plan.inside_distance.assign(static_cast<size_t>(work.width) * work.height, 0.0f);
  for (int y = 0; y < work.height; ++y)
    for (int x = 0; x < work.width; ++x)
      plan.inside_distance[static_cast<size_t>(y) * work.width + x] = distance.at<float>(y + 1, x + 1);

  plan.background.bounds = work;
  if (frame.same_frame)
    plan.background.displacement.assign(static_cast<size_t>(work.width) * work.height, Eigen::Vector2f::Zero());
  else
    plan.background = background_flow(frame.target, frame.source, work, options.dis_preset);
  if (!frame.same_frame && options.align_face_to_image)
    plan.face_alignment = align_face_to_image(frame.face_flow, plan.background, work, plan.face_size);

  // Control points: the face outline, evenly thinned.
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(inside, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  std::vector<cv::Point> outline;
  for (const auto& contour : contours) outline.insert(outline.end(), contour.begin(), contour.end());
  const size_t stride = std::max<size_t>(1, (outline.size() + options.max_control_points - 1) /
                                                static_cast<size_t>(options.max_control_points));
  std::vector<cv::Point> chosen;
  for (size_t i = 0; i < outline.size(); i += stride) chosen.push_back(outline[i]);
  plan.control_points.resize(2, static_cast<Eigen::Index>(chosen.size()));
  plan.control_correction.resize(2, static_cast<Eigen::Index>(chosen.size()));
  for (size_t i = 0; i < chosen.size(); ++i) {
    const int x = work.x + chosen[i].x, y = work.y + chosen[i].y;
    const Eigen::Vector2f face_flow =
        (plan.face_source_point(frame.face_flow, x, y) - Eigen::Vector2d(x + 0.5, y + 0.5)).cast<float>();
    const Eigen::Vector2f correction = face_flow - plan.background.at(x, y);
    plan.control_points.col(static_cast<Eigen::Index>(i)) = Eigen::Vector2d(x + 0.5, y + 0.5);
    plan.control_correction.col(static_cast<Eigen::Index>(i)) =
        correction.allFinite() ? Eigen::Vector2d(correction.cast<double>()) : Eigen::Vector2d::Zero();
  }

  plan.correction.assign(static_cast<size_t>(work.width) * work.height, Eigen::Vector2f::Zero());
  if (chosen.empty() || plan.control_correction.isZero(0)) return plan;
  // Only corners within a grid cell or so of the correction's reach are ever read.
  const double needed_within = plan.reach_px + 1.5 * options.mls_grid_step;
  const auto needed = [&](double x, double y) {
    const int px = std::clamp(static_cast<int>(x) - work.x, 0, work.width - 1);
    const int py = std::clamp(static_cast<int>(y) - work.y, 0, work.height - 1);
    const size_t index = static_cast<size_t>(py) * work.width + px;
    return plan.outside_distance[index] < needed_within &&
           plan.inside_distance[index] < plan.feather_px + 1.5 * options.mls_grid_step;
  };
  const MlsField field(plan.control_points, plan.control_points + plan.control_correction,
                       options.mls_variant, work, options.mls_grid_step, needed, bands);
  run_in_row_bands(bands, 0, work.height, [&](int first_row, int end_row) {
    for (int y = first_row; y < end_row; ++y)
      for (int x = 0; x < work.width; ++x) {
        const size_t index = static_cast<size_t>(y) * work.width + x;
        if (plan.inside_distance[index] > plan.feather_px + 1)
          continue;  // deep in the face: unused
        const float d = plan.outside_distance[index];
        const float fade = plan.reach_px > 0 ? fade_out(static_cast<float>(d / plan.reach_px))
                                             : (d <= 0 ? 1.0f : 0.0f);
        if (fade <= 0) continue;
        plan.correction[index] =
            fade * field.displacement(work.x + x + 0.5, work.y + y + 0.5).cast<float>();
      }
  });
  return plan;
}

double seam_gradient_ratio(const BlendFrame& frame, const BlendPlan& plan, const ConstImageView& edited) {
  const Rect area = intersect(intersect(plan.work, frame.target.bounds), edited.bounds);
  if (is_empty(area) || frame.target.channels < 3 || edited.channels < 3) return 1;
  const int w = area.width, h = area.height;
  std::vector<unsigned char> edge(static_cast<size_t>(w) * h, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float face = plan.face_weight(area.x + x, area.y + y);
      edge[static_cast<size_t>(y) * w + x] = face > 0.02f && face < 0.98f;
    }
  const auto luma = [](const ConstImageView& image, int x, int y) {
    const float* p = image.pixel(x, y);
    const double value = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
    return std::isfinite(value) ? value : 0.0;
  };
  const auto energy_at = [&](const ConstImageView& image, int x, int y) {
    const double gx = 0.5 * (luma(image, x + 1, y) - luma(image, x - 1, y));
    const double gy = 0.5 * (luma(image, x, y + 1) - luma(image, x, y - 1));
    return gx * gx + gy * gy;
  };
  double original = 0, result = 0;
  for (int y = 1; y < h - 1; ++y)
    for (int x = 1; x < w - 1; ++x) {
      bool in_band = false;
      for (int dy = -2; dy <= 2 && !in_band; ++dy)
        for (int dx = -2; dx <= 2 && !in_band; ++dx) {
          const int sx = x + dx, sy = y + dy;
          in_band = sx >= 0 && sy >= 0 && sx < w && sy < h && edge[static_cast<size_t>(sy) * w + sx];
        }
      if (!in_band) continue;
      original += energy_at(frame.target, area.x + x, area.y + y);
      result += energy_at(edited, area.x + x, area.y + y);
    }
  return original > 0 ? result / original : 1.0;
}

void copy_pixels(const ConstImageView& from, const ImageView& out, const Rect& roi) {
  if (is_empty(roi)) return;
  if (!contains(from.bounds, roi) || !contains(out.bounds, roi) || from.channels != out.channels)
    throw Error({}, "copy: the region lies outside an image, or the channels differ");
  for (int y = roi.y; y < roi.y + roi.height; ++y)
    std::memcpy(out.pixel(roi.x, y), from.pixel(roi.x, y),
                sizeof(float) * static_cast<size_t>(roi.width) * from.channels);
}

void render_boundary_blend(const BlendFrame& frame, const BlendPlan& plan,
                           const BoundaryBlendOptions& options, const ImageView& out,
                           const Rect& roi) {
  if (out.channels != frame.target.channels)
    throw Error({}, "blend: the output has " + std::to_string(out.channels) + " channels, frame t " +
                        std::to_string(frame.target.channels));
  copy_pixels(frame.target, out, roi);  // I_t wherever the plan leaves it alone
  const Rect active = intersect(roi, plan.work);
  if (is_empty(active)) return;
  const Rect& work = plan.work;
  const int channels = options.warped_channels;
  float face[8], around[8];
  for (int y = active.y; y < active.y + active.height; ++y)
    for (int x = active.x; x < active.x + active.width; ++x) {
      const size_t index = static_cast<size_t>(y - work.y) * work.width + (x - work.x);
      const float weight = plan.face_weight(x, y);
      const Eigen::Vector2f correction = plan.correction[index];
      if (weight <= 0 && correction.isZero(0)) continue;  // I_t as it is
      float* pixel = out.pixel(x, y);
      if (weight > 0) {
        const Eigen::Vector2d from = plan.face_source_point(frame.face_flow, x, y);
        sample_bicubic(frame.source, from.x(), from.y(), channels, face);
      }
      if (weight < 1) sample_bicubic(frame.target, x + 0.5 + correction.x(), y + 0.5 + correction.y(), channels, around);
      for (int c = 0; c < channels; ++c)
        pixel[c] = weight >= 1 ? face[c] : weight <= 0 ? around[c] : weight * face[c] + (1 - weight) * around[c];
    }
}

void boundary_blend(const BlendFrame& frame, const BoundaryBlendOptions& options,
                    const ImageView& out, const Rect& roi) {
  render_boundary_blend(frame, plan_boundary_blend(frame, options), options, out, roi);
}

}  // namespace mien
