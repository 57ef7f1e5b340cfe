// The SRPS lexer: token kinds, exact source locations (line and byte column, from 1), numbers
// read exactly, comments and every line-break convention.
#include "control/detail/lexer.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace srps::control {
namespace {

using ::testing::HasSubstr;

struct Brief {
  TokenKind kind;
  std::string text;
  int line;
  int column;
  bool operator==(const Brief&) const = default;
};

std::ostream& operator<<(std::ostream& out, const Brief& b) {
  return out << static_cast<int>(b.kind) << " '" << b.text << "' " << b.line << ":" << b.column;
}

std::vector<Brief> brief(std::string_view text) {
  std::vector<Brief> out;
  for (const Token& t : tokenize(text, "t.srps"))
    out.push_back({t.kind, t.text, t.location.line, t.location.column});
  return out;
}

constexpr auto W = TokenKind::Word;
constexpr auto N = TokenKind::Number;
constexpr auto EQ = TokenKind::Equals;
constexpr auto EOL = TokenKind::EndOfLine;
constexpr auto END = TokenKind::EndOfInput;
constexpr auto BAD = TokenKind::Invalid;

TEST(Lexer, LoadLineWithLocations) {
  EXPECT_EQ(brief("LOAD home = J 0 -90 90 0 0 0\n"), (std::vector<Brief>{{W, "LOAD", 1, 1},
                                                                         {W, "home", 1, 6},
                                                                         {EQ, "=", 1, 11},
                                                                         {W, "J", 1, 13},
                                                                         {N, "0", 1, 15},
                                                                         {N, "-90", 1, 17},
                                                                         {N, "90", 1, 21},
                                                                         {N, "0", 1, 24},
                                                                         {N, "0", 1, 26},
                                                                         {N, "0", 1, 28},
                                                                         {EOL, "", 1, 29},
                                                                         {END, "", 2, 1}}));
}

TEST(Lexer, FileNameInEveryLocation) {
  for (const Token& t : tokenize("GO a\nGOS b", "dir/pick.srps"))
    EXPECT_EQ(t.location.file, "dir/pick.srps");
}

TEST(Lexer, LastLineWithoutBreakStillEnds) {
  EXPECT_EQ(brief("OPEN"),
            (std::vector<Brief>{{W, "OPEN", 1, 1}, {EOL, "", 1, 5}, {END, "", 1, 5}}));
  EXPECT_EQ(brief(""), (std::vector<Brief>{{END, "", 1, 1}}));
  EXPECT_EQ(brief("\n"), (std::vector<Brief>{{EOL, "", 1, 1}, {END, "", 2, 1}}));
}

TEST(Lexer, CommentsEndTheLineAtTheSemicolon) {
  EXPECT_EQ(brief("GO home ; to the start = J 1 2\n; whole line\nOPEN;x"),
            (std::vector<Brief>{{W, "GO", 1, 1},
                                {W, "home", 1, 4},
                                {EOL, "", 1, 9},
                                {EOL, "", 2, 1},
                                {W, "OPEN", 3, 1},
                                {EOL, "", 3, 5},
                                {END, "", 3, 7}}));
}

TEST(Lexer, EveryLineBreakConvention) {
  for (const char* text : {"GO a\nGO b\n", "GO a\r\nGO b\r\n", "GO a\rGO b\r"}) {
    const auto tokens = brief(text);
    ASSERT_EQ(tokens.size(), 7u) << text;
    EXPECT_EQ(tokens[3], (Brief{W, "GO", 2, 1}));
    EXPECT_EQ(tokens[4], (Brief{W, "b", 2, 4}));
  }
  // A comment ending in CRLF takes the whole break.
  EXPECT_EQ(brief("OPEN ; c\r\nSNAP")[2], (Brief{W, "SNAP", 2, 1}));
}

TEST(Lexer, TabsAreOneColumn) { EXPECT_EQ(brief("\tGO\thome")[1], (Brief{W, "home", 1, 5})); }

TEST(Lexer, NumbersAreReadExactly) {
  const auto tokens = tokenize("0 -90 +1.5 .25 -.5 5. 1e3 2.5E-3 -0 0.1 123456789.123456789", "t");
  const std::vector<double> expected = {
      0, -90, 1.5, 0.25, -0.5, 5, 1000, 0.0025, -0.0, 0.1, 123456789.123456789};
  ASSERT_EQ(tokens.size(), expected.size() + 2);
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(tokens[i].kind, N) << i;
    EXPECT_EQ(tokens[i].number, expected[i]) << tokens[i].text;
  }
  EXPECT_TRUE(std::signbit(tokens[8].number));  // "-0" keeps its sign
  // Subnormals are numbers too (they can come out of the printer).
  EXPECT_EQ(tokenize("5e-324", "t")[0].number, 5e-324);
}

TEST(Lexer, WordsKeepDotsBetweenParts) {
  EXPECT_EQ(brief("TOUCH F1.3 f2.3 PALM"), (std::vector<Brief>{{W, "TOUCH", 1, 1},
                                                               {W, "F1.3", 1, 7},
                                                               {W, "f2.3", 1, 12},
                                                               {W, "PALM", 1, 17},
                                                               {EOL, "", 1, 21},
                                                               {END, "", 1, 21}}));
  // A trailing dot is not part of the word.
  EXPECT_EQ(brief("F1.")[1].kind, BAD);
}

TEST(Lexer, EqualsNeedsNoSpaces) {
  EXPECT_EQ(brief("LOAD a=J"), (std::vector<Brief>{{W, "LOAD", 1, 1},
                                                   {W, "a", 1, 6},
                                                   {EQ, "=", 1, 7},
                                                   {W, "J", 1, 8},
                                                   {EOL, "", 1, 9},
                                                   {END, "", 1, 9}}));
}

TEST(Lexer, NumbersWithUnitsAreMalformed) {
  const auto tokens = tokenize("PINCH 40mm", "t");
  ASSERT_EQ(tokens[1].kind, BAD);
  EXPECT_EQ(tokens[1].text, "40mm");
  EXPECT_EQ(tokens[1].location.column, 7);
  EXPECT_THAT(tokens[1].message, HasSubstr("malformed number '40mm'"));
  EXPECT_THAT(tokens[1].message, HasSubstr("units are implied"));
  for (const char* bad : {"1.2.3", "5e", "1e+", "7x7", "3_"}) {
    const auto t = tokenize(bad, "t");
    EXPECT_EQ(t[0].kind, BAD) << bad;
    EXPECT_EQ(t[0].text, bad);
    EXPECT_THAT(t[0].message, HasSubstr("malformed number")) << bad;
  }
}

TEST(Lexer, NumbersOutOfRange) {
  for (const char* bad : {"1e999", "-1e400", "1e-400"}) {
    const auto t = tokenize(bad, "t");
    EXPECT_EQ(t[0].kind, BAD) << bad;
    EXPECT_THAT(t[0].message, HasSubstr("out of range")) << bad;
  }
}

TEST(Lexer, UnexpectedCharactersAreOneTokenPerRun) {
  const auto tokens = tokenize("GO @#! home", "t");
  ASSERT_EQ(tokens.size(), 5u);
  EXPECT_EQ(tokens[1].kind, BAD);
  EXPECT_EQ(tokens[1].text, "@#!");
  EXPECT_EQ(tokens[1].location.column, 4);
  EXPECT_EQ(tokens[1].message, "unexpected character '@'");
  EXPECT_EQ(tokens[2].text, "home");
  // Non-ASCII and control bytes are named by value.
  EXPECT_EQ(tokenize("\xC3\xA9", "t")[0].message, "unexpected byte 0xC3");
  EXPECT_EQ(tokenize(std::string("\0", 1), "t")[0].message, "unexpected byte 0x00");
  // A sign that starts no number.
  EXPECT_EQ(tokenize("- 5", "t")[0].message, "unexpected character '-'");
}

TEST(Lexer, Helpers) {
  EXPECT_TRUE(equalsIgnoreCase("GoS", "gos"));
  EXPECT_FALSE(equalsIgnoreCase("GO", "GOS"));
  EXPECT_EQ(toUpper("gRasp_1"), "GRASP_1");
  EXPECT_EQ(toLower("gRasp_1"), "grasp_1");
  EXPECT_EQ(editDistance("GOS", "gos"), 0);
  EXPECT_EQ(editDistance("GRSP", "GRASP"), 1);
  EXPECT_EQ(editDistance("", "OPEN"), 4);
  EXPECT_EQ(editDistance("kitten", "sitting"), 3);
  Token t;
  t.kind = TokenKind::EndOfLine;
  EXPECT_EQ(describeToken(t), "end of line");
  t.kind = TokenKind::Number;
  t.text = "5";
  EXPECT_EQ(describeToken(t), "number 5");
  t.kind = TokenKind::Word;
  t.text = "home";
  EXPECT_EQ(describeToken(t), "'home'");
  EXPECT_TRUE(isKeyword(t, "HOME"));
}

}  // namespace
}  // namespace srps::control
