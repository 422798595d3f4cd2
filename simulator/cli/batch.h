#pragma once
// Batch runs: N independent runs of one experiment with seeds S, S+1, ..., on J local processes
// or as a Slurm job array; one result file per run, written atomically; a summary CSV.
#include <map>
#include <string>
#include <vector>

namespace swarmanoid::cli {

// The result of one run, as `swarmanoid run --result FILE` writes it (a flat JSON object).
struct RunResult {
  std::string status;  // "ok", "failed" or "interrupted" (SIGINT, SIGTERM: not done, a resume runs it again)
  std::uint64_t seed = 0;
  std::uint64_t ticks = 0;
  std::size_t robots = 0;
  double wall_s = 0;
  bool finished_by_loop_functions = false;
  std::string error;
  std::map<std::string, double> metrics;  // from the loop functions
};

// Writes `result` to `path` atomically (a temporary file renamed over it).
void WriteRunResult(const std::string& path, const RunResult& result);
// Reads a result file; false when it is missing or unreadable.
bool ReadRunResult(const std::string& path, RunResult& result);

// `swarmanoid batch ...`; returns the exit status.
int Batch(const std::vector<std::string>& args);

extern const char* const kBatchHelp;

}  // namespace swarmanoid::cli
