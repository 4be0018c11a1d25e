#include "tokenizer.hpp"

#include <cctype>

#include "hibre/lcmschema/error.hpp"

namespace hibre::lcmschema::detail {

namespace {
bool is_word_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool is_word_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.';
}
bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }
}  // namespace

Tokenizer::Tokenizer(std::string_view text, std::string file)
    : text_(text), file_(std::move(file)) {}

void Tokenizer::fail(int line, const std::string& what) const {
  throw SchemaError(file_ + ":" + std::to_string(line) + ": " + what);
}

const Token& Tokenizer::peek() {
  if (!has_peeked_) {
    peeked_ = scan();
    has_peeked_ = true;
  }
  return peeked_;
}

Token Tokenizer::next() {
  if (has_peeked_) {
    has_peeked_ = false;
    return peeked_;
  }
  return scan();
}

void Tokenizer::skip_space_and_comments() {
  while (pos_ < text_.size()) {
    const char c = text_[pos_];
    if (c == '\n') {
      ++line_;
      ++pos_;
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      ++pos_;
    } else if (text_.compare(pos_, 2, "//") == 0) {
      while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    } else if (text_.compare(pos_, 2, "/*") == 0) {
      const int start_line = line_;
      pos_ += 2;
      for (;;) {
        if (pos_ >= text_.size()) fail(start_line, "unterminated /* comment");
        if (text_.compare(pos_, 2, "*/") == 0) {
          pos_ += 2;
          break;
        }
        if (text_[pos_] == '\n') ++line_;
        ++pos_;
      }
    } else {
      return;
    }
  }
}

Token Tokenizer::scan() {
  skip_space_and_comments();
  Token t;
  t.line = line_;
  if (pos_ >= text_.size()) return t;  // End
  const size_t start = pos_;
  const char c = text_[pos_];
  const char c1 = pos_ + 1 < text_.size() ? text_[pos_ + 1] : '\0';
  if (is_word_start(c)) {
    while (pos_ < text_.size() && is_word_char(text_[pos_])) ++pos_;
    t.kind = TokenKind::Word;
  } else if (is_digit(c) || ((c == '-' || c == '+' || c == '.') && (is_digit(c1) || c1 == '.'))) {
    // A numeric literal: sign, digits, letters (hex digits, suffixes the
    // reader will reject), dots, and a sign right after a decimal exponent.
    ++pos_;
    const bool hex = c == '0' && (c1 == 'x' || c1 == 'X');
    while (pos_ < text_.size()) {
      const char d = text_[pos_];
      const char prev = text_[pos_ - 1];
      const bool exponent_sign = !hex && (d == '-' || d == '+') && (prev == 'e' || prev == 'E');
      if (!(is_word_char(d) || exponent_sign)) break;
      ++pos_;
    }
    t.kind = TokenKind::Number;
  } else if (c == '{' || c == '}' || c == '[' || c == ']' || c == ';' || c == ',' || c == '=') {
    ++pos_;
    t.kind = TokenKind::Punct;
  } else {
    const bool printable = std::isprint(static_cast<unsigned char>(c)) != 0;
    fail(line_, printable ? std::string("unexpected character '") + c + "'"
                          : "unexpected byte " + std::to_string(static_cast<unsigned char>(c)));
  }
  t.text = text_.substr(start, pos_ - start);
  return t;
}

}  // namespace hibre::lcmschema::detail
