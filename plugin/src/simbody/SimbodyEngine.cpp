#include "rotordrop/simbody/SimbodyEngine.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "rotordrop/model/StepSizeBound.h"
#include "rotordrop/simbody/SimbodyLiveView.h"
#include "rotordrop/simbody/SimbodyRotorModel.h"
#include "rotordrop/trajectory/OutputGrid.h"
#include "rotordrop/trajectory/StepHistoryRecorder.h"

namespace rotordrop {

using namespace SimTK;

namespace {

std::string formatNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

struct ConfiguredIntegrator {
  std::unique_ptr<Integrator> integrator;
  std::string description;
};

ConfiguredIntegrator makeIntegrator(MultibodySystem& system, const SimulationSettings& settings) {
  ConfiguredIntegrator made;
  const std::string step = formatNumber(settings.fixed_step_s) + " s";
  const std::string accuracy = formatNumber(settings.accuracy);
  switch (settings.integrator) {
    case IntegratorKind::RungeKutta3Fixed:
      made.integrator = std::make_unique<RungeKutta3Integrator>(system);
      made.integrator->setFixedStepSize(settings.fixed_step_s);
      made.description = "Simbody RK3, fixed step " + step;
      break;
    case IntegratorKind::RungeKuttaMersonFixed:
      made.integrator = std::make_unique<RungeKuttaMersonIntegrator>(system);
      made.integrator->setFixedStepSize(settings.fixed_step_s);
      made.description = "Simbody RK-Merson, fixed step " + step;
      break;
    case IntegratorKind::CPodes:
      made.integrator = std::make_unique<CPodesIntegrator>(system, CPodes::BDF, CPodes::Newton);
      made.integrator->setAccuracy(settings.accuracy);
      made.description = "Simbody CPodes BDF/Newton, accuracy " + accuracy;
      break;
    case IntegratorKind::CPodesThenRungeKuttaMerson:
      made.integrator = std::make_unique<CPodesIntegrator>(system, CPodes::BDF, CPodes::Newton);
      made.integrator->setAccuracy(settings.accuracy);
      made.description = "Simbody CPodes BDF/Newton until the first failure, then RK-Merson adaptive, accuracy " +
                         accuracy;
      break;
    case IntegratorKind::RungeKuttaMersonAdaptive:
    case IntegratorKind::RungeKutta4Fixed:
    case IntegratorKind::DormandPrinceAdaptive:
      made.integrator = std::make_unique<RungeKuttaMersonIntegrator>(system);
      made.integrator->setAccuracy(settings.accuracy);
      made.description = "Simbody RK-Merson adaptive, accuracy " + accuracy;
      if (settings.integrator != IntegratorKind::RungeKuttaMersonAdaptive)
        made.description += " (the model's integrator is direct-engine only)";
      break;
  }
  return made;
}

/// Kinetic energy and the power of every applied force (gravity included) at
/// a state realized to Dynamics: what the step history's energy balance needs.
struct PowerState {
  double kinetic_J = 0, power_W = 0;
};

PowerState powerOf(const MultibodySystem& system, const SimbodyMatterSubsystem& matter,
                   const State& state) {
  PowerState out;
  out.kinetic_J = matter.calcKineticEnergy(state);
  const Vector_<SpatialVec>& body_forces = system.getRigidBodyForces(state, Stage::Dynamics);
  for (MobilizedBodyIndex b(1); b < matter.getNumBodies(); ++b) {
    const MobilizedBody& body = matter.getMobilizedBody(b);
    // Spatial forces act at the body origin, expressed in Ground.
    out.power_W += ~body_forces[b][0] * body.getBodyAngularVelocity(state) +
                   ~body_forces[b][1] * body.getBodyOriginVelocity(state);
  }
  out.power_W += ~system.getMobilityForces(state, Stage::Dynamics) * state.getU();
  return out;
}

/// The continuous state of one step end, for the step interpolant.
struct StepEnd {
  double time_s = 0;
  Vector y, ydot;
};

/// What to tell the user when Simbody stopped: where, and which setting
/// most likely did it.
std::string failureMessage(const SimulationSettings& settings, const std::string& reason,
                           double time_s) {
  std::string message = "simbody engine: the run failed at t = " + formatNumber(time_s) +
                        " s: " + reason + ". ";
  switch (settings.integrator) {
    case IntegratorKind::RungeKutta3Fixed:
    case IntegratorKind::RungeKuttaMersonFixed:
      message += "simulation.step = " + formatNumber(settings.fixed_step_s) +
                 " s is likely above the stability limit of the stiffest element; use a smaller "
                 "simulation.step or the adaptive integrator rk-merson";
      break;
    default:
      message += "check simulation.accuracy (" + formatNumber(settings.accuracy) +
                 ") and the stiffest element, e.g. a contact stiffness far above the others";
  }
  return message;
}

bool isFiniteState(const State& state) {
  const Vector& y = state.getY();
  for (int i = 0; i < y.size(); ++i)
    if (!std::isfinite(y[i])) return false;
  return true;
}

}  // namespace

namespace {
Trajectory simulate(const ModelDescription& model, const ProgressCallback& progress,
                    const LiveViewSettings* live_view);
}  // namespace

Trajectory simulateWithSimbody(const ModelDescription& model, const ProgressCallback& progress) {
  return simulate(model, progress, nullptr);
}

Trajectory simulateWithSimbody(const ModelDescription& model, const ProgressCallback& progress,
                               const LiveViewSettings& live_view) {
  return simulate(model, progress, &live_view);
}

namespace {

Trajectory simulate(const ModelDescription& model, const ProgressCallback& progress,
                    const LiveViewSettings* live_view) {
  const auto wall_start = std::chrono::steady_clock::now();
  SimbodyRotorModel rotor(model);
  // Only watches: it reads the states the loop below reaches and changes none.
  std::unique_ptr<LiveRotorView> view;
  if (live_view) view = std::make_unique<LiveRotorView>(rotor, *live_view);
  const SimulationSettings& settings = model.simulation;
  auto configured = makeIntegrator(rotor.system(), settings);
  std::unique_ptr<Integrator> owned_integrator = std::move(configured.integrator);
  const double end = settings.end_time_s;
  const double dt_out = settings.output_interval_s;
  // Adaptive kinds are bounded by the model's contacts (never by the output
  // interval); a fixed step is the user's to choose.
  const bool fixed_step = settings.integrator == IntegratorKind::RungeKutta3Fixed ||
                          settings.integrator == IntegratorKind::RungeKuttaMersonFixed;
  const double max_step_s = maximumStepSize(model);
  auto prepare = [&](Integrator& integrator, const State& start) {
    integrator.setFinalTime(end);
    // Every internal step comes back to us (for the step history and the
    // interpolated output samples); output times are never landed on, so
    // that they change nothing.
    integrator.setReturnEveryInternalStep(true);
    if (!fixed_step && std::isfinite(max_step_s)) integrator.setMaximumStepSize(max_step_s);
    integrator.initialize(start);
  };
  prepare(*owned_integrator, rotor.makeInitialState());
  // cpodes-rk-merson: the explicit method takes over at the first failure.
  double switch_time_s = Infinity;
  if (settings.integrator == IntegratorKind::CPodesThenRungeKuttaMerson)
    for (const FailureEvent& failure : model.failures) switch_time_s = std::min(switch_time_s, failure.time_s);
  // Steps and evaluations of the integrators already retired.
  long long retired_steps = 0, retired_realizations = 0;

  const MultibodySystem& system = rotor.system();
  auto totalSteps = [&] { return retired_steps + owned_integrator->getNumStepsTaken(); };
  auto totalRealizations = [&] { return retired_realizations + owned_integrator->getNumRealizations(); };
  Trajectory trajectory = rotor.emptyTrajectory();
  auto& statistics = trajectory.statistics;
  statistics.engine = "simbody";
  statistics.integrator = configured.description;
  OutputGrid grid(end, dt_out);
  trajectory.samples.reserve(static_cast<std::size_t>(grid.count() + 1));

  StepHistoryRecorder recorder(trajectory.station_names.size(), trajectory.race_names.size(),
                               trajectory.contact_names.size());
  // The energies of the power channels, integrated over the steps, follow the
  // elements' channels.
  const std::vector<OutputChannel> energy_channels = recorder.trackEnergies(trajectory.channels);
  trajectory.channels.insert(trajectory.channels.end(), energy_channels.begin(),
                             energy_channels.end());
  StepEnd previous, current;
  auto keep = [&](StepEnd& into, const State& state) {
    system.realize(state, Stage::Acceleration);
    into.time_s = state.getTime();
    into.y = state.getY();
    into.ydot = state.getYDot();
  };
  // Output samples and contact onsets between step ends come from the cubic
  // Hermite interpolant of the step, the interpolation Simbody's own
  // integrators use, evaluated in a scratch state of ours: asking the
  // integrator for interpolated reports copies the whole State per report
  // (docs/performance.md). The scratch copy is refreshed after every event,
  // so that it carries the current failure flags; between events only its
  // time and continuous variables change.
  State scratch;
  auto interpolateInto = [&](double t) {
    const double h = current.time_s - previous.time_s;
    const CubicHermiteWeights w = cubicHermiteWeights(h > 0 ? (t - previous.time_s) / h : 1.0);
    scratch.setTime(t);
    // In place, each element summed in the order of the vector expression
    // h00 y0 + h10 h y0' + h01 y1 + h11 h y1' (the same bits), without its
    // three temporary vectors.
    const double a0 = w.h00, a1 = w.h10 * h, a2 = w.h01, a3 = w.h11 * h;
    Vector& y = scratch.updY();
    // Through the data pointers where the vectors are contiguous (always, for
    // a State's y and our own copies): element access in a Simbody built
    // without NDEBUG is a checked call per element.
    if (y.hasContiguousData() && previous.y.hasContiguousData() &&
        previous.ydot.hasContiguousData() && current.y.hasContiguousData() &&
        current.ydot.hasContiguousData()) {
      double* out = y.updContiguousScalarData();
      const double *y0 = previous.y.getContiguousScalarData(),
                   *f0 = previous.ydot.getContiguousScalarData(),
                   *y1 = current.y.getContiguousScalarData(),
                   *f1 = current.ydot.getContiguousScalarData();
      for (int i = 0; i < y.size(); ++i) out[i] = a0 * y0[i] + a1 * f0[i] + a2 * y1[i] + a3 * f1[i];
      return;
    }
    for (int i = 0; i < y.size(); ++i)
      y[i] = a0 * previous.y[i] + a1 * previous.ydot[i] + a2 * current.y[i] + a3 * current.ydot[i];
  };
  auto interpolant = [&](double t) {
    interpolateInto(t);
    system.realize(scratch, Stage::Velocity);
    return rotor.sample(scratch);
  };
  // A contact's onset or release is searched for with its penetration only:
  // positions, no velocities, forces or channels.
  const std::vector<RingContact>& contacts = rotor.contacts();
  auto penetration = [&](std::size_t contact, double t) {
    interpolateInto(t);
    system.realize(scratch, Stage::Position);
    return contacts[contact].calcPenetration(scratch);
  };
  auto restartRecorder = [&](const State& state) {
    keep(current, state);
    scratch = state;
    const PowerState power = powerOf(system, rotor.matter(), state);
    recorder.restart(rotor.sample(state), power.kinetic_J, power.power_W);
  };
  auto emitOutputsUpTo = [&](const State& step_end) {
    grid.takeUpTo(step_end.getTime(), [&](long long k, double t_output, bool at_step_end) {
      trajectory.samples.push_back(at_step_end ? rotor.sample(step_end) : interpolant(t_output));
      recorder.appendEnergies(trajectory.samples.back(), interpolant);
      if (progress && grid.reportsProgress(k)) progress(t_output, end);
    });
  };
  auto recordStep = [&](const State& step_end) {
    if (!(step_end.getTime() > current.time_s)) return;
    previous = current;
    keep(current, step_end);
    emitOutputsUpTo(step_end);
    const PowerState power = powerOf(system, rotor.matter(), step_end);
    recorder.step(rotor.sample(step_end), power.kinetic_J, power.power_W, interpolant, penetration);
  };

  double last_event_time = NaN;
  Array_<EventId> scheduled_ids;
  HandleEventsOptions handle_options(owned_integrator->getConstraintToleranceInUse());
  auto fail = [&](const std::string& reason, double time_s) {
    statistics.steps_taken = totalSteps();
    statistics.rhs_evaluations = totalRealizations();
    trajectory.step_history = recorder.finish();
    throw SimulationFailed(failureMessage(settings, reason, time_s), time_s, trajectory);
  };
  try {
    restartRecorder(owned_integrator->getState());
    emitOutputsUpTo(owned_integrator->getState());
    while (!owned_integrator->isSimulationOver()) {
      Integrator& integrator = *owned_integrator;
      const State& now = integrator.getState();
      double next_event = Infinity;
      system.realize(now, Stage::Time);
      system.calcTimeOfNextScheduledEvent(now, next_event, scheduled_ids,
                                          last_event_time != now.getTime());
      // The only report asked for is the end: every step comes back anyway.
      const Integrator::SuccessfulStepStatus status =
          integrator.stepTo(end, std::min(next_event, end));
      const State& reached = integrator.getState();
      if (!isFiniteState(reached)) fail("the state became non-finite", current.time_s);
      switch (status) {
        case Integrator::ReachedReportTime:
        case Integrator::TimeHasAdvanced:
        case Integrator::ReachedScheduledEvent:
          recordStep(reached);
          if (view) view->show(reached);
          break;
        case Integrator::ReachedEventTrigger: {
          // A failure's condition was met (FailureTrigger.h): the step ends
          // at the end of the event window, where the handler acts.
          State& at_event = integrator.updAdvancedState();
          recordStep(at_event);
          HandleEventsResults results;
          system.handleEvents(at_event, Event::Cause::Triggered, integrator.getTriggeredEvents(),
                              handle_options, results);
          integrator.reinitialize(results.getLowestModifiedStage(),
                                  results.getExitStatus() == HandleEventsResults::ShouldTerminate);
          restartRecorder(integrator.getAdvancedState());
          if (integrator.getAdvancedState().getTime() >= end) break;
          continue;
        }
        case Integrator::EndOfSimulation:
        case Integrator::StartOfContinuousInterval:
        case Integrator::ReachedStepLimit:
          break;
        default:
          fail("the integrator returned an unexpected status (" +
                   Integrator::getSuccessfulStepStatusString(status) + ")",
               reached.getTime());
      }
      // Decided by the time reached, not by the status: CPodes reports a
      // step that ends on the event or final time as a report time, and
      // keeps doing so instead of announcing the end.
      if (reached.getTime() >= end) break;
      if (reached.getTime() >= next_event) {
        HandleEventsResults results;
        system.handleEvents(integrator.updAdvancedState(), Event::Cause::Scheduled,
                            scheduled_ids, handle_options, results);
        last_event_time = reached.getTime();
        const bool terminate = results.getExitStatus() == HandleEventsResults::ShouldTerminate;
        if (last_event_time >= switch_time_s && !terminate) {
          // The event changed the state (an element failed); the new
          // integrator starts from it as from an initial state.
          const State from = integrator.getAdvancedState();
          retired_steps += integrator.getNumStepsTaken();
          retired_realizations += integrator.getNumRealizations();
          auto explicit_method = std::make_unique<RungeKuttaMersonIntegrator>(rotor.system());
          explicit_method->setAccuracy(settings.accuracy);
          owned_integrator = std::move(explicit_method);
          prepare(*owned_integrator, from);
          switch_time_s = Infinity;
        } else {
          integrator.reinitialize(results.getLowestModifiedStage(), terminate);
        }
        restartRecorder(owned_integrator->getAdvancedState());
      }
    }
  } catch (const SimulationFailed&) {
    throw;
  } catch (const std::exception& error) {
    fail(error.what(), current.time_s);
  }
  if (trajectory.samples.empty() || trajectory.samples.back().time_s < end)
  {
    trajectory.samples.push_back(rotor.sample(owned_integrator->getState()));
    recorder.appendEnergies(trajectory.samples.back(), interpolant);  // at the last step end
  }
  if (progress) progress(end, end);

  trajectory.step_history = recorder.finish();
  trajectory.failures = rotor.failureRecords(owned_integrator->getState());
  statistics.steps_taken = totalSteps();
  statistics.rhs_evaluations = totalRealizations();
  statistics.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return trajectory;
}

}  // namespace

}  // namespace rotordrop
