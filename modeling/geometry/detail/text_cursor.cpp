#include "modeling/geometry/detail/text_cursor.hpp"

#include "modeling/geometry/mesh_io.hpp"

#include <algorithm>
#include <cstring>
#include <limits>
#include <system_error>

namespace srps::modeling::detail {

void throwMeshError(std::string message) { throw MeshFileError(message); }

bool TextCursor::skipToToken() {
  for (;;) {
    skipBlanks();
    if (pos_ == end_) return false;
    if (*pos_ == '\n') {
      ++pos_;
      ++line_;
    } else if (isComment(*pos_)) {
      skipLine();
    } else {
      return true;
    }
  }
}

void TextCursor::skipLine() {
  const void* newline = std::memchr(pos_, '\n', static_cast<std::size_t>(end_ - pos_));
  if (newline == nullptr) {
    pos_ = end_;
  } else {
    pos_ = static_cast<const char*>(newline) + 1;
    ++line_;
  }
}

std::string_view TextCursor::token() {
  skipBlanks();
  const char* start = pos_;
  while (!isDelimiter(pos_)) ++pos_;
  return {start, static_cast<std::size_t>(pos_ - start)};
}

void TextCursor::skipTokenRest() {
  while (!isDelimiter(pos_)) ++pos_;
}

TextCursor::Scan TextCursor::scanDouble(double& value) {
  if (atLineEnd()) return Scan::kEndOfLine;
  const char* start = numberStart();
  const auto [ptr, ec] = std::from_chars(start, end_, value);
  if (ec == std::errc::result_out_of_range) {
    // from_chars leaves `value` alone here. Overflow becomes ±inf (and is then reported as a
    // non-finite coordinate); underflow is a legitimate tiny number that rounds to zero.
    const bool negative = *start == '-';
    const std::string_view text(start, static_cast<std::size_t>(ptr - start));
    const std::size_t e = text.find_first_of("eE");
    const bool tiny = e != std::string_view::npos && e + 1 < text.size() && text[e + 1] == '-';
    const double magnitude = tiny ? 0.0 : std::numeric_limits<double>::infinity();
    value = negative ? -magnitude : magnitude;
  } else if (ec != std::errc()) {
    return Scan::kBad;
  }
  if (!isDelimiter(ptr)) return Scan::kBad;
  pos_ = ptr;
  return Scan::kOk;
}

TextCursor::Scan TextCursor::scanIntegerUntil(std::int64_t& value, bool allow_slash) {
  if (atLineEnd()) return Scan::kEndOfLine;
  const auto [ptr, ec] = std::from_chars(numberStart(), end_, value);
  if (ec != std::errc()) return Scan::kBad;
  if (!isDelimiter(ptr) && !(allow_slash && *ptr == '/')) return Scan::kBad;
  pos_ = ptr;
  return Scan::kOk;
}

TextCursor::Scan TextCursor::scanInt(std::int64_t& value) { return scanIntegerUntil(value, false); }

TextCursor::Scan TextCursor::scanIntBeforeSlash(std::int64_t& value) {
  return scanIntegerUntil(value, true);
}

std::string TextCursor::describeNext() {
  skipBlanks();
  if (pos_ == end_) return "the end of the file";
  if (*pos_ == '\n' || isComment(*pos_)) return "the end of the line";
  const char* stop = pos_;
  while (!isDelimiter(stop)) ++stop;
  return quote({pos_, static_cast<std::size_t>(stop - pos_)});
}

std::string TextCursor::quote(std::string_view token) {
  constexpr std::size_t kMaxQuoted = 40;
  std::string quoted(token.substr(0, kMaxQuoted));
  // Binary junk in a text format would otherwise make an unreadable message.
  for (char& c : quoted) {
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
  }
  return cat('\'', quoted, token.size() > kMaxQuoted ? "...'" : "'");
}

void TextCursor::fail(std::string_view message) const {
  throwMeshError(cat(path_, ':', line_, ": ", message));
}

}  // namespace srps::modeling::detail
