// The closed-loop measure of an edit (docs/blend.md): the smile strength per frame of a
// re-fit of the edited frames against the edit's target β'_t and against the source fit.
// The edit works only if the re-fit follows the target, not the source.
//   closed_loop MODEL SOURCE.fit.json RETIME.json REFIT.fit.json [NAME+NAME]
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "mien/base/error.hpp"
#include "mien/edit/expression_edit.hpp"
#include "mien/model/model_file.hpp"
#include "mien/sidecar/fit_sidecar.hpp"
#include "mien/sidecar/retime_sidecar.hpp"

namespace {

struct Agreement {
  double rms = 0, correlation = 0;
};

Agreement agreement(const std::vector<double>& a, const std::vector<double>& b) {
  const double n = static_cast<double>(a.size());
  double ma = 0, mb = 0, sq = 0;
  for (size_t i = 0; i < a.size(); ++i) ma += a[i] / n, mb += b[i] / n, sq += (a[i] - b[i]) * (a[i] - b[i]);
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return {std::sqrt(sq / n), sab / std::sqrt(std::max(1e-300, saa * sbb))};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: closed_loop MODEL SOURCE.fit.json RETIME.json REFIT.fit.json [NAME+NAME]\n");
    return 2;
  }
  try {
    const mien::FaceModel model = mien::read_face_model(argv[1]);
    const mien::FitSidecar source = mien::read_fit_sidecar(argv[2]);
    const mien::RetimeSidecar retime = mien::read_retime_sidecar(argv[3]);
    const mien::FitSidecar refit = mien::read_fit_sidecar(argv[4]);
    std::vector<std::string> names;
    std::stringstream list(argc > 5 ? argv[5] : "mouthSmile_L+mouthSmile_R");
    for (std::string name; std::getline(list, name, '+');) names.push_back(name);

    std::vector<double> target, original, refitted;
    for (const mien::RetimeFrame& frame : retime.frames) {
      if (frame.frame < refit.first_frame || frame.frame > refit.last_frame) continue;
      const auto& r = refit.frames[static_cast<size_t>(frame.frame - refit.first_frame)];
      if (r.pose_interpolated) continue;  // lost by the tracker: nothing was measured there
      target.push_back(mien::expression_strength(model, frame.target_beta, names));
      original.push_back(mien::expression_strength(
          model, source.frames[static_cast<size_t>(frame.frame - source.first_frame)].beta, names));
      refitted.push_back(mien::expression_strength(model, r.beta, names));
    }
    if (target.size() < 2) throw mien::Error({argv[4], {}, {}}, "fewer than two frames to compare");
    const Agreement to_target = agreement(refitted, target), to_source = agreement(refitted, original);
    const Agreement target_vs_source = agreement(target, original);
    // The edit's gain as the re-fit saw it: the least-squares slope of the re-fitted strength
    // against the source's, both about their first frame (the edit's neutral): α if the edit
    // were realised exactly, 1 if it changed nothing.
    const auto gain = [&](const std::vector<double>& y) {
      double num = 0, den = 0;
      for (size_t i = 0; i < y.size(); ++i) {
        num += (y[i] - y[0]) * (original[i] - original[0]);
        den += (original[i] - original[0]) * (original[i] - original[0]);
      }
      return num / std::max(1e-300, den);
    };
    std::printf("frames %zu\n", target.size());
    std::printf("re-fit vs target: RMS %.4f, correlation %.3f\n", to_target.rms, to_target.correlation);
    std::printf("re-fit vs source: RMS %.4f, correlation %.3f\n", to_source.rms, to_source.correlation);
    std::printf("(target vs source: RMS %.4f, correlation %.3f)\n", target_vs_source.rms,
                target_vs_source.correlation);
    std::printf("gain about the first frame: target %.3f, re-fit %.3f (1 = unchanged)\n", gain(target), gain(refitted));
    return 0;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "closed_loop: error: %s\n", error.what());
    return 1;
  }
}
