#include <iostream>

#include "arguments.hpp"
#include "command.hpp"
#include "mien/base/error.hpp"

namespace mien::cli {
namespace {

int run_version(const std::vector<std::string>& args) {
  const Arguments a(args, {});  // takes nothing but --help
  if (!a.positional().empty()) throw Error({{}, {}, "version"}, "takes no arguments");
  std::cout << "mien " << MIEN_VERSION << "\n";
  return 0;
}

}  // namespace

int run_subcommand(const char* command, const char* usage,
                   const std::vector<Subcommand>& subcommands,
                   const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << usage;
    return args.empty() ? 2 : 0;
  }
  for (const Subcommand& subcommand : subcommands)
    if (args[0] == subcommand.name) return subcommand.run({args.begin() + 1, args.end()});
  throw Error({{}, {}, command}, "unknown subcommand '" + args[0] + "'\n" + usage);
}

const std::vector<Command>& commands() {
  static const std::vector<Command> table = {
      {"version", "print the version", run_version, "usage: mien version\n"},
      seq_command(),
      landmarks_command(),
      model_command(),
      track_command(),
      fit_command(),
      retime_command(),
      expressions_command(),
      flow_command(),
      blend_command(),
      edit_command(),
      preview_command(),
      farm_command(),
      shape_command(),
      overlay_command(),
      options_command(),
  };
  return table;
}

}  // namespace mien::cli
