#include "retime_flags.hpp"

#include <string>
#include <vector>

#include "mien/base/error.hpp"
#include "mien/edit/expression_edit.hpp"
#include "mien/edit/retime_option_table.hpp"
#include "mien/image/frame_rate.hpp"
#include "mien/image/frame_sequence.hpp"
#include "option_flags.hpp"

namespace mien::cli {

RetimeOptions read_retime_flags(const Arguments& a) {
  const OptionTable<RetimeOptions>& table = retime_option_table();
  RetimeOptions options;
  // The method first: which limits may be given depends on it, and a limit the method does
  // not take is refused as such, whatever its value.
  read_option_flags(a, {*find_option(table, "retime_method")}, options);
  // Each limit in seconds or in frames, not both: which one wins would be a guess.
  for (const char* limit : {"band", "max-hold"})
    if (a.has(limit) && a.has(std::string(limit) + "-seconds"))
      throw Error(
          {{}, {}, std::string("--") + limit},
          std::string("give --") + limit + " (frames) or --" + limit + "-seconds, not both");
  if (a.has("max-step") && a.has("max-jump-seconds"))
    throw Error({{}, {}, "--max-step"}, "give --max-step (frames) or --max-jump-seconds, not both");
  if (options.method == RetimeMethod::smooth) {
    std::vector<std::string> paper_only = {"max-step", "max-hold"};
    for (const auto& d : table)
      if (read_by_paper_retime_only(d)) paper_only.push_back(d.flag);
    for (const std::string& flag : paper_only)
      if (a.has(flag))
        throw Error({{}, {}, "--" + flag},
                    "limits the paper's DTW: give --retime paper with it (the smooth retime's "
                    "limits are --min-speed, --max-speed, --max-acceleration)");
  }
  read_option_flags(a, table, options);
  options.frame_rate = frame_rate_option(a);
  if (a.has("band")) options.band_frames = a.get_int("band", 0, 0, 100000);  // 0: the identity map
  if (a.has("max-step")) options.max_step_frames = a.get_int("max-step", 0, 1, 100);
  if (a.has("max-hold")) options.max_hold_frames = a.get_int("max-hold", 0, 0, 100);
  options.validate();
  return options;
}

EditSpec read_edit_flags(const Arguments& a) {
  ExpressionEdit edit;
  edit.kind = ExpressionEdit::Kind::magnitude;
  edit.alpha = a.get_double("alpha", 1.0, -1e3, 1e3);
  if (a.has("frames")) {
    const std::vector<int> frames = parse_frame_range(a.get("frames", ""));
    if (frames.back() - frames.front() + 1 != static_cast<int>(frames.size()))
      throw Error({{}, {}, "--frames"}, "must be one run FIRST-LAST");
    edit.first_frame = frames.front();
    edit.last_frame = frames.back();
  }
  if (a.has("neutral-frame") && a.has("neutral"))
    throw Error({{}, {}, "--neutral"}, "give either --neutral or --neutral-frame, not both");
  if (a.has("neutral-frame"))
    edit.neutral_frame = a.get_int("neutral-frame", 0, -2'000'000'000, 2'000'000'000);
  if (a.has("neutral")) {
    const std::string neutral = a.get("neutral", "");
    if (neutral != "shot" && neutral != "model")
      throw Error({{}, {}, "--neutral"}, "'" + neutral + "' is not one of shot, model");
    edit.model_neutral = neutral == "model";
  }
  if (a.has("components"))
    edit.components = parse_expression_names(a.get("components", ""), "--components");
  EditSpec spec;
  spec.ease_frames = a.get_int("ease", spec.ease_frames, 0, 100000);
  spec.edits = {edit};
  return spec;
}

}  // namespace mien::cli
