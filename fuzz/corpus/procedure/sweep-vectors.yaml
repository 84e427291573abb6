format: triaxcal-procedure/1
name: sweep over explicit vectors
method: matrix-lsq
method_parameters: {estimator: dft-hann, max_condition: 50}
bench: ../examples/benches/sim.yaml
dut: ../examples/duts/piezo-sim.yaml
mountings:
  - {motion: [1, 0, 0], up: [0, 0, 1], instruction: cable to the left}
  - {fixture: vectors, motion: [0, 1, 0], up: [0, 0, 1]}
  - {fixture: axis, axis: -z, up: x}
  - {fixture: clamp, theta_deg: -35.26, alpha_deg: 45}
excitation:
  sweep: {from_hz: 0.1, to_hz: 40, points: 6, spacing: log}
  amplitude: {velocity_mps: 0.05}
  settle_s: 2
  acquire_s: 20
  acquire_periods: 8
  repeats: 2
  on_limit: refuse
reports:
  - csv
  - {format: json, settings: {indent: 4}}
limits: {main_tolerance_percent: 2.5}
