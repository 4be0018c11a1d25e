#pragma once
// Text from files, processes and the network is bytes, not always UTF-8,
// and may hold NUL or control bytes. JSON (nlohmann) throws on invalid UTF-8
// when it writes (type_error.316), and C strings stop at NUL, so every such
// text is made safe where it leaves, by one set of helpers used everywhere:
// dump_json() for every JSON text hibre writes (a reply, an interface, a
// summary, a line of `hibre watch`), valid_utf8() for a string on its own,
// printable() for messages (NUL and control bytes escaped, so "track\0x"
// shows as 'track\x00x', not 'track').
#include <sstream>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace hibre::safe_text {

// `s` with every invalid UTF-8 sequence replaced by U+FFFD (RFC 3629: no
// overlong forms, no surrogates, nothing past U+10FFFF).
std::string valid_utf8(std::string_view s);

// `s` with control bytes other than newline and tab written \xNN, and
// invalid UTF-8 replaced by U+FFFD.
std::string printable(std::string_view s);

// The JSON text of `j` whatever bytes its strings hold: invalid sequences
// are written as U+FFFD (nlohmann's error_handler_t::replace), never thrown.
// indent as nlohmann's dump(): -1 on one line.
std::string dump_json(const nlohmann::json& j, int indent = -1);

// A number as a message quotes it: operator<<'s shortest form ("0.5",
// "1e+300", "inf", "42"), not std::to_string's fixed six decimals.
template <class T>
std::string number(T v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace hibre::safe_text
