#pragma once
// What a ring contact of the direct engine is at one state: its kinematics
// and forces (DirectFormulation::evaluateContact).

namespace rotordrop::direct {

/// Kinematics and forces of one ring contact at one state, exactly as
/// docs/theory.md defines them (contact point midway between the surfaces).
struct ContactEvaluation {
  double penetration_m = 0;        // delta = d - c (negative: open gap)
  double penetration_rate_m_s = 0; // n . (v_shaft - v_ring)
  double normal_x = 1, normal_y = 0;  // n, from ring centre towards shaft centre
  double normal_force_N = 0;       // N >= 0
  double friction_force_N = 0;     // F_t on the shaft along t = (-n_y, n_x)
  double slip_velocity_m_s = 0;    // shaft surface relative to ring surface along t
  double shaft_arm_m = 0;          // a_s = R - delta/2
  double ring_arm_m = 0;           // a_r = R + c + delta/2
  double bristle_rate_m_s = 0;     // ds/dt (stick-slip only)
  double sliding_rate_1_s = 0;     // dsigma/dt (stick-slip only)
};

}  // namespace rotordrop::direct
