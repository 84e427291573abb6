# The simulated low-frequency bench: a physical model of a long-stroke horizontal shaker,
# a laser Doppler vibrometer and a 24-bit DAQ (drivers/sim). Format: docs/bench-format.md.
format: triaxcal-bench/1
id: sim-lf-bench
description: Simulated long-stroke horizontal shaker, laser vibrometer, 24-bit DAQ
budget: ../budgets/sim-bench.yaml   # the Type B contributions of this bench (docs/uncertainty.md)
lab: ../lab.yaml   # the laboratory of certificates from this bench (docs/bench-format.md)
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
      distortion_percent: 0.5   # harmonic content of the table acceleration (2nd and 3rd)
      transverse_percent: 0.1   # lateral and vertical table motion relative to the main motion
  reference:
    plugin: sim-vibrometer
    asset: LDV-0001             # its lab-store asset, checked before a run (docs/lab-store.md)
    certificate:                # its own calibration certificate, cited by the certificates
      number: PTB-1.71-2026-0815
      issued_by: Physikalisch-Technische Bundesanstalt (PTB)
      date: "2026-03-02"
      traceable_to: the SI
    settings:
      noise_rms_mps: 2.0e-6
  daq:
    plugin: sim-daq
    asset: DAQ-0007
    certificate:
      number: EVCL-E-2026-1120
      issued_by: Example Vibration Calibration Laboratory, electrical section (DAkkS D-K-00000-01-00)
      date: "2026-11-20"
      traceable_to: the SI (DC voltage and time base)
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
  environment:                  # optional role: read with every acquisition
    plugin: sim-environment
    settings:
      temperature_c: 23.0
      drift_c_per_hour: 0.5
