#pragma once
// <magnetic_pull>: the unbalanced magnetic pull of an electric machine (the
// motor of an AMB machine) on its eccentric rotor. A kind declared beside its
// element (RegisteredElements.h): this header is its description and its
// whole declaration; its laws are rotordrop/simbody/MagneticPull.h and
// src/direct/MagneticPullElement.cpp, its theory docs/theory.md "Magnetic pull".

#include <string>
#include <utility>

#include "rotordrop/model/ElementDeclaration.h"

namespace rotordrop {

/// The pull of a stator on the rotor core at a station, along the core's
/// lateral offset e from the stator centre (away from it, toward the
/// narrowing air gap):
///   |F| = k e / (1 - (e/g)^2)^(3/2)   (air gap g > 0),   |F| = k e   (g = 0),
/// k the pull's linear stiffness (a negative stiffness of the rotor's
/// lateral motion) and g the radial air gap. The law with g is the first
/// harmonic of the Maxwell stress of a constant magnetomotive force across a
/// smooth air gap g (1 - (e/g) cos(phi)) (docs/theory.md). Failing it (the
/// drive switched off) removes it.
struct MagneticPullDescription {
  std::string name;
  std::string station;
  double stiffness_N_m = 0;
  double air_gap_m = 0;
  std::string housing;
  int source_line = 0;
};

inline ElementSchema declareMagneticPull() {
  using namespace declare;
  using D = MagneticPullDescription;
  ElementSchema element = failing(attachable(
      {"magnetic_pull", true, false,
       {nameOf<D>(),
        boundReference(required("station", K::Reference, "station at the axial centre of the core"),
                       &D::station, {"station"}, "station"),
        bound(ranged(required("stiffness", K::Stiffness,
                              "k: the pull per unit eccentricity at the centre (a negative "
                              "lateral stiffness)"),
                     kNonNegative, "a pull stiffness"),
              &D::stiffness_N_m),
        bound(ranged(optional("air_gap", K::Length, "0",
                              "g: the radial air gap, where the pull grows without bound; 0: the "
                              "linear pull k e"),
                     kNonNegative, "an air gap"),
              &D::air_gap_m),
        housingAttribute("the stator", &D::housing)},
       "unbalanced magnetic pull of an electric machine's stator on the eccentric rotor: a "
       "force along the eccentricity"},
      "station"));
  element.channels = {{"force_x", "N", "the pull on the rotor, stator x"},
                      {"force_y", "N", "the pull on the rotor, stator y"}};
  return registeredIn<D>(std::move(element));
}

}  // namespace rotordrop
