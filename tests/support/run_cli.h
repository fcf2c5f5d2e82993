#pragma once

// Runs the `semloc` command line in-process for tests, capturing its exit status and output.

#include <sstream>
#include <string>
#include <vector>

#include "apps/cli.h"

namespace semloc::test_support {

struct CliResult {
  int status = 0;
  std::string out;
  std::string err;
};

// `args` are the words after the program name, e.g. {"render", SCENE, "--out", DIR}.
inline CliResult RunSemloc(std::vector<std::string> args) {
  args.insert(args.begin(), "semloc");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const int status = cli::Run(static_cast<int>(argv.size()), argv.data(), out, err);
  return {status, out.str(), err.str()};
}

}  // namespace semloc::test_support
