#include "apps/srps/command.hpp"
#include "apps/srps/pipeline_job.hpp"
#include "apps/srps/regression_manifest.hpp"

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace srps::app {
namespace {

struct RegressOptions {
  std::vector<std::string> manifests;
  std::string out = "srps-regress";
};

// The table's columns padded to their widest entry.
void printTable(const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> widths;
  for (const auto& row : rows)
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (widths.size() <= c) widths.push_back(0);
      // Widths in characters, not bytes: "≥" and "±" are one each.
      std::size_t length = 0;
      for (const unsigned char ch : row[c]) length += (ch & 0xC0) != 0x80;
      widths[c] = std::max(widths[c], length);
    }
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      std::size_t length = 0;
      for (const unsigned char ch : row[c]) length += (ch & 0xC0) != 0x80;
      std::cout << row[c] << (c + 1 < row.size() ? std::string(widths[c] - length + 2, ' ') : "");
    }
    std::cout << '\n';
  }
}

}  // namespace

Command addRegressCommand(CLI::App& app) {
  auto options = std::make_shared<RegressOptions>();
  CLI::App* sub = app.add_subcommand(
      "regress",
      "Run the data sets of regression manifests through the pipeline and check each against the "
      "metrics and "
      "tolerances it must meet; a table on stdout, exit 1 on any regression (docs/pipeline.md)");
  sub->add_option("MANIFEST", options->manifests, "regression manifests (YAML, data/regression/)")
      ->required();
  sub->add_option("--out", options->out, "output folder: one sub-folder per run")
      ->capture_default_str();
  auto run = [options]() {
    std::vector<std::vector<std::string>> rows{{"run", "metric", "value", "expected", "verdict"}};
    int failed = 0, skipped = 0, passed = 0;
    for (const std::string& manifest : options->manifests)
      for (const RegressionRun& entry : loadManifest(manifest)) {
        std::cerr << "regress: " << entry.name << " (" << entry.source << ")\n";
        std::string why;
        const auto pipeline =
            pipelineOptionsFor(entry, std::filesystem::path(options->out) / entry.name, why);
        if (!pipeline) {
          rows.push_back({entry.name, "-", "-", "-", "skipped: " + why});
          ++skipped;
          continue;
        }
        const nlohmann::json summary = runPipeline(*pipeline);
        bool ok = true;
        for (const MetricCheck& check : checkRun(entry, summary)) {
          rows.push_back({entry.name, check.metric, check.value, check.expected,
                          check.ok ? "ok" : "REGRESSION"});
          ok = ok && check.ok;
        }
        // A stage that fails is a regression whether or not a metric looks at it.
        if (!summary.value("ok", false)) {
          rows.push_back({entry.name, "stage " + summary.value("failed_stage", std::string("?")),
                          "failed", "ok", "REGRESSION"});
          ok = false;
        }
        ok ? ++passed : ++failed;
      }
    printTable(rows);
    std::cout << passed << " passed, " << failed << " regressed, " << skipped << " skipped\n";
    return failed > 0 ? 1 : 0;
  };
  return {sub, run};
}

}  // namespace srps::app
