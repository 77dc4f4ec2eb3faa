name: stickslip
description: >
  Shor (2016) Tables 5.1-5.3: the controller comparison string (4000 ft of 5 in HWDP,
  800 ft of 6 in pipe, 200 ft of 8 in collars) in a vertical well, with per-component
  structural damping; the top drive, VFD, filters and delays of Table 5.2, the Stribeck bit of
  Table 5.3 and the controllers compared in section 5.6.
units: oilfield
well:
  plan: {type: vertical, total_depth: 5000 ft}
  hole_diameter: 8.5 in
string:
  - {kind: drill_pipe, name: HWDP 5x4.5, length: 4000 ft, od: 5 in, id: 4.5 in, material: {loss_factor: 0.01}}
  - {kind: drill_pipe, name: DP 6x4.5, length: 800 ft, od: 6 in, id: 4.5 in, material: {loss_factor: 0.02}}
  - {kind: collar, name: DC 8x2, length: 200 ft, od: 8 in, id: 2 in, material: {loss_factor: 0.1}}
  - {kind: bit, od: 8.5 in}
fluid: {density: 10 ppg}
friction: {cased: 0.2, open_hole: 0.25}
operation: {rpm: 60}
top_drive:                          # Table 5.2
  inertia: 1200 kg*m^2              # printed there as N.m
  vfd: {cutoff: 200 Hz, delay: 0 ms, torque_limit: 40000 N*m}
  encoder_filter: 4 ms              # time constant of the encoder low pass
  speed_filter: 0 ms                # additional speed low pass: none
  sensor_delay: 2 ms
  controller_delay: 0 ms
controllers:                        # section 5.6; the first is simulate's default
  stiff: {kind: pi, kp: 38000, ki: 100000}                       # Fig. 5.8a, 5.9a, 5.19
  stiff-soft: {kind: pi, kp: 3800, ki: 10000}                    # Fig. 5.8b, 5.9b
  tuned: {kind: pi, kp: 850, ki: 1061.65}                        # Fig. 5.12, 5.13a, 5.20
  tuned-off-bottom: {kind: pi, kp: 1350, ki: 2107.6875}          # Fig. 5.10a, 5.11a
  second-order: {kind: pi2, cf: 100, a1: 4, a2: 0.1, b1: 3, b2: 1}   # eq. 5.23, Fig. 5.13b, 5.21
  matching-10: {kind: impedance_matching, kp: 38000, ki: 100000, fraction: 0.10}   # Fig. 5.16a, 5.22
  matching-25: {kind: impedance_matching, kp: 38000, ki: 100000, fraction: 0.25}   # Fig. 5.16b
  matching-50: {kind: impedance_matching, kp: 38000, ki: 100000, fraction: 0.50}   # Fig. 5.15a, 5.23
  matching-100: {kind: impedance_matching, kp: 38000, ki: 100000, fraction: 1.00}  # Fig. 5.15b, 5.24
  ideal: {kind: speed}              # the top follows the set point exactly (a reference)
bit_rock:                           # Table 5.3, eq. 5.17 (the cutoff is not in the dissertation)
  kind: stribeck
  a: 100                            # N.m.rad/s
  b: 30                             # N.m.s/rad
  c: 4000                           # N.m
  cutoff_speed: 1 rpm               # stuck below 1 rpm until the torque exceeds the law there
setpoint: {kind: ramp, ramp_time: 1 s}
