<?xml version="1.0" encoding="UTF-8"?>
<!--
  drop_controlled_ambs.xml with the controller a real AMB loop would use: the
  same PID, but its derivative rolled off above 3 kHz, given to rotordrop as
  a transfer function (docs/model-format.md, controller="transfer_function";
  docs/theory.md, "Transfer-function controller"). An ideal derivative
  amplifies sensor noise without bound; a digital AMB controller filters it.
  Everything else - magnets, amplifier, coils, sensors, the power loss at
  0.1 s - is as in drop_controlled_ambs.xml (see there for every choice).

  C(s) = kp + kI / s + kd s / (s / p + 1), with kp = 7.45e4 A/m,
  kI = 7.45e5 A/(m s), kd = 60 A s/m as there and the filter pole
  p = 2 pi 3000 Hz = 18850 1/s, multiplied out over s (s + p):
    numerator   (kp + kd p) s^2 + (kp p + kI) s + kI p
              = 1.2055e6 s^2 + 1.405070e9 s + 1.404325e10   [A/m times s^k]
    denominator s^2 + p s + 0 = 1 18850 0
  The denominator's zero constant term is the integrator: the rotor still
  starts centred on its sensors. The filter's lag at the 80 Hz crossover is
  atan(80/3000) = 1.5 deg, so `rotordrop modes` gives each loop about the
  same margins as the ideal PID (phase margin about 40 deg, |S| 1.8).
-->
<rotordrop format="1" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="../rotordrop-model.xsd" title="Compressor rotor, 192 kg, 12 000 rpm, on controlled AMBs with a filtered PID (a transfer function) that lose power at 0.1 s">
  <gravity x="9.81" y="0"/>

  <material name="steel" youngs_modulus="211 GPa" poisson_ratio="0.3" density="7810" stiffness_damping="2e-5"/>

  <rotor name="rotor" spin="12000 rpm" max_element_length="50 mm" mass="lumped" start="equilibrium"/>
  <section rotor="rotor" name="nde_touchdown_journal" length="70 mm" outer_diameter="80 mm" material="steel"/>
  <section rotor="rotor" name="nde_amb_journal" length="150 mm" outer_diameter="120 mm" material="steel"/>
  <section rotor="rotor" name="impeller_shaft" length="710 mm" outer_diameter="150 mm" material="steel"/>
  <section rotor="rotor" name="de_amb_journal" length="150 mm" outer_diameter="120 mm" material="steel"/>
  <section rotor="rotor" name="de_touchdown_journal" length="70 mm" outer_diameter="80 mm" material="steel"/>

  <disk name="impeller1" rotor="rotor" position="400 mm" mass="16" polar_inertia="0.30" diametral_inertia="0.16"/>
  <disk name="impeller2" rotor="rotor" position="575 mm" mass="16" polar_inertia="0.30" diametral_inertia="0.16" unbalance="2e-4"/>
  <disk name="impeller3" rotor="rotor" position="750 mm" mass="16" polar_inertia="0.30" diametral_inertia="0.16"/>
  <disk name="nde_lamination" rotor="rotor" position="145 mm" mass="7" polar_inertia="0.028" diametral_inertia="0.02"/>
  <disk name="de_lamination" rotor="rotor" position="1005 mm" mass="7" polar_inertia="0.028" diametral_inertia="0.02"/>

  <controlled_magnetic_bearing name="amb_nde" rotor="rotor" position="145 mm" sensor_position="105 mm"
                               law="nonlinear" magnet_constant="4.1667e-6" air_gap="0.5 mm" bias_current="6"
                               controller="transfer_function"
                               numerator="1.2055e6 1.405070e9 1.404325e10" denominator="1 18850 0"
                               current_limit="6" amplifier_time_constant="1e-4" coil_time_constant="4 ms"/>
  <controlled_magnetic_bearing name="amb_de" rotor="rotor" position="1005 mm" sensor_position="1045 mm"
                               law="nonlinear" magnet_constant="4.1667e-6" air_gap="0.5 mm" bias_current="6"
                               controller="transfer_function"
                               numerator="1.2055e6 1.405070e9 1.404325e10" denominator="1 18850 0"
                               current_limit="6" amplifier_time_constant="1e-4" coil_time_constant="4 ms"/>

  <race name="race_nde" mass="1.2" polar_inertia="1.5e-3"/>
  <race name="race_de" mass="1.2" polar_inertia="1.5e-3"/>
  <race_support name="support_nde" race="race_nde" stiffness="5e7" damping="2000"
                torsional_damping="1e-4" drag_coefficient="0.0015"/>
  <race_support name="support_de" race="race_de" stiffness="5e7" damping="2000"
                torsional_damping="1e-4" drag_coefficient="0.0015"/>
  <ring_contact name="touchdown_nde" rotor="rotor" position="35 mm" race="race_nde" clearance="0.25 mm"
                stiffness="1e9" damping="500" law="linear"
                friction="stick-slip" static_friction="0.3" kinetic_friction="0.15"/>
  <ring_contact name="touchdown_de" rotor="rotor" position="1115 mm" race="race_de" clearance="0.25 mm"
                stiffness="1e9" damping="500" law="linear"
                friction="stick-slip" static_friction="0.3" kinetic_friction="0.15"/>


  <failure time="0.1" elements="amb_nde amb_de"/>
  <simulation end_time="0.3" output_interval="1e-4" integrator="rk-merson" accuracy="1e-6"/>
</rotordrop>
