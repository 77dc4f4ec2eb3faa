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
  # Impedance matching (Fig. 5.14): the dissertation prints no filter constants. Torque high
  # pass 1 s: a stuck bit is still wound up (the top turns at 60 rpm / (1 + fraction * 1 s /
  # 0.38 s), 0.38 s the pipe's one-way travel time; 5 s would hold it 14x slower at 100 %).
  # Low pass 0.45 s, second order: Fig. 5.37's shapes (R peaks 1.21 / 1.48 at 0.77 Hz for
  # 50 / 100 %; 10 % and 25 % within 0.02 / 0.09 of 1 above 0.5 Hz, sensitivity below 1.5).
  # 25 % and 50 % end the stick-slip; 100 % ends the sticking but its R > 1 covers the 1.31 Hz
  # second mode (R 1.27; the mode's damping ratio 0.0057), which grows until the VFD's 40 kN.m
  # limit holds it: Fig. 5.24's noise, here bounded by the limiter (simulate warns). A first
  # order 1 s low pass keeps 100 % quiet but loses Fig. 5.37 (peaks 1.02 / 1.07 at 3.5 Hz).
  # See docs/models/control.md, "Calibration of the stickslip case".
  matching-10: {kind: impedance_matching, kp: 38000, ki: 100000, fraction: 0.10, high_pass: 1 s, low_pass: 0.45 s, low_pass_order: 2}   # Fig. 5.16a, 5.22
  matching-25: {kind: impedance_matching, kp: 38000, ki: 100000, fraction: 0.25, high_pass: 1 s, low_pass: 0.45 s, low_pass_order: 2}   # Fig. 5.16b
  matching-50: {kind: impedance_matching, kp: 38000, ki: 100000, fraction: 0.50, high_pass: 1 s, low_pass: 0.45 s, low_pass_order: 2}   # Fig. 5.15a, 5.23
  matching-100: {kind: impedance_matching, kp: 38000, ki: 100000, fraction: 1.00, high_pass: 1 s, low_pass: 0.45 s, low_pass_order: 2}  # Fig. 5.15b, 5.24
  ideal: {kind: speed}              # the top follows the set point exactly (a reference)
bit_rock:                           # Table 5.3, eq. 5.17; cutoff and BHA inertia are not in it
  kind: stribeck
  a: 100                            # N.m.rad/s
  b: 30                             # N.m.s/rad
  c: 4000                           # N.m
  # Calibrated so that the stiff PI sticks and slips for the whole of section 5.6.5's 120 s
  # while the tuned, second-order and matching controllers end it (docs/models/control.md,
  # "Calibration of the stickslip case"): below 0.2 rpm the bit holds until the torque on it
  # exceeds law(0.2 rpm) = 8.8 kN.m (2.1x the 4204 N.m at 60 rpm). At 1 rpm (4958 N.m) the bit
  # sticks only while the string first winds up: the law's rising branch (b = 30 N.m.s/rad, a
  # damping ratio of about 0.035 of the stick-slip mode, the string's own 0.005) then damps the
  # oscillation out. (0.09 rpm was the value while the time domain turned the loss factors
  # into viscous damping, which damped the stick-slip mode 5x too much.)
  cutoff_speed: 0.2 rpm
  # The BHA beyond Table 5.1's 200 ft of collars (bit, stabilisers, MWD; eq. 5.18's J_BHA):
  # 100 kg.m^2, about 240 ft more of the 8 in collars. It lowers the free-bit mode from 0.28 to
  # 0.225 Hz and spreads the bit's break-out over J/Z = 24 ms; without it the stick-slip of
  # this string was erratic (backward rotation, escapes to steady rotation; measured with the
  # earlier viscous damping).
  bha_inertia: 100 kg*m^2
setpoint: {kind: ramp, ramp_time: 1 s}
