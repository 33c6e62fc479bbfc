#include "listing.hpp"

#include <sstream>

#include "mien/base/error.hpp"

namespace mien::render {

namespace {

std::string param_default(const Param& param) {
  const PropertySet& p = param.props();
  if (param.is_text()) return "\"" + p.get_string(kOfxParamPropDefault, 0, "") + "\"";
  std::ostringstream text;
  const int n = param.dimension();
  for (int i = 0; i < n; ++i) {
    if (i) text << ", ";
    if (param.is_integer())
      text << p.get_int(kOfxParamPropDefault, i, 0);
    else
      text << p.get_double(kOfxParamPropDefault, i, 0.0);
  }
  return n > 1 ? "[" + text.str() + "]" : text.str();
}

std::string short_context(const std::string& context) {
  const std::string prefix = "OfxImageEffectContext";
  return context.compare(0, prefix.size(), prefix) == 0 ? context.substr(prefix.size()) : context;
}

}  // namespace

bool list_plugins(PluginCache& plugins, std::ostream& out) {
  bool all_ok = true;
  for (const auto& plugin : plugins.all_plugins()) {
    out << plugin->identifier() << " " << plugin->major() << "." << plugin->minor() << "  ("
        << plugin->binary().bundle_path << ")\n";
    try {
      plugin->ensure_described();
    } catch (const Error& e) {
      out << "  cannot be described: " << e.what() << "\n";
      all_ok = false;
      continue;
    }
    const PropertySet& d = plugin->descriptor().props();
    out << "  label: " << d.get_string(kOfxPropLabel, 0, "") << "\n";
    out << "  render thread safety: "
        << d.get_string(kOfxImageEffectPluginRenderThreadSafety, 0, "") << "\n";
    out << "  render scale (multi-resolution): "
        << (d.get_int(kOfxImageEffectPropSupportsMultiResolution, 0, 1) ? "yes" : "no")
        << ", temporal access: " << (d.get_int(kOfxImageEffectPropTemporalClipAccess, 0, 0) ? "yes" : "no")
        << "\n";
    for (const auto& [name, context] : plugin->contexts()) {
      out << "  context " << short_context(name) << "\n";
      for (const auto& clip : context->clips()) {
        const PropertySet& c = clip->props();
        out << "    clip " << clip->name();
        if (c.get_int(kOfxImageClipPropOptional, 0, 0)) out << " (optional)";
        if (c.get_int(kOfxImageEffectPropTemporalClipAccess, 0, 0)) out << " (temporal)";
        out << "\n";
      }
      for (const auto& param : context->params().params()) {
        out << "    param " << param->name() << ": " << param->type();
        if (param->dimension() > 0 || param->is_text()) out << " = " << param_default(*param);
        const PropertySet& p = param->props();
        if ((param->type() == kOfxParamTypeDouble || param->type() == kOfxParamTypeInteger) &&
            p.has(kOfxParamPropMin)) {
          out << " in [" << p.get_double(kOfxParamPropMin, 0, 0.0) << ", "
              << p.get_double(kOfxParamPropMax, 0, 0.0) << "]";
          if (p.has(kOfxParamPropDisplayMin) && (p.get_double(kOfxParamPropDisplayMin, 0, 0.0) !=
                                                     p.get_double(kOfxParamPropMin, 0, 0.0) ||
                                                 p.get_double(kOfxParamPropDisplayMax, 0, 0.0) !=
                                                     p.get_double(kOfxParamPropMax, 0, 0.0)))
            out << " (slider " << p.get_double(kOfxParamPropDisplayMin, 0, 0.0) << " to "
                << p.get_double(kOfxParamPropDisplayMax, 0, 0.0) << ")";
        }
        if (param->type() == kOfxParamTypeChoice) {
          out << " {";
          const auto options = param->props().get_strings(kOfxParamPropChoiceOption);
          for (size_t i = 0; i < options.size(); ++i) out << (i ? ", " : "") << options[i];
          out << "}";
        }
        out << "\n";
      }
    }
  }
  for (const auto& problem : plugins.problems()) out << "skipped: " << problem << "\n";
  return all_ok;
}

}  // namespace mien::render
