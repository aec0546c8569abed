#include "rotordrop/simbody/RotorNodeBody.h"

#include "rotordrop/simbody/NodeMobilizer.h"

#include <cmath>
#include <stdexcept>

namespace rotordrop {

using namespace SimTK;

namespace {

Body::Rigid nodeBody(const NodeMassProperties& p, const std::string& name) {
  if (!(p.mass_kg > 0) || !(p.diametral_inertia_kg_m2 > 0) || !(p.polar_inertia_kg_m2 >= 0))
    throw std::invalid_argument("rotor node '" + name +
                                "' needs a positive mass and diametral inertia");
  // Ip <= 2 Id is the triangle inequality of a body symmetric about z; a
  // thin disk and the lumped shaft slice (rho J L/2 = 2 rho I L/2) sit on it.
  if (p.polar_inertia_kg_m2 > 2 * p.diametral_inertia_kg_m2 * (1 + 1e-12))
    throw std::invalid_argument("rotor node '" + name + "': polar inertia " +
                                std::to_string(p.polar_inertia_kg_m2) +
                                " kg m^2 exceeds twice its diametral inertia (no rigid body has that)");
  const double e = p.unbalance_kg_m / p.mass_kg;
  const Vec3 mass_centre(e * std::cos(p.unbalance_phase_rad), e * std::sin(p.unbalance_phase_rad), 0);
  const Inertia central(p.diametral_inertia_kg_m2, p.diametral_inertia_kg_m2,
                        p.polar_inertia_kg_m2);
  return Body::Rigid(
      MassProperties(p.mass_kg, mass_centre, central.shiftFromMassCenter(mass_centre, p.mass_kg)));
}

// x -> y exactly (a quarter turn about z written out, so that no cos(pi/2)
// round-off tilts the y slider).
const Rotation& quarterTurnAboutZ() {
  static const Rotation rotation(Mat33(0, -1, 0,  //
                                       1, 0, 0,   //
                                       0, 0, 1),
                                 true);
  return rotation;
}

}  // namespace

RotorNodeBody::RotorNodeBody(MobilizedBody& housing, double position_m,
                             const NodeMassProperties& mass_properties, const std::string& name,
                             Realisation realisation)
    : name_(name), position_m_(position_m), realisation_(realisation) {
  const Body::Rigid node = nodeBody(mass_properties, name);
  const Transform on_axis(Vec3(0, 0, position_m));
  if (realisation == Realisation::SingleBody) {
    body_ = NodeMobilizer(housing, on_axis, node, Transform());
    return;
  }
  MobilizedBody::Slider x(housing, on_axis, Body::Massless(), Transform());
  MobilizedBody::Slider y(x, Transform(quarterTurnAboutZ()), Body::Massless(),
                          Transform(quarterTurnAboutZ()));
  tilt_ = MobilizedBody::Universal(y, Transform(), Body::Massless(), Transform());
  body_ = MobilizedBody::Pin(tilt_, Transform(), node, Transform());
  x_ = x;
  y_ = y;
}

const MobilizedBody& RotorNodeBody::mobilizer(Dof dof) const {
  if (realisation_ == Realisation::SingleBody) return body_;
  switch (dof) {
    case X: return x_;
    case Y: return y_;
    case Tilt1:
    case Tilt2: return tilt_;
    case Spin: return body_;
  }
  throw std::invalid_argument("RotorNodeBody: unknown degree of freedom");
}

int RotorNodeBody::coordinateIndex(Dof dof) const {
  if (realisation_ == Realisation::SingleBody) return dof;
  return dof == Tilt2 ? 1 : 0;
}

GeneralizedCoordinate RotorNodeBody::coordinate(Dof dof) const {
  static const char* const names[] = {"x", "y", "theta_x", "theta_y", "spin"};
  return {mobilizer(dof), coordinateIndex(dof), coordinateIndex(dof),
          name_ + "." + names[dof]};
}

double RotorNodeBody::getQ(const State& state, Dof dof) const {
  return mobilizer(dof).getOneQ(state, coordinateIndex(dof));
}
void RotorNodeBody::setQ(State& state, Dof dof, double value) const {
  mobilizer(dof).setOneQ(state, coordinateIndex(dof), value);
}
double RotorNodeBody::getU(const State& state, Dof dof) const {
  return mobilizer(dof).getOneU(state, coordinateIndex(dof));
}
void RotorNodeBody::setU(State& state, Dof dof, double value) const {
  mobilizer(dof).setOneU(state, coordinateIndex(dof), value);
}

Vec2 RotorNodeBody::getLateralPosition(const State& state) const {
  return {getQ(state, X), getQ(state, Y)};
}

double RotorNodeBody::getSpinRate(const State& state) const {
  const MobilizedBody& housing = mobilizer(X).getParentMobilizedBody();
  const Vec3 relative = body_.getBodyAngularVelocity(state) - housing.getBodyAngularVelocity(state);
  return ~relative * Vec3(body_.getBodyRotation(state).z());
}

}  // namespace rotordrop
