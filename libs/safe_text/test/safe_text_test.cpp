// Hostile bytes in text: valid UTF-8 for JSON, escaped bytes for messages.
#include <gtest/gtest.h>

#include <string>

#include "safe_text/safe_text.hpp"

namespace {

using hibre::safe_text::printable;
using hibre::safe_text::valid_utf8;

const std::string kFffd = "\xEF\xBF\xBD";

TEST(SafeText, KeepsValidUtf8) {
  const std::string s = "caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80 ok\n";
  EXPECT_EQ(valid_utf8(s), s);
  EXPECT_EQ(printable(s), s);
}

TEST(SafeText, ReplacesEveryKindOfInvalidSequence) {
  EXPECT_EQ(valid_utf8("a\xFF" "b"), "a" + kFffd + "b");
  EXPECT_EQ(valid_utf8("\xC3"), kFffd);                      // truncated
  EXPECT_EQ(valid_utf8("\xC0\xAF"), kFffd + kFffd);          // overlong
  EXPECT_EQ(valid_utf8("\xED\xA0\x80"), kFffd + kFffd + kFffd);  // a surrogate
  EXPECT_EQ(valid_utf8("\xF4\x90\x80\x80"), kFffd + kFffd + kFffd + kFffd);  // > U+10FFFF
}

TEST(SafeText, PrintableEscapesNulAndControlBytes) {
  EXPECT_EQ(printable(std::string("track\0x", 7)), "track\\x00x");
  EXPECT_EQ(printable("a\x1b[2Jb\x7f"), "a\\x1b[2Jb\\x7f");
  EXPECT_EQ(printable("line\n\ttab"), "line\n\ttab");
}

TEST(SafeText, DumpJsonWritesInvalidUtf8AsReplacementCharacters) {
  const nlohmann::json j{{"message", "no service 'a\xFF\xFE'"}, {"n", 1}};
  EXPECT_THROW((void)j.dump(), nlohmann::json::type_error) << "what dump_json is for";
  EXPECT_EQ(hibre::safe_text::dump_json(j), "{\"message\":\"no service 'a" + kFffd + kFffd +
                                                "'\",\"n\":1}");
  EXPECT_EQ(nlohmann::json::parse(hibre::safe_text::dump_json(j, 2))["n"], 1);
}

}  // namespace
