// A stage's options on the command line, made from the stage's description table
// (mien/base/option_table.hpp): the flags Arguments accepts, reading them into the options
// with the table's ranges, and the help lines. No command states an option's range itself.
// Options the table does not offer on the command line are left out of all of them.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "arguments.hpp"
#include "mien/base/error.hpp"
#include "mien/base/option_table.hpp"

namespace mien::cli {

// The flags (without "--") of `table`, added to `into`.
template <typename Options>
std::set<std::string> with_option_flags(std::set<std::string> into,
                                        const OptionTable<Options>& table) {
  for (const auto& d : table)
    if (d.on_command_line()) into.insert(d.flag);
  return into;
}

// The value of `--flag` as `d` reads it: a number in its range, or one of its choices.
template <typename Options>
double parse_option_flag(const OptionDescription<Options>& d, const std::string& text) {
  const std::string flag = std::string("--") + d.flag;
  switch (d.kind) {
    case OptionKind::real:
      return parse_double(text, flag, d.low, d.high);
    case OptionKind::integer:
      return parse_int(text, flag, static_cast<int>(d.low), static_cast<int>(d.high));
    case OptionKind::choice:
      break;
  }
  std::string names;
  for (size_t i = 0; i < d.choices.size(); ++i) {
    if (text == d.choices[i]) return static_cast<double>(i);
    names += (i ? ", " : "") + d.choices[i];
  }
  throw Error({{}, {}, flag}, "'" + text + "' is not one of " + names);
}

// The flags of `table` that `a` holds, read into `options`.
template <typename Options>
void read_option_flags(const Arguments& a, const OptionTable<Options>& table, Options& options) {
  for (const auto& d : table)
    if (d.on_command_line() && a.has(d.flag))
      d.set(options, parse_option_flag(d, a.get(d.flag, "")));
}

// The flags of `table` that `a` holds, as arguments to pass on to another command.
template <typename Options>
std::vector<std::string> passed_option_flags(const Arguments& a,
                                             const OptionTable<Options>& table) {
  std::vector<std::string> args;
  for (const auto& d : table)
    if (d.on_command_line() && a.has(d.flag))
      args.insert(args.end(), {std::string("--") + d.flag, a.get(d.flag, "")});
  return args;
}

// `words` broken into lines of at most `width` columns (a longer word stays whole), the first
// starting at column `column`, the others indented by `indent`. A bracketed group of a usage
// synopsis ("[--dis medium]") is one word. No trailing newline.
inline std::string wrap_words(const std::string& words, size_t column, size_t indent,
                              size_t width = 100) {
  std::vector<std::string> pieces(1);
  int depth = 0;
  for (const char c : words) {
    if (c == ' ' && depth == 0) {
      pieces.emplace_back();
      continue;
    }
    depth += c == '[' ? 1 : c == ']' && depth > 0 ? -1 : 0;
    pieces.back() += c;
  }
  std::string text;
  size_t at = column;
  for (const std::string& word : pieces) {
    if (word.empty()) continue;
    if (!text.empty() && at + 1 + word.size() > width) {
      text += "\n" + std::string(indent, ' ');
      at = indent;
    } else if (!text.empty()) {
      text += ' ';
      ++at;
    }
    text += word;
    at += word.size();
  }
  return text;
}

// "[--dis medium] [--mls rigid] ...": the flags with their defaults, for a usage synopsis.
template <typename Options>
std::string option_flag_synopsis(const OptionTable<Options>& table) {
  std::string text;
  for (const auto& d : table)
    if (d.on_command_line())
      text += std::string(text.empty() ? "" : " ") + "[--" + d.flag + " " +
              option_value_text(d, d.default_value()) + "]";
  return text;
}

// The help of each flag: "  --reach      <help> (x face size, 0-10; default 0.35)", wrapped
// at 100 columns, its continuation lines at column 15 (a long flag's first line starts later).
template <typename Options>
std::string option_flag_help(const OptionTable<Options>& table) {
  constexpr size_t kHelpColumn = 15;
  std::string text;
  for (const auto& d : table) {
    if (!d.on_command_line()) continue;
    std::string flag = std::string("  --") + d.flag;
    flag.resize(std::max<size_t>(flag.size() + 2, kHelpColumn), ' ');
    std::string values;
    if (d.kind == OptionKind::choice) {
      for (size_t i = 0; i < d.choices.size(); ++i) values += (i ? ", " : "") + d.choices[i];
    } else {
      values = std::string(*d.unit ? d.unit : "") + (*d.unit ? ", " : "") +
               format_option_number(d.low) + "-" + format_option_number(d.high);
    }
    text += flag +
            wrap_words(std::string(d.help) + " (" + values + "; default " +
                           option_value_text(d, d.default_value()) + ")",
                       flag.size(), kHelpColumn) +
            "\n";
  }
  return text;
}

}  // namespace mien::cli
