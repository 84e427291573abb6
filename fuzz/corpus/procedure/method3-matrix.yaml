# Method 3 (D'Emilia et al. 2018): sensitivity matrix and offsets by linear least squares over
# four positions of the inclined clamp. Format: docs/procedure-format.md.
format: triaxcal-procedure/1
name: Method 3 - sensitivity matrix and offsets, 4 clamp positions
method: matrix-lsq
method_parameters:
  estimator: sine-fit
bench: ../examples/benches/sim.yaml
dut: ../examples/duts/mems-sim.yaml
mountings:
  - {fixture: clamp, theta_deg: 35, alpha_deg: 45}
  - {fixture: clamp, theta_deg: 35, alpha_deg: 135}
  - {fixture: clamp, theta_deg: 35, alpha_deg: 225}
  - {fixture: clamp, theta_deg: 35, alpha_deg: 315}
excitation:
  frequencies_hz: [0.2, 0.5, 1, 2, 6]
  amplitude: {acceleration_mps2: 1.0}
  settle_periods: 3
  acquire_periods: 10
  repeats: 1
  on_limit: clip          # 0.2 Hz at 1 m/s^2 needs 0.63 m: clipped to the stroke, and said so
reports: [json, csv]
limits:
  main_tolerance_percent: 5
  transverse_max_percent: 5
