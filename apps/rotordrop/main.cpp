#include <exception>
#include <iostream>

#include "Command.h"
#include "rotordrop/model/ModelReader.h"

namespace rotordrop::app {
std::vector<Command>& registeredCommands() {
  static std::vector<Command> commands;
  return commands;
}
}  // namespace rotordrop::app

namespace {
void printOverview() {
  std::cout << "rotordrop - transient drop of a magnetic-bearing rotor onto its\n"
               "auxiliary bearings (Simbody plugin and an independent formulation)\n\n"
               "usage: rotordrop COMMAND [ARGS...]\n"
               "       rotordrop COMMAND --help   full help of one command\n\ncommands:\n";
  for (const auto& command : rotordrop::app::registeredCommands())
    std::cout << "  " << command.name << std::string(10 - std::min<size_t>(9, command.name.size()), ' ')
              << command.summary << '\n';
  std::cout << "\nAll quantities are SI (m, s, kg, N, rad) unless a unit is stated.\n";
}
}  // namespace

int main(int argc, char** argv) {
  using namespace rotordrop::app;
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    printOverview();
    return args.empty() ? 2 : 0;
  }
  for (const auto& command : registeredCommands()) {
    if (command.name != args[0]) continue;
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    for (const auto& arg : rest)
      if (arg == "--help" || arg == "-h") {
        std::cout << command.help;
        return 0;
      }
    try {
      return command.run(rest);
    } catch (const UsageError& error) {
      std::cerr << "rotordrop " << command.name << ": " << error.what()
                << "\n(see 'rotordrop " << command.name << " --help')\n";
      return 2;
    } catch (const rotordrop::ModelError& error) {
      std::cerr << error.what() << '\n';
      return 1;
    } catch (const std::exception& error) {
      std::cerr << "rotordrop " << command.name << ": error: " << error.what() << '\n';
      return 1;
    }
  }
  std::cerr << "rotordrop: unknown command '" << args[0] << "'\n";
  printOverview();
  return 2;
}
