// to_json(EditSpec): the inverse of parse_edit_spec (edit/expression_edit.cpp), field for field.
#include "mien/edit/expression_edit.hpp"

namespace mien {
namespace {

nlohmann::json edit_json(const ExpressionEdit& edit) {
  nlohmann::json record;
  if (edit.first_frame && edit.last_frame)
    record["frames"] = std::to_string(*edit.first_frame) + "-" + std::to_string(*edit.last_frame);
  switch (edit.kind) {
    case ExpressionEdit::Kind::magnitude:
      record["type"] = "magnitude";
      record["alpha"] = edit.alpha;
      if (edit.neutral_frame) record["neutral_frame"] = *edit.neutral_frame;
      else record["neutral"] = edit.model_neutral ? "model" : "shot";
      if (!edit.components.empty()) record["components"] = edit.components;
      break;
    case ExpressionEdit::Kind::replace:
      record["type"] = "replace";
      if (edit.key_frame) record["key_frame"] = *edit.key_frame;
      break;
    case ExpressionEdit::Kind::identity:
      record["type"] = "identity";
      record["alpha"] = edit.alpha;
      if (edit.training_identity) record["training_identity"] = *edit.training_identity;
      else record["fit"] = edit.identity_fit;
      break;
  }
  return record;
}

}  // namespace

nlohmann::json to_json(const EditSpec& spec) {
  nlohmann::json edits = nlohmann::json::array();
  for (const ExpressionEdit& edit : spec.edits) edits.push_back(edit_json(edit));
  return {{"schema", "mien.edit"}, {"version", 1}, {"ease_frames", spec.ease_frames}, {"edits", edits}};
}

}  // namespace mien
