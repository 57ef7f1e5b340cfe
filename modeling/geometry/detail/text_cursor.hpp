#pragma once

// Shared by the mesh readers: a forward-only scanner over a file held in memory that knows the
// current line number, and the helpers that turn a failure into a MeshFileError with the file
// name in front. Internal to modeling/geometry; not part of the public interface.

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>

namespace srps::modeling::detail {

inline void appendPart(std::string& out, std::string_view text) { out.append(text); }
inline void appendPart(std::string& out, char c) { out.push_back(c); }
template <class T>
requires std::is_arithmetic_v<T>
void appendPart(std::string& out, T value) {
  char buffer[40];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

// Error messages are built only on the failure path, so a plain concatenation is enough.
template <class... Parts>
std::string cat(const Parts&... parts) {
  std::string out;
  (appendPart(out, parts), ...);
  return out;
}

[[noreturn]] void throwMeshError(std::string message);

class TextCursor {
 public:
  enum class Scan { kOk, kEndOfLine, kBad };

  // `comment` starts a comment that runs to the end of the line ('#' in OFF and OBJ); '\0' means
  // the format has none. `path` must outlive the cursor.
  TextCursor(std::string_view path, std::string_view text, char comment = '\0')
      : path_(path),
        begin_(text.data()),
        pos_(text.data()),
        end_(text.data() + text.size()),
        comment_(comment) {}

  std::size_t line() const { return line_; }
  std::size_t offset() const { return static_cast<std::size_t>(pos_ - begin_); }
  bool atEnd() const { return pos_ == end_; }

  // Moves to the next token, crossing blank lines and comments; false at the end of the text.
  bool skipToToken();
  // Skips blanks within the line and reports whether nothing but a comment remains on it.
  bool atLineEnd() {
    skipBlanks();
    return pos_ == end_ || *pos_ == '\n' || isComment(*pos_);
  }
  // Moves past the next line break (or to the end of the text).
  void skipLine();

  // The next token on the current line, consumed; empty at the end of the line.
  std::string_view token();
  // The next token on the current line, left in place.
  std::string_view peekToken() {
    const char* start = pos_;
    const std::string_view next = token();
    pos_ = start;
    return next;
  }
  // The next token after skipToToken(), consumed; empty at the end of the text.
  std::string_view nextToken() { return skipToToken() ? token() : std::string_view(); }

  // Numbers on the current line. kBad leaves the cursor in front of the offending token so that
  // describeNext() can quote it.
  Scan scanDouble(double& value);
  Scan scanInt(std::int64_t& value);
  // Like scanInt, but the number may be followed directly by '/' (OBJ's "i/t/n" corners).
  Scan scanIntBeforeSlash(std::int64_t& value);
  // Skips the rest of the current token.
  void skipTokenRest();

  // The next character, or '\0' at the end of the text.
  char peek() const { return pos_ == end_ ? '\0' : *pos_; }

  // "'abc'", "the end of the line" or "the end of the file", for "expected ... but found ...".
  std::string describeNext();
  // `token` in quotes, shortened and with control bytes replaced, fit for an error message.
  static std::string quote(std::string_view token);

  // Throws MeshFileError "path:line: message".
  [[noreturn]] void fail(std::string_view message) const;

 private:
  static bool isBlank(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
  }
  bool isComment(char c) const { return comment_ != '\0' && c == comment_; }
  bool isDelimiter(const char* p) const {
    return p == end_ || isBlank(*p) || *p == '\n' || isComment(*p);
  }
  void skipBlanks() {
    while (pos_ != end_ && isBlank(*pos_)) ++pos_;
  }
  // Writers sometimes emit an explicit '+', which std::from_chars rejects.
  const char* numberStart() const {
    if (*pos_ == '+' && pos_ + 1 != end_ && pos_[1] != '-' && pos_[1] != '+') return pos_ + 1;
    return pos_;
  }
  Scan scanIntegerUntil(std::int64_t& value, bool allow_slash);

  std::string_view path_;
  const char* begin_;
  const char* pos_;
  const char* end_;
  std::size_t line_ = 1;
  char comment_;
};

}  // namespace srps::modeling::detail
