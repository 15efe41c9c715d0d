#pragma once

#include <string>
#include <vector>

namespace hes_test {

struct CommandResult {
  int exitCode = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

// Runs a program with arguments (no shell), capturing both streams. OSG_OPTIMIZER=OFF is
// always set for the child; `extraEnv` entries (NAME=VALUE) replace inherited ones of that name.
CommandResult run(const std::string& program, const std::vector<std::string>& args,
                  const std::vector<std::string>& extraEnv = {});

}  // namespace hes_test
