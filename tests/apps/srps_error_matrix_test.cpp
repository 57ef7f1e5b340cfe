// Every row of docs/errors.md, run as written from a folder of bad inputs: the exit code and a
// line of stderr must be the row's, nothing may crash, and no row may leave a file behind.
#include "tests/apps/cli_inputs.hpp"
#include "tests/apps/cli_process.hpp"
#include "tests/support/test_data.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace srps;

namespace {

struct Row {
  int line = 0;         // in docs/errors.md
  std::string command;  // after "srps "
  int exit_code = 0;
  std::string message;  // a whole line of stderr
};

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  for (std::size_t i = 1; i < line.size(); ++i) {
    if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '|') {
      cell += '|';
      ++i;
    } else if (line[i] == '|') {
      out.push_back(cell);
      cell.clear();
    } else {
      cell += line[i];
    }
  }
  return out;
}

// A cell holding `code`: the code, else the cell trimmed.
std::string code(std::string cell) {
  const auto open = cell.find('`'), close = cell.rfind('`');
  if (open != std::string::npos && close > open) return cell.substr(open + 1, close - open - 1);
  const auto first = cell.find_first_not_of(' '), last = cell.find_last_not_of(' ');
  return first == std::string::npos ? std::string() : cell.substr(first, last - first + 1);
}

// The rows of the tables whose first column is a command: | `srps ...` | exit | `message` | why |
std::vector<Row> readRows(const fs::path& file) {
  std::ifstream in(file);
  std::vector<Row> rows;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (!line.starts_with("| `srps ")) continue;
    const std::vector<std::string> c = cells(line);
    if (c.size() < 3) {
      ADD_FAILURE() << file << ":" << number << ": a row needs command, exit code and message";
      continue;
    }
    rows.push_back({number, code(c[0]).substr(5), std::stoi(code(c[1])), code(c[2])});
  }
  return rows;
}

std::set<std::string> listing(const fs::path& dir) {
  std::set<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const std::string name = fs::relative(entry.path(), dir).string();
    if (name != "stdout.txt" && name != "stderr.txt") files.insert(name);
  }
  return files;
}

bool hasLine(const std::string& text, const std::string& line) {
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    if (text.compare(start, end - start, line) == 0) return true;
    start = end + 1;
  }
  return false;
}

TEST(ErrorMatrix, EveryRowGivesItsExitCodeAndMessageAndLeavesNoFile) {
  const fs::path doc = fs::path(SRPS_SOURCE_DIR) / "docs" / "errors.md";
  const std::vector<Row> rows = readRows(doc);
  ASSERT_GE(rows.size(), 50u) << doc;
  const fs::path dir = test::scratchDir("error-matrix");
  const fs::path inputs = dir / "inputs";
  test::writeCliInputs(inputs);
  const std::set<std::string> before = listing(inputs);
  for (const Row& row : rows) {
    // Every row ends in seconds; a minute means a bound is missing.
    const test::ProcessResult run = test::srps(row.command, dir, inputs, 60);
    const std::string where =
        "docs/errors.md:" + std::to_string(row.line) + ": srps " + row.command;
    EXPECT_FALSE(run.signalled) << where << "\n" << run.err;
    EXPECT_EQ(run.exit_code, row.exit_code) << where << "\n" << run.err;
    EXPECT_TRUE(hasLine(run.err, row.message))
        << where << "\nexpected the line: " << row.message << "\nstderr:\n"
        << run.err;
    // srps pipeline reports a failed stage in its summary and report: its output by design.
    std::set<std::string> written;
    for (const std::string& name : listing(inputs))
      if (!before.contains(name)) written.insert(name);
    if (row.command.starts_with("pipeline ")) {
      for (const char* name : {"piped", "piped/summary.json", "piped/report.html"})
        written.erase(name);
    }
    std::string left;
    for (const std::string& name : written) left += " " + name;
    EXPECT_TRUE(written.empty()) << where << ": left" << left;
    for (const std::string& name : listing(inputs))
      if (!before.contains(name)) fs::remove_all(inputs / name);
  }
  fs::remove_all(dir);
}

}  // namespace
