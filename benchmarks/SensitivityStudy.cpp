// The perturbation study of docs/sensitivity.md, direct formulation only (it
// is fast enough for many runs; `rotordrop compare --perturbations N` does the
// two-engine version). For each model:
//   1. divergence: the drop state is moved by 1e-12 ... 1e-7 m (M1, along x,
//      at the first failure time) and the largest |r_M1 - r_M1,unperturbed| / c
//      up to a series of times is printed;
//   2. ensemble: N runs moved by 1 nm in directions 2 pi k / N, with the
//      spread of the window metrics over [drop + 0.1 s, drop + 0.2 s].
// Usage: rotordrop_sensitivity [--runs N] [MODEL.xml ...] (default: models/cases/B..E)

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "rotordrop/direct/DirectEngine.h"
#include "rotordrop/model/ModelReader.h"

namespace {

using namespace rotordrop;
constexpr double kPi = 3.14159265358979323846;

ModelDescription perturbed(const ModelDescription& m, double drop_s, double dx, double dy) {
  ModelDescription p = m;
  StatePerturbation s;
  s.time_s = drop_s;
  s.body = m.stations.at(0).name;
  s.dx_m = dx;
  s.dy_m = dy;
  p.perturbations.push_back(s);
  return p;
}

void divergence(const ModelDescription& m, double drop_s) {
  const Trajectory base = simulateDirect(m);
  const double c = m.ring_contacts.at(0).radial_clearance_m;
  const double offsets[] = {0.005, 0.01, 0.02, 0.04, 0.06, 0.08, 0.1, 0.12, 0.15, 0.2};
  std::printf("  divergence: largest |dr_%s| / c up to drop + t\n  %-8s", m.stations[0].name.c_str(), "size [m]");
  for (double t : offsets) std::printf(" %8.3f", t);
  std::printf("\n");
  for (double size : {1e-12, 1e-11, 1e-10, 1e-9, 1e-8, 1e-7}) {
    const Trajectory tr = simulateDirect(perturbed(m, drop_s, size, 0));
    std::printf("  %-8.0e", size);
    double worst = 0;
    std::size_t next = 0;
    for (std::size_t k = 0; k < tr.samples.size() && next < 10; ++k) {
      const auto& a = base.samples[k].stations[0];
      const auto& b = tr.samples[k].stations[0];
      worst = std::max(worst, std::hypot(a.x_m - b.x_m, a.y_m - b.y_m));
      while (next < 10 && tr.samples[k].time_s >= drop_s + offsets[next] - 1e-12) {
        std::printf(" %8.1e", worst / c);
        ++next;
      }
    }
    std::printf("\n");
  }
}

void ensemble(const ModelDescription& m, double drop_s, int runs) {
  std::vector<double> peak, spin, fraction, radius;
  const double start = drop_s + 0.1, end = drop_s + 0.2;
  for (int k = 0; k < runs; ++k) {
    const double angle = 2 * kPi * k / runs;
    const Trajectory tr = simulateDirect(perturbed(m, drop_s, 1e-9 * std::cos(angle), 1e-9 * std::sin(angle)));
    double p = 0, s = 0, r = 0;
    int count = 0, in_contact = 0;
    for (const auto& sample : tr.samples) {
      if (sample.time_s < start || sample.time_s > end + 1e-12) continue;
      p = std::max(p, sample.contacts[0].normal_force_N);
      s += sample.races.empty() ? 0.0 : sample.races[0].spin_rad_s;
      in_contact += sample.contacts[0].normal_force_N > 1.0;
      ++count;
      r = std::max(r, std::hypot(sample.stations[0].x_m, sample.stations[0].y_m));
    }
    peak.push_back(p);
    spin.push_back(s / count);
    fraction.push_back(static_cast<double>(in_contact) / count);
    radius.push_back(r);
  }
  auto line = [](std::vector<double> v, const char* name) {
    std::sort(v.begin(), v.end());
    double mean = 0;
    for (double x : v) mean += x;
    mean /= static_cast<double>(v.size());
    std::printf("  %-36s min %10.4g  median %10.4g  max %10.4g  mean %10.4g\n", name, v.front(), v[v.size() / 2],
                v.back(), mean);
  };
  const int large = static_cast<int>(std::count_if(peak.begin(), peak.end(), [](double p) { return p > 1e4; }));
  std::printf("  ensemble: %d runs moved by 1 nm; window [%.3g, %.3g] s; runs with peak > 10 kN: %d\n", runs, start,
              end, large);
  line(peak, "contact peak normal force [N]");
  line(fraction, "contact fraction");
  line(spin, "mean race spin [rad/s]");
  line(radius, "largest station orbit radius [m]");
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 32;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--runs" && i + 1 < argc) runs = std::max(2, std::atoi(argv[++i]));
    else files.push_back(a);
  }
  if (files.empty())
    for (const char* c : {"B_journal_lost_Kb1e7_Cb200", "C_journal_lost_Kb1e7_Cb1000", "D_journal_lost_Kb5e7_Cb200",
                          "E_journal_lost_Kb5e7_Cb1000"})
      files.push_back(std::string(ROTORDROP_MODELS_DIR) + "/cases/" + c + ".xml");
  for (const auto& file : files) {
    ModelDescription m = readModelFile(file, {{"simulation.accuracy", "1e-8"}, {"simulation.output_interval", "1e-5"}});
    m.simulation.integrator = IntegratorKind::DormandPrinceAdaptive;
    if (m.failures.empty() || m.ring_contacts.empty()) continue;
    double drop_s = m.failures.front().time_s;
    for (const auto& f : m.failures) drop_s = std::min(drop_s, f.time_s);
    std::printf("%s (Dormand-Prince 1e-8, samples every 1e-5 s)\n", std::filesystem::path(file).stem().c_str());
    divergence(m, drop_s);
    ensemble(m, drop_s, runs);
    std::printf("\n");
  }
  return 0;
}
