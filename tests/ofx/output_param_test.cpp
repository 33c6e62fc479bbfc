// The check a node's button makes before it writes the file a parameter names
// (mien/ofx/output_file.hpp): a name a JSON sidecar cannot record is refused before the
// analysis runs, naming the parameter and showing the bad bytes (#27, item 13).
#include <gtest/gtest.h>

#include <string>

#include "mien/base/error.hpp"
#include "mien/ofx/output_file.hpp"

namespace {

using mien::ofx::check_output_param;
using mien::ofx::FileParam;

std::string refusal(const std::vector<FileParam>& inputs, const FileParam& output) {
  try {
    check_output_param(inputs, output, "mien.fit");
  } catch (const mien::Error& error) {
    return error.what();
  }
  return "";
}

TEST(OutputParam, AnInputNameThatIsNotUtf8IsRefusedNamingTheParameter) {
  const std::string text =
      refusal({{"landmarks_file", "/tmp/lm\xff\xfe.json"}}, {"fit_file", "/tmp/fit.json"});
  EXPECT_NE(text.find("landmarks_file"), std::string::npos) << text;
  EXPECT_NE(text.find("'/tmp/lm\\xff\\xfe.json' is not UTF-8 text"), std::string::npos) << text;
}

TEST(OutputParam, AnOutputNameThatIsNotUtf8IsRefusedNamingTheParameter) {
  const std::string text =
      refusal({{"landmarks_file", "/tmp/lm.json"}}, {"fit_file", "/tmp/fit\xe9.json"});
  EXPECT_NE(text.find("fit_file"), std::string::npos) << text;
  EXPECT_NE(text.find("'/tmp/fit\\xe9.json' is not UTF-8 text"), std::string::npos) << text;
}

TEST(OutputParam, Utf8NamesThatExistNowherePass) {
  EXPECT_EQ(refusal({{"landmarks_file", "/nonexistent/caf\xc3\xa9.json"}},
                    {"fit_file", "/nonexistent/fit.json"}),
            "");
}

}  // namespace
