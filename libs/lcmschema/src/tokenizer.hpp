#pragma once
// Splits a .lcm text into tokens, skipping whitespace and both kinds of
// comments. Internal to the parser.
#include <string>
#include <string_view>

namespace hibre::lcmschema::detail {

enum class TokenKind { End, Word, Number, Punct };

struct Token {
  TokenKind kind = TokenKind::End;
  std::string_view text;  // points into the tokenized text
  int line = 0;
};

// Words are identifiers, possibly dotted (`pkg.sub.name_t`). Numbers are what
// lcm-gen accepts as const values and array sizes (`3`, `0x10`, `-1.5e-3`),
// validated later by whoever reads them. Punct is one of { } [ ] ; , =.
class Tokenizer {
 public:
  Tokenizer(std::string_view text, std::string file);

  // The next token (kind End at the end of the text); throws SchemaError on a
  // character that no token starts with or an unterminated /* comment.
  Token next();
  const Token& peek();

  [[noreturn]] void fail(int line, const std::string& what) const;
  const std::string& file() const { return file_; }

 private:
  void skip_space_and_comments();
  Token scan();

  std::string_view text_;
  std::string file_;
  size_t pos_ = 0;
  int line_ = 1;
  bool has_peeked_ = false;
  Token peeked_;
};

}  // namespace hibre::lcmschema::detail
