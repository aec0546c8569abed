#pragma once
// Subcommands of the rotordrop executable register themselves here.

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace rotordrop::app {

struct Command {
  std::string name;     // e.g. "run"
  std::string summary;  // one line for the command list
  std::string help;     // full text printed by "rotordrop NAME --help"
  /// Receives the arguments after the command name; returns the exit code.
  std::function<int(const std::vector<std::string>&)> run;
};

std::vector<Command>& registeredCommands();

/// Define one at namespace scope in a command's .cpp file.
struct CommandRegistration {
  explicit CommandRegistration(Command command) {
    registeredCommands().push_back(std::move(command));
  }
};

/// Thrown for bad command-line usage; main prints it with a pointer to --help.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace rotordrop::app
