#pragma once

#include "control/program.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace srps::control {

enum class TokenKind {
  Word,        // [A-Za-z_][A-Za-z0-9_]* with optional .part suffixes (F1.3): keywords and names
  Number,      // [+-] digits [. digits] [e [+-] digits], or [+-] . digits ...; finite
  Equals,      // =
  EndOfLine,   // every line has one, the last too; a comment ends the line's tokens
  EndOfInput,  // once, last
  Invalid,     // a character or number the language has no place for; `message` says why
};

struct Token {
  TokenKind kind = TokenKind::EndOfInput;
  std::string text;     // as written; empty for EndOfLine and EndOfInput
  double number = 0.0;  // the value of a Number
  std::string message;  // why an Invalid token is invalid
  SourceLocation location;
};

// Splits SRPS text into tokens. Never fails: what cannot be a token becomes an Invalid token
// (one per bad run of characters), and the parser reports it. Lines end at "\n", "\r\n" or a
// lone "\r". An EndOfLine token sits where the line's code ends: on the ';' of a comment, else
// on the line break (one past the last character).
std::vector<Token> tokenize(std::string_view text, const std::string& file_name);

// Text helpers shared by the parser and the checker. Keywords and names compare ignoring ASCII
// case.
bool equalsIgnoreCase(std::string_view a, std::string_view b);
std::string toUpper(std::string_view text);
std::string toLower(std::string_view text);
bool isKeyword(const Token& token, std::string_view upper_case_keyword);
// Case-insensitive Levenshtein distance, for "did you mean" hints.
int editDistance(std::string_view a, std::string_view b);
// How a token reads in a message: "end of line", "number 5", "'home'", "'='".
std::string describeToken(const Token& token);

}  // namespace srps::control
