#include "rotordrop/direct/DirectEngine.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "rotordrop/direct/DirectFormulation.h"
#include "rotordrop/direct/DormandPrince54.h"
#include "rotordrop/direct/RungeKutta4.h"
#include "rotordrop/model/StepSizeBound.h"
#include "rotordrop/trajectory/OutputGrid.h"
#include "rotordrop/trajectory/StepHistoryRecorder.h"

#include "FailureTriggerWitness.h"

namespace rotordrop {
namespace {

using direct::DirectFormulation;

/// Something that happens at an exact time between integration intervals.
struct ScheduledEvent {
  double time_s;
  const FailureEvent* failure = nullptr;
  const StatePerturbation* perturbation = nullptr;
};

// Failures before perturbations at equal times, each in model order.
bool eventBefore(const ScheduledEvent& a, const ScheduledEvent& b) {
  if (a.time_s != b.time_s) return a.time_s < b.time_s;
  return a.failure && !b.failure;
}

std::vector<ScheduledEvent> scheduleOf(const ModelDescription& model) {
  std::vector<ScheduledEvent> events;
  // A triggered failure joins the schedule when its condition is met.
  for (const auto& f : model.failures)
    if (!f.triggered()) events.push_back({f.time_s, &f, nullptr});
  for (const auto& p : model.perturbations) events.push_back({p.time_s, nullptr, &p});
  std::stable_sort(events.begin(), events.end(), eventBefore);
  return events;
}

/// A triggered failure not yet met: its witness and the witness's value at
/// the start of the step being taken.
struct ArmedTrigger {
  direct::FailureTriggerWitness witness;
  double at_step_start = 0;
  bool met = false;
};

/// The first time in (t_start, t_end] at which witness(interpolant) >= 0,
/// given w(t_start) < 0 <= w(t_end): the Illinois variant of regula falsi on
/// the step's own interpolant, to 1e-13 s or four ulps of t (the bracket's
/// right end is returned, so the condition holds there).
template <class Witness>
double locateCrossing(double t_start, double w_start, double t_end, double w_end,
                      const Witness& witness) {
  double a = t_start, fa = w_start, b = t_end, fb = w_end;
  int side = 0;
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double tolerance = std::max(1e-13, 4 * std::numeric_limits<double>::epsilon() * std::abs(b));
    if (b - a <= tolerance) break;
    double c = b - fb * (b - a) / (fb - fa);
    // Keep the estimate strictly inside the bracket (bisect if it is not).
    if (!(c > a && c < b)) c = 0.5 * (a + b);
    const double fc = witness(c);
    if (fc >= 0) {
      b = c;
      fb = fc;
      if (side == +1) fa *= 0.5;  // Illinois: halve the end that stays
      side = +1;
    } else {
      a = c;
      fa = fc;
      if (side == -1) fb *= 0.5;
      side = -1;
    }
  }
  return b;
}

void applyEvent(const ScheduledEvent& event, DirectFormulation& formulation, Eigen::VectorXd& y) {
  if (event.failure) {
    for (const auto& name : event.failure->elements)
      if (!formulation.failElement(name, *event.failure, y))
        throw std::invalid_argument("direct engine: failure at t = " + std::to_string(event.time_s) +
                                    " names unknown element '" + name + "'");
  } else {
    const int body = formulation.bodyIndex(event.perturbation->body);
    if (body < 0)
      throw std::invalid_argument("direct engine: perturbation names unknown body '" +
                                  event.perturbation->body + "'");
    formulation.shiftBody(y, body, event.perturbation->dx_m, event.perturbation->dy_m);
  }
}

std::string formatNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

/// What to tell the user when the integration stopped: where, and which
/// setting most likely did it.
std::string failureMessage(const ModelDescription& model, const DirectFormulation& formulation,
                           const std::string& reason, double time_s) {
  const SimulationSettings& settings = model.simulation;
  std::string message = "direct engine: the run failed at t = " + formatNumber(time_s) +
                        " s: " + reason + ". ";
  const DirectFormulation::FastestElement fastest = formulation.fastestElement();
  if (settings.integrator == IntegratorKind::RungeKutta4Fixed) {
    const double stable_step_s = fastest.rate_1_s > 0 ? 2.78 / fastest.rate_1_s : 0;
    message += "simulation.step = " + formatNumber(settings.fixed_step_s) + " s";
    if (stable_step_s > 0 && settings.fixed_step_s > stable_step_s)
      message += " is above RK4's stability limit of about " + formatNumber(stable_step_s) +
                 " s set by element '" + fastest.name + "' (|lambda| = " +
                 formatNumber(fastest.rate_1_s) + " 1/s)";
    message += "; use a smaller simulation.step or the adaptive integrator dormand-prince";
  } else {
    message += "the step size collapsed: check simulation.accuracy (" +
               formatNumber(settings.accuracy) + ") and the stiffest element";
    if (!fastest.name.empty()) message += " ('" + fastest.name + "')";
    message += ", e.g. a contact stiffness far above the others";
  }
  return message;
}

/// Drives one integrator through the run. The integrator stops only at event
/// times and the end; output samples on the grid k * output_interval
/// (computed by multiplication, so they do not drift) are interpolated from
/// the step that contains them, and every accepted step feeds the step
/// history, so neither the trajectory nor the metrics depend on the grid.
template <class Integrator>
void integrate(const ModelDescription& model, DirectFormulation& formulation, Integrator& integrator,
               Trajectory& trajectory, const ProgressCallback& progress,
               const direct::StateObserver& observer) {
  const double end = model.simulation.end_time_s;
  const double dt_out = model.simulation.output_interval_s;
  if (!(end >= 0) || !(dt_out > 0))
    throw std::invalid_argument("direct engine: end time must be >= 0 and output interval > 0");
  auto rhs = [&formulation](double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt) {
    formulation.derivatives(t, y, dydt);
  };
  std::vector<ScheduledEvent> events = scheduleOf(model);
  std::size_t next_event = 0;
  Eigen::VectorXd y = formulation.initialState();
  Eigen::VectorXd scratch(y.size()), dydt(y.size());
  Eigen::VectorXd cut_state(y.size()), cut_derivative(y.size());
  double t = 0;
  std::vector<ArmedTrigger> armed;
  for (std::size_t f = 0; f < model.failures.size(); ++f)
    if (model.failures[f].triggered())
      armed.push_back({direct::FailureTriggerWitness(model, f, formulation)});
  // Applies the events due at t; a failure is recorded as it acts.
  auto applyDueEvents = [&]() {
    bool changed = false;
    while (next_event < events.size() && events[next_event].time_s <= t) {
      const ScheduledEvent& event = events[next_event++];
      applyEvent(event, formulation, y);
      if (event.failure && !event.failure->triggered())
        trajectory.failures.push_back(
            {static_cast<std::size_t>(event.failure - model.failures.data()), event.time_s});
      changed = true;
    }
    return changed;
  };
  // Triggers whose condition holds at the current state (met inside the
  // step just cut here, or already at the start of an interval) are set off:
  // the failure joins the schedule at t + delay. The others start the next
  // step from their value here.
  auto setOffTriggers = [&]() {
    for (auto it = armed.begin(); it != armed.end();) {
      const double w = it->witness(y);
      if (!(it->met || w >= 0)) {
        it->at_step_start = w;
        ++it;
        continue;
      }
      const FailureEvent& failure = model.failures[it->witness.failure()];
      const ScheduledEvent event{t + failure.delay_s, &failure, nullptr};
      events.insert(std::upper_bound(events.begin() + static_cast<std::ptrdiff_t>(next_event),
                                     events.end(), event, eventBefore),
                    event);
      trajectory.failures.push_back({it->witness.failure(), event.time_s, t});
      it = armed.erase(it);
    }
  };
  // Until nothing more is due: a failure with no delay acts at once and may
  // set off another trigger.
  auto settleEvents = [&]() {
    bool changed = false;
    for (;;) {
      changed = applyDueEvents() || changed;
      setOffTriggers();
      if (!(next_event < events.size() && events[next_event].time_s <= t)) return changed;
    }
  };
  // Events at or before the start act on the initial state; a condition
  // that holds there is met at t = 0.
  settleEvents();

  OutputGrid grid(end, dt_out);
  trajectory.samples.reserve(static_cast<std::size_t>(grid.count() + 1));

  StepHistoryRecorder recorder(trajectory.station_names.size(), trajectory.race_names.size(),
                               trajectory.contact_names.size());
  // The energies of the power channels, integrated over the steps, follow the
  // elements' channels.
  const std::vector<OutputChannel> energy_channels = recorder.trackEnergies(trajectory.channels);
  trajectory.channels.insert(trajectory.channels.end(), energy_channels.begin(),
                             energy_channels.end());
  auto restartRecorder = [&]() {
    formulation.derivatives(t, y, dydt);
    const DirectFormulation::KineticEnergyAndPower kinetic = formulation.kineticEnergyAndPower(y, dydt);
    recorder.restart(formulation.sample(t, y), kinetic.kinetic_J, kinetic.power_W);
  };
  // The step just taken, between its start and end (also for the energies
  // of the samples emitted inside it).
  const StepInterpolant interpolant = [&](double at) {
    integrator.interpolate(at, scratch);
    return formulation.sample(at, scratch);
  };
  // Onsets and releases are searched for with the contact's penetration
  // alone, without a whole (allocated) sample per probe.
  const ContactPenetrationProbe penetration = [&](std::size_t contact, double at) {
    integrator.interpolate(at, scratch);
    return formulation.contactPenetration(static_cast<int>(contact), scratch);
  };
  auto emit = [&](double time_s, const Eigen::VectorXd& state) {
    trajectory.samples.push_back(formulation.sample(time_s, state));
    if (observer) observer(time_s, state, formulation);
    // Last: its midpoint interpolation reuses scratch, which state may be.
    recorder.appendEnergies(trajectory.samples.back(), interpolant);
  };
  grid.takeUpTo(0.0, [&](long long, double, bool) { emit(0.0, y); });
  restartRecorder();

  // Made once, not per step: the step record reuses its storage.
  TrajectorySample step_end;
  auto on_step = [&](double t_start, double t_step_end, const Eigen::VectorXd& y_step_end) {
    // A trigger met inside the step ends it there: the step is cut at the
    // earliest crossing, located on the step's interpolant, and nothing of
    // it after that time is output or recorded.
    double t_end = t_step_end;
    const Eigen::VectorXd* y_end = &y_step_end;
    for (auto& trigger : armed) {
      const double w_end = trigger.witness(y_step_end);
      if (trigger.at_step_start < 0 && w_end >= 0) {
        const double crossing = locateCrossing(
            t_start, trigger.at_step_start, t_step_end, w_end, [&](double at) {
              integrator.interpolate(at, scratch);
              return trigger.witness(scratch);
            });
        t_end = std::min(t_end, crossing);
        trigger.met = true;
      }
      trigger.at_step_start = w_end;
    }
    const bool cut = t_end < t_step_end;
    for (auto& trigger : armed) {
      if (!trigger.met || !cut) continue;
      // Met later in the step than the cut: not met yet.
      integrator.interpolate(t_end, scratch);
      trigger.met = trigger.witness(scratch) >= 0;
    }
    if (cut) {
      integrator.interpolate(t_end, cut_state);
      y_end = &cut_state;
    }
    if (cut || std::any_of(armed.begin(), armed.end(), [](const ArmedTrigger& a) { return a.met; }))
      integrator.stopAt(t_end);
    grid.takeUpTo(t_end, [&](long long k, double t_output, bool at_step_end) {
      if (at_step_end) {
        emit(t_end, *y_end);
      } else {
        integrator.interpolate(t_output, scratch);
        emit(t_output, scratch);
      }
      if (progress && grid.reportsProgress(k)) progress(t_output, end);
    });
    // The derivative at the step end first (the integrator's own, or the
    // cut's): the sample and the energies then reuse what it evaluated.
    if (cut) formulation.derivatives(t_end, *y_end, cut_derivative);
    const DirectFormulation::KineticEnergyAndPower kinetic = formulation.kineticEnergyAndPower(
        *y_end, cut ? cut_derivative : integrator.endDerivative());
    formulation.sampleInto(t_end, *y_end, step_end);
    recorder.step(step_end, kinetic.kinetic_J, kinetic.power_W, interpolant, penetration);
  };

  try {
    while (t < end) {
      const double t_stop =
          std::min(next_event < events.size() ? events[next_event].time_s : end, end);
      // Ends at t_stop, or earlier where a trigger's condition is met.
      integrator.advanceTo(rhs, t, y, t_stop, on_step);
      const bool changed = settleEvents();
      if (changed) {
        integrator.stateChanged();
        restartRecorder();
      }
    }
  } catch (const direct::IntegrationFailure& failure) {
    trajectory.step_history = recorder.finish();
    trajectory.statistics.steps_taken = integrator.steps();
    trajectory.statistics.rhs_evaluations = integrator.rhsEvaluations();
    throw SimulationFailed(failureMessage(model, formulation, failure.what(), failure.time()),
                           failure.time(),
                           trajectory);
  }
  // The end time off the output grid is sampled as well.
  if (trajectory.samples.back().time_s < end) emit(end, y);
  if (progress) progress(end, end);
  trajectory.step_history = recorder.finish();
  trajectory.statistics.steps_taken = integrator.steps();
  trajectory.statistics.rhs_evaluations = integrator.rhsEvaluations();
}

}  // namespace

Trajectory simulateDirect(const ModelDescription& model, const ProgressCallback& progress) {
  return direct::simulateDirectObserved(model, {}, progress);
}

Trajectory direct::simulateDirectObserved(const ModelDescription& model, const StateObserver& observer,
                                          const ProgressCallback& progress) {
  const auto wall_start = std::chrono::steady_clock::now();
  DirectFormulation formulation(model);
  Trajectory trajectory;
  for (const auto& s : model.stations) trajectory.station_names.push_back(s.name);
  for (const auto& r : model.races) trajectory.race_names.push_back(r.name);
  for (const auto& c : model.ring_contacts) trajectory.contact_names.push_back(c.name);
  trajectory.channels = formulation.channels();
  trajectory.statistics.engine = "direct";

  const SimulationSettings& settings = model.simulation;
  std::ostringstream name;
  if (settings.integrator == IntegratorKind::RungeKutta4Fixed) {
    name << "rk4 (fixed step " << settings.fixed_step_s << " s)";
    trajectory.statistics.integrator = name.str();
    direct::RungeKutta4 integrator(formulation.stateSize(), settings.fixed_step_s);
    integrate(model, formulation, integrator, trajectory, progress, observer);
  } else {
    // Every other kind (the Simbody ones included) runs on Dormand-Prince.
    name << "dormand-prince 5(4) (accuracy " << settings.accuracy << ")";
    trajectory.statistics.integrator = name.str();
    const Eigen::VectorXd atol = settings.accuracy * formulation.stateScales();
    // The step is bounded by the model's contacts, never by the output
    // interval, so that no impact is stepped over and sampling changes nothing.
    const double max_step_s = std::min(maximumStepSize(model), std::max(settings.end_time_s, 1e-9));
    direct::DormandPrince54 integrator(atol, settings.accuracy, std::min(1e-6, max_step_s),
                                       max_step_s);
    integrate(model, formulation, integrator, trajectory, progress, observer);
  }
  trajectory.statistics.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return trajectory;
}

}  // namespace rotordrop
