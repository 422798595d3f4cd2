#pragma once
// Helpers for the reliability tests: the command line run with stdout and stderr apart, scratch
// folders, and the signs of a sanitizer report.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "integration/harness.h"

namespace swarmanoid::testing::reliability {

namespace fs = std::filesystem;

struct CliResult {
  int status = -1;  // the exit status; -1 when killed by a signal (an abort, a sanitizer)
  std::string out, err;
};

// A fresh folder for one test's files.
inline fs::path ScratchDir(const std::string& name) {
  static int counter = 0;
  const fs::path dir = fs::temp_directory_path() /
                       ("swarmanoid_rel_" + std::to_string(getpid()) + "_" + std::to_string(counter++) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

inline void WriteText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// Runs `swarmanoid ARGUMENTS` (a shell command line) from the working folder; `environment`
// ("NAME=value ...") is set for it alone.
inline CliResult Swarmanoid(const std::string& arguments, const std::string& environment = "") {
  static int counter = 0;
  const fs::path base = fs::temp_directory_path() /
                        ("swarmanoid_rel_cli_" + std::to_string(getpid()) + "_" + std::to_string(counter++));
  const std::string out_file = base.string() + ".out", err_file = base.string() + ".err";
  const std::string command =
      (environment.empty() ? "" : "env " + environment + " ") + std::string(SWARMANOID_CLI) + " " + arguments +
      " > " + out_file + " 2> " + err_file;
  const int status = std::system(command.c_str());
  CliResult r;
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = ReadFile(out_file);
  r.err = ReadFile(err_file);
  fs::remove(out_file);
  fs::remove(err_file);
  return r;
}

// A report of ASan, UBSan, LSan or TSan in a process's stderr.
inline bool HasSanitizerReport(const std::string& err) {
  return err.find("Sanitizer") != std::string::npos || err.find("runtime error:") != std::string::npos;
}

// 64-bit FNV-1a: a stable digest of output bytes, the same on every platform.
inline std::uint64_t Fnv1a(const std::string& bytes, std::uint64_t h = 14695981039346656037ull) {
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace swarmanoid::testing::reliability
