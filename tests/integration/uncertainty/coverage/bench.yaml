# The simulated bench of the coverage study: examples/benches/sim.yaml without the table's
# distortion and transverse motion (fixed biases, the same in every run), so that what varies
# between seeded runs is what the budget says: mounting misalignment and noise.
format: triaxcal-bench/1
id: sim-coverage-bench
description: Simulated long-stroke horizontal shaker, laser vibrometer, 24-bit DAQ
budget: budget.yaml   # misalignment only: the random effects the study draws
roles:
  exciter:
    plugin: sim-exciter
    limits:
      stroke_m: 0.30            # peak-to-peak travel: displacement amplitude <= 0.15 m
      velocity_mps: 0.8         # peak
      acceleration_mps2: 30     # peak
      frequency_hz: [0.1, 50]
    ramp_s: 2.0
    settings:
      distortion_percent: 0   # no fixed biases: only random effects vary between runs
      transverse_percent: 0
  reference:
    plugin: sim-vibrometer
    settings:
      noise_rms_mps: 2.0e-6
  daq:
    plugin: sim-daq
    settings:
      sample_rate_hz: 1000
      bits: 24
      range_v: 10
  dut:
    plugin: sim-dut
  positioner:
    plugin: sim-positioner
    settings:
      angle_tolerance_deg: 0.05 # each mounting is off by up to this much about each axis
