// The retime trade-off (docs/retime.md): for one magnitude edit of a fitted shot and several
// DTW settings, how long a source frame is held, how far the map jumps, and how far the
// retimed faces' strength is from the target's, before any expression flow.
//   retime_tradeoff MODEL FIT.json ALPHA NEUTRAL COMPONENTS BAND/STEP/HOLD/BIAS[/WEIGHT]...
// NEUTRAL: a frame number, "shot" or "model"; COMPONENTS: a+b, or "all" for the whole β.
// Strength: of the components (all: mouthSmile_L + mouthSmile_R).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "mien/base/error.hpp"
#include "mien/edit/expression_edit.hpp"
#include "mien/edit/retime.hpp"
#include "mien/model/model_file.hpp"
#include "mien/sidecar/fit_sidecar.hpp"

int main(int argc, char** argv) {
  if (argc < 7) {
    std::fprintf(stderr, "usage: retime_tradeoff MODEL FIT.json ALPHA NEUTRAL COMPONENTS BAND/STEP/HOLD/BIAS[/WEIGHT]...\n");
    return 2;
  }
  try {
    const mien::FaceModel model = mien::read_face_model(argv[1]);
    const mien::FitSidecar fit = mien::read_fit_sidecar(argv[2]);
    const std::string neutral = argv[4];
    std::string edit = std::string(R"({"type": "magnitude", "alpha": )") + argv[3];
    if (neutral == "shot" || neutral == "model")
      edit += R"(, "neutral": ")" + neutral + "\"";
    else
      edit += R"(, "neutral_frame": )" + neutral;
    std::vector<std::string> smile = {"mouthSmile_L", "mouthSmile_R"};
    if (std::string(argv[5]) != "all") {
      smile = mien::parse_expression_names(argv[5], "COMPONENTS");
      edit += R"(, "components": [)";
      for (size_t k = 0; k < smile.size(); ++k) edit += (k ? ",\"" : "\"") + smile[k] + "\"";
      edit += "]";
    }
    const mien::EditSpec spec = mien::parse_edit_spec(
        R"({"schema": "mien.edit", "version": 1, "edits": [)" + edit + "}]}", "edit");
    std::printf("| band/step/hold/bias/weight | longest hold | largest jump | farthest from t | max (used − target) | max abs | RMS |\n");
    for (int k = 6; k < argc; ++k) {
      mien::DtwOptions dtw;
      double weight = mien::RetimeOptions().component_weight;
      if (std::sscanf(argv[k], "%d/%d/%d/%lf/%lf", &dtw.band, &dtw.max_step, &dtw.max_hold,
                      &dtw.bias, &weight) < 4)
        throw mien::Error({{}, {}, argv[k]}, "expected BAND/STEP/HOLD/BIAS[/WEIGHT]");
      mien::RetimeOptions options(dtw);  // the settings are in frames, whatever the fit's rate
      options.component_weight = weight;
      const mien::RetimeSidecar retime = mien::retime_shot(fit, model, spec, options);
      int hold = 1, longest = 1, jump = 0, farthest = 0;
      double worst = -1e300, worst_abs = 0, squares = 0;  // worst: the largest overshoot, used − target
      for (size_t t = 0; t < retime.frames.size(); ++t) {
        const auto& f = retime.frames[t];  // the paper's DTW: whole source frames
        const int source_frame = f.source_before();
        const double used = mien::expression_strength(
            model, fit.frames[static_cast<size_t>(source_frame - fit.first_frame)].beta, smile);
        const double error = used - mien::expression_strength(model, f.target_beta, smile);
        worst = std::max(worst, error);
        worst_abs = std::max(worst_abs, std::abs(error));
        squares += error * error;
        farthest = std::max(farthest, std::abs(source_frame - f.frame));
        if (t > 0) {
          const int step = source_frame - retime.frames[t - 1].source_before();
          hold = step == 0 ? hold + 1 : 1;
          longest = std::max(longest, hold);
          jump = std::max(jump, step);
        }
      }
      std::printf("| %d/%d/%d/%g/%g | %d | %d | %d | %.3f | %.3f | %.3f |\n", dtw.band, dtw.max_step, dtw.max_hold, dtw.bias, options.component_weight, longest, jump, farthest, worst, worst_abs,
                  std::sqrt(squares / static_cast<double>(retime.frames.size())));
    }
  } catch (const mien::Error& error) {
    std::fprintf(stderr, "retime_tradeoff: %s\n", error.what());
    return 1;
  }
  return 0;
}
