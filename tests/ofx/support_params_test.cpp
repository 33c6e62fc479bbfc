// Choice options of plugins/support: from a table of names and from core's enum name
// functions, in the order given (the option index is the value the plug-in gets back).
#include <gtest/gtest.h>

#include "mien/image/image.hpp"
#include "mien/ofx/params.hpp"

namespace {

TEST(SupportParams, ChoiceOptionsFromANameTable) {
  const char* const names[] = {"nearest", "linear", "cubic"};
  EXPECT_EQ(mien::ofx::choice_options(names), (std::vector<std::string>{"nearest", "linear", "cubic"}));
}

TEST(SupportParams, ChoiceOptionsFromCoresEnumNames) {
  using mien::PixelType;
  EXPECT_EQ(mien::ofx::enum_options({PixelType::float32, PixelType::half, PixelType::uint8},
                                    mien::pixel_type_name),
            (std::vector<std::string>{"float", "half", "uint8"}));
}

}  // namespace
