// Hostile bytes in text: valid UTF-8 for JSON, escaped bytes for messages.
#include <gtest/gtest.h>

#include <string>

#include "strict_yaml/error.hpp"
#include "strict_yaml/text.hpp"

namespace {

using hibre::strict_yaml::printable;
using hibre::strict_yaml::valid_utf8;

const std::string kFffd = "\xEF\xBF\xBD";

TEST(StrictYamlText, KeepsValidUtf8) {
  const std::string s = "caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80 ok\n";
  EXPECT_EQ(valid_utf8(s), s);
  EXPECT_EQ(printable(s), s);
}

TEST(StrictYamlText, ReplacesEveryKindOfInvalidSequence) {
  EXPECT_EQ(valid_utf8("a\xFF" "b"), "a" + kFffd + "b");
  EXPECT_EQ(valid_utf8("\xC3"), kFffd);                      // truncated
  EXPECT_EQ(valid_utf8("\xC0\xAF"), kFffd + kFffd);          // overlong
  EXPECT_EQ(valid_utf8("\xED\xA0\x80"), kFffd + kFffd + kFffd);  // a surrogate
  EXPECT_EQ(valid_utf8("\xF4\x90\x80\x80"), kFffd + kFffd + kFffd + kFffd);  // > U+10FFFF
}

TEST(StrictYamlText, PrintableEscapesNulAndControlBytes) {
  EXPECT_EQ(printable(std::string("track\0x", 7)), "track\\x00x");
  EXPECT_EQ(printable("a\x1b[2Jb\x7f"), "a\\x1b[2Jb\\x7f");
  EXPECT_EQ(printable("line\n\ttab"), "line\n\ttab");
}

TEST(StrictYamlText, AnErrorQuotingANulByteSaysItAll) {
  const hibre::strict_yaml::Error e({"m.yaml", 3, 9}, std::string("name: 'track\0er' is not valid", 29));
  EXPECT_EQ(std::string(e.what()), "m.yaml:3:9: name: 'track\\x00er' is not valid");
}

}  // namespace
