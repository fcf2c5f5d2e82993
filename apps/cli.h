#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace semloc::cli {

// Exit statuses of the command line (docs/cli.md).
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;   // run-time failure.
inline constexpr int kExitBadInput = 2;  // bad input or usage; the message names it.

// Runs `semloc` with argv (argv[0] is the program name). Results and progress go to `out`,
// errors to `err`. Never throws: every error becomes a message and an exit status.
int Run(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

// What a flag or positional argument takes.
enum class FlagKind {
  kText,        // a word or path.
  kInteger,     // a whole number, possibly negative.
  kUnsigned,    // a whole number >= 0 (seeds).
  kNumber,      // a real number; NaN is refused.
  kTextList,    // one or more words.
  kNumberList,  // numbers separated by commas.
  kSwitch,      // a flag without a value.
};

// One flag or positional argument of a subcommand, as the command line declares it.
struct FlagDescription {
  std::string command;  // "run", "features train", "stress merge", ...
  std::string name;     // "--particles", or a positional's "SCENE".
  FlagKind kind = FlagKind::kText;
  bool required = false;
};

// Every flag and positional argument of every subcommand, in declaration order (for tests and
// tools that walk them all).
std::vector<FlagDescription> DescribeFlags();

}  // namespace semloc::cli
