#include "rotordrop/direct/DirectEngine.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "rotordrop/direct/DirectFormulation.h"
#include "rotordrop/direct/DormandPrince54.h"
#include "rotordrop/direct/RungeKutta4.h"

namespace rotordrop {
namespace {

using direct::DirectFormulation;

/// Something that happens at an exact time between integration intervals.
struct ScheduledEvent {
  double time_s;
  const FailureEvent* failure = nullptr;
  const StatePerturbation* perturbation = nullptr;
};

std::vector<ScheduledEvent> scheduleOf(const ModelDescription& model) {
  std::vector<ScheduledEvent> events;
  for (const auto& f : model.failures) events.push_back({f.time_s, &f, nullptr});
  for (const auto& p : model.perturbations) events.push_back({p.time_s, nullptr, &p});
  // Failures before perturbations at equal times, each in model order.
  std::stable_sort(events.begin(), events.end(), [](const ScheduledEvent& a, const ScheduledEvent& b) {
    if (a.time_s != b.time_s) return a.time_s < b.time_s;
    return a.failure && !b.failure;
  });
  return events;
}

void applyEvent(const ScheduledEvent& event, DirectFormulation& formulation, Eigen::VectorXd& y) {
  if (event.failure) {
    for (const auto& name : event.failure->elements)
      if (!formulation.failElement(name))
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

/// Drives one integrator through the run: output samples on the grid
/// k * output_interval (computed by multiplication, so they do not drift),
/// intervals ending exactly at every event time.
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
  const std::vector<ScheduledEvent> events = scheduleOf(model);
  std::size_t next_event = 0;
  Eigen::VectorXd y = formulation.initialState();
  double t = 0;
  // Events at or before the start act on the initial state.
  while (next_event < events.size() && events[next_event].time_s <= 0)
    applyEvent(events[next_event++], formulation, y);

  const long long output_count = static_cast<long long>(std::floor(end / dt_out + 1e-9)) + 1;
  trajectory.samples.reserve(static_cast<std::size_t>(output_count + 1));
  long long next_output = 0;
  auto outputTime = [&](long long k) { return std::min(end, static_cast<double>(k) * dt_out); };
  const long long progress_every = std::max<long long>(1, output_count / 100);

  while (true) {
    double t_output = next_output < output_count ? outputTime(next_output) : end;
    const double t_event = next_event < events.size() ? events[next_event].time_s : end;
    // An output time that equals an event time up to rounding is that time,
    // so the sample is the state just before the event (not just after).
    if (std::abs(t_output - t_event) <= 1e-13 * std::max(1.0, std::abs(t_event))) t_output = t_event;
    const double t_stop = std::min({t_output, t_event, end});
    integrator.advanceTo(rhs, t, y, t_stop);
    t = t_stop;
    // The sample at an event time is the state just before the event.
    if (next_output < output_count && t_stop == t_output) {
      trajectory.samples.push_back(formulation.sample(t, y));
      if (observer) observer(t, y, formulation);
      if (progress && next_output % progress_every == 0) progress(t, end);
      ++next_output;
    }
    bool changed = false;
    while (next_event < events.size() && events[next_event].time_s <= t_stop &&
           events[next_event].time_s <= end) {
      applyEvent(events[next_event++], formulation, y);
      changed = true;
    }
    if (changed) integrator.stateChanged();
    if (t_stop >= end) {
      // End time off the output grid: sample it as well.
      if (trajectory.samples.empty() || trajectory.samples.back().time_s < end) {
        trajectory.samples.push_back(formulation.sample(t, y));
        if (observer) observer(t, y, formulation);
      }
      break;
    }
  }
  if (progress) progress(end, end);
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
  trajectory.statistics.engine = "direct";

  const SimulationSettings& settings = model.simulation;
  std::ostringstream name;
  if (settings.integrator == IntegratorKind::RungeKutta4Fixed) {
    name << "rk4 (fixed step " << settings.fixed_step_s << " s)";
    direct::RungeKutta4 integrator(formulation.stateSize(), settings.fixed_step_s);
    integrate(model, formulation, integrator, trajectory, progress, observer);
  } else {
    // Every other kind (the Simbody ones included) runs on Dormand-Prince.
    name << "dormand-prince 5(4) (accuracy " << settings.accuracy << ")";
    const Eigen::VectorXd atol = settings.accuracy * formulation.stateScales();
    // The output interval bounds the step so that no sample is reached by
    // one huge step across a failure-free stretch.
    direct::DormandPrince54 integrator(atol, settings.accuracy, std::min(1e-6, settings.output_interval_s),
                                       settings.output_interval_s);
    integrate(model, formulation, integrator, trajectory, progress, observer);
  }
  trajectory.statistics.integrator = name.str();
  trajectory.statistics.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return trajectory;
}

}  // namespace rotordrop
