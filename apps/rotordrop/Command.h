#pragma once
// Subcommands of the rotordrop executable register themselves here; main.cpp
// gives each a CLI11 subcommand, parses, and maps failures to exit codes.

#include <CLI/CLI.hpp>

#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "rotordrop/model/ModelReader.h"

namespace rotordrop::app {

/// Exit status of every command. Scripts rely on these: keep them stable and
/// keep kExitCodeHelp in step.
enum ExitCode : int {
  kExitSuccess = 0,
  /// The model is invalid, a run failed, or (--strict) a result is outside
  /// the model's validity range.
  kExitFailure = 1,
  kExitUsage = 2,          // the command line is malformed
  kExitDisagree = 3,       // compare: the engines disagree beyond a tolerance
  kExitFiguresFailed = 4,  // run --plot: results written, figures not drawn
};

/// The exit-status table every command's --help ends with.
extern const char* const kExitCodeHelp;

struct Command {
  std::string name;     // e.g. "run"
  std::string summary;  // one line for the command list
  /// Declares the command's description, options and footer on its
  /// subcommand; returns what runs the command once the line is parsed.
  std::function<std::function<int()>(CLI::App&)> setup;
};

std::vector<Command>& registeredCommands();

/// Define one at namespace scope in a command's .cpp file.
struct CommandRegistration {
  explicit CommandRegistration(Command command) {
    registeredCommands().push_back(std::move(command));
  }
};

/// Thrown for bad command-line usage; main prints it with a pointer to --help
/// and exits with kExitUsage.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// "PATH=VALUE" of a --set option. Malformed syntax (no '=', a path that is
/// not element.attribute, an empty value) is a UsageError; whether the model
/// has that element and accepts the value is for the model reader to say.
ParameterOverride parseOverrideArgument(const std::string& text);

/// A CLI11 check: the option's value is a finite number greater than 0.
CLI::Validator positiveNumber();

/// "rotordrop 0.1.0 (git db0211f)": what --version prints.
std::string versionLine();

/// Usage line first, then the description, the options and the footer: the
/// order the hand-written help had and readers expect.
/// A command's long description (set with App::description by its setup) is
/// moved here by main, so that the command list shows the one-line summary.
class HelpFormatter : public CLI::Formatter {
 public:
  void setIntroduction(const CLI::App* app, std::string text) { introductions_[app] = std::move(text); }
  std::string make_help(const CLI::App* app, std::string name, CLI::AppFormatMode mode) const override;
  /// "usage: rotordrop run MODEL.xml [options]": the arguments before the options.
  std::string make_usage(const CLI::App* app, std::string name) const override;

 private:
  std::map<const CLI::App*, std::string> introductions_;
};

}  // namespace rotordrop::app
