#pragma once
// What every gnuplot figure of rotordrop shares (GnuplotFigures.h,
// ModalFigures.h, TouchdownFigure.h): quoting text from models into scripts,
// running gnuplot in the results folder, checking that the figures it wrote
// are whole, and the shared style (terminals, orbit axes, tic spacing).

#include <stdexcept>
#include <string>
#include <vector>

namespace rotordrop {

/// A figure could not be drawn; what() says why and what to do.
class FigureError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Text from a model or a results file (which anyone may have sent) as a
/// gnuplot string literal: single-quoted, because gnuplot runs `...` as a
/// shell command inside double quotes but substitutes nothing inside single
/// quotes, where only '' (one quote) is special. Control characters become
/// spaces: a newline would end the command and start a new one from the
/// text. rotordrop's terminals are noenhanced, so {}^_@& are drawn as they are.
std::string gnuplotString(const std::string& text);

/// Lines of user text as one gnuplot string expression with line breaks.
std::string gnuplotLines(const std::vector<std::string>& lines);

/// User text for a comment line of a data file (a newline would turn the
/// rest into a data row) and for messages (no terminal control sequences):
/// control characters become spaces.
std::string printableText(const std::string& text);

/// dir/name ("name" alone for an empty dir).
std::string joinPath(const std::string& dir, const std::string& name);

bool isRegularFile(const std::string& path);
bool isDirectory(const std::string& path);

/// Full path of an executable found on PATH, or "" if there is none.
std::string findExecutableOnPath(const std::string& program);

/// Runs program with arguments in directory dir, stdout and stderr to
/// log_path, stdin from /dev/null; the exit status, -1 if it could not be
/// started or was killed. What the figure writers run gnuplot and ffmpeg with.
int runInDirectory(const std::string& program, const std::vector<std::string>& arguments,
                   const std::string& dir, const std::string& log_path);
/// The last count lines of a text file, each on a new line indented by two
/// spaces: the tail of a log quoted in an error message.
std::string lastLines(const std::string& path, int count);
/// The whole file as bytes ("" if it cannot be read).
std::string readBinaryFile(const std::string& path);

/// Why a figure file gnuplot wrote is not a whole figure, or "" if it is: a
/// PNG must start with the PNG signature and end with the IEND chunk, an SVG
/// must end with </svg>, a PDF must start with %PDF- and end with %%EOF. gnuplot exits with 0 even when the disk fills up
/// under it, leaving an empty or cut-off file, so the files are looked at.
std::string figureDefect(const std::string& path);

/// Runs `gnuplot script_name` in dir (its output to dir/log_name), then
/// checks each of figures (paths; .png, .svg or .pdf, see figureDefect). Throws
/// FigureError if gnuplot is not on PATH (the script is then left for the
/// user to run: the message says how), if it fails (with its last words),
/// or if a figure is not whole.
void runGnuplot(const std::string& dir, const std::string& script_name,
                const std::string& log_name, const std::vector<std::string>& figures);

/// The formats every rotordrop figure is written in, as the scripts' default
/// "formats" list: "png svg pdf".
extern const char* const kFigureFormats;

/// The lines (two-space indented, inside a `do for [format in formats]`
/// loop) that pick the terminal for `format` and open base_name.png, .svg or
/// .pdf: pngcairo and svg at width_px x height_px, pdfcairo at the same size
/// in points (72 per inch) so that the PDF is laid out like the PNG; Sans at
/// font_pt, noenhanced (see gnuplotString).
std::string gnuplotTerminals(const std::string& base_name, int width_px, int height_px,
                             int font_pt = 10);

/// How orbits are drawn: gravity pointing down the page. The coordinate along
/// gravity is the vertical axis, reversed when gravity is positive; without
/// gravity x is to the right and y up.
struct OrbitAxes {
  bool vertical_is_x = true;
  bool reverse_vertical = true;
  /// gnuplot's `set theta` for a polar plot in the same orientation (angle 0
  /// along +x, growing towards +y), e.g. "bottom ccw" for gravity along +x.
  std::string polarTheta() const;
};
OrbitAxes orbitAxes(double gravity_x_m_s2, double gravity_y_m_s2);

/// A round tic spacing (1, 2 or 5 times a power of ten) giving one or two
/// tics on each side of zero on an axis from -extent to extent (never more
/// than the extent, never less than a fifth of it), so that small square
/// panels do not crowd their labels.
double niceStep(double extent);

}  // namespace rotordrop
