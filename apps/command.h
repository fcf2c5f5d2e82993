#pragma once

// The subcommands of `semloc` (apps/cli.cpp dispatches to them). Each lives in its own file with
// its flags and their conversion to a harness job's options; the jobs do the work. Flags are
// declared through FlagSet, so only apps/cli.cpp compiles CLI11 (a header-only library that
// costs every file including it about ten seconds of compile time).

#include <cstdint>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace semloc::cli {

// One subcommand's flags and positional arguments, as CLI11 takes them (apps/cli.cpp).
class FlagSet {
 public:
  // What the option added last may add to its declaration.
  class Option {
   public:
    virtual ~Option() = default;
    virtual Option* required() = 0;
    virtual Option* check_positive() = 0;           // a number > 0.
    virtual Option* check_non_negative() = 0;       // a number >= 0.
    virtual Option* capture_default_str() = 0;      // `--help` shows the current value.
    virtual Option* delimiter(char separator) = 0;  // a list given as A,B,C.
  };

  virtual ~FlagSet() = default;
  // `name` is "--flag" or a positional "NAME".
  virtual Option* add_option(const std::string& name, std::string& value,
                             const std::string& help) = 0;
  virtual Option* add_option(const std::string& name, std::optional<std::string>& value,
                             const std::string& help) = 0;
  virtual Option* add_option(const std::string& name, int& value, const std::string& help) = 0;
  virtual Option* add_option(const std::string& name, std::optional<int>& value,
                             const std::string& help) = 0;
  virtual Option* add_option(const std::string& name, std::uint64_t& value,
                             const std::string& help) = 0;
  virtual Option* add_option(const std::string& name, double& value, const std::string& help) = 0;
  virtual Option* add_option(const std::string& name, std::optional<double>& value,
                             const std::string& help) = 0;
  virtual Option* add_option(const std::string& name, std::vector<std::string>& value,
                             const std::string& help) = 0;
  virtual Option* add_option(const std::string& name, std::optional<std::vector<double>>& value,
                             const std::string& help) = 0;
  virtual void add_flag(const std::string& name, bool& value, const std::string& help) = 0;
  // A nested subcommand ("semloc features train"); the parent then requires one.
  virtual FlagSet* add_subcommand(const std::string& name, const std::string& description) = 0;
  // A nested subcommand the parent may also run without ("semloc stress SUITE" and
  // "semloc stress merge DIR...").
  virtual FlagSet* add_optional_subcommand(const std::string& name,
                                           const std::string& description) = 0;
  // Whether this (sub)command was on the command line (after parsing).
  virtual bool parsed() const = 0;
};

// Where the subcommands are declared.
class Subcommands {
 public:
  virtual ~Subcommands() = default;
  virtual FlagSet* add_subcommand(const std::string& name, const std::string& description) = 0;
};

class Command {
 public:
  virtual ~Command() = default;
  // Declares the subcommand and its flags; returns its FlagSet.
  virtual FlagSet* Register(Subcommands& app) = 0;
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
std::unique_ptr<Command> MakeFeaturesCommand();
std::unique_ptr<Command> MakeSrEvalCommand();
std::unique_ptr<Command> MakeStressCommand();
std::unique_ptr<Command> MakeLocateCommand();
std::unique_ptr<Command> MakeMultimodalCommand();

}  // namespace semloc::cli
