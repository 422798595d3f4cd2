// swarmanoid new controller NAME: see new_controller.cpp.
#pragma once
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace swarmanoid::cli {

// A mistake on the command line (exit status 2).
struct NewUsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

extern const char* const kNewHelp;
int NewCommand(const std::vector<std::string>& args, std::FILE* out);

}  // namespace swarmanoid::cli
