<?xml version="1.0" encoding="UTF-8"?>
<!--
  The fluid-film bearing test rig of the seed paper ("Transient drop analysis
  of auxiliary bearings in fluid film/magnetic bearing supported rotor"),
  Table 1: three rotor stations M1 M2 M3, two auxiliary-bearing races under M1
  and M3, magnetic bearings at the ends, the tested journal bearing in the
  middle. Both AMBs fail at 0.1 s; the run ends at 0.3 s.

  The paper's case A ("first case with journal bearing") is this file with
  Cb = 200 N*s/m; this base keeps Cb = 1000 N*s/m and the journal bearing
  active, and the case files in cases/ change only what differs.

  Geometry the paper omits, and what we fixed:
  - Shaft radius: not given. We use 63.5 mm (a 5 in shaft) at every station;
    it only enters the friction moment arms and the ring radii.
  - Auxiliary-bearing radial clearance: not given (the text says such
    clearances are typically half the AMB air gap). We use 0.25 mm.
  - Journal-bearing radial clearance: not given; the text says it is larger
    than the auxiliary clearance, to protect the babbitt. We use 0.30 mm and
    model the bore as a ring fixed in the housing (jb_bore) with the same
    contact constants as the auxiliary bearings.
  - Gravity direction: the paper's equations put the weight along X, which
    its figures show as vertical downward; so gravity is 9.81 m/s^2 along +x.
  - Race drag radius: defaults to the ring radius (shaft radius + clearance).
  Units the paper prints wrongly: Cc "200 N/m" is a damping, 200 N*s/m; Cbθ
  "1e-4 N.s/m" damps race spin, so it is 1e-4 N*m*s/rad.
-->
<rotordrop format="1" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="rotordrop-model.xsd" title="Fluid film test rig (paper Table 1): AMBs fail at 0.1 s, journal bearing active, Kb 1e7 N/m, Cb 1000 N*s/m">
  <gravity x="9.81" y="0"/>

  <!-- Rotor stations: 14.9 kg each; J 0.083 / 0.149 / 0.083 kg*m^2; the
       unbalance e_u = 5.73e-7 m sits on the central mass only. -->
  <station name="M1" mass="14.9" polar_inertia="0.083" shaft_radius="63.5 mm" spin="22000 rpm"/>
  <station name="M2" mass="14.9" polar_inertia="0.149" unbalance="5.73e-7" shaft_radius="63.5 mm" spin="22000 rpm"/>
  <station name="M3" mass="14.9" polar_inertia="0.083" shaft_radius="63.5 mm" spin="22000 rpm"/>

  <!-- Auxiliary-bearing inner races M4 (under M1) and M5 (under M3), at rest. -->
  <race name="race1" mass="2" polar_inertia="0.01"/>
  <race name="race3" mass="2" polar_inertia="0.01"/>

  <shaft name="shaft" stations="M1 M2 M3"
         bending_stiffness="114e6" bending_damping="1646.9"
         torsional_stiffness="1e6" torsional_damping="15.56"/>

  <magnetic_bearing name="amb1" station="M1" stiffness="1.75e7" damping="1000"/>
  <magnetic_bearing name="amb3" station="M3" stiffness="1.75e7" damping="1000"/>

  <!-- The tested journal bearing; cross-coupled terms keep their sign. -->
  <fluid_film_bearing name="jb" station="M2"
                      kxx="2.17e9" kxy="2.31e6" kyx="13.86e6" kyy="2.17e9"
                      cxx="803e3" cxy="2276" cyx="-210" cyy="803e3"/>

  <race_support name="aux1" race="race1" stiffness="1e7" damping="1000"
                torsional_damping="1e-4" drag_coefficient="0.0015"/>
  <race_support name="aux3" race="race3" stiffness="1e7" damping="1000"
                torsional_damping="1e-4" drag_coefficient="0.0015"/>

  <!-- Shaft-in-race contacts, the paper's linear law (eq. 8). -->
  <ring_contact name="contact1" station="M1" race="race1" clearance="0.25 mm"
                stiffness="5e8" damping="200" law="linear"
                friction="stick-slip" static_friction="0.5" kinetic_friction="0.2"/>
  <ring_contact name="contact3" station="M3" race="race3" clearance="0.25 mm"
                stiffness="5e8" damping="200" law="linear"
                friction="stick-slip" static_friction="0.5" kinetic_friction="0.2"/>
  <!-- The journal-bearing bore, fixed in the housing (no race). -->
  <ring_contact name="jb_bore" station="M2" clearance="0.30 mm"
                stiffness="5e8" damping="200" law="linear"
                friction="stick-slip" static_friction="0.5" kinetic_friction="0.2"/>

  <!-- The drop: both magnetic bearings lose power. -->
  <failure time="0.1" elements="amb1 amb3"/>

  <!-- 0.3 s as in the paper; its fixed step was 1e-5 s. -->
  <simulation end_time="0.3" output_interval="1e-4" integrator="rk-merson"
              accuracy="1e-6" step="1e-5"/>
</rotordrop>
