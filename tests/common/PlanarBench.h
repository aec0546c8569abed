#pragma once
// A small Simbody system for force-element tests: bodies of 2 kg on planar
// mobilizers from Ground (q = theta, x, y; u = w, vx, vy), no gravity.

#include <vector>

#include <Simbody.h>

namespace rotordrop::test {

namespace planar_bench_detail {
using namespace SimTK;
struct PlanarBench {
  MultibodySystem system;
  SimbodyMatterSubsystem matter{system};
  GeneralForceSubsystem forces{system};
  std::vector<MobilizedBody::Planar> bodies;
  explicit PlanarBench(int body_count) {
    for (int i = 0; i < body_count; ++i)
      bodies.emplace_back(matter.updGround(), Transform(),
                          Body::Rigid(MassProperties(2, Vec3(0), Inertia(0.1))), Transform());
  }
  // q = (theta, x, y), u = (w, vx, vy) per body.
  State at(const std::vector<Vec3>& q, const std::vector<Vec3>& u) {
    State state = system.realizeTopology();
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      bodies[i].setQ(state, q[i]);
      bodies[i].setU(state, u[i]);
    }
    system.realize(state, Stage::Velocity);
    return state;
  }
  // (torque z, force x, force y) the element applies to body i, about its origin.
  Vec3 load(const Force& force, const State& state, int i) {
    Vector_<SpatialVec> body_forces(matter.getNumBodies(), SpatialVec(Vec3(0), Vec3(0)));
    Vector_<Vec3> particle_forces(0);
    Vector mobility_forces(matter.getNumMobilities(), 0.0);
    force.calcForceContribution(state, body_forces, particle_forces, mobility_forces);
    const SpatialVec& f = body_forces[bodies[i].getMobilizedBodyIndex()];
    return Vec3(f[0][2], f[1][0], f[1][1]);
  }
};
}  // namespace planar_bench_detail

using planar_bench_detail::PlanarBench;

}  // namespace rotordrop::test
