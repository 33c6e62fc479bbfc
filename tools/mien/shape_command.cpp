// `mien shape render | jaw`: pictures and measures of the 3D faces a shot's sidecars
// describe, for the paper's figures. `render` draws the face a fit found at a frame,
// s(β_t, γ), or the face an edit asks that frame to show, s(β'_t, γ') (Fig. 6 and Fig. 8's
// margins); `jaw` lists the chin and face width of every training identity and of a fit's,
// to choose an identity edit's guidance identity (Fig. 8: "a subject ... who has a wider chin").
#include <cstdio>
#include <iostream>

#include "arguments.hpp"
#include "command.hpp"
#include "mien/base/error.hpp"
#include "mien/image/image.hpp"
#include "mien/image/output_check.hpp"
#include "mien/model/model_file.hpp"
#include "mien/review/jaw_width.hpp"
#include "mien/review/mesh_render.hpp"
#include "mien/review/shot_shapes.hpp"
#include "mien/sidecar/fit_sidecar.hpp"
#include "mien/sidecar/retime_sidecar.hpp"
#include "model_path.hpp"

namespace mien::cli {
namespace {

const char* kUsage =
    "usage: mien shape render (--fit FIT.json | --retime RETIME.json) --frame N -o FILE.png\n"
    "                         [--model default|FILE] [--width 320] [--height 400] [--yaw DEGREES]\n"
    "       mien shape jaw [--model default|FILE] [--fit FIT.json] [--retime RETIME.json]\n"
    "  render --fit     the face the fit found at frame N, s(beta_N, gamma)\n"
    "  render --retime  the face the edit asks frame N to show, s(beta'_N, gamma')\n"
    "                   (framed like `mien model render`: one scale for every picture of a model)\n"
    "  jaw              chin width (iBUG jaw points 6-10), face width (0-16) and their ratio, in "
    "cm,\n"
    "                   at the neutral expression: the mean identity, the fit's, each training "
    "one\n";

int render(const std::vector<std::string>& args) {
  const Arguments a(args, {"fit", "retime", "frame", "out", "model", "width", "height", "yaw"});
  // Checked before any file is read: one source of the shape, a frame, the picture's size.
  if (a.has("fit") == a.has("retime"))
    throw Error({{}, {}, "--fit"}, "give one of --fit or --retime");
  const std::string sidecar = a.has("fit") ? a.get("fit", "") : a.get("retime", "");
  const int frame = a.get_int("frame", 0, -1'000'000'000, 1'000'000'000);
  if (!a.has("frame")) throw Error({{}, {}, "--frame"}, "required");
  const int width = a.get_int("width", 320, 1, 16384), height = a.get_int("height", 400, 1, 16384);
  const double yaw = a.get_double("yaw", 0, -180, 180);
  const std::string model_path = resolve_model_path(a.get("model", "default"));
  check_outputs({model_path, sidecar}, {a.require("out")});
  const FaceModel model = read_face_model(model_path);
  const Eigen::Matrix3Xd shape =
      a.has("fit") ? fitted_face(model, read_fit_sidecar(sidecar), frame, sidecar)
                   : edited_face(model, read_retime_sidecar(sidecar), frame, sidecar);
  // Framed on the mean neutral face, as `mien model render` frames it.
  MeshView view =
      frame_mesh(model.shape(model.neutral_expression(), model.mean_identity()), width, height);
  view.yaw_degrees = yaw;
  write_image(a.require("out"),
              render_mesh(shape, model.triangles(), model.vertex_normals(shape), view));
  return 0;
}

void print_jaw(const std::string& name, const JawWidth& width) {
  std::printf("%-10s %8.3f %8.3f %8.4f\n", name.c_str(), width.chin_cm, width.face_cm,
              width.ratio());
}

int jaw(const std::vector<std::string>& args) {
  const Arguments a(args, {"model", "fit", "retime"});
  const FaceModel model = read_face_model(resolve_model_path(a.get("model", "default")));
  // Columns a script can sort.
  std::printf("%-10s %8s %8s %8s\n", "identity", "chin_cm", "face_cm", "ratio");
  print_jaw("mean", measure_jaw_width(model, model.mean_identity()));
  if (a.has("fit")) {
    const FitSidecar fit = read_fit_sidecar(a.get("fit", ""));
    check_fit_matches_model(fit, model, a.get("fit", ""));
    print_jaw("fit", measure_jaw_width(model, fit.gamma));
  }
  if (a.has("retime")) {
    const RetimeSidecar retime = read_retime_sidecar(a.get("retime", ""));
    check_retime_matches_model(retime, model, a.get("retime", ""));
    print_jaw("edit", measure_jaw_width(model, retime.target_gamma));
  }
  for (int n = 0; n < model.training_identity_count(); ++n)
    print_jaw(std::to_string(n), measure_jaw_width(model, model.training_identity(n)));
  return 0;
}

int run_shape(const std::vector<std::string>& args) {
  return run_subcommand("shape", kUsage, {{"render", render}, {"jaw", jaw}}, args);
}

}  // namespace

Command shape_command() {
  return {"shape", "pictures and measures of a fit's or an edit's 3D faces (figures)", run_shape, kUsage};
}

}  // namespace mien::cli
