// `mien`: the command line. Dispatches to one subcommand per stage; every error reaches
// the user as one line `mien: error: ...` and a non-zero exit status.
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "arguments.hpp"
#include "command.hpp"
#include "mien/base/error.hpp"
#include "mien/base/utf8.hpp"

namespace {

void print_usage(std::ostream& out) {
  out << "usage: mien <command> [options]\n\ncommands:\n";
  for (const auto& command : mien::cli::commands())
    out << "  " << command.name << std::string(12 - std::string(command.name).size(), ' ')
        << command.summary << "\n";
  out << "\n`mien <command> --help` describes one command.\n";
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "help" || args[0] == "--help" || args[0] == "-h") {
    print_usage(args.empty() ? std::cerr : std::cout);
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "--version") return mien::cli::commands().front().run({});

  // Before any work: names end up in JSON sidecars, which hold UTF-8 only (mien/base/utf8.hpp).
  for (size_t i = 0; i < args.size(); ++i)
    if (!mien::is_utf8(args[i])) {
      std::cerr << "mien: error: argument " << i + 1 << " ('" << mien::escape_non_utf8(args[i])
                << "') is not UTF-8 text: the sidecars record file names as JSON, which holds "
                   "UTF-8 only; rename the file\n";
      return 2;
    }
  for (const auto& command : mien::cli::commands()) {
    if (args[0] != command.name) continue;
    try {
      return command.run({args.begin() + 1, args.end()});
    } catch (const mien::cli::HelpRequested&) {
      std::cout << command.usage;
      return 0;
    } catch (const mien::Error& error) {
      std::cerr << "mien: error: " << error.what() << "\n";
      return 1;
    } catch (const std::exception& error) {
      std::cerr << "mien: error: " << error.what() << "\n";
      return 1;
    }
  }
  std::cerr << "mien: error: unknown command '" << args[0] << "' (see `mien help`)\n";
  return 2;
}
