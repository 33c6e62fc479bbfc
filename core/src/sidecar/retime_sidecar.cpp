#include "mien/sidecar/retime_sidecar.hpp"

#include <cstdio>

#include "base/json_fields.hpp"
#include "mien/base/atomic_file.hpp"
#include "mien/base/checksum.hpp"
#include "mien/base/error.hpp"
#include "mien/base/remembered_checksum.hpp"
#include "mien/base/text_file.hpp"
#include "sidecar/file_reference_json.hpp"
#include "sidecar/model_reference_json.hpp"

namespace mien {
namespace {

using json_fields::Fields;
using json_fields::Json;

constexpr const char* kSchema = kRetimeSidecarSchema;
constexpr int kOldestVersion = 1;  // whole source frames (`source_frame`)
constexpr int kVersion = 2;        // source positions, real numbers (`source_position`)

}  // namespace

std::string format_source_position(double position) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", position);
  return text;
}

RetimeSidecar read_retime_sidecar(const std::string& path) {
  return parse_retime_sidecar(read_text_file(path), path);
}

RetimeSidecar parse_retime_sidecar(const std::string& text, const std::string& path) {
  const Json root = json_fields::parse_text(text, path);
  const Fields fields(path);
  const int version = fields.expect_schema_versions(root, kSchema, kOldestVersion, kVersion);
  RetimeSidecar retime;
  retime.model = read_model_reference(fields, root);
  retime.fit = read_file_reference(fields, root, "fit");
  retime.edit = fields.member(root, "edit", "");
  if (!retime.edit.is_object()) fields.fail("edit", "expected an object");
  const std::vector<int> range = fields.integers(root, "source_range", "", 2);
  if (range[1] < range[0])
    fields.fail("source_range", "must be [first, last] whole frame numbers, first <= last");
  retime.source_first = range[0];
  retime.source_last = range[1];
  retime.cost = fields.number(root, "cost", "");
  retime.target_gamma = fields.vector(root, "target_gamma", "", retime.model.identity_modes);

  const Json& frames = fields.array(root, "frames", "");
  for (size_t i = 0; i < frames.size(); ++i) {
    const std::string at = Fields::index("frames", i);
    RetimeFrame frame;
    frame.frame = fields.integer(frames[i], "frame", at);
    const Fields in_frame = fields.at_frame(frame.frame);
    if (!retime.frames.empty() && frame.frame <= retime.frames.back().frame)
      in_frame.fail(at + ".frame", frame.frame == retime.frames.back().frame ? "appears twice"
                                                                             : "is out of order");
    const char* position_field = version == 1 ? "source_frame" : "source_position";
    frame.source_position = version == 1 ? in_frame.integer(frames[i], position_field, at)
                                         : in_frame.number(frames[i], position_field, at);
    if (frame.source_position < retime.source_first || frame.source_position > retime.source_last)
      in_frame.fail(at + "." + position_field, format_source_position(frame.source_position) +
                                                   " lies outside source_range " +
                                                   std::to_string(retime.source_first) + "-" +
                                                   std::to_string(retime.source_last));
    if (version >= 2 && fields.has(frames[i], "flow_reaches"))
      frame.flow_reaches = in_frame.boolean(frames[i], "flow_reaches", at);
    frame.target_beta =
        in_frame.vector(frames[i], "target_beta", at, retime.model.expression_modes);
    retime.frames.push_back(std::move(frame));
  }
  return retime;
}

void write_retime_sidecar(const std::string& path, const RetimeSidecar& retime) {
  if (!std::isfinite(retime.cost)) throw Error({path, {}, "cost"}, "is not finite");
  if (!retime.target_gamma.allFinite())
    throw Error({path, {}, "target_gamma"}, "holds a NaN or infinite value");
  Json frames = Json::array();
  for (const RetimeFrame& f : retime.frames) {
    if (!f.target_beta.allFinite())
      throw Error({path, f.frame, "target_beta"}, "holds a NaN or infinite value");
    if (!std::isfinite(f.source_position))
      throw Error({path, f.frame, "source_position"}, "is not finite");
    Json frame = {{"frame", f.frame}, {"source_position", f.source_position}};
    if (f.flow_reaches) frame["flow_reaches"] = *f.flow_reaches;
    frame["target_beta"] = json_fields::vector_json(f.target_beta);
    frames.push_back(std::move(frame));
  }
  const Json root = {{"schema", kSchema},
                     {"version", kVersion},
                     {"model", model_reference_json(retime.model)},
                     {"fit", file_reference_json(retime.fit)},
                     {"edit", retime.edit},
                     {"source_range", {retime.source_first, retime.source_last}},
                     {"cost", retime.cost},
                     {"target_gamma", json_fields::vector_json(retime.target_gamma)},
                     {"frames", frames}};
  write_file_atomic(path, root.dump(1) + "\n");
}

void check_retime_made_from(const RetimeSidecar& retime, const std::string& retime_path,
                            const std::string& fit_path) {
  const uint32_t actual = remembered_crc32_of_file(fit_path);  // checked on every render call
  if (actual != retime.fit.checksum)
    throw Error({retime_path, {}, "fit.checksum"},
                "made from a fit with checksum " + hex32(retime.fit.checksum) + ", but " +
                    fit_path + " has " + hex32(actual) +
                    " (another fit, or the fit changed since: run `mien retime` again)");
}

}  // namespace mien
