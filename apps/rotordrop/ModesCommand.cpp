// rotordrop modes: the linear analysis of the levitated machine - its modes
// at the design speed, the Campbell diagram and the 1x critical speeds of a
// model's flexible rotor on its bearings, before anything fails
// (docs/modes.md).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "Command.h"
#include "ProgressBar.h"
#include "ResultsFolder.h"
#include "StabilityMarginsReport.h"
#include "rotordrop/analysis/ModalResults.h"
#include "rotordrop/analysis/SensitivityFigure.h"
#include "rotordrop/direct/ClosedLoopPoles.h"
#include "rotordrop/direct/LevitatedLinearSystem.h"
#include "rotordrop/direct/LoopStabilityMargins.h"
#include "rotordrop/direct/ModalAnalysis.h"
#include "rotordrop/model/ModelReader.h"
#include "rotordrop/simbody/SimbodyClosedLoopPoles.h"
#include "rotordrop/simbody/SimbodyModes.h"

namespace rotordrop::app {
namespace fs = std::filesystem;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadPerSPerRpm = kPi / 30;

const char* const kDescription = R"(
The linear analysis of the levitated machine of MODEL.xml: its flexible
<rotor> (Timoshenko beam elements, the model's mass setting) held by every
magnetic bearing (isotropic stiffness and damping) and fluid-film bearing
(its eight coefficients), before anything fails: every contact open (checked
against the static sag under gravity), the races not coupled, no unbalance
(a forcing, not part of the modes). Computed:
  * the modes at the rotor's own spin (its spin attribute, the design speed):
    natural frequency |lambda|/(2 pi) and damped frequency Im(lambda)/(2 pi)
    [Hz], damping ratio -Re(lambda)/|lambda| [-], logarithmic decrement
    -2 pi Re/Im [-], and whirl: forward when every moving node orbits in the
    sense of the spin (+z, from x to y), backward when every one orbits
    against it, mixed otherwise;
  * the Campbell diagram: the damped frequencies of the lowest --modes modes
    at each speed of --speeds;
  * the 1x critical speeds in that range, forward and backward, where a
    damped whirl frequency equals the spin frequency (of the modes with a
    damping ratio below 1/sqrt(2): a mode damped more has no resonance peak).
Engines: direct assembles M, C, G, K (lumped or consistent mass, as the
model says); simbody linearises the Simbody plugin's system (lumped node
bodies, always) at its static equilibrium found at rest, by central
differences with every node spinning at the speed, and takes the eigenvalues
of that A (node x, y and tilts only; spin angles, races and friction states
held). both runs the two, writes the direct engine's results, and compares
the natural frequencies at the design speed with the direct engine's lumped
modes (the equations the Simbody plugin solves).

Writes into the folder (as a unit, like 'rotordrop run'):
  modes.csv            the modes at the design speed:
                       mode, speed [rpm], natural_frequency [Hz],
                       damped_frequency [Hz], damping_ratio, log_decrement,
                       whirl (forward/backward/mixed), whirl_ratio (+1
                       circular forward .. -1 circular backward),
                       eigenvalue_real [1/s], eigenvalue_imag [1/s]
  campbell.csv         per speed and mode: speed [rpm], mode,
                       natural_frequency [Hz], damped_frequency [Hz],
                       damping_ratio, whirl, branch (k-th lowest of its whirl
                       at that speed; 0 for mixed whirl)
  critical_speeds.csv  speed [rpm], speed [rad/s], whirl, branch,
                       natural_frequency [Hz], damped_frequency [Hz],
                       damping_ratio
  mode_shapes.csv      per mode at the design speed and node: mode, node,
                       z [m], x, y (the shape when the largest orbit is at its
                       major axis), major_semi_axis (each node's, signed by
                       phase), all divided by the largest semi-major axis
  figures              unless --no-plot: campbell.png/.svg/.pdf (damped
                       frequency [Hz] against speed [rpm], forward solid,
                       backward dashed, the 1x line, critical speeds, the
                       design speed) and mode_shapes.png/.svg/.pdf, with their
                       gnuplot scripts (.gp), data (.dat) and logs (.log)
The mesh, the modes, the critical speeds (and with both, the comparison) are
printed to stdout; units as stated in each heading.

A model with a <controlled_magnetic_bearing> (an AMB as magnet pair, sensor,
PID controller and amplifier) is analysed as its closed loop instead: the
direct formulation's whole first-order system, the controllers' integrals
and coil currents included, linearised by central differences about the
levitated static equilibrium (every element working, the integrals carrying
the static load; every contact open, checked), every station spinning at the
speed, no unbalance. Its eigenvalues are the closed-loop poles: natural
frequency |lambda|/(2 pi) [Hz], damped frequency Im(lambda)/(2 pi) [Hz],
damping ratio -Re(lambda)/|lambda| [-], stable when Re(lambda) < 0; the
controller's own poles (integral, current lag) are among them. Computed at
the design speed and at each speed of --speeds; exit status 0 whether or
not the loop is stable (the printout says which). Written:
  closed_loop_poles.csv  speed [rpm], pole, natural_frequency [Hz],
                         damped_frequency [Hz], damping_ratio, stable (1/0),
                         eigenvalue_real [1/s], eigenvalue_imag [1/s]
and the stability margins of each AMB loop (ISO 14839-3, loop at a time):
each bearing's x and y loop broken at its controller's output with every
other loop closed, its open loop L(jw) = -T/(1+T) from the closed-loop
response T of a command injection (the same linearisation), on 1000
frequencies evenly in log f from 1 Hz to 10 kHz plus points about every
lightly damped pole, crossovers refined by bisection. At the design speed,
and at each speed of --speeds if it is given (about a second per speed on
the compressor); the table is printed for the design speed:
  stability_margins.csv  speed [rpm], bearing, axis, closed_loop_stable
                         (1/0), gain_reduction_margin [dB] and
                         gain_reduction_frequency [Hz] (how far the loop
                         gain may fall, negative dB), gain_increase_margin
                         [dB] and gain_increase_frequency [Hz] (how far it
                         may rise), phase_margin [deg] (180 + arg L at the
                         gain crossover |L| = 1, signed) and
                         gain_crossover_frequency [Hz], peak_sensitivity
                         [-] and [dB] (max |S|, S = 1/(1+L)) and
                         peak_sensitivity_frequency [Hz], zone (ISO 14839-3:
                         A max |S| <= 3, B <= 4, C <= 5, D above); "none"
                         where the grid holds no such crossover (the margin
                         is unbounded there), "unstable" for every margin
                         of an unstable closed loop
With --engine simbody the poles come from the Simbody plugin instead: its
system at its own closed-loop static equilibrium, linearised by central
differences on the lateral and tilt coordinates of the nodes, races and
housings, their rates and the controllers' Z states (coil currents, and
integrals where the integral gain is not zero), spin angles and rates held,
so without the torsion modes and the neutral spin eigenvalues of the direct
linearisation; the same closed_loop_poles.csv. The stability margins and
the sensitivity figure need the loops' inputs and outputs, which only the
direct linearisation has: not computed with --engine simbody (run --engine
direct for them). With --engine both the direct engine's results are
written, and at the design speed its poles with the spin angles and rates
held and the contacts frictionless (the plugin's state set) are paired one
to one with the plugin's and compared: the largest relative difference
|lambda_simbody - lambda_direct| / |lambda_direct| against --tolerance (exit
status 3 beyond it, or when the two find different numbers of poles).
Not computed for such a model (they need the machine as M, C, G, K, which a
controller's states are not): the Campbell diagram, the 1x critical speeds,
the mode shapes and whirl directions, their figures.
Unless --no-plot, the sensitivity figure at the design speed (of a stable
closed loop): sensitivity.png/.svg/.pdf, |S| [dB] of every loop against
frequency [Hz] with the zone limits, and its .gp, .dat and .log.
)";

const char* const kExamples = R"(
examples:
  rotordrop modes models/compressor/compressor_rotor.xml
  rotordrop modes models/compressor/compressor_rotor.xml --speeds 0:20000:81 --modes 6
  rotordrop modes models/compressor/compressor_rotor.xml --engine both --no-plot
  rotordrop modes models/compressor/compressor_rotor.xml --set amb_nde.stiffness=1e7)";

/// The files a modes folder is recognised by (a folder holding one may be replaced).
const std::vector<std::string> kModesFiles{"modes.csv", "campbell.csv", "critical_speeds.csv",
                                           "mode_shapes.csv", "closed_loop_poles.csv",
                                           "stability_margins.csv"};

struct SpeedRange {
  bool given = false;
  double from_rpm = 0, to_rpm = 0;
  int count = 31;
};

struct Options {
  std::string model_path;
  std::vector<ParameterOverride> overrides;
  SpeedRange speeds;
  int modes = 8;
  std::string engine = "direct";
  std::string out_dir;
  bool plot = true;
  double tolerance = 1e-3;
};

SpeedRange parseSpeeds(const std::string& text) {
  SpeedRange range;
  range.given = true;
  const auto first = text.find(':');
  const auto second = first == std::string::npos ? first : text.find(':', first + 1);
  auto fail = [&](const std::string& why) {
    return UsageError("--speeds '" + text + "': " + why +
                      "; expected FROM:TO:COUNT in rpm, e.g. 0:18000:31");
  };
  if (second == std::string::npos || text.find(':', second + 1) != std::string::npos)
    throw fail("not three fields");
  auto parse = [&](const std::string& field, const char* what) {
    std::size_t used = 0;
    double value = 0;
    try {
      value = std::stod(field, &used);
    } catch (const std::exception&) {
      used = std::string::npos;
    }
    if (used != field.size() || field.empty() || !std::isfinite(value))
      throw fail(std::string(what) + " '" + field + "' is not a number");
    return value;
  };
  range.from_rpm = parse(text.substr(0, first), "FROM");
  range.to_rpm = parse(text.substr(first + 1, second - first - 1), "TO");
  const double count = parse(text.substr(second + 1), "COUNT");
  if (range.from_rpm < 0) throw fail("FROM must be at least 0 rpm");
  if (!(range.to_rpm > range.from_rpm)) throw fail("TO must exceed FROM");
  if (count != std::floor(count) || count < 2 || count > 10000)
    throw fail("COUNT must be a whole number from 2 to 10000");
  range.count = static_cast<int>(count);
  return range;
}

std::string format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

/// Remembers every speed's modes: the critical-speed search asks again for
/// the Campbell sweep's speeds, and a Simbody linearisation is not free.
direct::ModeSolver remembering(direct::ModeSolver solve) {
  auto cache = std::make_shared<std::map<double, std::vector<direct::Mode>>>();
  return [solve = std::move(solve), cache](double speed) {
    const auto found = cache->find(speed);
    if (found != cache->end()) return found->second;
    return cache->emplace(speed, solve(speed)).first->second;
  };
}

/// A one-DOF oscillator's response to a harmonic force peaks only if its
/// damping ratio is below 1/sqrt(2); a mode damped more than that has no
/// resonance to be critical about. Without this bound, the over-damped
/// high modes (stiffness-proportional material damping makes every mode
/// above 2 / damping_s over-damped), whose pairs the spin turns into slowly
/// whirling ones with Im lambda of the order of the speed, would "cross" the
/// 1x line at a few rpm by the dozen.
constexpr double kResonantDampingRatio = 0.70710678118654752;

direct::ModeSolver resonant(direct::ModeSolver solve) {
  return [solve = std::move(solve)](double speed) {
    std::vector<direct::Mode> modes = solve(speed);
    modes.erase(std::remove_if(modes.begin(), modes.end(),
                               [](const direct::Mode& mode) {
                                 return !(mode.damping_ratio < kResonantDampingRatio);
                               }),
                modes.end());
    return modes;
  };
}

std::vector<direct::Mode> lowestModes(const std::vector<direct::Mode>& modes, int count) {
  std::vector<direct::Mode> out;
  for (const auto& mode : modes)
    if (!mode.rigid_body && static_cast<int>(out.size()) < count) out.push_back(mode);
  return out;
}

void printMachine(std::ostream& out, const direct::LevitatedMachine& machine) {
  const char* mass = machine.mass_discretisation == MassDiscretisation::Lumped ? "lumped" : "consistent";
  out << "rotor '" << machine.rotor_name << "': length " << format("%.4g", machine.rotor_length_m)
      << " m, mass " << format("%.4g", machine.rotor_mass_kg) << " kg; mesh "
      << machine.node_positions_m.size() << " nodes, " << machine.element_count
      << " Timoshenko beam elements, " << mass << " mass\n";
  for (const auto& b : machine.bearings) {
    out << "  " << b.kind << " '" << b.name << "' at z = " << format("%.4g", b.position_m)
        << " m (node " << b.node << "): ";
    const auto& c = b.coefficients;
    if (b.kind == "magnetic_bearing")
      out << "k = " << format("%.4g", c.kxx_N_m) << " N/m, c = " << format("%.4g", c.cxx_N_s_m)
          << " N s/m\n";
    else
      out << "kxx kxy kyx kyy = " << format("%.4g", c.kxx_N_m) << ' ' << format("%.4g", c.kxy_N_m)
          << ' ' << format("%.4g", c.kyx_N_m) << ' ' << format("%.4g", c.kyy_N_m)
          << " N/m, cxx cxy cyx cyy = " << format("%.4g", c.cxx_N_s_m) << ' '
          << format("%.4g", c.cxy_N_s_m) << ' ' << format("%.4g", c.cyx_N_s_m) << ' '
          << format("%.4g", c.cyy_N_s_m) << " N s/m\n";
  }
  for (const auto& c : machine.contacts)
    out << "  ring_contact '" << c.name << "' at z = " << format("%.4g", c.position_m)
        << " m (node " << c.node << "): clearance " << format("%.4g", 1e6 * c.radial_clearance_m)
        << " um, " << (std::isnan(c.static_gap_m) ? std::string("no static sag (rotor not held)")
                                                  : "gap " + format("%.4g", 1e6 * c.static_gap_m) +
                                                        " um at the static equilibrium: open")
        << '\n';
}

void printModes(std::ostream& out, const std::vector<direct::Mode>& modes) {
  out << "  mode  natural freq [Hz]  damped freq [Hz]  damping ratio [-]  log decrement [-]  whirl\n";
  for (std::size_t m = 0; m < modes.size(); ++m) {
    const auto& mode = modes[m];
    char line[160];
    std::snprintf(line, sizeof line, "  %4zu  %17.5g  %16.5g  %17.4g  %17.4g  %s\n", m + 1,
                  mode.natural_frequency_Hz, mode.damped_frequency_Hz, mode.damping_ratio,
                  mode.log_decrement, direct::toString(mode.whirl));
    out << line;
  }
  if (modes.empty()) out << "  (none: the rotor has no oscillating mode)\n";
}

void printCriticalSpeeds(std::ostream& out, const std::vector<direct::CriticalSpeed>& criticals) {
  out << "  speed [rpm]  speed [rad/s]  whirl     branch  damped freq [Hz]  damping ratio [-]\n";
  for (const auto& c : criticals) {
    char line[160];
    std::snprintf(line, sizeof line, "  %11.6g  %13.6g  %-8s  %c%-5d  %16.5g  %17.4g\n",
                  c.speed_rpm, c.speed_rad_s, direct::toString(c.whirl),
                  c.whirl == direct::WhirlDirection::Forward ? 'F' : 'B', c.branch,
                  c.mode.damped_frequency_Hz, c.mode.damping_ratio);
    out << line;
  }
  if (criticals.empty()) out << "  (none within the speed range)\n";
}

/// Simbody's modes against the direct engine's lumped ones at the design
/// speed, mode by mode in frequency order; returns the largest relative
/// difference of the natural frequencies (infinite if the whirl directions or
/// the numbers of modes differ).
double compareEngines(std::ostream& out, const std::vector<direct::Mode>& direct_modes,
                      const std::vector<direct::Mode>& simbody_modes, double speed_rpm) {
  out << "\nengines at the design speed " << format("%.6g", speed_rpm)
      << " rpm: direct (lumped mass, the equations the plugin solves) against simbody "
         "(linearised):\n"
         "  mode  direct [Hz]   simbody [Hz]  relative difference  damping ratio direct / simbody  whirl\n";
  double largest = 0;
  const std::size_t count = std::min(direct_modes.size(), simbody_modes.size());
  for (std::size_t m = 0; m < count; ++m) {
    const auto& d = direct_modes[m];
    const auto& s = simbody_modes[m];
    const double difference =
        std::abs(s.natural_frequency_Hz - d.natural_frequency_Hz) / d.natural_frequency_Hz;
    const bool same_whirl = d.whirl == s.whirl;
    largest = std::max(largest, same_whirl ? difference : HUGE_VAL);
    char line[200];
    std::snprintf(line, sizeof line, "  %4zu  %11.7g  %12.7g  %19.2e  %15.5g / %-14.5g  %s%s%s\n",
                  m + 1, d.natural_frequency_Hz, s.natural_frequency_Hz, difference,
                  d.damping_ratio, s.damping_ratio, direct::toString(d.whirl),
                  same_whirl ? "" : " / ", same_whirl ? "" : direct::toString(s.whirl));
    out << line;
  }
  if (direct_modes.size() != simbody_modes.size()) {
    out << "  the engines found " << direct_modes.size() << " and " << simbody_modes.size()
        << " modes\n";
    largest = HUGE_VAL;
  }
  return largest;
}

/// The two engines' closed-loop poles at one speed, paired one to one
/// (direct::matchPoles): the lowest `shown` printed, the largest relative
/// difference returned (infinite when the sets differ in size or in
/// stability).
double compareClosedLoopEngines(std::ostream& out, const direct::ClosedLoopPoles& direct_poles,
                                const direct::ClosedLoopPoles& simbody_poles, double speed_rpm,
                                int shown) {
  out << "\nengines at the design speed " << format("%.6g", speed_rpm)
      << " rpm: direct (spin angles and rates held, frictionless, as the plugin is linearised) "
         "against simbody:\n"
         "  pole  direct [Hz]   simbody [Hz]  relative difference  damping ratio direct / simbody\n";
  double largest = 0;
  int printed = 0;
  for (const direct::PolePair& pair : direct::matchPoles(direct_poles, simbody_poles)) {
    const auto& d = direct_poles.poles[pair.reference];
    const auto& s = simbody_poles.poles[pair.other];
    largest = std::max(largest, d.stable == s.stable ? pair.relative_difference : HUGE_VAL);
    if (printed++ >= shown) continue;
    char line[200];
    std::snprintf(line, sizeof line, "  %4zu  %11.7g  %12.7g  %19.2e  %15.5g / %.5g%s\n",
                  pair.reference + 1, d.natural_frequency_Hz, s.natural_frequency_Hz,
                  pair.relative_difference, d.damping_ratio, s.damping_ratio,
                  d.stable == s.stable ? "" : "  (stable in one engine only)");
    out << line;
  }
  if (printed > shown) out << "  (" << printed - shown << " more poles paired and compared)\n";
  if (direct_poles.poles.size() != simbody_poles.poles.size()) {
    out << "  the engines found " << direct_poles.poles.size() << " and " << simbody_poles.poles.size()
        << " poles\n";
    largest = HUGE_VAL;
  }
  return largest;
}

void printPoles(std::ostream& out, const direct::ClosedLoopPoles& poles, int shown) {
  out << "  pole  natural freq [Hz]  damped freq [Hz]  damping ratio [-]  eigenvalue re [1/s]  "
         "im [1/s]  stable\n";
  int printed = 0, left = 0;
  double highest_left_Hz = 0;
  for (std::size_t p = 0; p < poles.poles.size(); ++p) {
    const auto& pole = poles.poles[p];
    // Beyond the lowest, a pole is printed only if it is unstable.
    if (printed >= shown && pole.stable) {
      ++left;
      highest_left_Hz = pole.natural_frequency_Hz;
      continue;
    }
    ++printed;
    char line[200];
    std::snprintf(line, sizeof line, "  %4zu  %17.5g  %16.5g  %17.4g  %19.6g  %8.6g  %s\n", p + 1,
                  pole.natural_frequency_Hz, pole.damped_frequency_Hz, pole.damping_ratio,
                  pole.eigenvalue_1_s.real(), pole.eigenvalue_1_s.imag(),
                  pole.stable ? "yes" : "NO (unstable)");
    out << line;
  }
  if (left > 0)
    out << "  (" << left << " more stable poles up to " << format("%.5g", highest_left_Hz)
        << " Hz in closed_loop_poles.csv)\n";
  out << "  " << poles.neutral_count << " neutral eigenvalues (|lambda| < "
      << format("%.3g", poles.neutral_threshold_1_s)
      << " 1/s: the free spin angles and rates, states nothing restores) not listed\n";
}

int unstableCount(const direct::ClosedLoopPoles& poles) {
  int count = 0;
  for (const auto& pole : poles.poles) count += pole.stable ? 0 : (pole.damped_frequency_Hz > 0 ? 2 : 1);
  return count;
}

/// rotordrop modes for a model with controlled magnetic bearings: the
/// closed-loop poles, since the controller's states are no K or C.
int runClosedLoop(const Options& options, const ModelDescription& model) {
  const bool use_simbody = options.engine == "simbody";
  const bool compare_engines = options.engine == "both";
  const double design_speed_rad_s =
      model.rotors.empty() ? (model.stations.empty() ? 0.0 : model.stations[0].initial_spin_rad_s)
                           : model.rotors[0].initial_spin_rad_s;
  std::vector<double> speeds_rad_s{design_speed_rad_s};
  SpeedRange speeds = options.speeds;
  if (!speeds.given && design_speed_rad_s > 0) {
    speeds.given = true;
    speeds.to_rpm = 1.5 * design_speed_rad_s / kRadPerSPerRpm;
  }
  if (speeds.given)
    for (int i = 0; i < speeds.count; ++i)
      speeds_rad_s.push_back(kRadPerSPerRpm * (speeds.from_rpm + (speeds.to_rpm - speeds.from_rpm) *
                                                                     i / (speeds.count - 1)));

  fs::path out_dir = options.out_dir;
  if (out_dir.empty()) {
    out_dir = defaultResultsFolder(options.model_path, options.overrides);
    out_dir += "_modes";
  }
  checkReplaceable(out_dir, kModesFiles);

  std::ostream& out = std::cout;
  out << "model '" << model.title << "': " << model.controlled_magnetic_bearings.size()
      << " controlled magnetic bearing(s):";
  for (const auto& amb : model.controlled_magnetic_bearings) out << ' ' << amb.name;
  out << (use_simbody
              ? "\nthe closed loop is analysed (Simbody plugin linearised about its levitated static "
                "equilibrium, controller states included, spin angles and rates held, no unbalance; "
                "the stability margins are the direct engine's only: not computed).\n"
              : "\nthe closed loop is analysed (direct formulation linearised about the levitated "
                "static equilibrium, controller states included, no unbalance).\n")
      << "not computed for controlled AMBs: the Campbell diagram, the 1x critical speeds, the mode "
         "shapes and whirl directions and their figures (they need the machine as M, C, G, K; a "
         "controller's integrals and coil currents are not; docs/modes.md).\n";

  std::vector<direct::ClosedLoopPoles> results;
  {
    std::unique_ptr<SimbodyClosedLoopModel> simbody;
    if (use_simbody) simbody = std::make_unique<SimbodyClosedLoopModel>(model);
    ProgressBar progress("closed-loop poles");
    for (std::size_t i = 0; i < speeds_rad_s.size(); ++i) {
      results.push_back(use_simbody ? simbody->poles(speeds_rad_s[i])
                                    : direct::closedLoopPoles(model, speeds_rad_s[i]));
      progress.updateCount(static_cast<int>(i + 1), static_cast<int>(speeds_rad_s.size()), "speeds");
    }
    progress.finish();
  }

  const direct::ClosedLoopPoles& design = results.front();
  const int design_unstable = unstableCount(design);
  out << "\nclosed-loop poles at the design speed " << format("%.6g", design_speed_rad_s / kRadPerSPerRpm)
      << " rpm (" << design.state_count << " states linearised):\n";
  printPoles(out, design, 3 * options.modes);
  out << (design_unstable == 0
              ? std::string("the closed loop is STABLE at the design speed (every pole has Re < 0)\n")
              : "the closed loop is UNSTABLE at the design speed: " + std::to_string(design_unstable) +
                    " eigenvalue(s) with Re >= 0\n");

  int code = kExitSuccess;
  if (compare_engines) {
    ProgressBar progress("Simbody closed-loop poles");
    const direct::ClosedLoopPoles held =
        direct::closedLoopPolesWithSpinsHeld(model, design_speed_rad_s);
    const direct::ClosedLoopPoles plugin = SimbodyClosedLoopModel(model).poles(design_speed_rad_s);
    progress.finish();
    const double largest = compareClosedLoopEngines(out, held, plugin,
                                                    design_speed_rad_s / kRadPerSPerRpm, 3 * options.modes);
    const bool agree = largest <= options.tolerance;
    out << "largest relative difference of the poles: " << format("%.3g", largest) << " (tolerance "
        << format("%.3g", options.tolerance) << "): "
        << (agree ? "the engines agree" : "the engines DISAGREE") << '\n';
    if (!agree) code = kExitDisagree;
  }

  if (results.size() > 1) {
    out << "\nover the speeds from " << format("%.6g", speeds.from_rpm) << " to "
        << format("%.6g", speeds.to_rpm) << " rpm (" << speeds.count
        << " speeds): the least damped pole at each\n"
           "  speed [rpm]  natural freq [Hz]  damping ratio [-]  unstable eigenvalues\n";
    for (std::size_t i = 1; i < results.size(); ++i) {
      const auto& r = results[i];
      const direct::ClosedLoopPole* least = nullptr;
      for (const auto& pole : r.poles)
        if (!least || pole.damping_ratio < least->damping_ratio) least = &pole;
      char line[160];
      std::snprintf(line, sizeof line, "  %11.6g  %17.5g  %17.4g  %d\n", r.speed_rad_s / kRadPerSPerRpm,
                    least ? least->natural_frequency_Hz : 0.0, least ? least->damping_ratio : 0.0,
                    unstableCount(r));
      out << line;
    }
  }

  // The margins at the design speed, and at the poles' speeds when --speeds
  // asks for them: each is a linearisation, a Schur form and a triangular
  // solve per loop and frequency, about a second on the compressor, too
  // much for the default 31 speeds.
  // They need the loops' inputs and outputs, which only the direct
  // linearisation has (LevitatedLinearisation.h).
  const std::size_t margin_speeds = use_simbody ? 0 : options.speeds.given ? speeds_rad_s.size() : 1;
  std::vector<direct::StabilityMargins> margins;
  if (margin_speeds > 0) {
    ProgressBar progress("stability margins");
    for (std::size_t i = 0; i < margin_speeds; ++i) {
      margins.push_back(direct::loopStabilityMargins(model, speeds_rad_s[i]));
      progress.updateCount(static_cast<int>(i + 1), static_cast<int>(margin_speeds), "speeds");
    }
    progress.finish();
  }
  if (!margins.empty()) printStabilityMargins(out, margins.front());
  if (margins.size() > 1) {
    out << "  over the speeds (stability_margins.csv has every loop at every speed): the smallest of "
           "any loop at each\n"
           "  speed [rpm]  gain margin down [dB]  phase margin [deg]  max |S| [-]  zone\n";
    for (std::size_t i = 1; i < margins.size(); ++i) {
      const auto& m = margins[i];
      char line[200];
      if (!m.closed_loop_stable) {
        std::snprintf(line, sizeof line, "  %11.6g  closed loop UNSTABLE\n", m.speed_rad_s / kRadPerSPerRpm);
        out << line;
        continue;
      }
      double down = -HUGE_VAL, phase = HUGE_VAL, peak = 0;
      for (const auto& loop : m.loops) {
        if (loop.gain_reduction_dB.found) down = std::max(down, loop.gain_reduction_dB.value);
        if (loop.phase_margin_deg.found) phase = std::min(phase, loop.phase_margin_deg.value);
        peak = std::max(peak, loop.peak_sensitivity);
      }
      const std::string down_text = std::isfinite(down) ? format("%.4g", down) : "none";
      const std::string phase_text = std::isfinite(phase) ? format("%.4g", phase) : "none";
      std::snprintf(line, sizeof line, "  %11.6g  %21s  %18s  %11.4g  %c\n", m.speed_rad_s / kRadPerSPerRpm,
                    down_text.c_str(), phase_text.c_str(), peak, direct::sensitivityZone(peak));
      out << line;
    }
  }

  StagingFolder staging(out_dir, kModesFiles);
  if (!margins.empty())
    writeStabilityMarginsCsv((staging.path() / "stability_margins.csv").string(), margins);
  {
    std::ofstream csv(staging.path() / "closed_loop_poles.csv");
    csv << "speed [rpm],pole,natural_frequency [Hz],damped_frequency [Hz],damping_ratio,stable,"
           "eigenvalue_real [1/s],eigenvalue_imag [1/s]\n";
    csv.precision(10);
    // The design speed first, then the speed list (which may repeat it).
    for (const auto& r : results)
      for (std::size_t p = 0; p < r.poles.size(); ++p) {
        const auto& pole = r.poles[p];
        csv << r.speed_rad_s / kRadPerSPerRpm << ',' << p + 1 << ',' << pole.natural_frequency_Hz << ','
            << pole.damped_frequency_Hz << ',' << pole.damping_ratio << ',' << (pole.stable ? 1 : 0)
            << ',' << pole.eigenvalue_1_s.real() << ',' << pole.eigenvalue_1_s.imag() << '\n';
      }
    if (!csv) throw std::runtime_error("could not write " + (out_dir / "closed_loop_poles.csv").string());
  }
  // The sensitivity figure at the design speed; an unstable closed loop has
  // no steady sensitivity, and is not an error of the figure.
  std::string figure_error;
  const bool draw = options.plot && !margins.empty() && margins.front().closed_loop_stable;
  if (draw) {
    try {
      drawSensitivityFigure(staging.path().string(), model.title, margins.front());
    } catch (const std::exception& error) {
      figure_error = error.what();
      // The private folder's name would mislead once the folder is moved.
      const std::string from = staging.path().string(), to = out_dir.string();
      for (auto at = figure_error.find(from); at != std::string::npos; at = figure_error.find(from, at + to.size()))
        figure_error.replace(at, from.size(), to);
    }
  }
  staging.install();
  if (margins.empty())
    out << "\nresults: " << out_dir.string() << "/closed_loop_poles.csv (from the Simbody plugin)\n";
  else
    out << "\nresults: " << out_dir.string() << "/{closed_loop_poles.csv,stability_margins.csv}\n";
  if (draw && figure_error.empty()) out << "figure: " << out_dir.string() << "/sensitivity.{png,svg,pdf}\n";
  if (options.plot && !margins.empty() && !margins.front().closed_loop_stable)
    out << "sensitivity figure not drawn: the closed loop is unstable at the design speed\n";
  if (!figure_error.empty()) {
    std::cerr << "rotordrop modes: figure not drawn: " << figure_error << "\nthe numeric results are in "
              << out_dir.string() << " (--no-plot skips the figure)\n";
    return code == kExitSuccess ? kExitFiguresFailed : code;
  }
  return code;
}

int runModes(const Options& options) {
  const ModelDescription model = readModelFile(options.model_path, options.overrides);
  if (!model.controlled_magnetic_bearings.empty()) return runClosedLoop(options, model);
  const direct::LevitatedMachine machine = direct::levitatedMachine(model);

  SpeedRange speeds = options.speeds;
  if (!speeds.given) {
    if (!(machine.design_speed_rad_s > 0))
      throw std::runtime_error("rotor '" + machine.rotor_name +
                               "' does not spin (spin 0), so there is no default speed range: "
                               "give it with --speeds FROM:TO:COUNT (rpm)");
    speeds.to_rpm = 1.5 * machine.design_speed_rad_s / kRadPerSPerRpm;
  }
  std::vector<double> speeds_rad_s;
  for (int i = 0; i < speeds.count; ++i)
    speeds_rad_s.push_back(kRadPerSPerRpm *
                           (speeds.from_rpm + (speeds.to_rpm - speeds.from_rpm) * i / (speeds.count - 1)));

  fs::path out_dir = options.out_dir;
  if (out_dir.empty()) {
    out_dir = defaultResultsFolder(options.model_path, options.overrides);
    out_dir += "_modes";
  }
  checkReplaceable(out_dir, kModesFiles);  // before the work, not after it

  std::ostream& out = std::cout;
  printMachine(out, machine);

  const bool use_simbody = options.engine == "simbody";
  std::unique_ptr<SimbodyModalModel> simbody;
  if (options.engine != "direct") simbody = std::make_unique<SimbodyModalModel>(model);
  direct::ModeSolver solve;
  ModalResults results;
  results.title = model.title;
  results.model_path = options.model_path;
  results.machine = machine;
  results.design_speed_rad_s = machine.design_speed_rad_s;
  if (use_simbody) {
    const SimbodyModalModel* plugin = simbody.get();
    solve = remembering([plugin](double speed) { return plugin->modes(speed); });
    results.engine = "simbody (linearised), lumped node bodies";
  } else {
    const direct::RotorLinearSystem& system = results.machine.system;
    solve = remembering([&system](double speed) { return direct::modalAnalysis(system, speed); });
    results.engine = std::string("direct, ") +
                     (machine.mass_discretisation == MassDiscretisation::Lumped ? "lumped" : "consistent") +
                     " mass";
  }

  const double design_rpm = machine.design_speed_rad_s / kRadPerSPerRpm;
  results.design_modes = lowestModes(solve(machine.design_speed_rad_s), options.modes);
  out << "\nmodes at the design speed " << format("%.6g", design_rpm) << " rpm ("
      << results.engine << "):\n";
  printModes(out, results.design_modes);

  {
    ProgressBar progress("Campbell diagram");
    results.campbell = direct::campbell(solve, speeds_rad_s, options.modes, [&](int done, int total) {
      progress.updateCount(done, total, "speeds");
    });
    progress.finish();
  }
  // The Simbody linearisation's frequencies carry its finite differences'
  // noise (about 1e-9 relative), so its roots are refined to 1e-4 rad/s
  // (1e-3 rpm), far below any use of a critical speed.
  results.critical_speeds =
      direct::criticalSpeeds(resonant(solve), speeds_rad_s, 1, use_simbody ? 1e-4 : 1e-6);
  out << "\n1x critical speeds from " << format("%.6g", speeds.from_rpm) << " to "
      << format("%.6g", speeds.to_rpm) << " rpm (" << speeds.count
      << " speeds, refined; modes with damping ratio below 0.707):\n";
  printCriticalSpeeds(out, results.critical_speeds);

  int code = kExitSuccess;
  if (options.engine == "both") {
    ModelDescription lumped_model = model;
    lumped_model.rotors[0].mass = MassDiscretisation::Lumped;
    const direct::LevitatedMachine lumped = direct::levitatedMachine(lumped_model);
    const auto direct_modes =
        lowestModes(direct::modalAnalysis(lumped.system, machine.design_speed_rad_s), options.modes);
    const auto simbody_modes = lowestModes(simbody->modes(machine.design_speed_rad_s), options.modes);
    const double largest = compareEngines(out, direct_modes, simbody_modes, design_rpm);
    const bool agree = largest <= options.tolerance;
    out << "largest relative difference of the natural frequencies: " << format("%.3g", largest)
        << " (tolerance " << format("%.3g", options.tolerance) << "): "
        << (agree ? "the engines agree" : "the engines DISAGREE") << '\n';
    if (!agree) code = kExitDisagree;
  }

  StagingFolder staging(out_dir, kModesFiles);
  writeModalResultFiles(staging.path().string(), results);
  std::string figure_error;
  if (options.plot) {
    try {
      drawModalFigures(staging.path().string(), results);
    } catch (const std::exception& error) {
      figure_error = error.what();
      // The private folder's name would mislead once the folder is moved.
      const std::string from = staging.path().string(), to = out_dir.string();
      for (auto at = figure_error.find(from); at != std::string::npos; at = figure_error.find(from, at + to.size()))
        figure_error.replace(at, from.size(), to);
    }
  }
  staging.install();
  const std::string shown = out_dir.string();
  out << "\nresults: " << shown << "/{modes.csv,campbell.csv,critical_speeds.csv,mode_shapes.csv}\n";
  if (options.plot && figure_error.empty())
    out << "figures: " << shown << "/{campbell,mode_shapes}.{png,svg,pdf}\n";
  if (!figure_error.empty()) {
    std::cerr << "rotordrop modes: figures not drawn: " << figure_error
              << "\nthe numeric results are in " << shown << " (--no-plot skips the figures)\n";
    if (code == kExitSuccess) code = kExitFiguresFailed;
  }
  return code;
}

std::function<int()> setupModes(CLI::App& app) {
  auto options = std::make_shared<Options>();
  app.description(kDescription);
  app.footer(std::string(kExitCodeHelp) +
             "\nin modes, 1 is also: a model without a flexible <rotor> (e.g. the paper's\n"
             "lumped rig), or one whose contacts are closed while levitated; 3 comes\n"
             "only with --engine both, 4 only without --no-plot.\n" + kExamples);
  app.add_option("MODEL.xml", options->model_path,
                 "the model file (docs/model-format.md); it needs a flexible <rotor>")
      ->required()
      ->type_name("");
  app.add_option_function<std::string>(
         "--speeds", [options](const std::string& text) { options->speeds = parseSpeeds(text); },
         "the Campbell diagram's speeds in rpm: COUNT evenly\n"
         "spaced from FROM to TO (default 0 to 1.5 x the rotor's\n"
         "spin, 31 speeds); critical speeds are sought within")
      ->type_name("FROM:TO:COUNT")
      ->trigger_on_parse();
  app.add_option("--modes", options->modes,
                 "how many of the lowest modes to tabulate, track and\ndraw (default 8)")
      ->check(CLI::Range(1, 200))
      ->type_name("N");
  app.add_option("--engine", options->engine,
                 "direct (default): the assembled M, C, G, K;\n"
                 "simbody: the Simbody plugin's linearisation;\n"
                 "both: direct's results, and the two compared at\n"
                 "the design speed (exit status 3 if they differ by\n"
                 "more than --tolerance). With a\n"
                 "<controlled_magnetic_bearing>: direct gives the\n"
                 "closed-loop poles and stability margins, simbody\n"
                 "the poles only, both direct's and the poles compared")
      ->check(CLI::IsMember({"direct", "simbody", "both"}))
      ->type_name("NAME");
  app.add_option("--tolerance", options->tolerance,
                 "with --engine both: the largest relative difference\n"
                 "of the natural frequencies (or of the closed-loop\n"
                 "poles) that counts as agreement\n"
                 "(default 1e-3)")
      ->check(positiveNumber())
      ->type_name("F");
  app.add_option_function<std::string>(
         "--set",
         [options](const std::string& text) { options->overrides.push_back(parseOverrideArgument(text)); },
         "override a model value, e.g.\n"
         "--set amb_nde.stiffness=1e7, --set rotor.spin=10000rpm\n"
         "(as for 'rotordrop run'). Repeatable; a later value\n"
         "wins.")
      ->type_name("PATH=VALUE")
      ->trigger_on_parse();
  app.add_option("--out", options->out_dir,
                 "results folder (default:\n"
                 "results/<model file stem>_modes; with --set\n"
                 "results/<model file stem>-<8 hex digits>_modes, the\n"
                 "digits a hash of the sorted overrides, as for 'run')")
      ->type_name("DIR");
  // Two flags rather than "--plot,!--no-plot", whose help would read
  // "--plot,--no-plot{false}"; the later one on the command line wins.
  app.add_flag_callback("--plot", [options] { options->plot = true; },
                        "draw the figures with gnuplot (the default; needs\n"
                        "gnuplot on PATH, else the numbers are written and\n"
                        "the exit status is 4)")
      ->trigger_on_parse();
  app.add_flag_callback("--no-plot", [options] { options->plot = false; },
                        "write the numbers only")
      ->trigger_on_parse();
  return [options] { return runModes(*options); };
}

const CommandRegistration registration{
    {"modes", "modes, Campbell diagram and critical speeds of the levitated rotor (closed-loop poles on controlled AMBs)", setupModes}};

}  // namespace
}  // namespace rotordrop::app
