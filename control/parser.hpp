#pragma once

#include "control/program.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace srps::control {

struct ParseResult {
  // The statements that parsed; a line with an error is left out.
  Program program;
  // Every syntax error, in order: after an error the parser resumes at the next line, so one
  // pass reports one error per bad line.
  std::vector<Diagnostic> diagnostics;
  bool ok() const { return !hasErrors(diagnostics); }
};

// Parses SRPS text (docs/srps-language.md). Numbers are converted to SI here, once: the AST
// holds each value as written and in SI (Quantity). Never throws for any input text.
ParseResult parseProgram(std::string_view text, std::string file_name);

// The words that cannot name a position, frame, posture or object: every command keyword and
// the words inside commands (J, P, H, OBJECT, FORCE, TOUCH, VIA, MU), upper case.
const std::vector<std::string_view>& reservedWords();
bool isReservedWord(std::string_view word);

// Names are [A-Za-z_][A-Za-z0-9_]* and not reserved.
bool isValidName(std::string_view name);

}  // namespace srps::control
