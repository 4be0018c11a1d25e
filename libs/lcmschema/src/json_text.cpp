#include <charconv>
#include <cmath>

#include "hibre/lcmschema/json_text.hpp"
#include "safe_text/safe_text.hpp"

namespace hibre::lcmschema {

namespace {

using nlohmann::json;

// True when `s` can be written between quotes as it is: printable ASCII
// without '"' or '\\'. Most strings, and every base64 string, are.
bool plain(const std::string& s) {
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u >= 0x7F || c == '"' || c == '\\') return false;
  }
  return true;
}

class Writer {
 public:
  Writer(std::string& out, int indent) : out_(out), indent_(indent) {}

  void write(const json& v, int level) {
    switch (v.type()) {
      case json::value_t::object: return write_object(v, level);
      case json::value_t::array: return write_array(v, level);
      case json::value_t::string: return write_string(v.get_ref<const std::string&>());
      case json::value_t::number_integer: return write_number(v.get<int64_t>());
      case json::value_t::number_unsigned: return write_number(v.get<uint64_t>());
      case json::value_t::number_float: return write_double(v.get<double>());
      case json::value_t::boolean: out_ += v.get<bool>() ? "true" : "false"; return;
      default:  // null, binary, discarded: as nlohmann writes them
        out_ += safe_text::dump_json(v);
        return;
    }
  }

 private:
  void newline(int level) {
    if (indent_ < 0) return;
    out_ += '\n';
    out_.append(static_cast<size_t>(indent_) * static_cast<size_t>(level), ' ');
  }

  void write_object(const json& v, int level) {
    if (v.empty()) {
      out_ += "{}";
      return;
    }
    out_ += '{';
    bool first = true;
    for (const auto& [key, member] : v.items()) {
      if (!first) out_ += ',';
      first = false;
      newline(level + 1);
      write_string(key);
      out_ += indent_ < 0 ? ":" : ": ";
      write(member, level + 1);
    }
    newline(level);
    out_ += '}';
  }

  void write_array(const json& v, int level) {
    if (v.empty()) {
      out_ += "[]";
      return;
    }
    out_ += '[';
    bool first = true;
    for (const auto& element : v) {
      if (!first) out_ += ',';
      first = false;
      newline(level + 1);
      write(element, level + 1);
    }
    newline(level);
    out_ += ']';
  }

  void write_string(const std::string& s) {
    if (plain(s)) {
      out_.reserve(out_.size() + s.size() + 2);
      out_ += '"';
      out_ += s;
      out_ += '"';
    } else {
      out_ += safe_text::dump_json(json(s));
    }
  }

  template <class Integer>
  void write_number(Integer i) {
    char buf[24];
    out_.append(buf, std::to_chars(buf, buf + sizeof buf, i).ptr);
  }

  void write_double(double d) {
    if (!std::isfinite(d)) {
      out_ += "null";  // what nlohmann writes; JSON has no NaN or infinity
      return;
    }
    char buf[32];
    char* end = std::to_chars(buf, buf + sizeof buf, d).ptr;
    const std::string_view text(buf, static_cast<size_t>(end - buf));
    out_ += text;
    if (text.find_first_of(".e") == std::string_view::npos) out_ += ".0";
  }

  std::string& out_;
  int indent_;
};

}  // namespace

std::string to_text(const json& value, int indent) {
  std::string out;
  Writer(out, indent).write(value, 0);
  return out;
}

}  // namespace hibre::lcmschema
