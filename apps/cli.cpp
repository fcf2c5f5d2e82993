#include "apps/cli.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <deque>
#include <map>
#include <vector>

#include "apps/command.h"
#include "core/error.h"

namespace semloc::cli {
namespace {

// A number above zero (or at least zero). CLI11's PositiveNumber and NonNegativeNumber say the
// same but name their range as 0 to the largest double written out in full (over 300 digits).
CLI::Validator NumberAbove(bool or_zero) {
  return CLI::Validator(
      [or_zero](std::string& text) -> std::string {
        double value = 0.0;
        const bool number = CLI::detail::lexical_cast(text, value);
        if (number && (or_zero ? value >= 0.0 : value > 0.0)) return std::string();
        return std::string("expected a number ") + (or_zero ? ">= 0" : "> 0") + ", got " + text;
      },
      or_zero ? "NUMBER >= 0" : "NUMBER > 0");
}

// Digits only, and within 64 bits: CLI11 reads "-1" into an unsigned value as 2^64 - 1 and a
// number beyond 2^64 - 1 as 2^64 - 1.
const CLI::Validator kWholeNumber(
    [](std::string& text) -> std::string {
      std::uint64_t value = 0;
      const char* end = text.data() + text.size();
      const auto [stop, error] = std::from_chars(text.data(), end, value);
      if (!text.empty() && error == std::errc() && stop == end) return std::string();
      const bool digits = !text.empty() && std::all_of(text.begin(), text.end(),
                                                       [](char c) { return c >= '0' && c <= '9'; });
      return digits ? "expected a whole number <= 18446744073709551615, got " + text
                    : "expected a whole number >= 0, got " + text;
    },
    "UINT");

// No flag means NaN; CLI11 would read "nan" into a double.
const CLI::Validator kNotNan(
    [](std::string& text) -> std::string {
      double value = 0.0;
      if (CLI::detail::lexical_cast(text, value) && std::isnan(value)) {
        return "expected a number, got " + text;
      }
      return std::string();
    },
    "NUMBER");

class CliOption : public FlagSet::Option {
 public:
  CliOption(CLI::Option* option, FlagDescription* description)
      : option_(option), description_(description) {}
  Option* required() override {
    if (description_ != nullptr) description_->required = true;
    return Apply(option_->required());
  }
  Option* check_positive() override { return Apply(option_->check(NumberAbove(false))); }
  Option* check_non_negative() override { return Apply(option_->check(NumberAbove(true))); }
  Option* capture_default_str() override { return Apply(option_->capture_default_str()); }
  Option* delimiter(char separator) override { return Apply(option_->delimiter(separator)); }
  CLI::Option* cli() const { return option_; }

 private:
  Option* Apply(CLI::Option*) { return this; }
  CLI::Option* option_;
  FlagDescription* description_;  // in the registry, or nullptr.
};

// Where CliFlags record their declarations (DescribeFlags); a deque keeps pointers stable.
using FlagRegistry = std::deque<FlagDescription>;

// A subcommand's flags, backed by its CLI::App.
class CliFlags : public FlagSet {
 public:
  CliFlags(CLI::App* app, std::string command, FlagRegistry* registry)
      : app_(app), command_(std::move(command)), registry_(registry) {}
  CLI::App* app() const { return app_; }

  Option* add_option(const std::string& name, std::string& value,
                     const std::string& help) override {
    return Add(name, value, help, FlagKind::kText);
  }
  Option* add_option(const std::string& name, std::optional<std::string>& value,
                     const std::string& help) override {
    return Add(name, value, help, FlagKind::kText);
  }
  Option* add_option(const std::string& name, int& value, const std::string& help) override {
    return Add(name, value, help, FlagKind::kInteger);
  }
  Option* add_option(const std::string& name, std::optional<int>& value,
                     const std::string& help) override {
    return Add(name, value, help, FlagKind::kInteger);
  }
  Option* add_option(const std::string& name, std::uint64_t& value,
                     const std::string& help) override {
    Option* option = Add(name, value, help, FlagKind::kUnsigned);
    options_.back()->cli()->check(kWholeNumber);
    return option;
  }
  Option* add_option(const std::string& name, double& value, const std::string& help) override {
    Option* option = Add(name, value, help, FlagKind::kNumber);
    options_.back()->cli()->check(kNotNan);
    return option;
  }
  Option* add_option(const std::string& name, std::optional<double>& value,
                     const std::string& help) override {
    Option* option = Add(name, value, help, FlagKind::kNumber);
    options_.back()->cli()->check(kNotNan);
    return option;
  }
  Option* add_option(const std::string& name, std::vector<std::string>& value,
                     const std::string& help) override {
    return Add(name, value, help, FlagKind::kTextList);
  }
  Option* add_option(const std::string& name, std::optional<std::vector<double>>& value,
                     const std::string& help) override {
    return Add(name, value, help, FlagKind::kNumberList);
  }
  void add_flag(const std::string& name, bool& value, const std::string& help) override {
    app_->add_flag(name, value, help);
    Describe(name, FlagKind::kSwitch);
  }
  FlagSet* add_subcommand(const std::string& name, const std::string& description) override {
    app_->require_subcommand(1);
    return AddChild(name, description);
  }
  FlagSet* add_optional_subcommand(const std::string& name,
                                   const std::string& description) override {
    app_->require_subcommand(0, 1);
    return AddChild(name, description);
  }
  bool parsed() const override { return app_->parsed(); }

 private:
  template <typename T>
  Option* Add(const std::string& name, T& value, const std::string& help, FlagKind kind) {
    options_.push_back(
        std::make_unique<CliOption>(app_->add_option(name, value, help), Describe(name, kind)));
    return options_.back().get();
  }
  FlagDescription* Describe(const std::string& name, FlagKind kind) {
    if (registry_ == nullptr) return nullptr;
    registry_->push_back({.command = command_, .name = name, .kind = kind});
    return &registry_->back();
  }
  FlagSet* AddChild(const std::string& name, const std::string& description) {
    children_.push_back(std::make_unique<CliFlags>(app_->add_subcommand(name, description),
                                                   command_ + " " + name, registry_));
    return children_.back().get();
  }

  CLI::App* app_;
  std::string command_;
  FlagRegistry* registry_;
  std::vector<std::unique_ptr<CliOption>> options_;
  std::vector<std::unique_ptr<CliFlags>> children_;
};

class CliSubcommands : public Subcommands {
 public:
  CliSubcommands(CLI::App& app, FlagRegistry* registry) : app_(app), registry_(registry) {}
  FlagSet* add_subcommand(const std::string& name, const std::string& description) override {
    subcommands_.push_back(
        std::make_unique<CliFlags>(app_.add_subcommand(name, description), name, registry_));
    return subcommands_.back().get();
  }

 private:
  CLI::App& app_;
  FlagRegistry* registry_;
  std::vector<std::unique_ptr<CliFlags>> subcommands_;
};

std::vector<std::unique_ptr<Command>> MakeCommands() {
  std::vector<std::unique_ptr<Command>> commands;
  commands.push_back(MakeValidateCommand());
  commands.push_back(MakeRenderCommand());
  commands.push_back(MakeDatasetCommand());
  commands.push_back(MakeTemplatesCommand());
  commands.push_back(MakeDetectEvalCommand());
  commands.push_back(MakeRunCommand());
  commands.push_back(MakeLocateCommand());
  commands.push_back(MakeFeaturesCommand());
  commands.push_back(MakeSrEvalCommand());
  commands.push_back(MakeMultimodalCommand());
  commands.push_back(MakeStressCommand());
  return commands;
}

}  // namespace

int Run(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"semloc: simulation-backed tests for object-based robot localization"};
  app.set_version_flag("--version", std::string("semloc ") + SEMLOC_VERSION);
  app.require_subcommand(1);

  std::vector<std::unique_ptr<Command>> commands = MakeCommands();
  CliSubcommands declared(app, nullptr);
  std::vector<CLI::App*> subcommands;
  for (const auto& command : commands) {
    subcommands.push_back(static_cast<CliFlags*>(command->Register(declared))->app());
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e, out, err);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e, out, err);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e, out, err);
  } catch (const CLI::ParseError& e) {
    app.exit(e, out, err);
    return kExitBadInput;
  }

  try {
    for (size_t i = 0; i < commands.size(); ++i) {
      if (*subcommands[i]) return commands[i]->Execute(out, err);
    }
  } catch (const InputError& e) {
    err << "semloc: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    err << "semloc: error: " << e.what() << "\n";
    return kExitFailure;
  }
  return kExitBadInput;
}

std::vector<FlagDescription> DescribeFlags() {
  CLI::App app;
  FlagRegistry registry;
  CliSubcommands declared(app, &registry);
  const std::vector<std::unique_ptr<Command>> commands = MakeCommands();
  for (const auto& command : commands) command->Register(declared);
  return {registry.begin(), registry.end()};
}

}  // namespace semloc::cli
