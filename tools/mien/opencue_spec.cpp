#include "opencue_spec.hpp"

#include <set>
#include <stdexcept>

namespace mien::cli::opencue {
namespace {

// cuebot's JobSpec.NAME_REGEX after it turns '-' into '_': what job, layer, show and shot
// names may be. Checked here so a bad name fails at `mien farm`, not at submission.
void check_name(const std::string& what, const std::string& name) {
  bool ok = name.size() >= 3;
  for (char c : name)
    ok = ok && ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                c == '_' || c == '.' || c == '-');
  if (!ok)
    throw std::invalid_argument(what + " '" + name +
                                "': OpenCue names are at least 3 letters, digits, '_', '.' or '-'");
}

void check_variable_name(const std::string& name) {
  bool ok = !name.empty() && !(name[0] >= '0' && name[0] <= '9');
  for (char c : name)
    ok = ok && ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_');
  if (!ok) throw std::invalid_argument("environment variable '" + name + "': not a variable name");
}

// Text content and (double-quoted) attribute values: '&', '<', '>' and '"' escaped, so a
// shell command keeps its quotes readable; control characters refused, since XML 1.0 has no
// way to write them.
std::string escaped(const std::string& what, const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n')
          throw std::invalid_argument(what + ": holds a control character XML cannot carry");
        out += c;
    }
  }
  return out;
}

void element(std::string& xml, const std::string& indent, const std::string& tag,
             const std::string& text) {
  xml += indent + "<" + tag + ">" + escaped(tag, text) + "</" + tag + ">\n";
}

}  // namespace

std::string write_spec(const Job& job) {
  check_name("job name", job.name);
  check_name("show", job.show);
  check_name("shot", job.shot);
  if (job.user.empty()) throw std::invalid_argument("user: empty");
  if (job.user == "root") throw std::invalid_argument("user 'root': cuebot refuses jobs of root");
  if (job.layers.empty()) throw std::invalid_argument("job: no layers");
  std::set<std::string> layer_names;
  for (const Layer& layer : job.layers) {
    check_name("layer", layer.name);
    if (!layer_names.insert(layer.name).second)
      throw std::invalid_argument("layer '" + layer.name + "': given twice");
    if (layer.type != "Render" && layer.type != "Util" && layer.type != "Post")
      throw std::invalid_argument("layer '" + layer.name + "': type must be Render, Util or Post");
    if (layer.chunk < 1) throw std::invalid_argument("layer '" + layer.name + "': chunk below 1");
    if (layer.command.empty() || layer.range.empty())
      throw std::invalid_argument("layer '" + layer.name + "': needs a command and a range");
  }
  for (const LayerDependency& d : job.depends)
    if (!layer_names.count(d.layer) || !layer_names.count(d.on_layer) || d.layer == d.on_layer)
      throw std::invalid_argument("dependency " + d.layer + " on " + d.on_layer +
                                  ": needs two different layers of the job");

  std::string xml = "<?xml version=\"1.0\"?>\n";
  xml += "<!DOCTYPE spec PUBLIC \"SPI Cue  Specification Language\" "
         "\"http://localhost:8080/spcue/dtd/cjsl-" + std::string(kSpecVersion) + ".dtd\">\n";
  xml += "<spec>\n";
  element(xml, "  ", "show", job.show);
  element(xml, "  ", "shot", job.shot);
  element(xml, "  ", "user", job.user);
  xml += "  <job name=\"" + escaped("job name", job.name) + "\">\n";
  element(xml, "    ", "paused", "False");
  if (!job.environment.empty()) {
    xml += "    <env>\n";
    for (const EnvironmentVariable& v : job.environment) {
      check_variable_name(v.name);
      xml += "      <key name=\"" + v.name + "\">" + escaped(v.name, v.value) + "</key>\n";
    }
    xml += "    </env>\n";
  }
  xml += "    <layers>\n";
  for (const Layer& layer : job.layers) {
    xml += "      <layer name=\"" + escaped("layer", layer.name) + "\" type=\"" + layer.type + "\">\n";
    element(xml, "        ", "cmd", layer.command);
    element(xml, "        ", "range", layer.range);
    element(xml, "        ", "chunk", std::to_string(layer.chunk));
    xml += "      </layer>\n";
  }
  xml += "    </layers>\n";
  xml += "  </job>\n";
  if (!job.depends.empty()) {
    xml += "  <depends>\n";
    for (const LayerDependency& d : job.depends) {
      // anyframe False: the whole layer waits for the whole layer it depends on.
      xml += "    <depend type=\"LAYER_ON_LAYER\" anyframe=\"False\">\n";
      element(xml, "      ", "depjob", job.name);
      element(xml, "      ", "deplayer", d.layer);
      element(xml, "      ", "onjob", job.name);
      element(xml, "      ", "onlayer", d.on_layer);
      xml += "    </depend>\n";
    }
    xml += "  </depends>\n";
  }
  xml += "</spec>\n";
  return xml;
}

}  // namespace mien::cli::opencue
