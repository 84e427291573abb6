# Coverage study, Method 1: one frequency, one acquisition per mounting.
format: triaxcal-procedure/1
name: coverage - axis by axis
method: axis-by-axis
bench: bench.yaml
dut: ../../../../examples/duts/mems-sim.yaml
mountings:
  - {fixture: axis, axis: x, up: z}
  - {fixture: axis, axis: y, up: z}
  - {fixture: axis, axis: z, up: x}
excitation:
  frequencies_hz: [2]
  amplitude: {acceleration_mps2: 2.0}
  settle_periods: 1
  acquire_periods: 10
  repeats: 1
reports: [json]
