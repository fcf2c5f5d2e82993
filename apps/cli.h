#pragma once

#include <ostream>

namespace semloc::cli {

// Exit statuses of the command line (docs/cli.md).
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;   // run-time failure.
inline constexpr int kExitBadInput = 2;  // bad input or usage; the message names it.

// Runs `semloc` with argv (argv[0] is the program name). Results and progress go to `out`,
// errors to `err`. Never throws: every error becomes a message and an exit status.
int Run(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace semloc::cli
