// The retime stage as `mien retime` and the Retime DTW node run it: a fit sidecar file and an
// edit in, the retime sidecar out with its provenance (the fit file and checksum) and a
// summary filled in.
#pragma once

#include <string>

#include "mien/base/provenance.hpp"
#include "mien/edit/expression_edit.hpp"
#include "mien/edit/retime.hpp"
#include "mien/model/face_model.hpp"
#include "mien/sidecar/fit_sidecar.hpp"
#include "mien/sidecar/retime_sidecar.hpp"

namespace mien {

struct RetimeSummary {
  int moved = 0;             // frames whose source position is not the frame itself
  double largest_jump = 0;   // the farthest |s(t) − t|, frames
  double largest_step = 0;   // the largest s(t) − s(t − 1): the map's fastest motion
  int flow_reaches = 0;      // frames whose own flow reaches the target (smooth method)
};
RetimeSummary summarize_retime(const RetimeSidecar& retime);

struct RetimeStageResult {
  RetimeSidecar sidecar;  // ready to write
  EditedShot edited;      // targets, and each edit's neutral frame
  RetimeSummary summary;
  RetimeLimits limits;    // the frame rate and the limits in frames it ran with, and warnings
};

// Reads the fit at `fit_path`, refuses it when it was made with another model or is stale
// (require_usable_fit), and retimes it. Errors about the fit name `fit_path`.
RetimeStageResult retime_fit_file(const FaceModel& model, const std::string& fit_path,
                                  const EditSpec& spec, const RetimeOptions& options = {});

// The same for a fit already read from the file `fit_file` refers to (its path names it in
// errors; path and checksum are the retime sidecar's provenance).
RetimeStageResult retime_fit(const FaceModel& model, const FitSidecar& fit,
                             const FileReference& fit_file, const EditSpec& spec,
                             const RetimeOptions& options = {});

// Before a retime sidecar is used without its fit (the blend): not stale, i.e. its fit file,
// where it can be found, is still the one it was made from (mien/base/provenance.hpp).
void require_fresh_retime(const RetimeSidecar& retime, const std::string& retime_path);

// Before a retime sidecar is used with its fit: made from the fit at `fit_path` as it is now (its
// checksum), and that fit usable with `model`. Errors name the stale file.
void require_usable_retime(const RetimeSidecar& retime, const std::string& retime_path,
                           const FitSidecar& fit, const std::string& fit_path,
                           const FaceModel& model);

}  // namespace mien
