// `mien expressions --fit shot.fit.json`: how strongly each frame of a fit shows chosen
// expressions, as a CSV table, and where each peaks: to find the section of a long shot
// worth editing (where does he smile?) before writing an edit.
#include <cstdio>
#include <iostream>
#include <sstream>

#include "arguments.hpp"
#include "command.hpp"
#include "mien/base/atomic_file.hpp"
#include "mien/base/error.hpp"
#include "mien/edit/expression_edit.hpp"
#include "mien/image/output_check.hpp"
#include "mien/model/model_file.hpp"
#include "mien/sidecar/fit_sidecar.hpp"
#include "model_path.hpp"

namespace mien::cli {
namespace {

const char* kUsage =
    "usage: mien expressions --fit FIT.json [--model default|FILE] [--strength NAME+NAME ...]\n"
    "                        [-o TABLE.csv]\n"
    "  --strength  a column per option: the projection of β − neutral on the sum of the named\n"
    "              expressions (0 neutral, 1 all of them at full); default\n"
    "              mouthSmile_L+mouthSmile_R (the smile; a,b is accepted too). `mien model info`\n"
    "              lists the names.\n"
    "  prints, per column, the median, the peak frame and the section around the peak that\n"
    "  stays above half-way from the median to the peak; a peak less than 0.1 (a tenth of the\n"
    "  named expressions at full) above the median is reported as no clear peak.\n";

void print_peak(const std::string& name, const FitSidecar& fit, const std::vector<double>& values) {
  const StrengthPeak p = find_strength_peak(values);
  if (!p.clear) {
    std::printf(
        "%s: median %.3f, largest %.3f at frame %d: no clear peak (less than %.1f above the "
        "median: the expression does not meaningfully occur in this shot)\n",
        name.c_str(), p.median, p.peak, fit.frames[p.peak_index].frame, kClearPeakRise);
    return;
  }
  std::printf("%s: median %.3f, peak %.3f at frame %d, above half-way over frames %d-%d\n",
              name.c_str(), p.median, p.peak, fit.frames[p.peak_index].frame,
              fit.frames[p.first].frame, fit.frames[p.last].frame);
}

int run_expressions(const std::vector<std::string>& args) {
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    std::cout << kUsage;
    return 0;
  }
  const Arguments a(args, {"fit", "model", "strength", "out"}, {}, {"strength"});
  const std::string fit_path = a.require("fit");
  const std::string model_file = resolve_model_path(a.get("model", "default"));
  if (a.has("out")) check_outputs({fit_path, model_file}, {a.get("out", "")});
  const FaceModel model = read_face_model(model_file);
  const FitSidecar fit = read_fit_sidecar(fit_path);
  check_fit_matches_model(fit, model, fit_path);
  if (fit.frames.empty()) throw Error({fit_path, {}, "frames"}, "the fit has no frames");
  std::vector<std::string> columns = a.all("strength");
  if (columns.empty()) columns = {"mouthSmile_L+mouthSmile_R"};

  std::vector<std::vector<double>> values(columns.size());
  for (size_t c = 0; c < columns.size(); ++c) {
    const std::vector<std::string> names = parse_expression_names(columns[c], "--strength");
    for (const FitFrame& frame : fit.frames)
      values[c].push_back(expression_strength(model, frame.beta, names));
    // One spelling in the table and the report (a CSV header cannot hold "a,b").
    columns[c] = names.front();
    for (size_t k = 1; k < names.size(); ++k) columns[c] += "+" + names[k];
  }

  if (a.has("out")) {
    std::ostringstream table;
    table << "frame";
    for (const std::string& column : columns) table << "," << column;
    table << "\n";
    char number[32];
    for (size_t t = 0; t < fit.frames.size(); ++t) {
      table << fit.frames[t].frame;
      for (const auto& column : values) {
        std::snprintf(number, sizeof number, ",%.6f", column[t]);
        table << number;
      }
      table << "\n";
    }
    write_file_atomic(a.get("out", ""), table.str());
    std::printf("wrote %s (%zu frames)\n", a.get("out", "").c_str(), fit.frames.size());
  }
  for (size_t c = 0; c < columns.size(); ++c) print_peak(columns[c], fit, values[c]);
  return 0;
}

}  // namespace

Command expressions_command() {
  return {"expressions", "per-frame strength of named expressions in a fit, and their peaks",
          run_expressions, kUsage};
}

}  // namespace mien::cli
