// `--smoothing auto`: the temporal λ's of Eq. 7 (λ1 velocity, λ2 acceleration) chosen per
// shot by held-out landmark error, the cross-validation of bench/fit_crossval made cheap
// enough to run before every fit. The mouth points (iBUG 48-67) of every k-th frame are
// held out (weight 0), the shot is fitted with each candidate pair, and the held-out points
// are predicted from that frame's fitted pose, identity and expression: too much smoothing
// cannot follow speech, too little lets β chase the tracker's noise and leaves a frame
// without mouth points to the prior. The defaults over-smooth fast speech (docs/fitting.md,
// "Choosing the smoothing per shot").
//
// Cheap because: the candidates lie along one line (the default pair scaled, its ratio
// kept), coarse steps first and then the best one's neighbours; each candidate starts from
// its neighbour's solution (fit_shot_from) and runs a few iterations; a long shot is
// sampled by a few windows rather than fitted whole.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mien/fit/fit.hpp"
#include "mien/model/face_model.hpp"
#include "mien/sidecar/landmark_track.hpp"

namespace mien {

// `default`: the λ's of the options (FitOptions' defaults unless set); `auto`: searched.
enum class SmoothingMode { given, automatic };
const char* smoothing_mode_name(SmoothingMode mode);  // "default" or "auto"
// Throws mien::Error naming `option` unless `text` is "default" or "auto".
SmoothingMode parse_smoothing_mode(const std::string& text, const std::string& option);

struct SmoothingSearchOptions {
  int hold_out_every = 5;  // k: the mouth points of every k-th frame are held out
  // Shots longer than windows × window_frames are sampled by `windows` windows of
  // window_frames frames spread evenly over the shot; shorter ones are searched whole.
  int window_frames = 150;
  int windows = 3;
  // Factors of the default (λ1, λ2): the coarse steps, then the best one's neighbours at
  // refine_factor above and below it (8 candidates, 8x to 1/4096 of the defaults: cap12 and
  // the fast synthetic shot still gained at 1/256, franck's smile lost below 1/1000).
  std::vector<double> coarse_scales = {8, 1, 1.0 / 8, 1.0 / 64, 1.0 / 512, 1.0 / 4096};
  double refine_factor = 2.8284271247461903;  // √8: halfway between coarse steps, in log
  int first_iterations = 20;      // the first candidate, from the mean face
  int candidate_iterations = 6;   // each later one, from its neighbour's solution
  // Candidates whose held-out error is within this fraction of the best one's count as tied;
  // of those, the one nearest the default pair is chosen (the defaults stand unless the
  // held-out points clearly prefer another smoothing).
  double tie_margin = 0.01;

  void validate() const;  // throws mien::Error naming the field
};

struct SmoothingCandidate {
  double scale = 1;  // of the default pair
  double lambda_velocity = 0;
  double lambda_acceleration = 0;
  double held_out_rms_px = 0;  // over all held-out mouth points of the sample
  int iterations = 0;          // summed over the sample's windows
};

struct SmoothingChoice {
  double lambda_velocity = 0;  // the chosen pair (for σ = 1, as FitOptions holds them)
  double lambda_acceleration = 0;
  std::vector<SmoothingCandidate> candidates;  // in the order they were fitted
  int chosen = -1;                             // index into candidates
  int sample_frames = 0;                       // frames of the shot in the sample
  int held_out_points = 0;
  bool whole_shot = false;  // the sample is the whole shot (no windows)
  bool cancelled = false;   // progress asked to stop: no choice was made
  double seconds = 0;
  // The chosen candidate's fit when the sample was the whole shot (the final fit starts
  // from it); empty otherwise.
  FitResult whole_shot_fit;
};

// Searches λ1, λ2 for `track` with everything else as in `options` (its λ1, λ2 are the
// default pair the candidates scale). `progress` gets (iterations done, iterations of the
// whole search, energy); false cancels (SmoothingChoice::cancelled). Throws what fit_shot
// throws for a track it refuses, and mien::Error when the track has no held-out points to
// judge by (no frame with mouth landmarks).
SmoothingChoice choose_smoothing(const FaceModel& model, const LandmarkTrack& track,
                                 const FitOptions& options,
                                 const SmoothingSearchOptions& search = {},
                                 const Progress& progress = {});

// What the fit sidecar's options record of the search: {"mode": "auto", "held_out_every",
// "sample_frames", "held_out_points", "candidates": [{λ1, λ2, held-out RMS}], "chosen"}.
nlohmann::json smoothing_record(const SmoothingChoice& choice, const SmoothingSearchOptions& search);
// One line per candidate for stderr, the chosen one marked.
std::string smoothing_report(const SmoothingChoice& choice);

}  // namespace mien
