// The fit sidecar (JSON, schema "mien.fit", version 1; docs/formats.md): what the joint
// fit (Algorithm 1) found for a shot — one identity γ, per frame the expression β_t and
// the weak-perspective pose — with what it was made from and how the energy went down.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "mien/base/provenance.hpp"
#include "mien/model/face_model.hpp"
#include "mien/model/pose.hpp"
#include "mien/sidecar/model_reference.hpp"

namespace mien {

// The file's "schema" (docs/formats.md): what a writer checks before replacing a file.
inline constexpr const char* kFitSidecarSchema = "mien.fit";

struct FitFrame {
  int frame = 0;
  Eigen::VectorXd beta;  // E expression coefficients
  Pose pose;
  double residual_px = 0;          // RMS reprojection error of the frame's weighted landmarks
  bool pose_interpolated = false;  // no landmarks in this frame: the pose comes from its neighbours
  // The model vertex each landmark was matched to in this frame, in the track's order (the
  // contour landmarks move along the jaw line, §3.1.2): what overlays draw. Empty in
  // sidecars written before the field existed.
  std::vector<int> landmark_vertices;
  // The frame's own identity, for fits that give each frame one (the per-frame baseline);
  // empty when the frame uses the shot's γ. Optional "gamma" of a frame in the file.
  Eigen::VectorXd gamma;
};

// The energies of Eq. 3-7 after one step of one iteration.
struct EnergyRecord {
  int iteration = 0;
  std::string step;  // "pose", "contour", "identity", "expression", ...
  double total = 0;
  double fitting = 0;           // E_f
  double identity_prior = 0;    // λγ E_γ
  double expression_prior = 0;  // λβ E_β
  double temporal = 0;          // E_e
};

struct FitSidecar {
  ModelReference model;     // the model fitted: its name, checksum and sizes
  FileReference landmarks;  // the track fitted: its path as given, the CRC-32 of its bytes
  int first_frame = 0;
  int last_frame = 0;
  int image_width = 0;
  int image_height = 0;
  // Width / height of a frame pixel (the landmark track's): every frame's pose carries it
  // (Pose::pixel_aspect). Optional top-level "pixel_aspect", absent = 1, written only when not.
  double pixel_aspect = 1;
  // Frames per second of the shot (the landmark track's, or `mien fit --fps`): what the
  // retime converts its limits in seconds with. Optional top-level "frame_rate", positive and
  // finite; absent = unknown, written only when known.
  std::optional<double> frame_rate;
  nlohmann::json options =
      nlohmann::json::object();  // the fit's options (λ's, weights, iterations)
  Eigen::VectorXd gamma;
  std::vector<FitFrame> frames;  // one per frame of [first_frame, last_frame], ascending
  std::vector<EnergyRecord> energies;
  std::string stop_reason;
  // Why the fit stopped, as fit_termination_name() writes it ("iteration_cap": the Fit Face
  // node warns); empty in sidecars written before the field existed.
  std::string termination;

  // The fitted frame `t`; nullptr outside [first_frame, last_frame]. Callers ask this instead
  // of indexing `frames` with t − first_frame themselves.
  const FitFrame* find(int t) const {
    if (t < first_frame || t > last_frame || frames.empty()) return nullptr;
    const size_t index = static_cast<size_t>(t - first_frame);
    return index < frames.size() ? &frames[index] : nullptr;
  }
};

// Throw mien::Error naming the file, the frame and the field: wrong schema or version,
// missing field, non-finite number, coefficient counts that differ from the declared
// modes, frames missing, repeated or outside [first_frame, last_frame], a pixel aspect
// outside [kMinPixelAspect, kMaxPixelAspect] (mien/sidecar/landmark_track.hpp), a frame rate that is not
// a positive finite number (the writer refuses the same). The poses read carry
// the sidecar's pixel aspect.
FitSidecar read_fit_sidecar(const std::string& path);
// The same from text in memory; `name` stands for the file in error messages.
FitSidecar parse_fit_sidecar(const std::string& text, const std::string& name);
void write_fit_sidecar(const std::string& path, const FitSidecar& fit);  // atomic

// Refuses a sidecar made with another model than `model` (checksum or sizes differ).
void check_fit_matches_model(const FitSidecar& fit, const FaceModel& model,
                             const std::string& path);

}  // namespace mien
