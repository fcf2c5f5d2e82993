#include "apps/cli.h"

#include <CLI/CLI.hpp>
#include <algorithm>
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

// Digits only: CLI11 reads "-1" into an unsigned value as 2^64 - 1.
const CLI::Validator kWholeNumber(
    [](std::string& text) -> std::string {
      const bool digits = !text.empty() && std::all_of(text.begin(), text.end(),
                                                       [](char c) { return c >= '0' && c <= '9'; });
      return digits ? std::string() : "expected a whole number >= 0, got " + text;
    },
    "UINT");

class CliOption : public FlagSet::Option {
 public:
  explicit CliOption(CLI::Option* option) : option_(option) {}
  Option* required() override { return Apply(option_->required()); }
  Option* check_positive() override { return Apply(option_->check(NumberAbove(false))); }
  Option* check_non_negative() override { return Apply(option_->check(NumberAbove(true))); }
  Option* capture_default_str() override { return Apply(option_->capture_default_str()); }
  Option* delimiter(char separator) override { return Apply(option_->delimiter(separator)); }
  CLI::Option* cli() const { return option_; }

 private:
  Option* Apply(CLI::Option*) { return this; }
  CLI::Option* option_;
};

// A subcommand's flags, backed by its CLI::App.
class CliFlags : public FlagSet {
 public:
  explicit CliFlags(CLI::App* app) : app_(app) {}
  CLI::App* app() const { return app_; }

  Option* add_option(const std::string& name, std::string& value,
                     const std::string& help) override {
    return Add(name, value, help);
  }
  Option* add_option(const std::string& name, std::optional<std::string>& value,
                     const std::string& help) override {
    return Add(name, value, help);
  }
  Option* add_option(const std::string& name, int& value, const std::string& help) override {
    return Add(name, value, help);
  }
  Option* add_option(const std::string& name, std::optional<int>& value,
                     const std::string& help) override {
    return Add(name, value, help);
  }
  Option* add_option(const std::string& name, std::uint64_t& value,
                     const std::string& help) override {
    Option* option = Add(name, value, help);
    options_.back()->cli()->check(kWholeNumber);
    return option;
  }
  Option* add_option(const std::string& name, double& value, const std::string& help) override {
    return Add(name, value, help);
  }
  Option* add_option(const std::string& name, std::optional<double>& value,
                     const std::string& help) override {
    return Add(name, value, help);
  }
  Option* add_option(const std::string& name, std::vector<std::string>& value,
                     const std::string& help) override {
    return Add(name, value, help);
  }
  Option* add_option(const std::string& name, std::optional<std::vector<double>>& value,
                     const std::string& help) override {
    return Add(name, value, help);
  }
  void add_flag(const std::string& name, bool& value, const std::string& help) override {
    app_->add_flag(name, value, help);
  }
  FlagSet* add_subcommand(const std::string& name, const std::string& description) override {
    app_->require_subcommand(1);
    children_.push_back(std::make_unique<CliFlags>(app_->add_subcommand(name, description)));
    return children_.back().get();
  }
  FlagSet* add_optional_subcommand(const std::string& name,
                                   const std::string& description) override {
    app_->require_subcommand(0, 1);
    children_.push_back(std::make_unique<CliFlags>(app_->add_subcommand(name, description)));
    return children_.back().get();
  }
  bool parsed() const override { return app_->parsed(); }

 private:
  template <typename T>
  Option* Add(const std::string& name, T& value, const std::string& help) {
    options_.push_back(std::make_unique<CliOption>(app_->add_option(name, value, help)));
    return options_.back().get();
  }

  CLI::App* app_;
  std::vector<std::unique_ptr<CliOption>> options_;
  std::vector<std::unique_ptr<CliFlags>> children_;
};

class CliSubcommands : public Subcommands {
 public:
  explicit CliSubcommands(CLI::App& app) : app_(app) {}
  FlagSet* add_subcommand(const std::string& name, const std::string& description) override {
    subcommands_.push_back(std::make_unique<CliFlags>(app_.add_subcommand(name, description)));
    return subcommands_.back().get();
  }

 private:
  CLI::App& app_;
  std::vector<std::unique_ptr<CliFlags>> subcommands_;
};

}  // namespace

int Run(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"semloc: simulation-backed tests for object-based robot localization"};
  app.set_version_flag("--version", std::string("semloc ") + SEMLOC_VERSION);
  app.require_subcommand(1);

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
  CliSubcommands declared(app);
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

}  // namespace semloc::cli
