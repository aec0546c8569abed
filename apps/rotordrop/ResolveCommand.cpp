// rotordrop resolve: a model exactly as the engines see it, written back as
// one XML file (ModelWriter.h): includes and sets applied, every default
// written, SI units.

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "Command.h"
#include "rotordrop/model/ModelReader.h"
#include "rotordrop/model/ModelWriter.h"

namespace rotordrop::app {
namespace fs = std::filesystem;

namespace {

const char* const kDescription = R"(
The model exactly as the engines see it, includes and sets applied, every
default written. Reads MODEL.xml as 'rotordrop run' would - its <include>s
and <set>s applied, then every --set, and every check of the reader passed -
and writes the model as one model file: no <include> or
<set>, every attribute written, defaults included, each number in SI with its
SI unit (e.g. clearance="0.0002 m", spin="1256.6370614359173 rad/s"). Use it
to see what a case with includes and overrides really runs, to diff two
cases, or to freeze a model before editing it by hand. Reading the written
file gives the same model again
(docs/model-format.md, "Writing a model back").

What is written in another form than it was given:
  * a flexible rotor: its materials (shear_modulus, also when poisson_ratio
    was given), the rotor with its mesh controls, its sections in axial order
    and its disks by mass and inertias (also when given by their geometry);
    the elements on it by rotor= and position= (the position of their mesh
    node). The mesh and its node stations are derived again by the reader.
  * a drag_radius taken from a ring contact is written as that radius;
    a ring contact's exponent is always written.
  * the title is the resolved one (a case's own, else its base's).
Without -o the file goes to stdout; nothing else is printed there.
)";

const char* const kExamples = R"(
examples:
  rotordrop resolve models/cases/B_journal_lost_Kb1e7_Cb200.xml
  rotordrop resolve models/paper_rig.xml --set aux1.stiffness=5e7 -o resolved.xml
  diff <(rotordrop resolve models/cases/B_journal_lost_Kb1e7_Cb200.xml) \
       <(rotordrop resolve models/cases/C_journal_lost_Kb1e7_Cb1000.xml))";

struct Options {
  std::string model_path;
  std::vector<ParameterOverride> overrides;
  std::string out_path;
};

/// Writes through a temporary file beside the target and renames it, so
/// that an interrupted write never leaves half a model under the name.
void writeFileAtomically(const fs::path& target, const std::string& text) {
  const fs::path temporary = target.string() + ".partial";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out)
      throw std::runtime_error("cannot create '" + temporary.string() +
                               "': its folder does not exist or is not writable");
    out << text;
    out.close();
    if (!out) throw std::runtime_error("cannot write '" + temporary.string() + "'");
  }
  std::error_code error;
  fs::rename(temporary, target, error);
  if (error) {
    fs::remove(temporary, error);
    throw std::runtime_error("cannot write '" + target.string() + "'");
  }
}

int runResolve(const Options& options) {
  const ModelDescription model = readModelFile(options.model_path, options.overrides);
  const std::string xml = modelXml(model);
  if (options.out_path.empty() || options.out_path == "-") {
    std::cout << xml << std::flush;
    return std::cout ? kExitSuccess : kExitFailure;
  }
  if (fs::is_directory(options.out_path))
    throw UsageError("-o '" + options.out_path + "' is a directory; expected the path of the file to write");
  writeFileAtomically(options.out_path, xml);
  std::cerr << "resolved model: " << options.out_path << "\n";
  return kExitSuccess;
}

std::function<int()> setupResolve(CLI::App& app) {
  auto options = std::make_shared<Options>();
  app.description(kDescription);
  app.footer(std::string(kExitCodeHelp) +
             "\nin resolve, 1 is: the model is invalid (the message says file:line and\n"
             "what was expected) or the output file cannot be written.\n" + kExamples);
  app.add_option("MODEL.xml", options->model_path, "the model file (docs/model-format.md)")
      ->required()
      ->type_name("");
  app.add_option_function<std::string>(
         "--set",
         [options](const std::string& text) { options->overrides.push_back(parseOverrideArgument(text)); },
         "override a model value before writing, e.g.\n"
         "--set aux1.stiffness=5e7 (as for 'rotordrop run').\n"
         "Repeatable; a later value wins.")
      ->type_name("PATH=VALUE")
      ->trigger_on_parse();
  app.add_option("-o,--out", options->out_path,
                 "write the model to FILE (replaced if it exists)\n"
                 "instead of stdout")
      ->type_name("FILE");
  return [options] { return runResolve(*options); };
}

const CommandRegistration registration{
    {"resolve", "write a model as the engines see it: includes, sets, every default",
     setupResolve}};

}  // namespace
}  // namespace rotordrop::app
