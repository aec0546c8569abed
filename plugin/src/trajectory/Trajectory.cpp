#include "rotordrop/trajectory/Trajectory.h"

#include <algorithm>
#include <iomanip>
#include <istream>
#include <ostream>
#include <sstream>
#include <stdexcept>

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

}  // namespace

void writeTrajectoryCsv(const Trajectory& trajectory, std::ostream& out) {
  const auto names = headerNames(trajectory);
  for (std::size_t i = 0; i < names.size(); ++i)
    out << (i ? "," : "") << names[i];
  out << '\n' << std::setprecision(12);
  for (const auto& sample : trajectory.samples) {
    out << sample.time_s;
    for (const auto* bodies : {&sample.stations, &sample.races})
      for (const auto& body : *bodies)
        out << ',' << body.x_m << ',' << body.y_m << ',' << body.spin_rad_s;
    for (const auto& contact : sample.contacts)
      out << ',' << contact.penetration_m << ',' << contact.normal_force_N
          << ',' << contact.friction_force_N << ',' << contact.slip_velocity_m_s;
    out << '\n';
  }
}

Trajectory readTrajectoryCsv(std::istream& in, const std::string& source_name,
                             const std::vector<std::string>& race_names) {
  Trajectory trajectory;
  std::string line;
  if (!std::getline(in, line))
    throw std::runtime_error(source_name + ":1: empty file, expected a header row");
  const auto headers = splitCsv(line);
  if (headers.empty() || headers[0] != "t [s]")
    throw std::runtime_error(source_name + ":1: expected the first column 't [s]'");

  // Bodies have columns x, y, spin; contacts penetration, normal_force,
  // friction_force, slip_velocity. Which bodies are races the names decide.
  std::size_t column = 1;
  std::vector<bool> body_is_race;
  while (column < headers.size()) {
    std::string owner, quantity;
    splitHeader(headers[column], owner, quantity);
    if (quantity == "x") {
      if (column + 2 >= headers.size())
        throw std::runtime_error(source_name + ":1: truncated body columns for '" + owner + "'");
      const bool is_race = std::find(race_names.begin(), race_names.end(), owner) != race_names.end();
      body_is_race.push_back(is_race);
      (is_race ? trajectory.race_names : trajectory.station_names).push_back(owner);
      column += 3;
    } else if (quantity == "penetration") {
      if (column + 3 >= headers.size())
        throw std::runtime_error(source_name + ":1: truncated contact columns for '" + owner + "'");
      trajectory.contact_names.push_back(owner);
      column += 4;
    } else {
      throw std::runtime_error(source_name + ":1: unexpected column '" +
                               headers[column] + "'");
    }
  }

  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    const auto cells = splitCsv(line);
    if (cells.size() != headers.size())
      throw std::runtime_error(source_name + ":" + std::to_string(line_number) +
                               ": expected " + std::to_string(headers.size()) +
                               " values, found " + std::to_string(cells.size()));
    std::vector<double> values(cells.size());
    for (std::size_t i = 0; i < cells.size(); ++i) {
      try {
        std::size_t used = 0;
        values[i] = std::stod(cells[i], &used);
        if (used != cells[i].size()) throw std::invalid_argument("trailing");
      } catch (const std::exception&) {
        throw std::runtime_error(source_name + ":" + std::to_string(line_number) +
                                 ": column '" + headers[i] + "' is not a number: '" +
                                 cells[i] + "'");
      }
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
    trajectory.samples.push_back(std::move(sample));
  }
  return trajectory;
}

}  // namespace rotordrop
