// The UTF-8 check that keeps file names a JSON sidecar cannot record out of the command line,
// the host and the nodes (mien/base/utf8.hpp), against RFC 3629's boundaries.
#include "mien/base/utf8.hpp"

#include <gtest/gtest.h>

namespace mien {
namespace {

TEST(Utf8, WellFormedTextPasses) {
  for (const char* text : {"", "shot.####.exr", "caf\xc3\xa9.json", "\xe2\x82\xac",
                           "\xf0\x9f\x98\x80", "\xed\x9f\xbf", "\xf4\x8f\xbf\xbf"})
    EXPECT_TRUE(is_utf8(text)) << escape_non_utf8(text);
}

TEST(Utf8, IllFormedTextIsRefused) {
  for (const char* text : {"lm\xff\xfe.json",   // Latin-1 bytes
                           "\xc0\xaf",          // an overlong '/'
                           "\xe0\x80\xaf",      // an overlong '/' in three bytes
                           "\xed\xa0\x80",      // a surrogate
                           "\xf4\x90\x80\x80",  // past U+10FFFF
                           "\xc3",              // cut short
                           "\x80"})             // a lone continuation byte
    EXPECT_FALSE(is_utf8(text)) << escape_non_utf8(text);
}

TEST(Utf8, TheEscapedFormShowsEachBadByteAndKeepsTheRest) {
  EXPECT_EQ(escape_non_utf8("lm\xff\xfe.json"), "lm\\xff\\xfe.json");
  EXPECT_EQ(escape_non_utf8("caf\xc3\xa9\xc3"), "caf\xc3\xa9\\xc3");
}

}  // namespace
}  // namespace mien
