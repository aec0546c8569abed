#include "rotordrop/trajectory/Trajectory.h"

#include <sys/stat.h>

#include <algorithm>
#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <istream>
#include <ostream>
#include <sstream>
#include <stdexcept>

#ifndef ROTORDROP_PROJECT_VERSION
#error "ROTORDROP_PROJECT_VERSION must be defined by the build (project(VERSION) in CMakeLists.txt)"
#endif

namespace rotordrop {
namespace {

constexpr const char* kBodyColumns[][2] = {
    {"x", "m"}, {"y", "m"}, {"spin", "rad/s"}};
constexpr const char* kContactColumns[][2] = {{"penetration", "m"},
                                              {"normal_force", "N"},
                                              {"friction_force", "N"},
                                              {"slip_velocity", "m/s"}};

std::vector<std::string> headerNames(const Trajectory& trajectory) {
  std::vector<std::string> names{"t [s]"};
  auto add = [&](const std::vector<std::string>& owners, const auto& columns) {
    for (const auto& owner : owners)
      for (const auto& column : columns)
        names.push_back(owner + "." + column[0] + " [" + column[1] + "]");
  };
  add(trajectory.station_names, kBodyColumns);
  add(trajectory.race_names, kBodyColumns);
  add(trajectory.contact_names, kContactColumns);
  for (const auto& channel : trajectory.channels)
    names.push_back(channel.column() + " [" + channel.unit + "]");
  return names;
}

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream stream(line);
  std::string cell;
  while (std::getline(stream, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

// "M1.x [m]" -> owner "M1", quantity "x".
void splitHeader(const std::string& header, std::string& owner,
                 std::string& quantity) {
  const auto unit_start = header.find(" [");
  const std::string name = header.substr(0, unit_start);
  const auto dot = name.rfind('.');
  owner = dot == std::string::npos ? "" : name.substr(0, dot);
  quantity = dot == std::string::npos ? name : name.substr(dot + 1);
}

// Whether headers[column...] is the block "owner.q0 [..], owner.q1 [..], ..."
// of the quantities given (a body's or a contact's columns).
template <std::size_t N>
bool isBlock(const std::vector<std::string>& headers, std::size_t column,
             const char* const (&quantities)[N][2]) {
  if (column + N > headers.size()) return false;
  std::string first_owner, owner, quantity;
  for (std::size_t i = 0; i < N; ++i) {
    splitHeader(headers[column + i], owner, quantity);
    if (i == 0) first_owner = owner;
    if (owner.empty() || owner != first_owner || quantity != quantities[i][0]) return false;
  }
  return true;
}

// "AMB1.force_x [N]" -> {"AMB1", "force_x", "N"}; false unless the header has
// that shape (a non-empty owner, quantity and unit).
bool parseChannelHeader(const std::string& header, OutputChannel& channel) {
  const auto unit_start = header.find(" [");
  if (unit_start == std::string::npos || header.size() < unit_start + 4 || header.back() != ']')
    return false;
  const std::string name = header.substr(0, unit_start);
  const auto dot = name.rfind('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == name.size()) return false;
  channel.owner = name.substr(0, dot);
  channel.quantity = name.substr(dot + 1);
  channel.unit = header.substr(unit_start + 2, header.size() - unit_start - 3);
  return channel.unit.find_first_of("[]") == std::string::npos &&
         channel.quantity.find(' ') == std::string::npos;
}

constexpr const char* kCommentStart = "# rotordrop trajectory";

// A run id may hold anything; in the comment line it must not contain the
// separators (space, '=') nor end the line, so everything outside a safe
// set is written as %XX.
std::string percentEncode(const std::string& text) {
  static const std::string safe =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_.:+";
  std::string out;
  for (const char c : text) {
    if (safe.find(c) != std::string::npos) {
      out += c;
    } else {
      char buffer[4];
      std::snprintf(buffer, sizeof buffer, "%%%02X", static_cast<unsigned char>(c));
      out += buffer;
    }
  }
  return out;
}

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::string percentDecode(const std::string& text, const std::string& where) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '%') {
      out += text[i];
      continue;
    }
    const int high = i + 2 < text.size() ? hexDigit(text[i + 1]) : -1;
    const int low = i + 2 < text.size() ? hexDigit(text[i + 2]) : -1;
    if (high < 0 || low < 0) throw std::runtime_error(where + ": bad %XX escape in the run id");
    out += static_cast<char>(high * 16 + low);
    i += 2;
  }
  return out;
}

// "# rotordrop trajectory run_id=ID version=V": the run id, "" if absent.
std::string runIdOfComment(const std::string& line, const std::string& where) {
  std::stringstream words(line.substr(std::string(kCommentStart).size()));
  std::string run_id;
  for (std::string word; words >> word;)
    if (word.rfind("run_id=", 0) == 0) run_id = percentDecode(word.substr(7), where);
  return run_id;
}

// A cell as a finite number, or why not. strtod rather than std::stod: stod
// throws on subnormal values, which are valid (tiny forces and gaps).
bool parseFinite(const std::string& cell, double& value, bool& finite) {
  const char* begin = cell.c_str();
  char* end = nullptr;
  errno = 0;
  value = std::strtod(begin, &end);
  if (end == begin || static_cast<std::size_t>(end - begin) != cell.size()) return false;
  finite = std::isfinite(value);
  return true;
}

}  // namespace

std::string rotordropVersion() { return ROTORDROP_PROJECT_VERSION; }

int Trajectory::channelIndex(const std::string& column) const {
  for (std::size_t i = 0; i < channels.size(); ++i)
    if (channels[i].column() == column) return static_cast<int>(i);
  return -1;
}

void requireRegularFile(const std::string& path, std::uintmax_t max_bytes) {
  struct stat status {};
  if (::stat(path.c_str(), &status) != 0)
    throw std::runtime_error(path + ": cannot open (" + std::strerror(errno) + ")");
  if (!S_ISREG(status.st_mode))
    throw std::runtime_error(path + ": not a regular file (a directory, FIFO or device is "
                             "not a results file)");
  if (static_cast<std::uintmax_t>(status.st_size) > max_bytes)
    throw std::runtime_error(path + ": " + std::to_string(status.st_size) +
                             " bytes, more than the " + std::to_string(max_bytes) +
                             " bytes this reader accepts");
}

Trajectory readTrajectoryCsvFile(const std::string& path,
                                 const std::vector<std::string>& race_names) {
  requireRegularFile(path, kMaxTrajectoryCsvBytes);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  return readTrajectoryCsv(in, path, race_names);
}

namespace {

/// A row of trajectory.csv, each number as printf's "%.<digits>g" writes it
/// (std::to_chars with a precision is specified so, and the stream's
/// precision-only format is that too), without a stream's per-value work: the
/// stream took about a tenth of a paper case's whole `rotordrop run`.
class CsvRow {
 public:
  void clear() { text_.clear(); }
  void number(double value, int digits) {
    char digits_text[40];
    const auto written = std::to_chars(digits_text, digits_text + sizeof digits_text, value,
                                       std::chars_format::general, digits);
    text_.append(digits_text, written.ptr);
  }
  void next(double value) {
    text_ += ',';
    number(value, kValueDigits);
  }
  const std::string& text() const { return text_; }

  // Times get more digits than the values: the last two samples may be
  // closer than 12 digits resolve, and the reader insists that t increases.
  static constexpr int kTimeDigits = 15;
  static constexpr int kValueDigits = 12;

 private:
  std::string text_;
};

}  // namespace

void writeTrajectoryCsv(const Trajectory& trajectory, std::ostream& out) {
  if (!trajectory.statistics.run_id.empty())
    out << kCommentStart << " run_id=" << percentEncode(trajectory.statistics.run_id)
        << " version=" << percentEncode(rotordropVersion()) << '\n';
  const auto names = headerNames(trajectory);
  for (std::size_t i = 0; i < names.size(); ++i)
    out << (i ? "," : "") << names[i];
  out << '\n';
  CsvRow row;
  for (const auto& sample : trajectory.samples) {
    row.clear();
    row.number(sample.time_s, CsvRow::kTimeDigits);
    for (const auto* bodies : {&sample.stations, &sample.races})
      for (const auto& body : *bodies) {
        row.next(body.x_m);
        row.next(body.y_m);
        row.next(body.spin_rad_s);
      }
    for (const auto& contact : sample.contacts) {
      row.next(contact.penetration_m);
      row.next(contact.normal_force_N);
      row.next(contact.friction_force_N);
      row.next(contact.slip_velocity_m_s);
    }
    // A short row would shift every later column: refuse it here rather than
    // write a file that reads back wrong.
    if (sample.channels.size() != trajectory.channels.size())
      throw std::invalid_argument("trajectory sample at t = " + std::to_string(sample.time_s) +
                                  " s has " + std::to_string(sample.channels.size()) +
                                  " channel values for " +
                                  std::to_string(trajectory.channels.size()) + " channels");
    for (const double value : sample.channels) row.next(value);
    out << row.text() << '\n';
  }
}

Trajectory readTrajectoryCsv(std::istream& in, const std::string& source_name,
                             const std::vector<std::string>& race_names) {
  Trajectory trajectory;
  std::string line;
  int line_number = 0;
  auto where = [&] { return source_name + ":" + std::to_string(line_number); };
  // Comment lines before the header; ours carries the run id.
  bool have_header = false;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty() || line[0] != '#') {
      have_header = true;
      break;
    }
    if (line.rfind(kCommentStart, 0) == 0) trajectory.statistics.run_id = runIdOfComment(line, where());
  }
  if (!have_header)
    throw std::runtime_error(where() + ": " + (line_number ? "no header row" : "empty file") +
                             ", expected a header row");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const auto headers = splitCsv(line);
  if (headers.empty() || headers[0] != "t [s]")
    throw std::runtime_error(where() + ": expected the first column 't [s]'");

  // Bodies have columns x, y, spin; contacts penetration, normal_force,
  // friction_force, slip_velocity. Which bodies are races the names decide.
  // Every column after those blocks is an element's channel.
  std::size_t column = 1;
  std::vector<bool> body_is_race;
  while (column < headers.size()) {
    std::string owner, quantity;
    splitHeader(headers[column], owner, quantity);
    if (isBlock(headers, column, kBodyColumns)) {
      const bool is_race = std::find(race_names.begin(), race_names.end(), owner) != race_names.end();
      body_is_race.push_back(is_race);
      (is_race ? trajectory.race_names : trajectory.station_names).push_back(owner);
      column += 3;
    } else if (isBlock(headers, column, kContactColumns)) {
      trajectory.contact_names.push_back(owner);
      column += 4;
    } else {
      break;
    }
  }
  const std::size_t first_channel_column = column;
  for (; column < headers.size(); ++column) {
    OutputChannel channel;
    if (!parseChannelHeader(headers[column], channel))
      throw std::runtime_error(where() + ": column " + std::to_string(column + 1) + " '" +
                               headers[column] +
                               "' is neither part of a body (x, y, spin) or contact "
                               "(penetration, normal_force, friction_force, slip_velocity) "
                               "block nor a channel 'owner.quantity [unit]'");
    if (trajectory.channelIndex(channel.column()) >= 0)
      throw std::runtime_error(where() + ": channel '" + channel.column() + "' appears twice");
    trajectory.channels.push_back(std::move(channel));
  }

  while (std::getline(in, line)) {
    ++line_number;
    // getline sets eof only when the input ended before a newline: whoever
    // wrote the file stopped in the middle of this row (a full disk, a copy
    // cut short), so even a row with all its cells may have lost digits.
    if (in.eof())
      throw std::runtime_error(where() + ": the last row has no line end: the file is "
                               "truncated (was the run or the copy interrupted?)");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const auto cells = splitCsv(line);
    if (cells.size() != headers.size())
      throw std::runtime_error(where() + ": expected " + std::to_string(headers.size()) +
                               " values, found " + std::to_string(cells.size()));
    std::vector<double> values(cells.size());
    for (std::size_t i = 0; i < cells.size(); ++i) {
      bool finite = true;
      if (!parseFinite(cells[i], values[i], finite))
        throw std::runtime_error(where() + ": column '" + headers[i] + "' is not a number: '" +
                                 cells[i] + "'");
      if (!finite)
        throw std::runtime_error(where() + ": column '" + headers[i] + "' is not finite: '" +
                                 cells[i] + "' (the run diverged, or the file was edited)");
    }
    if (!trajectory.samples.empty() && !(values[0] > trajectory.samples.back().time_s)) {
      std::ostringstream message;
      message << where() << ": time " << std::setprecision(15) << values[0]
              << " s does not come after the previous row's "
              << trajectory.samples.back().time_s
              << " s (rows out of order or repeated: not a file rotordrop wrote)";
      throw std::runtime_error(message.str());
    }
    TrajectorySample sample;
    sample.time_s = values[0];
    std::size_t v = 1;
    for (std::size_t b = 0; b < body_is_race.size(); ++b, v += 3)
      (body_is_race[b] ? sample.races : sample.stations)
          .push_back({values[v], values[v + 1], values[v + 2]});
    for (std::size_t c = 0; c < trajectory.contact_names.size(); ++c, v += 4)
      sample.contacts.push_back(
          {values[v], values[v + 1], values[v + 2], values[v + 3]});
    sample.channels.assign(values.begin() + static_cast<std::ptrdiff_t>(first_channel_column),
                           values.end());
    trajectory.samples.push_back(std::move(sample));
  }
  if (in.bad()) throw std::runtime_error(source_name + ": read error");
  return trajectory;
}

}  // namespace rotordrop
