// SRPS text through the lexer, parser and checker, and the printer's promise that its text reads
// back to the same program: parse(print(p)) prints as print(p).
#include "control/checker.hpp"
#include "control/detail/printer.hpp"
#include "control/parser.hpp"
#include "tests/fuzz/fuzz_support.hpp"

#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace srps::control;
  const ParseResult parsed = parseProgram(srps::fuzz::asText(data, size), "fuzz.srps");
  (void)checkProgram(parsed.program);

  const std::string printed = printProgram(parsed.program);
  const ParseResult reparsed = parseProgram(printed, "printed.srps");
  if (!reparsed.ok() || printProgram(reparsed.program) != printed) {
    std::fprintf(stderr, "the printed program does not read back to itself:\n%s\n",
                 printed.c_str());
    for (const Diagnostic& d : reparsed.diagnostics)
      std::fprintf(stderr, "%s\n", formatDiagnostic(d).c_str());
    std::abort();
  }
  return 0;
}
