#include <exception>
#include <iostream>
#include <memory>

#include "Command.h"
#include "FailureHints.h"
#include "rotordrop/model/ModelReader.h"

namespace {

using namespace rotordrop::app;

const char* const kOverview =
    "rotordrop - transient drop of a magnetic-bearing rotor onto its\n"
    "auxiliary bearings (Simbody plugin and an independent formulation)\n\n"
    "  rotordrop COMMAND --help   full help of one command\n"
    "All quantities are SI (m, s, kg, N, rad) unless a unit is stated.";

void configure(CLI::App& app) {
  app.set_version_flag("--version", versionLine(), "print the version and git revision and exit");
  app.set_help_flag("-h,--help", "print this help and exit");
}

void reportUsageError(const CLI::App* command, const std::string& message) {
  const std::string name = command ? "rotordrop " + command->get_name() : "rotordrop";
  std::cerr << name << ": " << message << "\n(see '" << name << " --help')\n";
}

const CLI::App* parsedCommand(const CLI::App& app) {
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    if (sub->parsed()) return sub;
  return nullptr;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app(kOverview, "rotordrop");
  auto formatter = std::make_shared<HelpFormatter>();
  formatter->column_width(26);
  app.formatter(formatter);
  configure(app);
  app.footer(kExitCodeHelp);
  app.require_subcommand(1);

  std::vector<std::pair<CLI::App*, std::function<int()>>> commands;
  for (const auto& command : registeredCommands()) {
    CLI::App* sub = app.add_subcommand(command.name, command.summary);
    configure(*sub);
    commands.emplace_back(sub, command.setup(*sub));
    formatter->setIntroduction(sub, sub->get_description());
    sub->description(command.summary);
  }

  if (argc < 2) {
    std::cerr << app.help();
    return kExitUsage;
  }
  if (std::string(argv[1]) == "help") {  // as earlier versions accepted
    std::cout << app.help();
    return kExitSuccess;
  }
  const auto known = [&](const std::string& name) {
    for (const auto& command : commands)
      if (command.first->check_name(name)) return true;
    return false;
  };
  if (argv[1][0] != '-' && !known(argv[1])) {
    // CLI11 would only say that a command is required.
    reportUsageError(nullptr, std::string("unknown command '") + argv[1] + "'");
    return kExitUsage;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    reportUsageError(parsedCommand(app), e.what());
    return kExitUsage;
  } catch (const UsageError& e) {  // thrown by option callbacks while parsing
    reportUsageError(parsedCommand(app), e.what());
    return kExitUsage;
  }

  for (const auto& [sub, run] : commands) {
    if (!sub->parsed()) continue;
    const std::string name = "rotordrop " + sub->get_name();
    try {
      return run();
    } catch (const UsageError& error) {
      reportUsageError(sub, error.what());
      return kExitUsage;
    } catch (const rotordrop::ModelError& error) {
      std::cerr << error.what() << '\n';
      return kExitFailure;
    } catch (const std::exception& error) {
      // The original message first: it is what a search or a bug report needs.
      std::cerr << name << ": error: " << failureMessage(error) << '\n' << failureHint(error);
      return kExitFailure;
    }
  }
  return kExitUsage;  // unreachable: require_subcommand(1)
}
