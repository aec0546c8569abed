#include "rotordrop/simbody/SimbodyEngine.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "rotordrop/simbody/SimbodyRotorModel.h"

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

}  // namespace

Trajectory simulateWithSimbody(const ModelDescription& model, const ProgressCallback& progress) {
  const auto wall_start = std::chrono::steady_clock::now();
  SimbodyRotorModel rotor(model);
  const SimulationSettings& settings = model.simulation;
  auto configured = makeIntegrator(rotor.system(), settings);
  Integrator& integrator = *configured.integrator;

  TimeStepper stepper(rotor.system(), integrator);
  stepper.initialize(rotor.makeInitialState());

  Trajectory trajectory = rotor.emptyTrajectory();
  const auto sample_count = static_cast<long long>(
      std::ceil(settings.end_time_s / settings.output_interval_s - 1e-9));
  trajectory.samples.reserve(sample_count + 1);
  trajectory.samples.push_back(rotor.sample(stepper.getState()));
  for (long long k = 1; k <= sample_count; ++k) {
    const double t = std::min(settings.end_time_s, k * settings.output_interval_s);
    stepper.stepTo(t);
    trajectory.samples.push_back(rotor.sample(stepper.getState()));
    if (progress) progress(t, settings.end_time_s);
  }

  auto& statistics = trajectory.statistics;
  statistics.engine = "simbody";
  statistics.integrator = configured.description;
  statistics.steps_taken = integrator.getNumStepsTaken();
  statistics.rhs_evaluations = integrator.getNumRealizations();
  statistics.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return trajectory;
}

}  // namespace rotordrop
