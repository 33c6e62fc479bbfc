#include "mien/ofx/flow_stage_cache.hpp"

#include <deque>
#include <tuple>

#include "mien/base/cache_paths.hpp"
#include "mien/model/model_cache.hpp"
#include "mien/ofx/option_params.hpp"
#include "mien/pixels/expression_flow.hpp"
#include "mien/stage/retime_stage.hpp"

namespace mien::ofx {

void define_flow_params(const ParamDefiner& params) {
  params.define_string(kModelFileParam, "Model file", "", kOfxParamStringIsFilePath,
                       "the face model the fit was made with; empty: the cache's default model");
  define_option_params(params, expression_flow_option_table());
}

std::shared_ptr<const ExpressionFlowStage> FlowStageCache::get(const std::string& model_name,
                                                               const std::string& fit_path,
                                                               const std::string& retime_path) {
  auto model = shared_face_model(resolve_model_path(model_name.empty() ? "default" : model_name));
  auto fit = fits_.get(fit_path);
  auto retime = retimes_.get(retime_path);
  require_usable_retime(*retime, retime_path, *fit, fit_path, *model);
  const std::lock_guard<std::mutex> lock(mutex_);
  if (stage_ && stage_->made_from(model, fit, retime)) return stage_;
  stage_ = std::make_shared<const ExpressionFlowStage>(model, fit, fit_path, retime, retime_path);
  return stage_;
}

std::shared_ptr<const ExpressionFlowStage> shared_flow_stage(const std::string& model_name,
                                                             const std::string& fit_path,
                                                             const std::string& retime_path) {
  using Names = std::tuple<std::string, std::string, std::string>;
  struct Entry {
    Names names;
    std::shared_ptr<FlowStageCache> cache;
  };
  // A few shots or edits open at once; each cache holds one stage (a frame-sized mesh basis).
  constexpr size_t kKept = 4;
  static std::mutex mutex;
  static std::deque<Entry> entries;  // most recently used first
  const Names names{model_name, fit_path, retime_path};
  std::shared_ptr<FlowStageCache> cache;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    for (auto it = entries.begin(); it != entries.end(); ++it)
      if (it->names == names) {
        cache = it->cache;
        entries.erase(it);
        break;
      }
    if (!cache) cache = std::make_shared<FlowStageCache>();
    entries.push_front({names, cache});
    if (entries.size() > kKept) entries.pop_back();
  }
  return cache->get(model_name, fit_path, retime_path);  // its own lock: other files go on
}

}  // namespace mien::ofx
