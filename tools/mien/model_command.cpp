// `mien model build | info | obj`: builds the face model file from ICT-FaceKit, describes a
// model file, and exports a shape of any identity and expression mix as OBJ.
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "arguments.hpp"
#include "command.hpp"
#include "mien/base/error.hpp"
#include "mien/image/image.hpp"
#include "mien/image/output_check.hpp"
#include "mien/model/builder.hpp"
#include "mien/model/ict_facekit.hpp"
#include "mien/model/model_file.hpp"
#include "mien/model/obj.hpp"
#include "mien/review/mesh_render.hpp"

namespace mien::cli {
namespace {

const char* kUsage =
    "usage: mien model build --facekit DIR -o MODEL [--layout bilinear|additive] [--region "
    "full|narrow]\n"
    "                        [--identity-space ict|sampled] [--training-identities 70]\n"
    "                        [--expression-modes 40] [--identity-modes 51] [--seed 2012] "
    "[--held-out 8]\n"
    "       mien model info MODEL\n"
    "       mien model obj MODEL -o FILE.obj [--identity mean|N] [--expression NAME=WEIGHT ...]\n"
    "       mien model render MODEL -o FILE.png [--identity mean|N] [--expression NAME=WEIGHT "
    "...]\n"
    "                         [--width 320] [--height 400] [--yaw DEGREES]\n";

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string percent_list(const nlohmann::json& fractions, int count) {
  std::string text;
  char item[32];
  for (int k = 0; k < count && k < static_cast<int>(fractions.size()); ++k) {
    std::snprintf(item, sizeof item, "%s%.2f", k ? " " : "", 100.0 * fractions[k].get<double>());
    text += item;
  }
  return text;
}

// Every file under ICT-FaceKit's folder: the inputs of `model build`.
std::vector<std::string> files_under(const std::string& folder) {
  std::vector<std::string> files;
  std::error_code error;
  for (std::filesystem::recursive_directory_iterator it(folder, error), end; !error && it != end;
       it.increment(error))
    if (it->is_regular_file(error)) files.push_back(it->path().string());
  return files;
}

int build(const std::vector<std::string>& args) {
  const Arguments a(args,
                    {"facekit", "out", "layout", "region", "identity-space", "training-identities",
                     "expression-modes", "identity-modes", "seed", "held-out"});
  const std::string layout = a.get("layout", "bilinear");
  const std::string region_text = a.get("region", "full");
  if (region_text != "full" && region_text != "narrow")
    throw Error({{}, {}, "--region"}, "must be full or narrow");
  const FaceRegion region = region_text == "full" ? FaceRegion::full : FaceRegion::narrow;
  const std::string out = a.require("out");
  check_outputs(files_under(a.require("facekit")), {out});
  const auto start = std::chrono::steady_clock::now();

  FaceModel model;
  if (layout == "additive") {
    const int modes = a.get_int("identity-modes", 100, 1, 100);
    const IctFaceKit kit = read_ict_facekit(a.require("facekit"), region, modes);
    std::cerr << "read ICT-FaceKit (" << kit.neutral.cols() << " vertices) in "
              << seconds_since(start) << " s\n";
    model = build_additive_model(kit, modes);
  } else if (layout == "bilinear") {
    ModelBuildOptions options;
    const std::string space = a.get("identity-space", "ict");
    if (space != "sampled" && space != "ict")
      throw Error({{}, {}, "--identity-space"}, "must be sampled or ict");
    options.identity_space = space == "ict" ? IdentitySpace::ict_modes : IdentitySpace::sampled;
    options.training_identities =
        a.get_int("training-identities", options.training_identities, 2, 1000);
    options.expression_modes = a.get_int("expression-modes", options.expression_modes, 1, 54);
    options.identity_modes = a.get_int("identity-modes", options.identity_modes, 1, 1000);
    options.seed =
        static_cast<uint32_t>(a.get_int("seed", static_cast<int>(options.seed), 0, 2'147'483'647));
    options.held_out_identities = a.get_int("held-out", options.held_out_identities, 0, 1000);
    const IctFaceKit kit = read_ict_facekit(a.require("facekit"), region);
    std::cerr << "read ICT-FaceKit (" << kit.neutral.cols() << " vertices) in "
              << seconds_since(start) << " s\n";
    ModelBuildReport report;
    model = build_bilinear_model(kit, options, &report);
    std::printf(
        "expression modes kept %d of 54 (the mean face and %d more): %.4f%% of the variation\n",
        options.expression_modes, options.expression_modes - 1,
        100 * report.kept_expression_energy);
    if (options.identity_space == IdentitySpace::ict_modes)
      std::printf(
          "identity modes: the mean face and ICT's first %d modes (%.4f%% of ICT's identity "
          "variance), fitted from %d identities\n",
          options.identity_modes - 1, 100 * report.kept_identity_energy,
          options.training_identities);
    else
      std::printf(
          "identity modes kept %d of %d (the mean face and %d more): %.4f%% of the variation\n",
          options.identity_modes, options.training_identities, options.identity_modes - 1,
          100 * report.kept_identity_energy);
    std::printf("gauge gamma0 = 1: training identities represented within %.2f%% of their scale\n",
                100 * report.gauge_scale_spread);
    std::printf("reconstruction RMS over vertices: training %.4f mm, held-out identities %.4f mm\n",
                report.training_rms_mm, report.held_out_rms_mm);
    std::printf(
        "expressions on the mean identity: delta RMS error %.4f mm (%.2f%% of ICT's deltas)\n",
        report.expression_delta_rms_mm, 100 * report.expression_delta_relative);
    std::printf("deformation transfer onto ICT's own neutral: max vertex error %.2e mm\n",
                report.transfer_self_error_mm);
  } else {
    throw Error({{}, {}, "--layout"}, "must be bilinear or additive");
  }
  write_face_model(out, model);
  std::printf("wrote %s (%s, N=%d, E=%d, I=%d) in %.1f s\n", out.c_str(), layout.c_str(),
              model.vertex_count(), model.expression_modes(), model.identity_modes(),
              seconds_since(start));
  return 0;
}

int info(const std::vector<std::string>& args) {
  const Arguments a(args, {});
  if (a.positional().size() != 1) throw Error({{}, {}, "model"}, "give one model file");
  const auto start = std::chrono::steady_clock::now();
  const FaceModel model = read_face_model(a.positional()[0]);
  const double load_seconds = seconds_since(start);
  const auto meta = nlohmann::json::parse(model.metadata_json());
  std::printf("model        %s\n", a.positional()[0].c_str());
  std::printf("name         %s (%s layout)\n", meta.value("name", "?").c_str(),
              meta.value("layout", "?").c_str());
  std::printf("checksum     crc32 %08x\n", model.checksum());
  std::printf("units        %s\n", meta.value("units", "cm").c_str());
  std::printf("vertices     %d (3N = %d rows), %d triangles\n", model.vertex_count(),
              3 * model.vertex_count(), static_cast<int>(model.triangles().cols()));
  std::printf("modes        E = %d expression, I = %d identity\n", model.expression_modes(),
              model.identity_modes());
  // Every name, eight to a line: what edits and `mien expressions --strength` refer to.
  std::printf("expressions  %zu named:", model.expression_names().size());
  for (size_t k = 0; k < model.expression_names().size(); ++k)
    std::printf("%s%s", k % 8 == 0 && k > 0 ? "\n             " : " ",
                model.expression_names()[k].c_str());
  std::printf("\n");
  // The size of one whole named expression in β units: the fit's expression λ's are per it.
  std::printf("             mean |beta_name - beta_neutral|^2 = %.4g (the fit's expression unit)\n",
              model.mean_squared_expression_delta());
  std::printf("identities   %d training\n", model.training_identity_count());
  if (meta.contains("options") && meta["options"].value("identity_space", "") == "ict_modes")
    std::printf(
        "identity     gamma = [1, w]: ICT's own weights on its first %d modes (the energies "
        "below are those modes' shares of ICT's identity variance)\n",
        model.identity_modes() - 1);
  std::printf(
      "landmarks    %zu (iBUG-68), 66-point map available; contour chains %zu right, %zu left\n",
      model.landmarks_ibug68().size(), model.contour_right().size(), model.contour_left().size());
  if (meta.contains("expression_energy")) {
    // The energies are of the variation modes, after the first (the mean face, β0 = γ0 = 1).
    std::printf("energy %%     expression modes 2-%d: %s\n", model.expression_modes(),
                percent_list(meta["expression_energy"], model.expression_modes() - 1).c_str());
    std::printf("energy %%     identity modes 2-%d:   %s\n", model.identity_modes(),
                percent_list(meta["identity_energy"], model.identity_modes() - 1).c_str());
    std::printf("kept         %.4f%% expression, %.4f%% identity variation\n",
                100 * meta["kept_expression_energy"].get<double>(),
                100 * meta["kept_identity_energy"].get<double>());
    std::printf("error        training %.4f mm RMS, held-out identities %.4f mm RMS\n",
                meta["training_rms_mm"].get<double>(), meta["held_out_rms_mm"].get<double>());
    std::printf(
        "expressions  delta RMS error on the mean identity %.4f mm (%.2f%% of ICT's deltas)\n",
        meta.value("expression_delta_rms_mm", 0.0),
        100 * meta.value("expression_delta_relative", 0.0));
  }
  std::printf("loaded in    %.3f s\n", load_seconds);
  return 0;
}

// "NAME=WEIGHT" pairs of --expression.
std::vector<std::pair<std::string, double>> expression_weights(const Arguments& a) {
  std::vector<std::pair<std::string, double>> weights;
  for (const std::string& item : a.all("expression")) {
    const size_t equals = item.find('=');
    if (equals == std::string::npos)
      throw Error({{}, {}, "--expression"}, "'" + item + "' is not NAME=WEIGHT");
    weights.emplace_back(item.substr(0, equals),
                         parse_double(item.substr(equals + 1), "--expression " + item, -100, 100));
  }
  return weights;
}

// The shape that --identity and --expression describe.
Eigen::Matrix3Xd chosen_shape(const FaceModel& model, const Arguments& a) {
  const Eigen::VectorXd gamma = a.get("identity", "mean") == "mean"
                                    ? model.mean_identity()
                                    : model.training_identity(a.get_int(
                                          "identity", 0, 0, model.training_identity_count() - 1));
  return model.shape(model.mix_expressions(expression_weights(a)), gamma);
}

int obj(const std::vector<std::string>& args) {
  const Arguments a(args, {"out", "identity", "expression"}, {}, {"expression"});
  if (a.positional().size() != 1) throw Error({{}, {}, "model"}, "give one model file");
  check_outputs({a.positional()[0]}, {a.require("out")});
  const FaceModel model = read_face_model(a.positional()[0]);
  const Eigen::Matrix3Xd shape = chosen_shape(model, a);
  write_obj(a.require("out"), shape, model.triangles(), model.vertex_normals(shape));
  return 0;
}

int render(const std::vector<std::string>& args) {
  const Arguments a(args, {"out", "identity", "expression", "width", "height", "yaw"}, {},
                    {"expression"});
  if (a.positional().size() != 1) throw Error({{}, {}, "model"}, "give one model file");
  check_outputs({a.positional()[0]}, {a.require("out")});
  const int width = a.get_int("width", 320, 1, 16384), height = a.get_int("height", 400, 1, 16384);
  const double yaw = a.get_double("yaw", 0, -180, 180);
  expression_weights(a);  // checked before the model is read
  const FaceModel model = read_face_model(a.positional()[0]);
  const Eigen::Matrix3Xd shape = chosen_shape(model, a);
  // Framed on the mean neutral face, so that pictures of one model share one scale.
  MeshView view =
      frame_mesh(model.shape(model.neutral_expression(), model.mean_identity()), width, height);
  view.yaw_degrees = yaw;
  write_image(a.require("out"),
              render_mesh(shape, model.triangles(), model.vertex_normals(shape), view));
  return 0;
}

int run_model(const std::vector<std::string>& args) {
  return run_subcommand("model", kUsage,
                        {{"build", build}, {"info", info}, {"obj", obj}, {"render", render}}, args);
}

}  // namespace

Command model_command() {
  return {"model", "build, describe and export the face model", run_model, kUsage};
}

}  // namespace mien::cli
