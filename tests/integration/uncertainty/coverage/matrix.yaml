# Coverage study, Method 3: one frequency, four clamp positions.
format: triaxcal-procedure/1
name: coverage - matrix lsq
method: matrix-lsq
bench: bench.yaml
dut: ../../../../examples/duts/mems-sim.yaml
mountings:
  - {fixture: clamp, theta_deg: 35, alpha_deg: 45}
  - {fixture: clamp, theta_deg: 35, alpha_deg: 135}
  - {fixture: clamp, theta_deg: 35, alpha_deg: 225}
  - {fixture: clamp, theta_deg: 35, alpha_deg: 315}
excitation:
  frequencies_hz: [2]
  amplitude: {acceleration_mps2: 2.0}
  settle_periods: 1
  acquire_periods: 10
  repeats: 1
reports: [json]
