// One description per option (mien/base/option_table.hpp): for every option of the stages
// described so far (the expression flow and the boundary blend), the command line's help,
// the command line's parsing, the node's parameter as a host sees it (`mien-render --list`)
// and the stage's validate() state the same name, default and range. Each expectation is
// built here from the table's fields, not by the functions under test.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "arguments.hpp"
#include "mien/base/error.hpp"
#include "mien/pixels/boundary_blend.hpp"
#include "mien/pixels/expression_flow.hpp"
#include "option_flags.hpp"
#include "render_fixture.hpp"

namespace mien {
namespace {

std::string run_output(const std::string& command) {
  std::string output;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return output;
  char buffer[4096];
  for (size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) output.append(buffer, n);
  pclose(pipe);
  return output;
}

// The node's line for an option as mien-render --list prints it (ostream's default format).
template <typename Options>
std::string expected_param_line(const OptionDescription<Options>& d) {
  std::ostringstream line;
  const double value = d.default_value();
  switch (d.kind) {
    case OptionKind::real:
      line << "param " << d.name << ": OfxParamTypeDouble = " << value << " in [" << d.low << ", "
           << d.high << "]";
      if (d.display_low != d.low || d.display_high != d.high)
        line << " (slider " << d.display_low << " to " << d.display_high << ")";
      break;
    case OptionKind::integer:
      line << "param " << d.name << ": OfxParamTypeInteger = " << static_cast<int>(value) << " in ["
           << d.low << ", " << d.high << "]";
      break;
    case OptionKind::choice:
      line << "param " << d.name << ": OfxParamTypeChoice = " << static_cast<int>(value) << " {";
      for (size_t i = 0; i < d.choices.size(); ++i) line << (i ? ", " : "") << d.choices[i];
      line << "}";
      break;
  }
  return line.str();
}

// The command line's help line of an option holds its flag, its range or choices and its default.
template <typename Options>
void expect_help_states(const std::string& help, const OptionDescription<Options>& d) {
  const std::string flag = std::string("  --") + d.flag + " ";
  const size_t at = help.find(flag);
  ASSERT_NE(at, std::string::npos) << flag << " is missing from:\n" << help;
  const std::string line = help.substr(at, help.find('\n', at) - at);
  std::string values;
  if (d.kind == OptionKind::choice) {
    for (size_t i = 0; i < d.choices.size(); ++i) values += (i ? ", " : "") + d.choices[i];
  } else {
    std::ostringstream range;
    range << d.low << "-" << d.high;
    values = range.str();
  }
  EXPECT_NE(line.find(values), std::string::npos) << line;
  std::ostringstream fallback;
  if (d.kind == OptionKind::choice)
    fallback << "default " << d.choices.at(static_cast<size_t>(d.default_value()));
  else
    fallback << "default " << d.default_value();
  EXPECT_NE(line.find(fallback.str()), std::string::npos) << line;
  EXPECT_NE(line.find(d.help), std::string::npos) << line;
}

// The command line takes the range's ends and refuses beyond them naming the flag; validate()
// refuses the same values naming the option.
template <typename Options>
void expect_range_enforced(const OptionTable<Options>& table) {
  for (const auto& d : table) {
    const std::string flag = std::string("--") + d.flag;
    if (d.kind == OptionKind::choice) {
      for (size_t i = 0; i < d.choices.size(); ++i) {
        Options options;
        cli::read_option_flags(cli::Arguments({flag, d.choices[i]}, {d.flag}), table, options);
        EXPECT_EQ(d.get(options), static_cast<double>(i)) << flag << " " << d.choices[i];
      }
      Options options;
      try {
        cli::read_option_flags(cli::Arguments({flag, "nonsense"}, {d.flag}), table, options);
        ADD_FAILURE() << flag << " took 'nonsense'";
      } catch (const Error& error) {
        EXPECT_NE(std::string(error.what()).find(flag), std::string::npos) << error.what();
      }
      continue;
    }
    for (const double end : {d.low, d.high}) {
      Options options;
      std::ostringstream text;
      text.precision(17);
      text << end;
      cli::read_option_flags(cli::Arguments({flag, text.str()}, {d.flag}), table, options);
      EXPECT_EQ(d.get(options), end) << flag;
      EXPECT_NO_THROW(validate_options(table, options, "test")) << d.name << " = " << end;
    }
    const double step = d.kind == OptionKind::integer ? 1 : std::max(1e-3, (d.high - d.low) * 1e-3);
    for (const double beyond : {d.low - step, d.high + step, std::nan("")}) {
      std::ostringstream text;
      text.precision(17);
      text << beyond;
      Options options;
      try {
        cli::read_option_flags(cli::Arguments({flag, text.str()}, {d.flag}), table, options);
        ADD_FAILURE() << flag << " took " << text.str();
      } catch (const Error& error) {
        EXPECT_NE(std::string(error.what()).find(flag), std::string::npos) << error.what();
      }
      if (d.kind == OptionKind::integer && std::isnan(beyond)) continue;  // no int holds it
      d.set(options, beyond);
      try {
        validate_options(table, options, "test");
        ADD_FAILURE() << d.name << " = " << beyond << " passed validate";
      } catch (const Error& error) {
        EXPECT_EQ(error.context().field, d.name);
      }
    }
  }
}

TEST(OptionAgreementTest, TheFlowsOptionsAgreeInTheCommandLineTheNodeAndValidate) {
  const std::string help = run_output(std::string(MIEN_PATH) + " flow --help");
  const std::string listing = test::run_render({"--list"}).output;
  for (const auto& d : expression_flow_option_table()) {
    expect_help_states(help, d);
    EXPECT_NE(listing.find(expected_param_line(d)), std::string::npos)
        << expected_param_line(d) << "\n"
        << listing;
  }
  expect_range_enforced(expression_flow_option_table());
}

TEST(OptionAgreementTest, TheBlendsOptionsAgreeInTheCommandLineTheNodeAndValidate) {
  const std::string help = run_output(std::string(MIEN_PATH) + " blend --help");
  const std::string listing = test::run_render({"--list"}).output;
  for (const auto& d : boundary_blend_option_table()) {
    expect_help_states(help, d);
    EXPECT_NE(listing.find(expected_param_line(d)), std::string::npos)
        << expected_param_line(d) << "\n"
        << listing;
  }
  expect_range_enforced(boundary_blend_option_table());
}

TEST(OptionAgreementTest, MienEditsUsageListsTheFlowAndBlendOptions) {
  const std::string help = run_output(std::string(MIEN_PATH) + " edit --help");
  for (const auto& d : expression_flow_option_table())
    EXPECT_NE(help.find(std::string("[--") + d.flag + " "), std::string::npos) << d.flag;
  for (const auto& d : boundary_blend_option_table())
    EXPECT_NE(help.find(std::string("[--") + d.flag + " "), std::string::npos) << d.flag;
}

}  // namespace
}  // namespace mien
