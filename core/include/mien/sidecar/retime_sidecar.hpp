// The retime sidecar (JSON, schema "mien.retime", version 2; docs/formats.md): the edit a
// user asked for, the target expression β'_t it gives each frame, and the source position
// s(t) whose face is copied into frame t (§4's map t -> j, here a real number: between two
// source frames, the face is theirs interpolated by optical flow, mien/pixels/frame_interpolation.hpp).
// Version 1 (whole source frames, `source_frame`) is still read.
#pragma once

#include "mien/base/provenance.hpp"
#include "mien/sidecar/model_reference.hpp"

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace mien {

// The file's "schema" (docs/formats.md): what a writer checks before replacing a file.
inline constexpr const char* kRetimeSidecarSchema = "mien.retime";

struct RetimeFrame {
  int frame = 0;                // t, the output frame
  double source_position = 0;   // s(t): a source frame number, or a point between two
  Eigen::VectorXd target_beta;  // β'_t
  // Whether the expression flow from frame t itself reaches β'_t (mien/edit/flow_reach.hpp); absent in
  // version 1 sidecars and in maps the paper's DTW made.
  std::optional<bool> flow_reaches;

  // The source frame at or before s(t), and the weight of the one after it (0 for a whole frame).
  int source_before() const { return static_cast<int>(std::floor(source_position)); }
  double source_fraction() const { return source_position - std::floor(source_position); }
  bool whole_source() const { return source_fraction() == 0; }
};

struct RetimeSidecar {
  ModelReference model;  // the model the targets are in: the fit's
  FileReference fit;  // the fit sidecar retimed: its path as given, the CRC-32 of its bytes
  nlohmann::json edit = nlohmann::json::object();  // the edit spec, as the user gave it
  int source_first = 0;                            // frames the map may draw from
  int source_last = 0;
  double cost = 0;                  // DTW cost of the map, distances in whole named expressions
  Eigen::VectorXd target_gamma;     // γ' (the fit's γ unless the edit changes the identity)
  std::vector<RetimeFrame> frames;  // ascending, no repeats
};

// A source position for messages: "2390", "2390.25".
std::string format_source_position(double position);

// Throws mien::Error naming the file, the frame and the field: wrong schema or version,
// missing field, non-finite number, β' of the wrong length, source positions outside the
// source range, repeated or unordered frames. Version 1's whole `source_frame` reads as the
// position.
RetimeSidecar read_retime_sidecar(const std::string& path);
// The same from text in memory; `name` stands for the file in error messages.
RetimeSidecar parse_retime_sidecar(const std::string& text, const std::string& name);
void write_retime_sidecar(const std::string& path, const RetimeSidecar& retime);  // atomic

// Refuses a retime sidecar that was not made from the fit file at `fit_path` as it is now
// (its recorded checksum differs: another fit, or the fit changed since), naming both files.
void check_retime_made_from(const RetimeSidecar& retime, const std::string& retime_path,
                            const std::string& fit_path);

}  // namespace mien
