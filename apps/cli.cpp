#include "apps/cli.h"

#include <CLI/CLI.hpp>
#include <vector>

#include "apps/command.h"
#include "core/error.h"

namespace semloc::cli {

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
  std::vector<CLI::App*> subcommands;
  for (const auto& command : commands) subcommands.push_back(command->Register(app));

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
