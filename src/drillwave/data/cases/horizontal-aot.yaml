name: horizontal-aot
description: >
  A horizontal well (vertical to 4400 ft, build at 10 deg/100ft to 90 deg, 5000 ft lateral)
  with an axial oscillation tool above a shock sub in the BHA, sliding with a mud motor,
  after the set-up of Shor (2016) section 4.9. For the AOT placement map and the
  torque-and-drag benefit of the tool.
units: oilfield
well:
  plan: {type: horizontal, kickoff_md: 4400 ft, build_length: 900 ft, lateral_length: 5000 ft, azimuth: 45 deg}
  hole_diameter: 8.5 in
  casing_shoe_md: 4000 ft
  casing_id: 8.835 in
string:
  - {kind: drill_pipe, name: DP 5 in, length: 9000 ft, od: 5 in, id: 4.276 in, weight: 19.5 lb/ft,
     joint_length: 31 ft, tool_joint: {od: 6.625 in, id: 3.25 in, length: 1.5 ft}}
  - {kind: hwdp, name: HWDP, length: 270 ft, od: 5 in, id: 3 in, weight: 49.3 lb/ft}
  - {kind: aot, name: AOT, length: 10 ft, od: 6.75 in, id: 2.25 in, frequency: 16 Hz,
     nozzles: {flow_area: 0.6 in2, discharge_coefficient: 0.95, pump_open_area: 7.0 in2}}
  - {kind: shock_sub, name: shock sub, length: 8 ft, od: 6.75 in, id: 2.25 in, axial_stiffness: 2.0e4 lbf/in}
  - {kind: collar, name: NMDC, length: 90 ft, od: 6.5 in, id: 2.875 in}
  - {kind: mwd, name: MWD, length: 30 ft, od: 6.75 in, id: 2.875 in}
  - {kind: motor, name: motor, length: 28 ft, od: 6.75 in, id: 2.5 in, rev_per_gal: 0.3 rev/gal}
  - {kind: bit, name: PDC, od: 8.5 in, axial_stiffness: 1.0e6 lbf/in}
material: {youngs_modulus: 207 GPa, shear_modulus: 79.3 GPa, density: 7850 kg/m3, loss_factor: 0.04}
fluid: {density: 10 ppg, viscosity: 20 cP}
friction: {cased: 0.2, open_hole: 0.3, static_cased: 0.25, static_open_hole: 0.35}
operation: {bit_depth: 10300 ft, rpm: 0, wob: 10 klbf, flow_rate: 500 gpm, mode: sliding}
rig: {surface_mass: 35000 lb, lines: 10, line_diameter: 1.375 in}
damping: {coulomb: true, axial_amplitude: 0.5 in, mud: true}
