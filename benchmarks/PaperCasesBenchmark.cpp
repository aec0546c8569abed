// Times every paper case in every engine and integrator and prints medians
// of repeated runs, with the ratios measured in this same run:
//   Simbody / direct          (same accuracy, and against the paper's RK4)
//   direct RK4 / minimal loop (the same equations and steps, hand-coded for
//                              the paper rig: the cost of the general formulation)
// Not a test: no speed is asserted anywhere. Usage:
//   rotordrop_benchmark [--repeats N] [--simbody-repeats N] [MODEL.xml ...]
// Without models it runs models/cases/*.xml of the source tree.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "MinimalPaperRig.h"
#include "rotordrop/direct/DirectEngine.h"
#include "rotordrop/model/ModelReader.h"
#include "rotordrop/simbody/SimbodyEngine.h"

namespace {

using namespace rotordrop;

struct Timing {
  double median_s = 0;
  long long rhs = 0;
  double final_x_m = 0;  // M1's x at the end, to show the runs are of the same motion
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

template <class Run>
Timing timeRuns(int repeats, Run run) {
  std::vector<double> walls;
  Timing t;
  for (int i = 0; i < repeats; ++i) {
    const auto start = std::chrono::steady_clock::now();
    run(t);
    walls.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  t.median_s = median(walls);
  return t;
}

Timing engineRun(const ModelDescription& m, bool simbody, int repeats) {
  return timeRuns(repeats, [&](Timing& t) {
    const Trajectory tr = simbody ? simulateWithSimbody(m) : simulateDirect(m);
    t.rhs = tr.statistics.rhs_evaluations;
    t.final_x_m = tr.samples.back().stations.at(0).x_m;
  });
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = 7, simbody_repeats = 3;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeats" && i + 1 < argc) repeats = std::max(1, std::atoi(argv[++i]));
    else if (a == "--simbody-repeats" && i + 1 < argc) simbody_repeats = std::max(1, std::atoi(argv[++i]));
    else if (a == "--help" || a == "-h") {
      std::printf("usage: rotordrop_benchmark [--repeats N] [--simbody-repeats N] [MODEL.xml ...]\n");
      return 0;
    } else files.push_back(a);
  }
  if (files.empty()) {
    for (const auto& e : std::filesystem::directory_iterator(std::string(ROTORDROP_MODELS_DIR) + "/cases"))
      if (e.path().extension() == ".xml") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
  }
  std::printf("medians of %d runs (Simbody: %d); 0.3 s of simulated time, output every 1e-4 s\n", repeats,
              simbody_repeats);
  std::printf("%-34s %-28s %10s %10s %13s\n", "case", "engine / integrator", "median [s]", "rhs evals", "M1 x(end) [m]");
  for (const auto& file : files) {
    const ModelDescription base = readModelFile(file);
    const std::string name = std::filesystem::path(file).stem().string();
    ModelDescription simbody = base, rk4 = base, dp = base, merson_fixed = base, rk3_fixed = base, cpodes = base;
    simbody.simulation.integrator = IntegratorKind::RungeKuttaMersonAdaptive;  // accuracy 1e-6 from the model
    merson_fixed.simulation.integrator = IntegratorKind::RungeKuttaMersonFixed;  // h = 1e-5 s
    rk3_fixed.simulation.integrator = IntegratorKind::RungeKutta3Fixed;          // h = 1e-5 s
    cpodes.simulation.integrator = IntegratorKind::CPodes;                       // accuracy 1e-6
    rk4.simulation.integrator = IntegratorKind::RungeKutta4Fixed;             // h = 1e-5 s from the model
    dp.simulation.integrator = IntegratorKind::DormandPrinceAdaptive;         // accuracy 1e-6
    const Timing ts = engineRun(simbody, true, simbody_repeats);
    const Timing ts_merson = engineRun(merson_fixed, true, simbody_repeats);
    const Timing ts_rk3 = engineRun(rk3_fixed, true, simbody_repeats);
    const Timing ts_cpodes = engineRun(cpodes, true, simbody_repeats);
    const Timing tr = engineRun(rk4, false, repeats);
    const Timing td = engineRun(dp, false, repeats);
    benchmarks::MinimalPaperRig minimal(base);
    const Timing tm = timeRuns(repeats, [&](Timing& t) {
      t.rhs = 0;
      const auto y = minimal.run(base.simulation.end_time_s, base.simulation.fixed_step_s, t.rhs);
      t.final_x_m = y[0];
    });
    auto row = [&](const char* what, const Timing& t) {
      std::printf("%-34s %-28s %10.4f %10lld %13.6e\n", name.c_str(), what, t.median_s, t.rhs, t.final_x_m);
    };
    row("simbody rk-merson 1e-6", ts);
    row("simbody rk-merson h=1e-5", ts_merson);
    row("simbody rk3 h=1e-5", ts_rk3);
    row("simbody cpodes 1e-6", ts_cpodes);
    row("direct dormand-prince 1e-6", td);
    row("direct rk4 h=1e-5", tr);
    row("minimal loop rk4 h=1e-5", tm);
    std::printf("%-34s ratios: simbody-merson/direct-dp %.1f (rhs %.2f), simbody-merson-fixed/direct-rk4 %.1f "
                "(rhs %.2f), direct-rk4/minimal %.2f\n\n",
                name.c_str(), ts.median_s / td.median_s, static_cast<double>(ts.rhs) / static_cast<double>(td.rhs),
                ts_merson.median_s / tr.median_s, static_cast<double>(ts_merson.rhs) / static_cast<double>(tr.rhs),
                tr.median_s / tm.median_s);
  }
  return 0;
}
