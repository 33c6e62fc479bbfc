// The expression flow stage of a node's files as they are now: Expression Flow renders it as
// an image, Boundary Blend draws it inside when no Flow clip is connected. Built once per
// content of the model, fit and retime files and shared by every instance in the process
// (shared_flow_stage): a host that makes an instance per frame (MLT's melt) would otherwise
// build the edit's frames and the mesh topology again for every frame. The model itself is the
// process's too (mien/model/model_cache.hpp).
#pragma once

#include <memory>
#include <mutex>
#include <string>

#include "mien/ofx/params.hpp"
#include "mien/ofx/sidecar_cache.hpp"
#include "mien/sidecar/fit_sidecar.hpp"
#include "mien/sidecar/retime_sidecar.hpp"
#include "mien/stage/flow_stage.hpp"

namespace mien::ofx {

// The parameter naming the face model the fit was made with, as every node that draws the
// flow spells it.
inline constexpr const char* kModelFileParam = "model_file";

// Declares the model file and the flow's options (expression_flow_option_table()).
void define_flow_params(const ParamDefiner& params);

class FlowStageCache {
 public:
  // `model_name`: a model file, or empty for the cache's default model. Every call checks the
  // sidecars against each other and the model (they go stale when an input changes, which
  // their caches cannot see); errors name the file.
  std::shared_ptr<const ExpressionFlowStage> get(const std::string& model_name,
                                                 const std::string& fit_path,
                                                 const std::string& retime_path);

 private:
  SidecarCache<FitSidecar> fits_{[](const std::string& path) { return read_fit_sidecar(path); }};
  SidecarCache<RetimeSidecar> retimes_{
      [](const std::string& path) { return read_retime_sidecar(path); }};
  std::mutex mutex_;  // guards stage_
  std::shared_ptr<const ExpressionFlowStage> stage_;
};

// The stage of these files from a process-wide set of caches, one per (model, fit, retime)
// names, the last few used kept. Thread-safe.
std::shared_ptr<const ExpressionFlowStage> shared_flow_stage(const std::string& model_name,
                                                             const std::string& fit_path,
                                                             const std::string& retime_path);

}  // namespace mien::ofx
