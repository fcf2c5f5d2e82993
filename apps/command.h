#pragma once

// The subcommands of `semloc` (apps/cli.cpp dispatches to them). Each lives in its own file with
// its flags and their conversion to a harness job's options; the jobs do the work.

#include <CLI/CLI.hpp>
#include <memory>
#include <ostream>

namespace semloc::cli {

class Command {
 public:
  virtual ~Command() = default;
  // Adds the subcommand and its flags to `app`; returns it.
  virtual CLI::App* Register(CLI::App& app) = 0;
  // Runs the subcommand after parsing; returns the exit status. Throws InputError for bad input
  // (every bad flag at once, named as the user typed it) and std::exception for failures.
  virtual int Execute(std::ostream& out, std::ostream& err) = 0;
};

std::unique_ptr<Command> MakeValidateCommand();
std::unique_ptr<Command> MakeRenderCommand();
std::unique_ptr<Command> MakeDatasetCommand();
std::unique_ptr<Command> MakeTemplatesCommand();
std::unique_ptr<Command> MakeDetectEvalCommand();
std::unique_ptr<Command> MakeRunCommand();

}  // namespace semloc::cli
