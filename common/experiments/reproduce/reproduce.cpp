#include "common/experiments/reproduce/reproduce.hpp"

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <thread>
#include <vector>

#include "common/core/error.hpp"
#include "common/experiments/reproduce/outputs.hpp"
#include "common/experiments/reproduce/report.hpp"
#include "common/experiments/reproduce/scaling.hpp"

namespace lamas {
namespace {

// Single-quoted for /bin/sh.
std::string Quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

int ExitCode(int status) { return status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1; }

// The first interpreter that has matplotlib: $LAMAS_PYTHON, python3 on the PATH,
// then Debian's /usr/bin/python3 (python3-matplotlib), which a PATH shim such as
// pyenv's can hide.
std::string FindPython() {
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("LAMAS_PYTHON")) candidates.emplace_back(env);
  candidates.insert(candidates.end(), {"python3", "/usr/bin/python3"});
  for (const std::string& python : candidates) {
    const std::string probe = Quoted(python) + " -c 'import matplotlib' >/dev/null 2>&1";
    if (ExitCode(std::system(probe.c_str())) == 0) return python;
  }
  return "";
}

}  // namespace

std::string DefaultPlotScript() {
  if (const char* env = std::getenv("LAMAS_PLOT_SCRIPT")) return env;
  return std::string(LAMAS_SOURCE_DIR) + "/scripts/plot_results.py";
}

std::string DrawFigures(const std::string& dir, const std::string& script) {
  if (!std::filesystem::exists(script)) return "plot script " + script + " not found";
  const std::string python = FindPython();
  if (python.empty()) return "python3 with matplotlib is not available";
  const std::string command = Quoted(python) + " " + Quoted(script) + " " + Quoted(dir) + " >/dev/null";
  const int code = ExitCode(std::system(command.c_str()));
  return code == 0 ? "" : "the plot script failed with exit code " + std::to_string(code);
}

namespace {

// Checks --out and --threads, creates the directory; returns the thread count.
int PrepareRun(const ReproduceRequest& request) {
  if (request.out.empty()) throw UsageError("--out is required");
  if (request.threads < 0) throw UsageError("--threads must be >= 0");
  std::error_code error;
  std::filesystem::create_directories(request.out, error);
  if (error) throw UsageError("cannot create --out directory " + request.out + ": " + error.message());
  return request.threads > 0 ? request.threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

std::string DrawOrWarn(const ReproduceRequest& request) {
  std::string note = DrawFigures(request.out, request.plot_script.empty() ? DefaultPlotScript() : request.plot_script);
  if (!note.empty()) std::cerr << "lamas: warning: figures skipped: " << note << "\n";
  return note;
}

}  // namespace

ScalingResults ReproduceScaling(const ReproduceRequest& request) {
  const ScalingScale scale = ScalingScaleByName(request.scale);
  const int threads = PrepareRun(request);
  ScalingResults results = RunScaling(scale, request.seed, threads, request.progress && !request.quiet);
  WriteScalingOutputs(request.out, results);
  WriteTextFile(request.out, "report.md", ScalingReportMarkdown(results, DrawOrWarn(request)));
  return results;
}

Results Reproduce(const ReproduceRequest& request) {
  const Selection selection = ParseSelection(request.experiment);
  const Scale scale = ScaleByName(request.scale);
  const int threads = PrepareRun(request);
  Results results = RunSelection(selection, scale, request.seed, threads, request.progress && !request.quiet);
  WriteOutputs(request.out, results);
  WriteTextFile(request.out, "report.md", ReportMarkdown(results, DrawOrWarn(request)));
  return results;
}

}  // namespace lamas
