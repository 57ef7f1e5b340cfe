#pragma once

#include "control/program.hpp"

#include <string>

namespace srps::control {

// The canonical text of a program: one statement per line, keywords in upper case, names as
// written, single spaces, numbers in the units of the language (deg, mm, N) in their shortest
// form that reads back to the same double, so that parseProgram(printProgram(p)) == p.
// Comments and blank lines are not part of the program and are not printed. Values must be
// finite (the parser and Quantity guarantee it).
std::string printProgram(const Program& program);

// One statement, without the line break.
std::string printStatement(const Statement& statement);

// The shortest decimal that std::from_chars reads back as exactly `value` ("90", "0.1", "1e-05").
std::string formatNumber(double value);

}  // namespace srps::control
