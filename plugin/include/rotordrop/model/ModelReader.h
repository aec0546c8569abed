#pragma once
// Reading a model from XML into a validated ModelDescription.

#include <stdexcept>
#include <string>
#include <vector>

#include "rotordrop/model/ModelDescription.h"

namespace rotordrop {

/// An error in a model's input, located at file:line. what() is
/// "file:line: what is wrong and what was expected".
class ModelError : public std::runtime_error {
 public:
  ModelError(std::string file, int line, const std::string& message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  /// The message without the "file:line: " prefix.
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  std::string message_;
};

/// One "--set path=value" override: path is "element_name.attribute" (e.g.
/// "aux1.stiffness") or "simulation.attribute"; value is text as in the XML,
/// with an optional unit suffix.
struct ParameterOverride {
  std::string path;
  std::string value;
};

/// A "--set" text that is not of the form element.attribute=value (no '=',
/// an empty path or value, a path without '.'): a command-line usage error,
/// found without looking at any model. An override of the right form that
/// the model rejects (unknown element or attribute, bad value) is a
/// ModelError located at "command line" instead.
class OverrideSyntaxError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Parses "path=value", trimming both; throws OverrideSyntaxError.
ParameterOverride parseParameterOverride(const std::string& text);

/// Reads, resolves includes of, applies overrides to, and validates a model.
/// Throws ModelError on any problem; never returns a partial model. The model
/// file and every included file must be regular files of at most
/// kMaxModelFileBytes (ModelSchema.h): devices, FIFOs and directories are
/// refused before they are opened.
ModelDescription readModelFile(const std::string& path,
                               const std::vector<ParameterOverride>& overrides = {});
/// The same for XML text of at most kMaxModelFileBytes; source_name stands
/// for the file in messages and relative includes resolve against the
/// working directory.
ModelDescription readModelString(const std::string& xml, const std::string& source_name,
                                 const std::vector<ParameterOverride>& overrides = {});

}  // namespace rotordrop
