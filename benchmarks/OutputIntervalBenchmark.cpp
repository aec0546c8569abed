// What the output interval costs: every paper case in three engine set-ups
// (Simbody RK-Merson accuracy 1e-6, direct Dormand-Prince 1e-6, direct RK4
// h = 1e-5 s, all from the models' settings) at several output intervals,
// with median wall time, force evaluations, integrator steps and step-history
// steps, and the ratios t(dt)/t(first dt) measured in this same run.
// The repeats are interleaved over the intervals (run 1 at every interval,
// then run 2, ...), so that a change of the machine's load during the run
// falls on all intervals alike. Not a test: no speed is asserted. Usage:
//   rotordrop_output_interval_benchmark [--repeats N] [--simbody-repeats N]
//       [--intervals 1e-4,1e-5,1e-6] [MODEL.xml ...]
// Without models it runs models/cases/*.xml of the source tree.
//
// The file also compiles against a build from before the step history
// (commit e925244 and earlier): the step-history column then reads "-".
// docs/performance.md gives the command used for that.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "rotordrop/direct/DirectEngine.h"
#include "rotordrop/model/ModelReader.h"
#include "rotordrop/simbody/SimbodyEngine.h"

namespace {

using namespace rotordrop;

template <class T, class = void>
struct HasStepHistory : std::false_type {};
template <class T>
struct HasStepHistory<T, std::void_t<decltype(std::declval<const T&>().step_history.steps)>>
    : std::true_type {};

/// Accepted steps seen by the step history; -1 where there is none.
template <class T>
long long historySteps(const T& trajectory) {
  if constexpr (HasStepHistory<T>::value)
    return trajectory.step_history.recorded ? trajectory.step_history.steps : -1;
  else
    return -1;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Setup {
  const char* name;
  bool simbody;
  IntegratorKind integrator;
};

const Setup kSetups[] = {
    {"simbody rk-merson 1e-6", true, IntegratorKind::RungeKuttaMersonAdaptive},
    {"direct dormand-prince 1e-6", false, IntegratorKind::DormandPrinceAdaptive},
    {"direct rk4 h=1e-5", false, IntegratorKind::RungeKutta4Fixed},
};

struct Cell {
  std::vector<double> walls;
  long long rhs = 0, steps = 0, history_steps = -1, samples = 0;
  bool counts_vary = false;  // a repeat gave other counts than the first (it should not)
  double final_x_m = 0;
};

std::string countText(long long n) { return n < 0 ? std::string("-") : std::to_string(n); }

}  // namespace

int main(int argc, char** argv) {
  int repeats = 5, simbody_repeats = 3;
  std::vector<std::string> intervals = {"1e-4", "1e-5", "1e-6"};
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeats" && i + 1 < argc) repeats = std::max(1, std::atoi(argv[++i]));
    else if (a == "--simbody-repeats" && i + 1 < argc) simbody_repeats = std::max(1, std::atoi(argv[++i]));
    else if (a == "--intervals" && i + 1 < argc) {
      intervals.clear();
      std::stringstream list(argv[++i]);
      for (std::string item; std::getline(list, item, ',');)
        if (!item.empty()) intervals.push_back(item);
    } else if (a == "--help" || a == "-h") {
      std::printf("usage: rotordrop_output_interval_benchmark [--repeats N] [--simbody-repeats N] "
                  "[--intervals DT,DT,...] [MODEL.xml ...]\n");
      return 0;
    } else files.push_back(a);
  }
  if (intervals.empty()) {
    std::fprintf(stderr, "--intervals: no interval given\n");
    return 2;
  }
  if (files.empty()) {
    for (const auto& e : std::filesystem::directory_iterator(std::string(ROTORDROP_MODELS_DIR) + "/cases"))
      if (e.path().extension() == ".xml") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
  }
  std::printf("medians of %d runs (Simbody: %d), repeats interleaved over the output intervals; "
              "end time and integrator settings from the models\n",
              repeats, simbody_repeats);
  std::printf("| case | engine / integrator | output interval [s] | median wall [s] | force evaluations | "
              "steps taken | step-history steps | samples | M1 x(end) [m] |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  std::vector<std::string> ratio_lines;
  for (const auto& file : files) {
    const std::string name = std::filesystem::path(file).stem().string();
    for (const Setup& setup : kSetups) {
      std::vector<ModelDescription> models;
      for (const auto& dt : intervals) {
        ModelDescription m = readModelFile(file, {{"simulation.output_interval", dt}});
        m.simulation.integrator = setup.integrator;
        models.push_back(std::move(m));
      }
      std::vector<Cell> cells(intervals.size());
      const int n = setup.simbody ? simbody_repeats : repeats;
      for (int r = 0; r < n; ++r) {
        for (std::size_t k = 0; k < intervals.size(); ++k) {
          const auto start = std::chrono::steady_clock::now();
          const Trajectory tr = setup.simbody ? simulateWithSimbody(models[k]) : simulateDirect(models[k]);
          cells[k].walls.push_back(
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
          Cell& c = cells[k];
          const long long rhs = tr.statistics.rhs_evaluations, steps = tr.statistics.steps_taken;
          const long long hsteps = historySteps(tr), samples = static_cast<long long>(tr.samples.size());
          if (r > 0 && (rhs != c.rhs || steps != c.steps || hsteps != c.history_steps)) c.counts_vary = true;
          c.rhs = rhs;
          c.steps = steps;
          c.history_steps = hsteps;
          c.samples = samples;
          c.final_x_m = tr.samples.back().stations.at(0).x_m;
        }
      }
      bool same_steps = true;
      for (std::size_t k = 0; k < intervals.size(); ++k) {
        const Cell& c = cells[k];
        same_steps = same_steps && c.steps == cells[0].steps && c.rhs == cells[0].rhs &&
                     c.history_steps == cells[0].history_steps;
        std::printf("| %s | %s | %s | %.4f | %lld | %lld | %s | %lld | %.6e |%s\n", name.c_str(), setup.name,
                    intervals[k].c_str(), median(c.walls), c.rhs, c.steps, countText(c.history_steps).c_str(),
                    c.samples, c.final_x_m, c.counts_vary ? " (counts differed between repeats)" : "");
      }
      std::string line = name + "  " + setup.name + ":";
      const double t0 = median(cells[0].walls);
      for (std::size_t k = 1; k < intervals.size(); ++k) {
        char buffer[96];
        std::snprintf(buffer, sizeof buffer, "  t(%s)/t(%s) = %.3f", intervals[k].c_str(), intervals[0].c_str(),
                      median(cells[k].walls) / t0);
        line += buffer;
      }
      line += same_steps ? "  (steps and evaluations identical at every interval)"
                         : "  (steps or evaluations differ between intervals)";
      ratio_lines.push_back(line);
      std::fflush(stdout);
    }
  }
  std::printf("\nratios of median wall times, measured in this run:\n");
  for (const auto& line : ratio_lines) std::printf("%s\n", line.c_str());
  return 0;
}
