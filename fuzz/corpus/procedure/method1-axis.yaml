# Method 1 (ISO 16063 style): each DUT axis in turn along the table's motion.
format: triaxcal-procedure/1
name: Method 1 - axis by axis
method: axis-by-axis
bench: ../examples/benches/sim.yaml
dut: ../examples/duts/mems-sim.yaml
mountings:
  - {fixture: axis, axis: x, up: z}
  - {fixture: axis, axis: y, up: z}
  - {fixture: axis, axis: z, up: x}
excitation:
  frequencies_hz: [0.5, 1, 2, 6]
  amplitude: {acceleration_mps2: 1.0}
  settle_periods: 3
  acquire_periods: 10
  repeats: 2
reports: [json, csv]
limits:
  main_tolerance_percent: 5
  transverse_max_percent: 5
