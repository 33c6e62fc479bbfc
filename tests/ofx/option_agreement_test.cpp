// One description per option (mien/base/option_table.hpp): for every option of the stages
// described so far (the fit, the retime, the expression flow and the boundary blend), the command
// line's help, the command line's parsing, the node's parameter as a host sees it (`mien-render
// --list`), the stage's validate() and the sidecar's record state the same name, default and
// range. Each expectation is built here from the table's fields, not by the functions under
// test (numbers in the help as format_option_number writes them, tested below).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <string>

#include "arguments.hpp"
#include "mien/base/error.hpp"
#include "mien/edit/retime_option_table.hpp"
#include "mien/fit/fit_option_table.hpp"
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
      line << "param " << d.param_name() << ": OfxParamTypeDouble = " << value << " in [" << d.low
           << ", " << d.high << "]";
      if (d.display_low != d.low || d.display_high != d.high)
        line << " (slider " << d.display_low << " to " << d.display_high << ")";
      break;
    case OptionKind::integer:
      line << "param " << d.param_name() << ": OfxParamTypeInteger = " << static_cast<int>(value)
           << " in [" << d.low << ", " << d.high << "]";
      break;
    case OptionKind::choice:
      line << "param " << d.param_name() << ": OfxParamTypeChoice = " << static_cast<int>(value)
           << " {";
      for (size_t i = 0; i < d.choices.size(); ++i) line << (i ? ", " : "") << d.choices[i];
      line << "}";
      break;
  }
  return line.str();
}

// The command line's help of an option (its lines up to the next flag's, wrapped lines
// joined) holds its help, its range or choices and its default; an option not offered on the
// command line has none.
template <typename Options>
void expect_help_states(const std::string& help, const OptionDescription<Options>& d) {
  if (!d.on_command_line()) {
    EXPECT_EQ(*d.flag, '\0') << d.name << " is not offered on the command line yet has a flag";
    return;
  }
  const std::string flag = std::string("  --") + d.flag + " ";
  const size_t at = help.find(flag);
  ASSERT_NE(at, std::string::npos) << flag << " is missing from:\n" << help;
  const size_t next = help.find("\n  --", at);
  std::string block;
  for (const char c : help.substr(at, next == std::string::npos ? std::string::npos : next - at))
    if (c != ' ' && c != '\n') block += c;  // wrapped: compare without the breaks and spaces
  const auto squeezed = [](const std::string& text) {
    std::string out;
    for (const char c : text)
      if (c != ' ') out += c;
    return out;
  };
  std::string values;
  if (d.kind == OptionKind::choice) {
    for (size_t i = 0; i < d.choices.size(); ++i) values += (i ? ", " : "") + d.choices[i];
  } else {
    values = format_option_number(d.low) + "-" + format_option_number(d.high);
  }
  EXPECT_NE(block.find(squeezed(values)), std::string::npos) << block;
  const std::string fallback =
      "default " + (d.kind == OptionKind::choice
                        ? d.choices.at(static_cast<size_t>(d.default_value()))
                        : format_option_number(d.default_value()));
  EXPECT_NE(block.find(squeezed(fallback)), std::string::npos) << block;
  EXPECT_NE(block.find(squeezed(d.help)), std::string::npos) << block;
}

// The node's listing has the option's parameter, or (not offered in a node) no parameter of
// its name.
template <typename Options>
void expect_param_states(const std::string& listing, const OptionDescription<Options>& d) {
  if (d.in_node()) {
    EXPECT_NE(listing.find(expected_param_line(d)), std::string::npos)
        << expected_param_line(d) << "\n"
        << listing;
  } else {
    EXPECT_EQ(listing.find(std::string("param ") + d.param_name() + ":"), std::string::npos)
        << d.name << " is not offered in a node yet is a parameter";
  }
}

// The command line takes the range's ends and refuses beyond them naming the flag; validate()
// refuses the same values naming the option.
template <typename Options>
void expect_range_enforced(const OptionTable<Options>& table) {
  for (const auto& d : table) {
    const std::string flag = std::string("--") + d.flag;
    if (!d.on_command_line()) {  // validate() alone
      Options options;
      for (const double end : {d.low, d.high}) {
        d.set(options, end);
        if (d.name == std::string("coordinate_iterations")) continue;  // also <= max_iterations
        EXPECT_NO_THROW(validate_options(table, options, "test")) << d.name << " = " << end;
      }
      Options beyond;
      d.set(beyond, d.high + 1);
      try {
        validate_options(table, beyond, "test");
        ADD_FAILURE() << d.name << " = " << d.high + 1 << " passed validate";
      } catch (const Error& error) {
        EXPECT_EQ(error.context().field, d.name);
      }
      continue;
    }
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
    expect_param_states(listing, d);
  }
  expect_range_enforced(expression_flow_option_table());
}

TEST(OptionAgreementTest, TheBlendsOptionsAgreeInTheCommandLineTheNodeAndValidate) {
  const std::string help = run_output(std::string(MIEN_PATH) + " blend --help");
  const std::string listing = test::run_render({"--list"}).output;
  for (const auto& d : boundary_blend_option_table()) {
    expect_help_states(help, d);
    expect_param_states(listing, d);
  }
  expect_range_enforced(boundary_blend_option_table());
}

TEST(OptionAgreementTest, TheFitsOptionsAgreeInTheCommandLineTheNodeValidateAndTheSidecar) {
  const std::string help = run_output(std::string(MIEN_PATH) + " fit --help");
  const std::string listing = test::run_render({"--list"}).output;
  const OptionTable<FitOptions>& table = fit_option_table();
  for (const auto& d : table) {
    expect_help_states(help, d);
    expect_param_states(listing, d);
  }
  expect_range_enforced(table);
  // The Fit Face node runs the paper's fit: no method parameter.
  EXPECT_EQ(listing.find("param method:"), std::string::npos);
}

TEST(OptionAgreementTest, TheRetimesOptionsAgreeInTheCommandLineTheNodeAndValidate) {
  const std::string help = run_output(std::string(MIEN_PATH) + " retime --help");
  const std::string listing = test::run_render({"--list"}).output;
  for (const auto& d : retime_option_table()) {
    expect_help_states(help, d);
    expect_param_states(listing, d);
  }
  expect_range_enforced(retime_option_table());
}

// The sidecar records every option, each read back exactly: set each option to a value other
// than its default (the end of its range farthest from it; another choice), record, read.
TEST(OptionAgreementTest, AFitSidecarRecordsEveryOptionAndReadsItBack) {
  const OptionTable<FitOptions>& table = fit_option_table();
  for (const auto& d : table) {
    FitOptions options = default_fit_options(FitMethod::joint);
    const double fallback = d.default_value();
    double value = std::fabs(d.high - fallback) > std::fabs(d.low - fallback) ? d.high : d.low;
    if (d.name == std::string("coordinate_iterations")) value = options.max_iterations;
    d.set(options, value);
    FitSidecar sidecar;
    sidecar.options = fit_options_record(options);
    const FitOptions read = recorded_fit_options(sidecar, "shot.fit.json");
    for (const auto& e : table)
      EXPECT_EQ(e.get(read), e.get(options)) << e.name << " after setting " << d.name;
  }
  // Every option has its key: a sidecar replays its fit.
  const nlohmann::json record = fit_options_record(FitOptions{});
  EXPECT_EQ(record.at("coordinate_iterations"), 1);
  EXPECT_EQ(record.at("weights").at("brows"), 0.5);
  // A sidecar older than an option's record gives that option its default; a method's
  // defaults are the method's.
  FitSidecar old;
  old.options = {{"method", "per_frame"}, {"huber_sigmas", 2.0}};
  const FitOptions replay = recorded_fit_options(old, "old.fit.json");
  EXPECT_EQ(replay.method, FitMethod::per_frame);
  EXPECT_EQ(replay.huber_sigmas, 2.0);
  EXPECT_EQ(replay.lambda_expression, default_fit_options(FitMethod::per_frame).lambda_expression);
  // A recorded value of the wrong kind or outside its range names the file and the option.
  for (const nlohmann::json& bad :
       {nlohmann::json{{"contours", "silhouette"}}, nlohmann::json{{"max_iterations", 2.5}},
        nlohmann::json{{"weights", {{"other", -1.0}}}},
        nlohmann::json{{"weights", 3}},  // not an object
        nlohmann::json{{"max_iterations", 20}, {"coordinate_iterations", 30}}}) {
    FitSidecar broken;
    broken.options = bad;
    try {
      recorded_fit_options(broken, "broken.fit.json");
      ADD_FAILURE() << bad.dump() << " was read";
    } catch (const Error& error) {
      EXPECT_EQ(error.context().file, "broken.fit.json");
      EXPECT_EQ(error.context().field.rfind("options.", 0), 0u) << error.context().field;
    }
  }
}

TEST(OptionAgreementTest, OptionNumbersReadBackExactlyInTheirShortestForm) {
  EXPECT_EQ(format_option_number(0.35), "0.35");
  EXPECT_EQ(format_option_number(10), "10");
  EXPECT_EQ(format_option_number(1e12), "1000000000000");
  EXPECT_EQ(format_option_number(1e-6), "1e-06");
  EXPECT_EQ(format_option_number(-2.5), "-2.5");
  EXPECT_EQ(format_option_number(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(format_option_number(std::nan("")), "nan");
}

TEST(OptionAgreementTest, MienEditsUsageListsTheRetimeFlowAndBlendOptions) {
  const std::string help = run_output(std::string(MIEN_PATH) + " edit --help");
  for (const auto& d : retime_option_table())
    EXPECT_NE(help.find(std::string("[--") + d.flag + " "), std::string::npos) << d.flag;
  for (const auto& d : expression_flow_option_table())
    EXPECT_NE(help.find(std::string("[--") + d.flag + " "), std::string::npos) << d.flag;
  for (const auto& d : boundary_blend_option_table())
    EXPECT_NE(help.find(std::string("[--") + d.flag + " "), std::string::npos) << d.flag;
}

}  // namespace
}  // namespace mien
