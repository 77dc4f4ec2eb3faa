name: mobility-deep-horizontal
description: >
  Shor (2016) section 5.7.2 well 1 (Fig. 5.27-5.30, 5.33): vertical to 4000 m, a build of
  90 deg over 400 m MD (6.75 deg/30 m), a horizontal lateral to 5000 m.
  The drillstring is the same in all five mobility cases: 4700 m of 5-1/2 in 21.9 lb/ft
  drill pipe (ID 4.778 in, NC54 tool joints 7 in x 4 in, 25 lb/ft with the joints), 180 m of
  5-1/2 in heavy-weight drill pipe (ID 3.375 in, 57 lb/ft) and 120 m of 6-3/4 in x 2-13/16 in
  collars above an 8-1/2 in bit; depth sweeps lengthen the drill pipe at the top. Steel with a
  loss factor of 0.01, 1200 kg/m3 mud of 20 cP (mud damping), wall friction 0.2 in the
  9-5/8 in casing to 1500 m and 0.3 in open hole as the reversing Coulomb equivalent with an
  assumed twist amplitude of one turn (360 deg, a stick-slip cycle at 60 rpm: the bit speed
  swings by about 2 pi rad/s at the first mode's 0.13-0.3 Hz). The top drive and its chain are
  those of Shor (2016) Table 5.2; the first controller, a stiff PI, is the mobility's default.
units: si
well:
  plan: {type: horizontal, kickoff_md: 4000, build_length: 400, lateral_length: 600}
  hole_diameter: 8.5 in
  casing_shoe_md: 1500
  casing_id: 8.681 in
string:                          # one drillstring for all five mobility cases
  - {kind: drill_pipe, name: DP 5-1/2 in 21.9 lb/ft, length: 4700, od: 5.5 in, id: 4.778 in,
     weight: 25 lb/ft, joint_length: 31 ft, tool_joint: {od: 7 in, id: 4 in, length: 1.5 ft}}
  - {kind: hwdp, name: HWDP 5-1/2 in, length: 180, od: 5.5 in, id: 3.375 in, weight: 57 lb/ft}
  - {kind: collar, name: DC 6-3/4 in, length: 120, od: 6.75 in, id: 2.8125 in}
  - {kind: bit, name: PDC 8-1/2 in, od: 8.5 in}
material: {youngs_modulus: 207 GPa, shear_modulus: 79.3 GPa, density: 7850 kg/m3, loss_factor: 0.01}
fluid: {density: 1200 kg/m3, viscosity: 20 cP}
friction: {cased: 0.2, open_hole: 0.3}
operation: {bit_depth: 5000, rpm: 60, wob: 0, mode: rotating}
damping: {mud: true, coulomb: true, torsional_amplitude: 360 deg}
top_drive:
  inertia: 1200 kg*m^2
  vfd: {cutoff: 200 Hz, delay: 0 ms, torque_limit: 60000 N*m}
  encoder_filter: 4 ms
  sensor_delay: 2 ms
controllers:
  stiff: {kind: pi, kp: 38000, ki: 100000}      # Aarsnes & Shor (2018), Shor (2016) Fig. 5.8a
  tuned-3000: {kind: pi, kp: 1803, ki: 2303}     # kp = 4 Z, zero at the first mode at 3000 m (0.203 Hz)
  matching-50: {kind: impedance_matching, kp: 38000, ki: 100000, fraction: 0.5, high_pass: 1 s, low_pass: 1 s}
  ideal: {kind: speed}                           # the top follows the set point (Z_td = 0)
