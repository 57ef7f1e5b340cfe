#include "control/detail/lexer.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <system_error>

namespace srps::control {
namespace {

bool isLetter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isWordChar(char c) { return isLetter(c) || isDigit(c); }
bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\f' || c == '\v'; }
bool isLineBreak(char c) { return c == '\n' || c == '\r'; }
char lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }
char upper(char c) { return (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c; }

std::string describeCharacter(char c) {
  const auto byte = static_cast<unsigned char>(c);
  if (byte >= 0x21 && byte < 0x7f) return std::string("character '") + c + "'";
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "byte 0x%02X", static_cast<unsigned>(byte));
  return buffer;
}

class Lexer {
 public:
  Lexer(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  std::vector<Token> run() {
    std::vector<Token> tokens;
    bool line_has_content = false;  // whether the current line still needs its EndOfLine
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      line_has_content = true;
      if (isBlank(c)) {
        advance(1);
      } else if (isLineBreak(c)) {
        tokens.push_back(make(TokenKind::EndOfLine, pos_, 0));
        advance(c == '\r' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '\n' ? 2 : 1);
        newLine();
        line_has_content = false;
      } else if (c == ';') {
        // The comment runs to the line break, which then ends the line as usual.
        tokens.push_back(make(TokenKind::EndOfLine, pos_, 0));
        while (pos_ < text_.size() && !isLineBreak(text_[pos_])) advance(1);
        if (pos_ < text_.size()) {
          advance(text_[pos_] == '\r' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '\n' ? 2
                                                                                            : 1);
          newLine();
        }
        line_has_content = false;
      } else if (c == '=') {
        tokens.push_back(make(TokenKind::Equals, pos_, 1));
        advance(1);
      } else if (startsNumber()) {
        tokens.push_back(number());
      } else if (isLetter(c)) {
        tokens.push_back(word());
      } else {
        tokens.push_back(invalidRun());
      }
    }
    if (line_has_content) tokens.push_back(make(TokenKind::EndOfLine, pos_, 0));
    tokens.push_back(make(TokenKind::EndOfInput, pos_, 0));
    return tokens;
  }

 private:
  char at(std::size_t i) const { return i < text_.size() ? text_[i] : '\0'; }

  void advance(std::size_t count) {
    pos_ += count;
    column_ += static_cast<int>(count);
  }
  void newLine() {
    ++line_;
    column_ = 1;
  }

  // `start` is a byte offset on the current line.
  Token make(TokenKind kind, std::size_t start, std::size_t length) const {
    Token t;
    t.kind = kind;
    t.text = std::string(text_.substr(start, length));
    t.location = {file_, line_, column_ - static_cast<int>(pos_ - start)};
    return t;
  }

  bool startsNumber() const {
    std::size_t i = pos_;
    if (at(i) == '+' || at(i) == '-') ++i;
    return isDigit(at(i)) || (at(i) == '.' && isDigit(at(i + 1)));
  }

  Token number() {
    const std::size_t start = pos_;
    std::size_t i = pos_;
    const bool negative = at(i) == '-';
    if (at(i) == '+' || at(i) == '-') ++i;
    const std::size_t digits_start = i;
    while (isDigit(at(i))) ++i;
    if (at(i) == '.') {
      ++i;
      while (isDigit(at(i))) ++i;
    }
    if (at(i) == 'e' || at(i) == 'E') {
      std::size_t j = i + 1;
      if (at(j) == '+' || at(j) == '-') ++j;
      if (isDigit(at(j))) {
        while (isDigit(at(j))) ++j;
        i = j;
      }
    }
    const std::size_t number_end = i;
    // "10mm", "1.2.3", "5e": the number runs into something that is neither space nor operator.
    while (isWordChar(at(i)) || at(i) == '.' ||
           ((at(i) == '+' || at(i) == '-') && (at(i - 1) == 'e' || at(i - 1) == 'E')))
      ++i;
    advance(i - start);
    Token t = make(TokenKind::Number, start, i - start);
    if (i != number_end) {
      t.kind = TokenKind::Invalid;
      const std::string_view rest = text_.substr(number_end, i - number_end);
      const bool letters_only = std::all_of(rest.begin(), rest.end(), isLetter);
      t.message = "malformed number '" + t.text + "'";
      if (letters_only)
        t.message +=
            ": units are implied (angles in deg, lengths in mm, forces in N); write the number "
            "alone";
      return t;
    }
    double value = 0.0;
    const char* first = text_.data() + digits_start;
    const char* last = text_.data() + number_end;
    const auto [end, error] = std::from_chars(first, last, value);
    if (error != std::errc() || end != last) {
      t.kind = TokenKind::Invalid;
      t.message = "number '" + t.text + "' is out of range";
      return t;
    }
    t.number = negative ? -value : value;
    return t;
  }

  Token word() {
    const std::size_t start = pos_;
    std::size_t i = pos_;
    while (isWordChar(at(i))) ++i;
    while (at(i) == '.' && isWordChar(at(i + 1))) {
      ++i;
      while (isWordChar(at(i))) ++i;
    }
    advance(i - start);
    return make(TokenKind::Word, start, i - start);
  }

  // One token for a run of characters that start nothing, so that a UTF-8 sequence or a
  // stretch of binary is one complaint, not one per byte.
  Token invalidRun() {
    const std::size_t start = pos_;
    std::size_t i = pos_;
    auto startsSomething = [this](std::size_t k) {
      const char c = at(k);
      if (isBlank(c) || isLineBreak(c) || c == ';' || c == '=' || isLetter(c)) return true;
      std::size_t j = k;
      if (at(j) == '+' || at(j) == '-') ++j;
      return isDigit(at(j)) || (at(j) == '.' && isDigit(at(j + 1)));
    };
    do {
      ++i;
    } while (i < text_.size() && !startsSomething(i));
    advance(i - start);
    Token t = make(TokenKind::Invalid, start, i - start);
    t.message = "unexpected " + describeCharacter(text_[start]);
    return t;
  }

  std::string_view text_;
  const std::string& file_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int column_ = 1;
};

}  // namespace

std::vector<Token> tokenize(std::string_view text, const std::string& file_name) {
  return Lexer(text, file_name).run();
}

bool equalsIgnoreCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (lower(a[i]) != lower(b[i])) return false;
  return true;
}

std::string toUpper(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = upper(c);
  return out;
}

std::string toLower(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = lower(c);
  return out;
}

bool isKeyword(const Token& token, std::string_view upper_case_keyword) {
  return token.kind == TokenKind::Word && equalsIgnoreCase(token.text, upper_case_keyword);
}

int editDistance(std::string_view a, std::string_view b) {
  std::vector<int> previous(b.size() + 1), current(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const int substitution = previous[j - 1] + (lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1);
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
    }
    std::swap(previous, current);
  }
  return previous[b.size()];
}

std::string describeToken(const Token& token) {
  switch (token.kind) {
    case TokenKind::EndOfLine:
    case TokenKind::EndOfInput:
      return "end of line";
    case TokenKind::Number:
      return "number " + token.text;
    case TokenKind::Equals:
      return "'='";
    case TokenKind::Word:
    case TokenKind::Invalid:
      break;
  }
  return "'" + token.text + "'";
}

}  // namespace srps::control
