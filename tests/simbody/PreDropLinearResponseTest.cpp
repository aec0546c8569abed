// Before the drop the rig is linear: static sag solves K x = F_gravity and the
// unbalance orbit solves (K - W^2 M + i W C) X = F_unbalance. The plugin's
// nonlinear simulation must settle onto both.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>

#include "common/TestModels.h"
#include "rotordrop/simbody/SimbodyEngine.h"

namespace rotordrop {
namespace {

// Lateral DOFs [x1 y1 x2 y2 x3 y3] of the three stations, pre-drop (AMBs,
// journal bearing and shaft act; the races are decoupled from the rotor).
struct LinearRotor {
  Eigen::Matrix<double, 6, 6> M, K, C;
};

LinearRotor assemble(const ModelDescription& m) {
  LinearRotor r;
  r.M.setZero();
  r.K.setZero();
  r.C.setZero();
  for (int i = 0; i < 3; ++i) r.M(2 * i, 2 * i) = r.M(2 * i + 1, 2 * i + 1) = m.stations[i].mass_kg;
  for (const auto& amb : m.magnetic_bearings) {
    const int i = m.stationIndex(amb.station);
    for (int d = 0; d < 2; ++d) {
      r.K(2 * i + d, 2 * i + d) += amb.stiffness_N_m;
      r.C(2 * i + d, 2 * i + d) += amb.damping_N_s_m;
    }
  }
  for (const auto& jb : m.fluid_film_bearings) {
    const int i = 2 * m.stationIndex(jb.station);
    r.K(i, i) += jb.kxx_N_m; r.K(i, i + 1) += jb.kxy_N_m;
    r.K(i + 1, i) += jb.kyx_N_m; r.K(i + 1, i + 1) += jb.kyy_N_m;
    r.C(i, i) += jb.cxx_N_s_m; r.C(i, i + 1) += jb.cxy_N_s_m;
    r.C(i + 1, i) += jb.cyx_N_s_m; r.C(i + 1, i + 1) += jb.cyy_N_s_m;
  }
  // The paper's eq. (1): Ks [1 -2 1]^T [1 -2 1] in each lateral direction.
  const double w[3] = {1, -2, 1};
  const auto& shaft = m.shaft_couplings.front();
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      for (int d = 0; d < 2; ++d) {
        r.K(2 * a + d, 2 * b + d) += shaft.bending_stiffness_N_m * w[a] * w[b];
        r.C(2 * a + d, 2 * b + d) += shaft.bending_damping_N_s_m * w[a] * w[b];
      }
  return r;
}

// Least-squares fit x(t) = mean + a cos(W t) + b sin(W t) over the samples.
struct HarmonicFit {
  double mean, amplitude;
};

HarmonicFit fit(const Trajectory& trajectory, double from_s, double spin, int dof) {
  std::vector<double> t, x;
  for (const auto& s : trajectory.samples) {
    if (s.time_s < from_s) continue;
    t.push_back(s.time_s);
    const auto& body = s.stations[dof / 2];
    x.push_back(dof % 2 ? body.y_m : body.x_m);
  }
  Eigen::MatrixXd A(t.size(), 3);
  Eigen::VectorXd y(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    A(i, 0) = 1;
    A(i, 1) = std::cos(spin * t[i]);
    A(i, 2) = std::sin(spin * t[i]);
    y(i) = x[i];
  }
  const Eigen::Vector3d c = A.colPivHouseholderQr().solve(y);
  return {c(0), std::hypot(c(1), c(2))};
}

TEST(PreDropLinearResponse, SagAndUnbalanceOrbitMatchTheLinearSolution) {
  ModelDescription model = test::paperRig();
  model.failures.clear();  // stay on the magnetic bearings
  model.simulation.end_time_s = 0.2;
  model.simulation.output_interval_s = 2e-5;
  model.simulation.accuracy = 1e-7;
  const Trajectory trajectory = simulateWithSimbody(model);

  const LinearRotor rotor = assemble(model);
  Eigen::Matrix<double, 6, 1> weight = Eigen::Matrix<double, 6, 1>::Zero();
  for (int i = 0; i < 3; ++i) weight(2 * i) = model.stations[i].mass_kg * 9.81;
  const Eigen::Matrix<double, 6, 1> sag = rotor.K.partialPivLu().solve(weight);

  const double spin = model.stations[1].initial_spin_rad_s;
  const double unbalance_force = model.stations[1].mass_kg *
                                 model.stations[1].unbalance_eccentricity_m * spin * spin;
  using Complex = std::complex<double>;
  Eigen::Matrix<Complex, 6, 6> dynamic_stiffness =
      rotor.K.cast<Complex>() - spin * spin * rotor.M.cast<Complex>() +
      Complex(0, spin) * rotor.C.cast<Complex>();
  Eigen::Matrix<Complex, 6, 1> force = Eigen::Matrix<Complex, 6, 1>::Zero();
  force(2) = unbalance_force;                  // x: m e W^2 cos(W t)
  force(3) = Complex(0, -1) * unbalance_force;  // y: m e W^2 sin(W t)
  const Eigen::Matrix<Complex, 6, 1> orbit = dynamic_stiffness.partialPivLu().solve(force);

  const double window_start_s = 0.2 - 20 * 2 * M_PI / spin;  // last 20 revolutions
  for (int dof = 0; dof < 6; ++dof) {
    const HarmonicFit measured = fit(trajectory, window_start_s, spin, dof);
    SCOPED_TRACE("station " + trajectory.station_names[dof / 2] + (dof % 2 ? " y" : " x"));
    if (dof % 2 == 0) {
      ASSERT_GT(sag(dof), 0);
      EXPECT_NEAR(measured.mean, sag(dof), 0.01 * sag(dof));
    }
    EXPECT_NEAR(measured.amplitude, std::abs(orbit(dof)), 0.01 * std::abs(orbit(dof)));
  }
}

}  // namespace
}  // namespace rotordrop
