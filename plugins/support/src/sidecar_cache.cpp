#include "mien/ofx/sidecar_cache.hpp"

namespace mien::ofx {

PropertySet define_sidecar_param(const ParamDefiner& params, const char* name,
                                 const std::string& label, const std::string& hint) {
  PropertySet p = params.define_string(name, label, "", kOfxParamStringIsFilePath, hint);
  p.set_int(kOfxParamPropStringFilePathExists, 1);
  return p;
}

}  // namespace mien::ofx
