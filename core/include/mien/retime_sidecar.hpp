// The retime sidecar (JSON, schema "mien.retime", version 1; docs/formats.md): the edit a
// user asked for, the target expression β'_t it gives each frame, and the dynamic time
// warping map t -> j (§4) choosing the source frame whose face is copied into frame t.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace mien {

struct RetimeFrame {
  int frame = 0;                // t, the output frame
  int source_frame = 0;         // j = map(t)
  Eigen::VectorXd target_beta;  // β'_t
};

struct RetimeSidecar {
  std::string model_name;
  uint32_t model_checksum = 0;
  int expression_modes = 0;
  int identity_modes = 0;
  std::string fit_file;
  uint32_t fit_checksum = 0;                       // CRC-32 of the fit sidecar's bytes
  nlohmann::json edit = nlohmann::json::object();  // the edit spec, as the user gave it
  int source_first = 0;                            // frames the map may draw from
  int source_last = 0;
  double cost = 0;                  // DTW cost of the map, distances in whole named expressions
  Eigen::VectorXd target_gamma;     // γ' (the fit's γ unless the edit changes the identity)
  std::vector<RetimeFrame> frames;  // ascending, no repeats
};

// Throws mien::Error naming the file, the frame and the field: wrong schema or version,
// missing field, non-finite number, β' of the wrong length, source frames outside the
// source range, repeated or unordered frames.
RetimeSidecar read_retime_sidecar(const std::string& path);
// The same from text in memory; `name` stands for the file in error messages.
RetimeSidecar parse_retime_sidecar(const std::string& text, const std::string& name);
void write_retime_sidecar(const std::string& path, const RetimeSidecar& retime);  // atomic

// Refuses a retime sidecar that was not made from the fit file at `fit_path` as it is now
// (its recorded checksum differs: another fit, or the fit changed since), naming both files.
void check_retime_made_from(const RetimeSidecar& retime, const std::string& retime_path,
                            const std::string& fit_path);

}  // namespace mien
