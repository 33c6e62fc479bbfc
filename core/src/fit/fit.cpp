// Algorithm 1: coordinate descent over pose, contour, identity and expression, with the
// energy recorded after every step; and the two baselines of §5.5 built from the same steps.
#include "mien/fit/fit.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>

#include "fit/problem.hpp"
#include "mien/base/error.hpp"
#include "mien/fit/fit_option_table.hpp"
#include "mien/model/ibug68.hpp"

namespace mien {
namespace {

using fitting::Problem;
using fitting::State;

double group_weight(int ibug68, const LandmarkWeights& w) {
  if (ibug68::kJaw.contains(ibug68)) return w.contour;
  if (ibug68::kBrows.contains(ibug68)) return w.brows;
  return w.other;
}

// The fit holds every frame from the track's first to its last, and fills frames without
// landmarks in from their neighbours (the temporal terms). A run of more than this many
// such frames is not one shot to fill in, and would allocate per frame: a track with two
// frames 4e9 apart took 22 GB. Refused before anything is allocated (docs/reliability.md).
constexpr int64_t kMaxFramesWithoutLandmarks = 1000;

void check_gaps(const LandmarkTrack& track) {
  int64_t previous = static_cast<int64_t>(track.frames.front().frame) - 1;  // last with points
  const auto check = [&](int64_t next) {
    const int64_t gap = next - previous - 1;
    if (gap > kMaxFramesWithoutLandmarks)
      throw Error({{}, static_cast<int>(previous + 1), "landmarks"},
                  "frames " + std::to_string(previous + 1) + "-" + std::to_string(next - 1) + " (" +
                      std::to_string(gap) + " frames) have no landmarks: more than the " +
                      std::to_string(kMaxFramesWithoutLandmarks) +
                      " the fit fills in; fit the parts either side as separate shots");
  };
  for (const LandmarkFrame& frame : track.frames)
    if (frame.points.cols() > 0) {
      check(frame.frame);
      previous = frame.frame;
    }
  check(static_cast<int64_t>(track.frames.back().frame) + 1);
}

// Landmarks more than one frame size outside the frame are not of this shot (a wrong
// --size for .pts files, another shot's track): the fit used to accept them and report a
// reprojection RMS of 819,783 px with exit 0 (docs/reliability.md).
void check_inside_frame(const LandmarkFrame& frame, const LandmarkTrack& track) {
  const double w = track.image_width, h = track.image_height;
  for (Eigen::Index k = 0; k < frame.points.cols(); ++k) {
    const double x = frame.points(0, k), y = frame.points(1, k);
    if (x < -w || x > 2 * w || y < -h || y > 2 * h)
      throw Error({{}, frame.frame, "points[" + std::to_string(k) + "]"},
                  "(" + std::to_string(x) + ", " + std::to_string(y) +
                      ") lies more than one frame size outside the " +
                      std::to_string(track.image_width) + "x" + std::to_string(track.image_height) +
                      " frame: the landmarks are not of this image size");
  }
}

// λγ (σ² + T σ_b²) over the problem's T observed frames: the identity prior as strong as
// the evidence the landmarks' systematic error leaves (FitOptions::landmark_bias_px).
void weigh_identity_prior(Problem& problem) {
  int observed = 0;
  for (const fitting::FrameLandmarks& f : problem.frames) observed += f.observed;
  problem.lambda_identity =
      problem.identity_prior_noise + observed * problem.identity_prior_per_frame;
}

// The problem over the track's whole frame range (every frame, observed or not).
Problem make_problem(const FaceModel& model, const LandmarkTrack& track,
                     const FitOptions& options) {
  if (track.point_count != ibug68::kPointCount && track.point_count != ibug68::kPaperPointCount)
    throw Error({{}, {}, "landmarks"}, "the fit needs 68- or 66-point landmarks");
  Problem problem;
  problem.model = &model;
  const double variance = options.landmark_sigma_px * options.landmark_sigma_px;
  // The expression terms count β in units of a whole named expression, so that one set of
  // λ's means the same on every model: 1 in the additive layout (blendshape weights), about
  // 1/41.6 in the default bilinear model (whitened coefficients, a full smile ≈ 7.4 units).
  const double expression_unit = 1.0 / model.mean_squared_expression_delta();
  problem.identity_prior_noise = options.lambda_identity * variance;
  problem.identity_prior_per_frame =
      options.lambda_identity * options.landmark_bias_px * options.landmark_bias_px;
  problem.lambda_expression = options.lambda_expression * variance * expression_unit;
  problem.lambda_velocity = options.lambda_velocity * variance * expression_unit;
  problem.lambda_acceleration = options.lambda_acceleration * variance * expression_unit;
  problem.huber_px = options.huber_sigmas * options.landmark_sigma_px;
  problem.free_begin = 1;  // β0 = γ0 = 1 in both layouts (mien/model/face_model.hpp)
  problem.expression_centre =
      model.neutral_expression().tail(model.expression_modes() - problem.free_begin);
  problem.identity_centre = model.mean_identity().tail(model.identity_modes() - problem.free_begin);
  problem.update_contours = options.contour_rule != ContourRule::fixed;
  problem.contour_visible_only = options.contour_rule == ContourRule::visible;
  // Only the visible rule reads the chains' normals. They come from the whole neutral mean
  // face, a contraction of the whole 3N × E × I core (230 MB with I = 51, 4 % of a converged
  // fit of 1,000 frames and more of a short one): not for the other rules.
  if (problem.contour_visible_only) {
    const Eigen::Matrix3Xd normals =
        model.vertex_normals(model.shape(model.neutral_expression(), model.mean_identity()));
    problem.contour_right_normals = normals(Eigen::all, model.contour_right());
    problem.contour_left_normals = normals(Eigen::all, model.contour_left());
  }

  // Landmarks in the track's order: the model vertex and group weight of each.
  std::vector<int> ibug_of;
  for (int k = 0; k < ibug68::kPointCount; ++k)
    if (ibug68::track_index(k, track.point_count) >= 0) ibug_of.push_back(k);
  const std::vector<int>& vertices = model.landmarks_ibug68();
  for (size_t i = 0; i < ibug_of.size(); ++i) {
    const int k = ibug_of[i];
    problem.initial_vertices.push_back(vertices[k]);
    if (ibug68::kJawRight.contains(k)) problem.contour_right.push_back(static_cast<int>(i));
    if (ibug68::kJawLeft.contains(k)) problem.contour_left.push_back(static_cast<int>(i));
  }
  std::vector<int> candidates = problem.initial_vertices;
  candidates.insert(candidates.end(), model.contour_right().begin(), model.contour_right().end());
  candidates.insert(candidates.end(), model.contour_left().begin(), model.contour_left().end());
  problem.candidate_rows = fitting::CandidateRows(model, candidates);
  Eigen::VectorXd group(static_cast<Eigen::Index>(ibug_of.size()));
  for (size_t i = 0; i < ibug_of.size(); ++i)
    group(static_cast<Eigen::Index>(i)) = group_weight(ibug_of[i], options.weights);

  if (track.frames.empty()) throw Error({{}, {}, "landmarks"}, "the track has no frames");
  const int first = track.frames.front().frame, last = track.frames.back().frame;
  check_gaps(track);
  bool any = false;
  for (int frame = first; frame <= last; ++frame) {
    fitting::FrameLandmarks f;
    f.frame = frame;
    f.points = Eigen::Matrix2Xd::Zero(2, group.size());
    f.weights = Eigen::VectorXd::Zero(group.size());
    if (const LandmarkFrame* record = track.find(frame);
        record && record->points.cols() == group.size()) {
      check_inside_frame(*record, track);
      f.points = record->points;
      // The camera is square (mien/model/pose.hpp): the fit works in square units, x times the aspect.
      if (track.pixel_aspect != 1) f.points.row(0) *= track.pixel_aspect;
      f.weights = group;
      if (record->confidence) f.weights.array() *= record->confidence->array();
      f.observed = (f.weights.array() > 0).any();
    }
    any = any || f.observed;
    problem.frames.push_back(std::move(f));
  }
  if (!any) throw Error({{}, {}, "landmarks"}, "no frame of the track has landmarks");
  weigh_identity_prior(problem);
  return problem;
}

using Clock = std::chrono::steady_clock;

struct Descent {
  std::vector<EnergyRecord> energies;
  std::map<std::string, double> seconds;
  int iterations = 0;
  FitTermination termination = FitTermination::iteration_cap;
  double last_relative_decrease = 0;
  std::string stop_reason;
};

void record(Descent& d, int iteration, const std::string& step, const fitting::Energy& e) {
  d.energies.push_back(
      {iteration, step, e.total(), e.fitting, e.identity_prior, e.expression_prior, e.temporal});
}

// Algorithm 1 on `problem` from `state`.
Descent coordinate_descent(const Problem& problem, State& state, const FitOptions& options,
                           const Progress& progress = {}) {
  Descent d;
  // The energy of `state`. A step that knows it sets `known` (the joint step evaluates its
  // accepted trial; contours that did not move leave it): every evaluation is a pass over
  // all frames' landmarks, and half of them used to repeat the one before.
  fitting::Energy current = fitting::energy(problem, state);
  bool known = false;
  double previous = current.total();
  record(d, 0, "initial", current);
  const std::vector<std::pair<const char*, std::function<void()>>> steps = {
      {"pose", [&] { fitting::fit_poses(problem, state); }},
      {"contour", [&] { fitting::update_contours(problem, state); }},
      {"identity", [&] { fitting::fit_identity(problem, state); }},
      {"expression", [&] { fitting::fit_expressions(problem, state); }},
  };
  fitting::JointLevenbergMarquardt joint;
  bool stalled = false;
  int contours_changed = 0;
  bool settled_contours = false;  // FitOptions::contour_settle_iterations passed
  const std::vector<std::pair<const char*, std::function<void()>>> joint_steps = {
      {"contour",
       [&] {
         contours_changed = settled_contours ? 0 : fitting::update_contours(problem, state);
         known = contours_changed == 0;
       }},
      {"joint",
       [&] {
         stalled = !joint.step(problem, state, contours_changed == 0, current);
         known = true;
       }},
  };
  for (int iteration = 1; iteration <= options.max_iterations; ++iteration) {
    settled_contours = options.contour_settle_iterations > 0 &&
                       iteration > options.contour_settle_iterations;
    for (const auto& [name, step] :
         iteration <= options.coordinate_iterations ? steps : joint_steps) {
      const auto start = Clock::now();
      known = false;
      step();
      d.seconds[name] += std::chrono::duration<double>(Clock::now() - start).count();
      if (!known) current = fitting::energy(problem, state);
      record(d, iteration, name, current);
    }
    d.iterations = iteration;
    const double total = d.energies.back().total;
    d.last_relative_decrease = (previous - total) / std::max(previous, 1e-300);
    previous = total;
    char reason[160];
    if (stalled) {
      d.termination = FitTermination::converged;
      d.stop_reason = "converged: no Levenberg-Marquardt step lowers the energy";
      return d;
    }
    if (d.last_relative_decrease < options.relative_tolerance) {
      std::snprintf(reason, sizeof reason, "relative decrease %.2g < tolerance %.2g",
                    d.last_relative_decrease, options.relative_tolerance);
      d.termination = FitTermination::tolerance;
      d.stop_reason = reason;
      return d;
    }
    if (progress && !progress({iteration, options.max_iterations, total})) {
      std::snprintf(reason, sizeof reason, "cancelled after iteration %d (last relative decrease %.2g)",
                    iteration, d.last_relative_decrease);
      d.termination = FitTermination::cancelled;
      d.stop_reason = reason;
      return d;
    }
  }
  // Not a failure: the state is the best reached. Say how far from converged it is.
  char reason[160];
  std::snprintf(reason, sizeof reason,
                "iteration cap %d reached, last relative decrease %.2g (tolerance %.2g)",
                options.max_iterations, d.last_relative_decrease, options.relative_tolerance);
  d.termination = FitTermination::iteration_cap;
  d.stop_reason = reason;
  return d;
}

// In the frame's own pixels (the fit's residuals are square units: x divided back).
double rms_residual(const Problem& problem, const State& state, int t, double pixel_aspect) {
  const fitting::FrameLandmarks& f = problem.frames[t];
  if (!f.observed) return 0;
  Eigen::Matrix2Xd residuals = fitting::residuals(problem, state, t);
  if (pixel_aspect != 1) residuals.row(0) /= pixel_aspect;
  const Eigen::VectorXd r2 = residuals.colwise().squaredNorm().transpose();
  return std::sqrt((r2.array() * f.weights.array()).sum() / f.weights.sum());
}

// The frames of `state` (square units) as the result gives them: poses and residuals in the
// frame's pixels of aspect `pixel_aspect`.
void write_frames(const Problem& problem, const State& state, double pixel_aspect,
                  FitResult& result) {
  for (int t = 0; t < problem.frame_count(); ++t) {
    FitFrame frame;
    frame.frame = problem.frames[t].frame;
    frame.beta = state.beta[t];
    frame.pose = with_pixel_aspect(state.pose[t], pixel_aspect);
    frame.residual_px = rms_residual(problem, state, t, pixel_aspect);
    frame.pose_interpolated = state.pose_interpolated[t];
    frame.landmark_vertices = state.vertices[t];
    result.frames.push_back(frame);
    result.landmark_vertices.push_back(state.vertices[t]);
  }
}

// The sub-problem of frames [begin, end) of `whole`.
Problem slice(const Problem& whole, int begin, int end) {
  Problem part = whole;
  part.frames.assign(whole.frames.begin() + begin, whole.frames.begin() + end);
  weigh_identity_prior(part);
  return part;
}

}  // namespace

const char* fit_method_name(FitMethod method) {
  switch (method) {
    case FitMethod::joint:
      return "joint";
    case FitMethod::per_frame:
      return "per_frame";
    case FitMethod::first_frame_identity:
      break;
  }
  return "first_frame_identity";
}

const char* contour_rule_name(ContourRule rule) {
  switch (rule) {
    case ContourRule::chain:
      return "chain";
    case ContourRule::visible:
      return "visible";
    case ContourRule::fixed:
      break;
  }
  return "fixed";
}

bool stopped_at_iteration_cap(const FitSidecar& fit) {
  return fit.termination == fit_termination_name(FitTermination::iteration_cap);
}

ContourRule parse_contour_rule(const std::string& text, const std::string& option) {
  for (ContourRule rule : {ContourRule::chain, ContourRule::visible, ContourRule::fixed})
    if (text == contour_rule_name(rule)) return rule;
  throw Error({{}, {}, option}, "'" + text + "' is not one of chain, visible, fixed");
}

const char* fit_termination_name(FitTermination termination) {
  switch (termination) {
    case FitTermination::converged:
      return "converged";
    case FitTermination::tolerance:
      return "tolerance";
    case FitTermination::iteration_cap:
      return "iteration_cap";
    case FitTermination::cancelled:
      return "cancelled";
    case FitTermination::per_frame:
      break;
  }
  return "per_frame";
}

void FitOptions::validate() const {
  validate_options(fit_option_table(), *this, "fit");
  if (coordinate_iterations > max_iterations)
    throw Error({{}, {}, "coordinate_iterations"}, "fit: " + std::to_string(coordinate_iterations) +
                                                       " is more than max_iterations (" +
                                                       std::to_string(max_iterations) + ")");
}

FitOptions default_fit_options(FitMethod method) {
  FitOptions options;
  options.method = method;
  if (method == FitMethod::per_frame) {
    options.lambda_identity = 1.0;
    options.lambda_expression = 10.0;
    options.lambda_velocity = options.lambda_acceleration = 0.0;
  } else if (method == FitMethod::first_frame_identity) {
    options.lambda_identity = 0.3;
    options.lambda_expression = 30.0;
  }
  return options;
}

// The result of one descent over `problem`.
FitResult descent_result(FitMethod method, const Problem& problem, const State& state,
                         double pixel_aspect, Descent&& descent) {
  FitResult result;
  result.method = method;
  result.gamma = state.gamma;
  write_frames(problem, state, pixel_aspect, result);
  result.energies = std::move(descent.energies);
  result.step_seconds = std::move(descent.seconds);
  result.iterations = descent.iterations;
  result.termination = descent.termination;
  result.last_relative_decrease = descent.last_relative_decrease;
  result.stop_reason = std::move(descent.stop_reason);
  return result;
}

FitResult fit_shot(const FaceModel& model, const LandmarkTrack& track, const FitOptions& options,
                   const Progress& progress) {
  options.validate();
  const Problem problem = make_problem(model, track, options);

  if (options.method == FitMethod::joint) {
    State state = fitting::initial_state(problem, model.mean_identity());
    Descent descent = coordinate_descent(problem, state, options, progress);
    return descent_result(options.method, problem, state, track.pixel_aspect, std::move(descent));
  }

  if (options.method == FitMethod::first_frame_identity) {
    // Dale et al.: γ from the first observed frame alone, then fixed while the whole shot
    // is fitted with the temporal terms.
    int first = 0;
    while (!problem.frames[first].observed) ++first;
    Problem one = slice(problem, first, first + 1);
    one.lambda_velocity = one.lambda_acceleration = 0;
    State first_state = fitting::initial_state(one, model.mean_identity());
    coordinate_descent(one, first_state, options);
    Problem rest = problem;
    rest.fit_identity = false;
    State state = fitting::initial_state(rest, first_state.gamma);
    Descent descent = coordinate_descent(rest, state, options, progress);
    return descent_result(options.method, rest, state, track.pixel_aspect, std::move(descent));
  }

  // Per frame ([22]): each observed frame alone, with its own γ and no temporal terms.
  // Frames without landmarks get the neutral expression and a pose interpolated from their
  // neighbours' fits.
  FitResult result;
  result.method = options.method;
  Problem single = problem;
  single.lambda_velocity = single.lambda_acceleration = 0;
  State poses = fitting::initial_state(problem, model.mean_identity());
  result.frames.resize(problem.frame_count());
  result.landmark_vertices.assign(problem.frame_count(), problem.initial_vertices);
  // The baseline's energy: the sum over frames of each frame's own energy, before and after
  // (its frames share nothing, so there is no whole-shot descent to record step by step).
  EnergyRecord before{0, "initial"}, after{0, "final"};
  const auto add = [](EnergyRecord& sum, const EnergyRecord& e) {
    sum.total += e.total;
    sum.fitting += e.fitting;
    sum.identity_prior += e.identity_prior;
    sum.expression_prior += e.expression_prior;
    sum.temporal += e.temporal;
  };
  int capped = 0;
  for (int t = 0; t < problem.frame_count(); ++t) {
    if (progress && !progress({t, problem.frame_count(), after.total})) {
      // Half the frames fitted is no shot: nothing of it is meant to be kept.
      result.termination = FitTermination::cancelled;
      result.stop_reason = "cancelled after " + std::to_string(t) + " frames";
      result.gamma = model.mean_identity();
      return result;
    }
    if (!problem.frames[t].observed) continue;
    const Problem one = slice(single, t, t + 1);
    State state = fitting::initial_state(one, model.mean_identity());
    const Descent descent = coordinate_descent(one, state, options);
    result.iterations = std::max(result.iterations, descent.iterations);
    capped += descent.termination == FitTermination::iteration_cap;
    add(before, descent.energies.front());
    add(after, descent.energies.back());
    for (const auto& [step, seconds] : descent.seconds) result.step_seconds[step] += seconds;
    FitResult part;
    write_frames(one, state, track.pixel_aspect, part);
    result.frames[t] = part.frames[0];
    result.landmark_vertices[t] = part.landmark_vertices[0];
    result.frame_gammas.push_back(state.gamma);
    poses.pose[t] = state.pose[0];
  }
  after.iteration = result.iterations;
  result.energies = {before, after};
  fitting::interpolate_unobserved_poses(problem, poses);
  for (int t = 0; t < problem.frame_count(); ++t)
    if (!problem.frames[t].observed)
      result.frames[t] = {problem.frames[t].frame, model.neutral_expression(),
                          with_pixel_aspect(poses.pose[t], track.pixel_aspect), 0.0,
                          true, problem.initial_vertices, {}};
  result.gamma = result.frame_gammas.front();
  result.termination = FitTermination::per_frame;
  result.stop_reason = "each frame fitted alone (at most " + std::to_string(result.iterations) +
                       " iterations; " + std::to_string(capped) + " frames stopped at the cap of " +
                       std::to_string(options.max_iterations) + ")";
  return result;
}

FitResult fit_shot_from(const FaceModel& model, const LandmarkTrack& track,
                        const FitOptions& options, const FitResult& start,
                        const Progress& progress) {
  options.validate();
  if (options.method != FitMethod::joint || start.method != FitMethod::joint)
    throw Error({{}, {}, "method"}, "a warm start needs the joint fit");
  const Problem problem = make_problem(model, track, options);
  const int frames = problem.frame_count();
  if (static_cast<int>(start.frames.size()) != frames || start.frames.front().frame != problem.frames.front().frame)
    throw Error({{}, {}, "frames"}, "the warm start covers another frame range than the track");
  State state;
  state.gamma = start.gamma;
  for (int t = 0; t < frames; ++t) {
    const FitFrame& frame = start.frames[static_cast<size_t>(t)];
    state.beta.push_back(frame.beta);
    // Back to the square units the descent works in (with_pixel_aspect undone).
    Pose square = frame.pose;
    square.translation.x() *= square.pixel_aspect;
    square.pixel_aspect = 1;
    state.pose.push_back(square);
    state.pose_interpolated.push_back(frame.pose_interpolated);
    state.vertices.push_back(start.landmark_vertices[static_cast<size_t>(t)]);
  }
  Descent descent = coordinate_descent(problem, state, options, progress);
  return descent_result(options.method, problem, state, track.pixel_aspect, std::move(descent));
}

std::string FitResult::brief_report() const {
  char text[256];
  const double first = energies.empty() ? 0 : energies.front().total,
               last = energies.empty() ? 0 : energies.back().total;
  std::snprintf(text, sizeof text, "%s fit: %d iterations, E %.6g -> %.6g, stopped: %s",
                fit_method_name(method), iterations, first, last, stop_reason.c_str());
  return text;
}

std::string FitResult::full_report() const {
  std::ostringstream out;
  out << brief_report() << "\n";
  char line[256];
  std::snprintf(line, sizeof line, "%4s  %-10s %14s %14s %12s %12s %12s\n", "iter", "step", "total",
                "fitting", "identity", "expression", "temporal");
  out << line;
  for (const EnergyRecord& e : energies) {
    std::snprintf(line, sizeof line, "%4d  %-10s %14.6f %14.6f %12.6f %12.6f %12.6f\n", e.iteration,
                  e.step.c_str(), e.total, e.fitting, e.identity_prior, e.expression_prior,
                  e.temporal);
    out << line;
  }
  out << "time per step:";
  for (const auto& [step, seconds] : step_seconds) {
    std::snprintf(line, sizeof line, " %s %.3f s", step.c_str(), seconds);
    out << line;
  }
  out << "\n";
  return out.str();
}

FitSidecar to_sidecar(const FitResult& result, const FaceModel& model, const LandmarkTrack& track,
                      const FitOptions& options) {
  FitSidecar fit;
  fit.model = ModelReference::of(model, "");  // the stage names it (fit_landmarks_file)
  fit.first_frame = result.frames.front().frame;
  fit.last_frame = result.frames.back().frame;
  fit.image_width = track.image_width;
  fit.image_height = track.image_height;
  fit.pixel_aspect = track.pixel_aspect;
  fit.frame_rate = track.frame_rate;  // for the retime's limits in seconds
  fit.options = fit_options_record(options);
  fit.gamma = result.gamma;
  fit.frames = result.frames;
  // The per-frame baseline: each observed frame keeps its own γ (frame_gammas, in frame order).
  for (size_t t = 0, k = 0; t < fit.frames.size() && k < result.frame_gammas.size(); ++t)
    if (!fit.frames[t].pose_interpolated) fit.frames[t].gamma = result.frame_gammas[k++];
  fit.energies = result.energies;
  fit.stop_reason = result.stop_reason;
  fit.termination = fit_termination_name(result.termination);
  return fit;
}

}  // namespace mien
