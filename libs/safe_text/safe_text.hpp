#pragma once
// Text from files and processes is bytes, not always UTF-8, and may hold
// NUL or control bytes. JSON (nlohmann) throws on invalid UTF-8, and C
// strings stop at NUL, so every such text is made safe where it leaves:
// valid_utf8() for JSON (invalid sequences become U+FFFD), printable() for
// messages (NUL and control bytes escaped, so "track\0x" shows as
// 'track\x00x', not 'track').
#include <string>

namespace hibre::strict_yaml {

// `s` with every invalid UTF-8 sequence replaced by U+FFFD.
std::string valid_utf8(const std::string& s);

// `s` with control bytes other than newline and tab written \xNN, and
// invalid UTF-8 replaced by U+FFFD.
std::string printable(const std::string& s);

}  // namespace hibre::strict_yaml
