#include "mien/stage/retime_stage.hpp"

#include <algorithm>
#include <cstdlib>

#include "mien/base/error.hpp"
#include "mien/base/provenance.hpp"
#include "mien/stage/fit_stage.hpp"

namespace mien {

RetimeSummary summarize_retime(const RetimeSidecar& retime) {
  RetimeSummary summary;
  for (size_t t = 0; t < retime.frames.size(); ++t) {
    const RetimeFrame& frame = retime.frames[t];
    if (t > 0)
      summary.largest_step = std::max(summary.largest_step, frame.source_position - retime.frames[t - 1].source_position);
    summary.flow_reaches += frame.flow_reaches.value_or(false);
    summary.moved += frame.source_position != frame.frame;
    summary.largest_jump = std::max(summary.largest_jump, std::abs(frame.source_position - frame.frame));
  }
  return summary;
}

RetimeStageResult retime_fit_file(const FaceModel& model, const std::string& fit_path,
                                  const EditSpec& spec, const RetimeOptions& options) {
  options.validate();
  const FileReference fit_reference = reference_to(fit_path);
  return retime_fit(model, read_fit_sidecar(fit_path), fit_reference, spec, options);
}

RetimeStageResult retime_fit(const FaceModel& model, const FitSidecar& fit,
                             const FileReference& fit_reference, const EditSpec& spec,
                             const RetimeOptions& options) {
  options.validate();
  require_usable_fit(fit, fit_reference.path, model);
  RetimeStageResult out;
  // Errors about the edit (its frames, names, neutral) name its fields; the caller knows
  // whether the edit came from a file, flags or parameters.
  EditSpec loaded = spec;
  load_identity_fits(loaded, model);  // the other fit an identity edit names, read here
  out.sidecar = retime_shot(fit, model, loaded, options, &out.edited);
  out.sidecar.fit = fit_reference;
  out.summary = summarize_retime(out.sidecar);
  out.limits = retime_limits(options, fit.frame_rate);  // as retime_shot ran: same inputs
  return out;
}

void require_fresh_retime(const RetimeSidecar& retime, const std::string& retime_path) {
  require_fresh(
      retime.fit, retime_path, "fit.checksum",
      "the shot was fitted again since the retime; retime again (mien retime, Retime DTW)");
}

void require_usable_retime(const RetimeSidecar& retime, const std::string& retime_path,
                           const FitSidecar& fit, const std::string& fit_path,
                           const FaceModel& model) {
  require_usable_fit(fit, fit_path, model);
  check_retime_made_from(retime, retime_path, fit_path);
}

}  // namespace mien
