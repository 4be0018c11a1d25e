#include "hibre/lcmschema/parser.hpp"

#include <cctype>
#include <cerrno>
#include <cfloat>
#include <cstdlib>
#include <limits>
#include <optional>

#include "hibre/lcmschema/fingerprint.hpp"
#include "tokenizer.hpp"

namespace hibre::lcmschema {

namespace {

using detail::Token;
using detail::TokenKind;
using detail::Tokenizer;

bool is_identifier(std::string_view s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  }
  return true;
}

// `a.b.c`: identifiers separated by single dots.
bool is_dotted_identifier(std::string_view s) {
  size_t start = 0;
  for (;;) {
    const size_t dot = s.find('.', start);
    if (!is_identifier(s.substr(start, dot == std::string_view::npos ? dot : dot - start)))
      return false;
    if (dot == std::string_view::npos) return true;
    start = dot + 1;
  }
}

std::string quoted(const Token& t) {
  return t.kind == TokenKind::End ? "end of file" : "'" + std::string(t.text) + "'";
}

// A whole-token integer in C syntax (decimal, 0x hex, 0 octal), like lcm-gen's
// strtoll(token, &end, 0) with *end == '\0'.
std::optional<int64_t> parse_integer(std::string_view text) {
  const std::string s(text);
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s.c_str(), &end, 0);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE) return std::nullopt;
  return static_cast<int64_t>(v);
}

std::optional<double> parse_real(std::string_view text) {
  const std::string s(text);
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE) return std::nullopt;
  return v;
}

std::pair<int64_t, int64_t> integer_range(Kind kind) {
  switch (kind) {
    case Kind::Int8: return {INT8_MIN, INT8_MAX};
    case Kind::Int16: return {INT16_MIN, INT16_MAX};
    case Kind::Int32: return {INT32_MIN, INT32_MAX};
    default: return {INT64_MIN, INT64_MAX};
  }
}

class Parser {
 public:
  Parser(std::string_view text, const std::string& file) : tok_(text, file) {}

  std::vector<StructType> parse_file() {
    std::vector<StructType> structs;
    for (;;) {
      const Token t = tok_.next();
      if (t.kind == TokenKind::End) return structs;
      if (t.text == "package") {
        const Token name = tok_.next();
        if (name.kind != TokenKind::Word || !is_dotted_identifier(name.text))
          tok_.fail(name.line, "expected a package name after 'package', got " + quoted(name));
        package_ = std::string(name.text);
        require(";", "after the package name");
      } else if (t.text == "struct") {
        structs.push_back(parse_struct());
        for (size_t i = 0; i + 1 < structs.size(); ++i) {
          if (structs[i].full_name == structs.back().full_name)
            tok_.fail(structs.back().line, "struct " + structs.back().full_name +
                                               " already declared at line " +
                                               std::to_string(structs[i].line));
        }
      } else if (t.text == "enum") {
        tok_.fail(t.line, "enum declarations are not supported (lcm-gen emits no C++ for them); "
                          "use const members");
      } else {
        tok_.fail(t.line, "expected 'package' or 'struct', got " + quoted(t));
      }
    }
  }

 private:
  void require(std::string_view punct, const char* where) {
    const Token t = tok_.next();
    if (t.kind != TokenKind::Punct || t.text != punct)
      tok_.fail(t.line, "expected '" + std::string(punct) + "' " + where + ", got " + quoted(t));
  }

  bool accept(std::string_view punct) {
    const Token& t = tok_.peek();
    if (t.kind == TokenKind::Punct && t.text == punct) {
      tok_.next();
      return true;
    }
    return false;
  }

  StructType parse_struct() {
    const Token name = tok_.next();
    if (name.kind != TokenKind::Word || !is_dotted_identifier(name.text))
      tok_.fail(name.line, "expected a struct name after 'struct', got " + quoted(name));
    StructType s;
    const std::string written(name.text);
    const size_t dot = written.rfind('.');
    if (dot == std::string::npos) {
      s.package = package_;
      s.name = written;
    } else {  // `struct pkg.name_t`: the name carries its own package, as in lcm-gen
      s.package = written.substr(0, dot);
      s.name = written.substr(dot + 1);
    }
    s.full_name = s.package.empty() ? s.name : s.package + "." + s.name;
    s.file = tok_.file();
    s.line = name.line;
    require("{", ("after 'struct " + written + "'").c_str());
    while (!accept("}")) {
      const Token t = tok_.next();
      if (t.kind == TokenKind::End) tok_.fail(t.line, "end of file inside struct " + s.name);
      if (t.kind != TokenKind::Word)
        tok_.fail(t.line, "expected a member type, 'const' or '}', got " + quoted(t));
      if (t.text == "const") {
        parse_const(s);
      } else if (t.text == "struct" || t.text == "enum") {
        tok_.fail(t.line, "nested " + std::string(t.text) + " declarations are not supported");
      } else {
        parse_members(s, t);
      }
    }
    s.base_hash = base_hash(s);
    return s;
  }

  void check_new_name(const StructType& s, const Token& name, const char* what) {
    if (name.kind != TokenKind::Word || !is_identifier(name.text))
      tok_.fail(name.line, std::string("expected a ") + what + " name, got " + quoted(name));
    if (s.member(name.text) != nullptr || s.constant(name.text) != nullptr)
      tok_.fail(name.line, "duplicate name '" + std::string(name.text) + "' in struct " + s.name);
  }

  void parse_const(StructType& s) {
    const Token type = tok_.next();
    const auto kind = primitive_kind(type.text);
    if (type.kind != TokenKind::Word || !kind || !(is_integer(*kind) || *kind == Kind::Float ||
                                                   *kind == Kind::Double))
      tok_.fail(type.line, "invalid type for const: " + quoted(type) +
                               " (int8_t, int16_t, int32_t, int64_t, float or double)");
    do {
      const Token name = tok_.next();
      check_new_name(s, name, "constant");
      require("=", ("after constant " + std::string(name.text)).c_str());
      const Token value = tok_.next();
      Constant c;
      c.name = std::string(name.text);
      c.kind = *kind;
      c.text = std::string(value.text);
      c.line = value.line;
      const std::string where = "constant " + c.name + " (" + kind_name(*kind) + ")";
      if (is_integer(*kind)) {
        const auto v = value.kind == TokenKind::Number ? parse_integer(value.text) : std::nullopt;
        if (!v) tok_.fail(value.line, "expected an integer value for " + where + ", got " + quoted(value));
        const auto [lo, hi] = integer_range(*kind);
        if (*v < lo || *v > hi) tok_.fail(value.line, "value " + c.text + " out of range for " + where);
        c.value = *v;
      } else {
        const auto v = value.kind == TokenKind::Number ? parse_real(value.text) : std::nullopt;
        if (!v) tok_.fail(value.line, "expected a number for " + where + ", got " + quoted(value));
        if (*kind == Kind::Float && (*v > FLT_MAX || *v < -FLT_MAX))
          tok_.fail(value.line, "value " + c.text + " out of range for " + where);
        c.value = *v;
      }
      s.constants.push_back(std::move(c));
    } while (accept(","));
    require(";", "after a const declaration");
  }

  void parse_members(StructType& s, const Token& type) {
    if (!is_dotted_identifier(type.text))
      tok_.fail(type.line, "invalid type name " + quoted(type));
    const std::string written(type.text);
    const auto kind = primitive_kind(written);
    std::string type_name = written;
    if (!kind && written.find('.') == std::string::npos && !package_.empty())
      type_name = package_ + "." + written;  // a short name means "in this file's package"
    do {
      const Token name = tok_.next();
      check_new_name(s, name, "member");
      Member m;
      m.name = std::string(name.text);
      m.kind = kind.value_or(Kind::Struct);
      m.type_name = type_name;
      m.line = name.line;
      while (accept("[")) m.dims.push_back(parse_dimension(s, m));
      s.members.push_back(std::move(m));  // visible as a size to the next member on the line
    } while (accept(","));
    require(";", "after a member declaration");
  }

  Dimension parse_dimension(const StructType& s, const Member& m) {
    const Token t = tok_.next();
    Dimension d;
    d.size_text = std::string(t.text);
    const std::string where = "array " + m.name;
    if (t.kind == TokenKind::Number) {
      const auto v = parse_integer(t.text);
      if (!v) tok_.fail(t.line, "array size " + quoted(t) + " of " + where + " is not an integer");
      if (*v <= 0 || *v > INT32_MAX)
        tok_.fail(t.line, "array size " + quoted(t) + " of " + where + " must be in 1..2^31-1");
      d.fixed_size = *v;
    } else if (t.kind == TokenKind::Word && is_identifier(t.text)) {
      if (const Constant* c = s.constant(t.text)) {
        if (!is_integer(c->kind))
          tok_.fail(t.line, "array size " + c->name + " of " + where + " must be an integer const");
        d.fixed_size = std::get<int64_t>(c->value);
        if (d.fixed_size <= 0 || d.fixed_size > INT32_MAX)
          tok_.fail(t.line, "array size " + c->name + " = " + c->text + " of " + where +
                                " must be in 1..2^31-1");
        d.size_text = c->text;  // lcm-gen 1.5 hashes the const's value text
      } else {
        const int i = s.member_index(t.text);
        if (i < 0)
          tok_.fail(t.line, "unknown array size '" + d.size_text + "' of " + where +
                                ": use a literal, an integer const, or an integer member "
                                "declared before the array");
        const Member& size_member = s.members[static_cast<size_t>(i)];
        if (!size_member.dims.empty() || !is_integer(size_member.kind))
          tok_.fail(t.line, "array size '" + d.size_text + "' of " + where +
                                " must be a scalar integer member (int8_t..int64_t)");
        d.variable = true;
        d.size_member = i;
      }
    } else {
      tok_.fail(t.line, "expected an array size for " + where + ", got " + quoted(t));
    }
    require("]", ("after the array size of " + m.name).c_str());
    return d;
  }

  Tokenizer tok_;
  std::string package_;
};

}  // namespace

std::vector<StructType> parse_lcm(std::string_view text, const std::string& file) {
  return Parser(text, file).parse_file();
}

}  // namespace hibre::lcmschema
