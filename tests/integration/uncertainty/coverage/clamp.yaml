# Coverage study, Method 2: one frequency, one acquisition at the 35°/45° clamp.
format: triaxcal-procedure/1
name: coverage - tilted clamp
method: tilted-clamp
bench: bench.yaml
dut: mems-diagonal.yaml
mountings:
  - {fixture: clamp, theta_deg: 35, alpha_deg: 45}
excitation:
  frequencies_hz: [2]
  amplitude: {acceleration_mps2: 2.0}
  settle_periods: 1
  acquire_periods: 10
  repeats: 1
reports: [json]
