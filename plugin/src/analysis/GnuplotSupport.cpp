#include "rotordrop/analysis/GnuplotSupport.h"

#include <sys/stat.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace rotordrop {
namespace {

bool isControl(char c) {
  const auto byte = static_cast<unsigned char>(c);
  return byte < 0x20 || byte == 0x7f;
}

bool endsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

std::string lastLines(const std::string& path, int count) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  std::string out;
  for (std::size_t i = lines.size() > static_cast<std::size_t>(count) ? lines.size() - count : 0;
       i < lines.size(); ++i)
    out += "\n  " + lines[i];
  return out;
}

int runInDirectory(const std::string& program, const std::vector<std::string>& arguments,
                   const std::string& dir, const std::string& log_path) {
  std::vector<char*> argv{const_cast<char*>(program.c_str())};
  for (const auto& argument : arguments) argv.push_back(const_cast<char*>(argument.c_str()));
  argv.push_back(nullptr);
  const pid_t child = ::fork();
  if (child < 0) return -1;
  if (child == 0) {
    const int log = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW, 0644);
    if (log >= 0) {
      ::dup2(log, STDOUT_FILENO);
      ::dup2(log, STDERR_FILENO);
      ::close(log);
    }
    // No terminal input: ffmpeg, for one, reads keys from it otherwise.
    const int nothing = ::open("/dev/null", O_RDONLY);
    if (nothing >= 0) ::dup2(nothing, STDIN_FILENO);
    if (::chdir(dir.c_str()) != 0) ::_exit(126);
    ::execv(program.c_str(), argv.data());
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(child, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string readBinaryFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream content;
  content << in.rdbuf();
  return content.str();
}

std::string gnuplotString(const std::string& text) {
  std::string out = "'";
  for (const char c : text) {
    if (isControl(c)) out += ' ';
    else if (c == '\'') out += "''";
    else out += c;
  }
  return out + "'";
}

std::string gnuplotLines(const std::vector<std::string>& lines) {
  std::string out;
  for (std::size_t i = 0; i < lines.size(); ++i)
    out += (i ? " . \"\\n\" . " : "") + gnuplotString(lines[i]);
  return out;
}

std::string printableText(const std::string& text) {
  std::string out = text;
  std::replace_if(out.begin(), out.end(), isControl, ' ');
  return out;
}

std::string joinPath(const std::string& dir, const std::string& name) {
  if (dir.empty()) return name;
  return dir.back() == '/' ? dir + name : dir + "/" + name;
}

bool isRegularFile(const std::string& path) {
  struct stat status {};
  return ::stat(path.c_str(), &status) == 0 && S_ISREG(status.st_mode);
}

bool isDirectory(const std::string& path) {
  struct stat status {};
  return ::stat(path.c_str(), &status) == 0 && S_ISDIR(status.st_mode);
}

std::string findExecutableOnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path) return "";
  std::stringstream entries(path);
  std::string dir;
  while (std::getline(entries, dir, ':')) {
    const std::string candidate = joinPath(dir.empty() ? "." : dir, program);
    if (isRegularFile(candidate) && ::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

std::string figureDefect(const std::string& path) {
  if (!isRegularFile(path)) return "it was not written";
  const std::string content = readBinaryFile(path);
  if (content.empty()) return "it is empty";
  if (endsWith(path, ".svg")) {
    const auto end = content.find_last_not_of(" \t\r\n");
    if (content.find("<svg") == std::string::npos || end == std::string::npos || end < 5 ||
        content.compare(end - 5, 6, "</svg>") != 0)
      return "it does not end with </svg>";
    return "";
  }
  if (endsWith(path, ".pdf")) {
    if (content.compare(0, 5, "%PDF-") != 0) return "it is not a PDF file";
    const auto end = content.find_last_not_of(" \t\r\n");
    if (end == std::string::npos || end < 4 || content.compare(end - 4, 5, "%%EOF") != 0)
      return "it is cut off (no %%EOF at its end)";
    return "";
  }
  static const std::string signature("\x89PNG\r\n\x1a\n", 8);
  // The IEND chunk closes every PNG: length 0, "IEND", its CRC.
  static const std::string iend("\0\0\0\0IEND\xae\x42\x60\x82", 12);
  if (content.compare(0, signature.size(), signature) != 0) return "it is not a PNG file";
  if (content.size() < signature.size() + iend.size() ||
      content.compare(content.size() - iend.size(), iend.size(), iend) != 0)
    return "it is cut off (no IEND chunk at its end)";
  return "";
}

void runGnuplot(const std::string& dir, const std::string& script_name,
                const std::string& log_name, const std::vector<std::string>& figures) {
  const std::string gnuplot = findExecutableOnPath("gnuplot");
  if (gnuplot.empty())
    throw FigureError("gnuplot was not found on PATH; install it (Debian: apt install "
                      "gnuplot-nox) and run 'gnuplot " + script_name + "' in " + dir +
                      " (script and data are already written there)");
  const std::string log = joinPath(dir, log_name);
  const int status = runInDirectory(gnuplot, {script_name}, dir, log);
  if (status != 0)
    throw FigureError("gnuplot failed (exit status " + std::to_string(status) + ") on " +
                      joinPath(dir, script_name) + "; its last words (" + log +
                      "):" + lastLines(log, 8));
  for (const auto& figure : figures) {
    const std::string defect = figureDefect(figure);
    if (!defect.empty())
      throw FigureError("gnuplot did not write " + figure + " completely: " + defect +
                        " (is the disk full?); see " + log + lastLines(log, 8));
  }
}

const char* const kFigureFormats = "png svg pdf";

std::string gnuplotTerminals(const std::string& base_name, int width_px, int height_px,
                             int font_pt) {
  const std::string size = std::to_string(width_px) + "," + std::to_string(height_px);
  const std::string font = "font \"Sans," + std::to_string(font_pt) + "\"";
  const std::string base = gnuplotString(base_name);
  std::ostringstream out;
  out << "  if (format eq \"png\") {\n"
         "    set terminal pngcairo noenhanced size " << size << " " << font << "\n"
         "    set output " << base << " . \".png\"\n"
         "  } else {\n"
         "    if (format eq \"svg\") {\n"
         "      set terminal svg noenhanced size " << size << " dynamic " << font
      << " background \"white\"\n"
         "      set output " << base << " . \".svg\"\n"
         "    } else {\n"
         "      set terminal pdfcairo noenhanced size " << width_px / 72.0 << "in,"
      << height_px / 72.0 << "in " << font << "\n"
         "      set output " << base << " . \".pdf\"\n"
         "    }\n"
         "  }\n";
  return out.str();
}

std::string OrbitAxes::polarTheta() const {
  // Where +x points on the page, and whether turning from +x to +y is
  // counterclockwise there.
  if (vertical_is_x) return reverse_vertical ? "bottom ccw" : "top clockwise";
  return reverse_vertical ? "right clockwise" : "right ccw";
}

OrbitAxes orbitAxes(double gravity_x_m_s2, double gravity_y_m_s2) {
  const double gx = gravity_x_m_s2, gy = gravity_y_m_s2;
  if (gx == 0 && gy == 0) return {false, false};
  OrbitAxes axes;
  axes.vertical_is_x = std::abs(gx) >= std::abs(gy);
  axes.reverse_vertical = (axes.vertical_is_x ? gx : gy) > 0;
  return axes;
}

double niceStep(double extent) {
  const double raw = extent / 2;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  // The smallest round step of at least half the extent, unless it exceeds
  // the whole extent (5 x 100 on an extent of 427 would leave the panel one
  // tic, at 0): then the round step below it.
  double below = decade;
  for (const double factor : {1.0, 2.0, 5.0, 10.0}) {
    const double step = factor * decade;
    if (step >= raw) return step <= extent ? step : below;
    below = step;
  }
  return 10 * decade;
}

}  // namespace rotordrop
