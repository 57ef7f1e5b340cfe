#include "apps/python/numpy_conversion.hpp"
#include "apps/python/python_bindings.hpp"

#include "control/checker.hpp"
#include "control/interpreter.hpp"
#include "control/parser.hpp"
#include "control/scene_program.hpp"
#include "control/simulator.hpp"
#include "modeling/error.hpp"
#include "modeling/robots/built_in_hand.hpp"
#include "modeling/world/scene_description.hpp"
#include "modeling/world/scene_robot.hpp"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace srps::python {
namespace {

// A program that does not parse, check or compile: the message holds every error as
// `file:line:col: ...`, one per line. Raised in Python as srps.ProgramError.
class ProgramError : public Error {
 public:
  using Error::Error;
};

py::dict diagnosticDict(const control::Diagnostic& d) {
  py::dict out;
  out["severity"] = std::string(control::severityName(d.severity));
  out["file"] = d.location.file;
  out["line"] = d.location.line;
  out["column"] = d.location.column;
  out["message"] = d.message;
  out["text"] = control::formatDiagnostic(d);  // file:line:col: severity: message
  return out;
}

// Every error of `diagnostics`, one `file:line:col: error: ...` per line.
std::string errorText(const std::vector<control::Diagnostic>& diagnostics) {
  std::string text;
  for (const auto& d : diagnostics)
    if (d.severity == control::Severity::Error)
      text += (text.empty() ? "" : "\n") + control::formatDiagnostic(d);
  return text;
}

// Parse and check diagnostics together; the checker runs only on a program that parses.
std::vector<control::Diagnostic> diagnose(const control::ParseResult& parsed,
                                          const control::CheckContext& context) {
  if (!parsed.ok()) return parsed.diagnostics;
  return control::checkProgram(parsed.program, context);
}

control::CompileOptions compileOptions(std::uint64_t seed, double plan_time) {
  if (!(plan_time > 0.0) || !std::isfinite(plan_time))
    throw py::value_error("plan_time must be a positive number of seconds");
  control::CompileOptions options;
  options.seed = seed;
  options.path.plan_time = plan_time;
  return options;
}

// A program that parses and passes the checker in `scene`, or ProgramError with every error.
control::Program checkedProgram(const std::string& text, const std::string& source,
                                const modeling::Scene& scene) {
  control::ParseResult parsed = control::parseProgram(text, source);
  const std::vector<control::Diagnostic> diagnostics =
      diagnose(parsed, control::checkContextFor(scene, modeling::robotForScene(scene)));
  if (control::hasErrors(diagnostics)) throw ProgramError(errorText(diagnostics));
  return std::move(parsed.program);
}

}  // namespace

void bindPrograms(py::module_& module) {
  py::register_exception<ProgramError>(module, "ProgramError", module.attr("Error"));
  module.def(
      "check_program",
      [](const std::string& text, const std::string& source,
         const std::optional<std::filesystem::path>& scene_file) {
        control::CheckContext context;
        context.hand = modeling::builtInHand();
        if (scene_file) {
          const modeling::Scene scene = modeling::loadScene(*scene_file);
          context = control::checkContextFor(scene, modeling::robotForScene(scene));
        }
        py::list out;
        for (const auto& d : diagnose(control::parseProgram(text, source), context))
          out.append(diagnosticDict(d));
        return out;
      },
      py::arg("text"), py::arg("source") = "program.srps", py::arg("scene") = py::none(),
      "Parses and checks an SRPS program (`srps check`): a list of diagnostics, each with "
      "severity, file, line, column, message and the `file:line:col: ...` text; empty when clean. "
      "With a scene file, reachability and object names are checked against it.");

  module.def(
      "compile_program",
      [](const std::string& text, const std::filesystem::path& scene_file,
         const std::string& source, std::uint64_t seed, double plan_time) {
        const modeling::Scene scene = modeling::loadScene(scene_file);
        const control::Program program = checkedProgram(text, source, scene);
        const control::CompileOptions options = compileOptions(seed, plan_time);
        const control::CompileResult compiled = [&] {
          py::gil_scoped_release release;
          return control::compileInScene(program, scene, options);
        }();
        if (!compiled.ok()) throw ProgramError(control::formatRunError(*compiled.run.error));
        return control::printCompiledProgram(program, compiled);
      },
      py::arg("text"), py::arg("scene"), py::arg("source") = "program.srps", py::arg("seed") = 1,
      py::arg("plan_time") = 5.0,
      "Compiles GOIN and GRASPIN into low-level lines in a scene (`srps compile`): the low-level "
      "program text. ProgramError carries `file:line:col: ...` of what failed.");

  module.def(
      "run_program",
      [](const std::string& text, const std::filesystem::path& scene_file,
         const std::string& source, std::uint64_t seed, double plan_time) {
        const modeling::Scene scene = modeling::loadScene(scene_file);
        const control::Program program = checkedProgram(text, source, scene);
        const control::CompileOptions options = compileOptions(seed, plan_time);
        const control::SceneRun run = [&] {
          py::gil_scoped_release release;
          return control::runInScene(program, scene, options, source);
        }();
        if (run.compile_failure)
          throw ProgramError(control::formatRunError(*run.compile_failure->error));
        const control::RunResult& result = run.result;
        const control::Simulator& simulator = *run.simulator;
        py::dict out;
        out["ok"] = result.ok();
        out["error"] = result.error ? py::cast(control::formatRunError(*result.error)) : py::none();
        py::list warnings;
        for (const auto& w : result.warnings) warnings.append(control::formatRunWarning(w));
        out["warnings"] = warnings;
        out["statements_run"] = result.statements_run;
        out["steps"] = simulator.trace().size();
        out["time"] = simulator.time();
        out["arm"] = simulator.arm();
        py::dict objects;
        for (std::size_t i = 0; i < scene.objects.size(); ++i)
          objects[py::str(scene.objects[i].name)] = matrixArray(simulator.objectPose(i));
        out["objects"] = objects;
        return out;
      },
      py::arg("text"), py::arg("scene"), py::arg("source") = "program.srps", py::arg("seed") = 1,
      py::arg("plan_time") = 5.0,
      "Runs an SRPS program on the simulated PUMA 560 and hand in a scene (`srps run`), compiling "
      "GOIN and GRASPIN first: ok, the first error and the warnings as `file:line:col: ...`, the "
      "statements run, simulated steps and time, the final arm joints and each object's pose.");
}

}  // namespace srps::python
