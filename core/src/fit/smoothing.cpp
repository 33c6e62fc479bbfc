#include "mien/fit/smoothing.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>

#include "mien/base/error.hpp"
#include "mien/model/ibug68.hpp"
#include "mien/model/pose.hpp"

namespace mien {
namespace {

// A part of the shot the candidates are fitted on, with its held-out points.
struct Window {
  LandmarkTrack training;  // the mouth points of every k-th frame at confidence 0
  // Per held-out frame: its index in the window's frame range and the track indices of the
  // points held out (those the tracker had given weight).
  std::vector<std::pair<int, std::vector<int>>> held_out;
  std::vector<const LandmarkFrame*> originals;  // the held-out frames' own records
  std::map<double, FitResult> fits;             // by candidate scale
};

LandmarkTrack sub_track(const LandmarkTrack& track, int first, int last) {
  LandmarkTrack part = track;
  part.frames.clear();
  for (const LandmarkFrame& frame : track.frames)
    if (frame.frame >= first && frame.frame <= last) part.frames.push_back(frame);
  return part;
}

// Holds out the mouth of every k-th frame of `part` (counted from the window's first frame,
// starting half a period in, as fit_crossval does).
Window make_window(LandmarkTrack part, int k) {
  Window w;
  const int first = part.frames.front().frame;
  for (LandmarkFrame& frame : part.frames) {
    if (frame.points.cols() == 0 || (frame.frame - first) % k != k / 2) continue;
    Eigen::VectorXd confidence =
        frame.confidence.value_or(Eigen::VectorXd::Ones(frame.points.cols()));
    std::vector<int> points;
    for (int p = ibug68::kMouth.first; p <= ibug68::kMouth.last; ++p) {
      const int index = ibug68::track_index(p, part.point_count);
      if (index < 0 || confidence(index) <= 0) continue;
      confidence(index) = 0;
      points.push_back(index);
    }
    if (points.empty()) continue;
    frame.confidence = confidence;
    w.held_out.push_back({frame.frame - first, points});
  }
  w.training = std::move(part);
  return w;
}

// Σ of squared held-out residuals (frame pixels) of `fit`, and how many points.
std::pair<double, int> held_out_error(const FaceModel& model, const Window& w,
                                      const LandmarkTrack& original, const FitResult& fit) {
  double squared = 0;
  int count = 0;
  for (const auto& [t, points] : w.held_out) {
    const FitFrame& frame = fit.frames[static_cast<size_t>(t)];
    const LandmarkFrame* record = original.find(frame.frame);
    std::vector<int> vertices;
    for (int index : points) vertices.push_back(fit.landmark_vertices[static_cast<size_t>(t)][static_cast<size_t>(index)]);
    const Eigen::Matrix2Xd predicted = project(frame.pose, model.vertices(frame.beta, fit.gamma, vertices));
    for (size_t i = 0; i < points.size(); ++i) {
      squared += (predicted.col(static_cast<Eigen::Index>(i)) - record->points.col(points[i])).squaredNorm();
      ++count;
    }
  }
  return {squared, count};
}

bool has_landmarks(const LandmarkTrack& track) {
  return std::any_of(track.frames.begin(), track.frames.end(),
                     [](const LandmarkFrame& f) { return f.points.cols() > 0; });
}

}  // namespace

const char* smoothing_mode_name(SmoothingMode mode) {
  return mode == SmoothingMode::automatic ? "auto" : "default";
}

SmoothingMode parse_smoothing_mode(const std::string& text, const std::string& option) {
  if (text == "default") return SmoothingMode::given;
  if (text == "auto") return SmoothingMode::automatic;
  throw Error({{}, {}, option}, "'" + text + "' is not one of default, auto");
}

void SmoothingSearchOptions::validate() const {
  if (hold_out_every < 2 || hold_out_every > 1000)
    throw Error({{}, {}, "hold_out_every"}, "must be 2 to 1000");
  if (window_frames < 10 || windows < 1) throw Error({{}, {}, "window_frames"}, "must be at least 10 frames, 1 window");
  if (coarse_scales.empty()) throw Error({{}, {}, "coarse_scales"}, "needs at least one scale");
  for (double s : coarse_scales)
    if (!std::isfinite(s) || s <= 0) throw Error({{}, {}, "coarse_scales"}, "must be positive numbers");
  if (!std::isfinite(refine_factor) || refine_factor < 1) throw Error({{}, {}, "refine_factor"}, "must be at least 1");
  if (first_iterations < 1 || candidate_iterations < 1)
    throw Error({{}, {}, "candidate_iterations"}, "must be at least 1");
  if (!std::isfinite(tie_margin) || tie_margin < 0 || tie_margin > 1)
    throw Error({{}, {}, "tie_margin"}, "must be 0 to 1");
}

SmoothingChoice choose_smoothing(const FaceModel& model, const LandmarkTrack& track,
                                 const FitOptions& options, const SmoothingSearchOptions& search,
                                 const Progress& progress) {
  options.validate();
  search.validate();
  if (options.method != FitMethod::joint)
    throw Error({{}, {}, "smoothing"}, "auto smoothing chooses the joint fit's temporal λ's; the " +
                                           std::string(fit_method_name(options.method)) + " fit has its own");
  if (track.frames.empty()) throw Error({{}, {}, "landmarks"}, "the track has no frames");
  const auto start = std::chrono::steady_clock::now();
  SmoothingChoice choice;

  // The sample: the whole shot when short, else windows spread evenly over it.
  const int first = track.frames.front().frame, last = track.frames.back().frame;
  const int length = last - first + 1;
  std::vector<Window> windows;
  choice.whole_shot = length <= search.windows * search.window_frames;
  if (choice.whole_shot) {
    windows.push_back(make_window(track, search.hold_out_every));
    choice.sample_frames = length;
  } else {
    for (int i = 0; i < search.windows; ++i) {
      const int begin =
          first + (search.windows == 1 ? (length - search.window_frames) / 2
                                       : static_cast<int>(std::lround(static_cast<double>(i) * (length - search.window_frames) /
                                                                      (search.windows - 1))));
      LandmarkTrack part = sub_track(track, begin, begin + search.window_frames - 1);
      if (part.frames.empty() || !has_landmarks(part)) continue;  // a lost stretch: judges nothing
      windows.push_back(make_window(std::move(part), search.hold_out_every));
      choice.sample_frames += windows.back().training.frames.back().frame - windows.back().training.frames.front().frame + 1;
    }
  }
  for (const Window& w : windows) choice.held_out_points += static_cast<int>(w.held_out.size());
  if (choice.held_out_points == 0)
    throw Error({{}, {}, "landmarks"}, "no frame has mouth landmarks to hold out: auto smoothing has nothing to judge by");
  choice.held_out_points = 0;  // counted as points below

  std::vector<double> scales = search.coarse_scales;
  std::sort(scales.begin(), scales.end(), std::greater<>());  // smooth to rough: each from the last
  const int candidates = static_cast<int>(scales.size()) + (search.refine_factor > 1 ? 2 : 0);
  const int total_iterations =
      static_cast<int>(windows.size()) * (search.first_iterations + (candidates - 1) * search.candidate_iterations);
  int done = 0;

  // Fits candidate `scale` on every window, from `from`'s solution (or cold when from <= 0).
  const auto fit_candidate = [&](double scale, double from) {
    SmoothingCandidate c;
    c.scale = scale;
    c.lambda_velocity = options.lambda_velocity * scale;
    c.lambda_acceleration = options.lambda_acceleration * scale;
    FitOptions o = options;
    o.lambda_velocity = c.lambda_velocity;
    o.lambda_acceleration = c.lambda_acceleration;
    double squared = 0;
    int count = 0;
    for (Window& w : windows) {
      const int base = done;
      const Progress step = [&](const ProgressStep& s) {
        return !progress || progress({base + s.done, total_iterations, s.energy});
      };
      FitResult fit;
      if (from > 0) {
        o.max_iterations = search.candidate_iterations;
        o.coordinate_iterations = 0;  // the neighbour's solution is already near: joint steps only
        fit = fit_shot_from(model, w.training, o, w.fits.at(from), step);
      } else {
        o.max_iterations = search.first_iterations;
        fit = fit_shot(model, w.training, o, step);
      }
      done = base + o.max_iterations;
      if (fit.termination == FitTermination::cancelled) return false;
      c.iterations += fit.iterations;
      const auto [s, n] = held_out_error(model, w, track, fit);
      squared += s, count += n;
      w.fits[scale] = std::move(fit);
    }
    c.held_out_rms_px = std::sqrt(squared / std::max(1, count));
    choice.held_out_points = count;
    choice.candidates.push_back(c);
    return true;
  };

  const auto finish = [&] {
    choice.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return choice;
  };
  for (size_t i = 0; i < scales.size(); ++i)
    if (!fit_candidate(scales[i], i == 0 ? 0 : scales[i - 1])) {
      choice.cancelled = true;
      return finish();
    }
  // The best coarse step's neighbours, each from its solution.
  // Of the candidates within the margin of the best held-out error, the one nearest the
  // default pair (in log scale): the defaults stand unless the held-out points clearly
  // prefer another smoothing. (The smoothest within the margin was tried first: on the slow
  // synthetic shot it took 8x the defaults, whose held-out error it beat by 0.4 %, and froze
  // the fit to 0.59x its truth's jitter.)
  const auto best_index = [&] {
    double best = choice.candidates.front().held_out_rms_px;
    for (const SmoothingCandidate& c : choice.candidates) best = std::min(best, c.held_out_rms_px);
    int chosen = -1;
    for (size_t i = 0; i < choice.candidates.size(); ++i)
      if (choice.candidates[i].held_out_rms_px <= best * (1 + search.tie_margin) &&
          (chosen < 0 || std::abs(std::log(choice.candidates[i].scale)) <
                             std::abs(std::log(choice.candidates[static_cast<size_t>(chosen)].scale))))
        chosen = static_cast<int>(i);
    return chosen;
  };
  if (search.refine_factor > 1) {
    const double centre = choice.candidates[static_cast<size_t>(best_index())].scale;
    for (double scale : {centre * search.refine_factor, centre / search.refine_factor}) {
      if (windows.front().fits.count(scale)) continue;
      if (!fit_candidate(scale, centre)) {
        choice.cancelled = true;
        return finish();
      }
    }
  }
  choice.chosen = best_index();
  const SmoothingCandidate& chosen = choice.candidates[static_cast<size_t>(choice.chosen)];
  choice.lambda_velocity = chosen.lambda_velocity;
  choice.lambda_acceleration = chosen.lambda_acceleration;
  if (choice.whole_shot) choice.whole_shot_fit = std::move(windows.front().fits.at(chosen.scale));
  return finish();
}

nlohmann::json smoothing_record(const SmoothingChoice& choice, const SmoothingSearchOptions& search) {
  nlohmann::json candidates = nlohmann::json::array();
  for (const SmoothingCandidate& c : choice.candidates)
    candidates.push_back({{"lambda_velocity", c.lambda_velocity},
                          {"lambda_acceleration", c.lambda_acceleration},
                          {"held_out_rms_px", c.held_out_rms_px}});
  return {{"mode", "auto"},
          {"held_out_every", search.hold_out_every},
          {"sample_frames", choice.sample_frames},
          {"held_out_points", choice.held_out_points},
          {"candidates", candidates},
          {"chosen", choice.chosen}};
}

std::string smoothing_report(const SmoothingChoice& choice) {
  std::string out;
  char line[200];
  for (size_t i = 0; i < choice.candidates.size(); ++i) {
    const SmoothingCandidate& c = choice.candidates[i];
    std::snprintf(line, sizeof line,
                  "smoothing: lambda-velocity %-9.4g lambda-acceleration %-9.4g (default x %-8.4g) "
                  "held-out mouth %.4f px%s\n",
                  c.lambda_velocity, c.lambda_acceleration, c.scale, c.held_out_rms_px,
                  static_cast<int>(i) == choice.chosen ? "  <- chosen" : "");
    out += line;
  }
  std::snprintf(line, sizeof line,
                "smoothing: auto chose lambda-velocity %g, lambda-acceleration %g from %zu candidates "
                "(%d held-out points; %s %d frames; %.2f s)\n",
                choice.lambda_velocity, choice.lambda_acceleration, choice.candidates.size(),
                choice.held_out_points, choice.whole_shot ? "the whole shot," : "windows of the shot,",
                choice.sample_frames, choice.seconds);
  out += line;
  return out;
}

}  // namespace mien
