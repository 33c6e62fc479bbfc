// A `mien` subcommand: one per pipeline stage (track, fit, retime, flow, blend, ...).
// Each lives in a file of its own and only parses arguments, reports progress and calls core/.
#pragma once

#include <string>
#include <vector>

namespace mien::cli {

struct Command {
  const char* name;                                  // what the user types: `mien <name> ...`
  const char* summary;                               // one line for `mien help`
  int (*run)(const std::vector<std::string>& args);  // args after the name; returns exit code
  const char* usage;  // what `mien <name> --help` prints (every sub-command's options included)
};

Command model_command();
Command seq_command();
Command landmarks_command();
Command track_command();
Command fit_command();
Command retime_command();
Command expressions_command();
Command flow_command();
Command blend_command();
Command edit_command();
Command farm_command();
Command shape_command();
Command overlay_command();
Command preview_command();
Command options_command();

// A command made of sub-commands (`mien model build ...`, `mien seq convert ...`).
struct Subcommand {
  const char* name;
  int (*run)(const std::vector<std::string>& args);  // the arguments after the sub-command
};
// Runs the sub-command args[0] names with the arguments after it. Without arguments prints
// `usage` and returns 2; with --help or -h prints it and returns 0; an unknown sub-command is
// an error naming it, with the usage.
int run_subcommand(const char* command, const char* usage,
                   const std::vector<Subcommand>& subcommands,
                   const std::vector<std::string>& args);

// Every subcommand, in the order `mien help` lists them.
const std::vector<Command>& commands();

}  // namespace mien::cli
