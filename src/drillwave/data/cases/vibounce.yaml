name: vibounce
description: >
  Shor (2016) Tables 4.1-4.2: the 1992 ViBounce demonstration string in a vertical well,
  surface equipment on 10 lines of 1.5 in drill line, a shock sub above a 90 ft collar,
  a tricone bit on a 2.85e6 lbf/in bit-rock spring. Bit-bounce phase diagram (Fig. 4.7)
  with three constant damping levels.
units: oilfield
well:
  plan: {type: vertical, total_depth: 8487.2 ft}
  hole_diameter: 8.5 in
string:
  - {kind: drill_pipe, name: DP 5x4, length: 3000 ft, od: 5 in, id: 4 in, weight: 24.03 lb/ft, joint_length: 31.58 ft}
  - {kind: drill_pipe, name: DP 5x4.276, length: 5000 ft, od: 5 in, id: 4.276 in, weight: 17.93 lb/ft, joint_length: 31.45 ft}
  - {kind: hwdp, name: HWDP, length: 90 ft, od: 5 in, id: 2.875 in, weight: 44.68 lb/ft, joint_length: 45 ft}
  - {kind: collar, name: DC upper, length: 300 ft, od: 6.5 in, id: 2.875 in, weight: 90.74 lb/ft, joint_length: 33.33 ft}
  - {kind: shock_sub, name: shock sub, length: 7.2 ft, od: 8.25 in, id: 2.8125 in, axial_stiffness: 7.5e4 lbf/in}
  - {kind: collar, name: DC lower, length: 90 ft, od: 6.5 in, id: 2.875 in, weight: 90.74 lb/ft, joint_length: 45 ft}
  - {kind: bit, name: tricone, od: 8.5 in, axial_stiffness: 2.85e6 lbf/in, lobes: 3}
material: {youngs_modulus: 207 GPa, shear_modulus: 79.3 GPa, density: 7850 kg/m3}
fluid: {density: 10 ppg}
friction: {cased: 0.2, open_hole: 0.3}
rig: {surface_mass: 35000 lb, lines: 10, line_diameter: 1.5 in}
operation: {bit_depth: 8487.2 ft, rpm: 100, wob: 30 klbf}
damping: {levels: [25, 50, 100], constant: 50}   # N·s/m² per metre of string (the text lost the values)
