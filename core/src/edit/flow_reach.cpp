#include "mien/edit/flow_reach.hpp"

#include <cmath>
#include <cstdio>

#include "mien/base/error.hpp"
#include "mien/model/pose.hpp"

namespace mien {
namespace {

// iBUG-68 (0-based): the inner lips' upper points and the lower ones facing them, and each
// eye's upper and lower lids.
constexpr int kInnerLipPairs[3][2] = {{61, 67}, {62, 66}, {63, 65}};
constexpr int kRightEyePairs[2][2] = {{37, 41}, {38, 40}};
constexpr int kLeftEyePairs[2][2] = {{43, 47}, {44, 46}};

template <size_t N>
double mean_gap(const Eigen::Matrix3Xd& points, const int (&pairs)[N][2]) {
  double sum = 0;
  for (const auto& pair : pairs) sum += (points.col(pair[0]) - points.col(pair[1])).norm();
  return sum / static_cast<double>(N);
}

Eigen::Matrix3Xd as_points(const Eigen::VectorXd& rows) {
  return Eigen::Map<const Eigen::Matrix3Xd>(rows.data(), 3, rows.size() / 3);
}

}  // namespace

void FlowReachOptions::validate() const {
  for (const auto& [value, field] :
       {std::pair{max_residual_cm, "max_residual_cm"},
        std::pair{opening_tolerance_cm, "opening_tolerance_cm"},
        std::pair{eye_opening_tolerance_cm, "eye_opening_tolerance_cm"}})
    if (!std::isfinite(value) || value < 0 || value > 100)
      throw Error({{}, {}, field}, "must be from 0 to 100 cm");
}

FaceOpenings face_openings(const Eigen::Matrix3Xd& landmarks68) {
  if (landmarks68.cols() != 68) throw Error({}, "face_openings: needs the 68 iBUG landmark points");
  FaceOpenings openings;
  openings.mouth_cm = mean_gap(landmarks68, kInnerLipPairs);
  openings.eye_cm =
      std::max(mean_gap(landmarks68, kRightEyePairs), mean_gap(landmarks68, kLeftEyePairs));
  return openings;
}

std::string FrameReach::reason() const {
  if (reachable) return "";
  char text[160];
  std::snprintf(text, sizeof text, "residual %.2f cm, mouth %+.2f cm, eyes %+.2f cm", residual_cm,
                mouth_opening_cm, eye_opening_cm);
  return text;
}

FlowReachTable::FlowReachTable(const FaceModel& model, const FitSidecar& fit,
                               const EditedShot& edited, const FlowReachOptions& options)
    : options_(options) {
  options.validate();
  if (edited.target_beta.size() != fit.frames.size())
    throw Error({{}, {}, "target_beta"}, "flow_reach: one target per frame of the fit");
  // The landmark vertices stand for the face: the lips, jaw, eyes and brows are where an
  // edit moves it most, and 68 points keep this linear in the shot's length.
  const std::vector<int>& landmarks = model.landmarks_ibug68();
  const Eigen::VectorXd mean = model.mean_rows(landmarks);
  const Eigen::MatrixXd source_basis = model.expression_basis(fit.gamma, landmarks);
  const Eigen::MatrixXd target_basis = edited.target_gamma == fit.gamma
                                           ? source_basis
                                           : model.expression_basis(edited.target_gamma, landmarks);
  for (size_t t = 0; t < fit.frames.size(); ++t) {
    source_.push_back(as_points(mean + source_basis * fit.frames[t].beta));
    target_.push_back(as_points(mean + target_basis * edited.target_beta[t]));
    rotation_.push_back(rotation_matrix(fit.frames[t].pose));
  }
}

FrameReach FlowReachTable::reach(int t, int before, double after_weight) const {
  const Eigen::Matrix3Xd source =
      after_weight == 0
          ? source_[static_cast<size_t>(before)]
          : Eigen::Matrix3Xd((1 - after_weight) * source_[static_cast<size_t>(before)] +
                             after_weight * source_[static_cast<size_t>(before) + 1]);
  const Eigen::Matrix3Xd& target = target_[static_cast<size_t>(t)];
  FrameReach r;
  // The residual as the flow limits it: in the image plane at frame t's pose, in cm.
  r.residual_cm = (rotation_[static_cast<size_t>(t)].topRows<2>() * (target - source))
                      .colwise()
                      .norm()
                      .maxCoeff();
  const FaceOpenings from = face_openings(source), to = face_openings(target);
  r.mouth_opening_cm = to.mouth_cm - from.mouth_cm;
  r.eye_opening_cm = to.eye_cm - from.eye_cm;
  r.reachable = r.residual_cm <= options_.max_residual_cm &&
                r.mouth_opening_cm <= options_.opening_tolerance_cm &&
                r.eye_opening_cm <= options_.eye_opening_tolerance_cm;
  return r;
}

std::vector<FrameReach> flow_reach(const FaceModel& model, const FitSidecar& fit,
                                   const EditedShot& edited, const FlowReachOptions& options) {
  const FlowReachTable table(model, fit, edited, options);
  std::vector<FrameReach> reach;
  for (int t = 0; t < table.frames(); ++t) reach.push_back(table.reach(t, t, 0));
  return reach;
}

}  // namespace mien
