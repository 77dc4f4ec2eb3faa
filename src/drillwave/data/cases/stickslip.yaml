name: stickslip
description: >
  Shor (2016) Tables 5.1-5.3: the controller comparison string (4000 ft of 5 in HWDP,
  800 ft of 6 in pipe, 200 ft of 8 in collars) in a vertical well, with per-component
  structural damping. Top drive, VFD and controller sections are added by the control issue.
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
