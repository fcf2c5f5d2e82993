#pragma once

// Helpers the subcommands share: flag parsing, naming options by their flags, progress output.

#include <filesystem>
#include <functional>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/pose2.h"

namespace semloc::cli {

// "X,Y,YAW_DEG" (metres, metres, degrees) as given to `flag`. Throws InputError naming the flag.
Pose2 ParsePose(const std::string& text, const std::string& flag);

// The problems of an options struct's Validate() text, one per line, with the option names the
// user did not type replaced by the flags that set them: "ClosedLoopOptions.num_steps = 0: must
// be >= 1" with {"ClosedLoopOptions.num_steps", "--steps"} becomes the problem "--steps = 0:
// must be >= 1". Lines of options without a flag keep their names.
std::vector<Problem> ProblemsNamingFlags(const std::string& violations,
                                         const std::map<std::string, std::string>& flags);

// Rethrows `error` with its problems' option names replaced by flags, as above (for errors a
// job raises after validating).
[[noreturn]] void RethrowNamingFlags(const InputError& error,
                                     const std::map<std::string, std::string>& flags);

// Throws InputError with every problem, if there is any.
void ThrowIfAny(std::vector<Problem> problems);

// A progress callback (done, total) drawing a bar on `err` when it is a terminal, else writing a
// line "done/total unit" at each tenth of the work (logs and pipes see a long job move).
std::function<void(int, int)> ProgressBar(std::ostream& err, const std::string& unit);

// The shipped station (harness::ShippedStation: installed data, else the source tree).
std::filesystem::path DefaultScene();

// Whether standard error is a terminal (progress output is drawn only then).
bool StderrIsTerminal();

}  // namespace semloc::cli
