# The simulated bench of sim.yaml behind real protocols: triaxcal-benchsim (docs/benchsim.md)
# serves it on loopback with its defaults — Modbus TCP 127.0.0.1:1502 unit 1 (shaker controller,
# environment transmitter, rotary stage), SCPI 127.0.0.1:5025 (digitizer), the MEMS stream on
# the pty linked at /tmp/triaxcal-benchsim.tty. Start it first:
#
#     build/bin/triaxcal-benchsim --dut examples/duts/mems-own-clock.yaml --seed 1
#     build/bin/triaxcal run procedures/method3-matrix.yaml --bench examples/benches/emulated.yaml \
#         --dut examples/duts/mems-own-clock.yaml --seed 1 --yes
#
# Format: docs/bench-format.md. Same physics and budget as sim.yaml.
format: triaxcal-bench/1
id: benchsim-lf-bench
description: Emulated long-stroke shaker (Modbus controller), laser vibrometer into a SCPI digitizer, MEMS on a serial link, motorised clamp
budget: ../budgets/sim-bench.yaml
lab: ../lab.yaml   # the laboratory of certificates from this bench (docs/bench-format.md)
roles:
  exciter:
    plugin: modbus-exciter
    limits:
      stroke_m: 0.30
      velocity_mps: 0.8
      acceleration_mps2: 30
      frequency_hz: [0.1, 50]
    ramp_s: 2.0
    settings:
      uri: "modbus+tcp://127.0.0.1:1502?unit=1&timeout_ms=1000&retries=2"
      register_map: benchsim-sc100      # plugins/instruments/modbus-exciter/maps/
  reference:
    plugin: analog-vibrometer
    asset: LDV-0001             # its lab-store asset, checked before a run (docs/lab-store.md)
    certificate:                # its own calibration certificate, cited by the certificates
      number: PTB-1.71-2026-0815
      issued_by: Physikalisch-Technische Bundesanstalt (PTB)
      date: "2026-03-02"
      traceable_to: the SI
    settings:
      quantity: velocity
      scale_per_v: 1.0                  # m/s per V, as reference_scale_per_v below
      model: "benchsim laser Doppler vibrometer, analog velocity decoder"
      serial: "LDV-0001"
  daq:
    plugin: scpi-digitizer
    asset: DAQ-0007
    certificate:
      number: EVCL-E-2026-1120
      issued_by: Example Vibration Calibration Laboratory, electrical section (DAkkS D-K-00000-01-00)
      date: "2026-11-20"
      traceable_to: the SI (DC voltage and time base)
    settings:
      uri: "scpi+tcp://127.0.0.1:5025?timeout_ms=2000"
      model: benchsim-dig4
      sample_rate_hz: 1000
      range_v: 10
      reference_channel: 1
      reference_scale_per_v: 1.0
  dut:
    plugin: serial-mems
    settings:
      uri: "serial:///tmp/triaxcal-benchsim.tty?format=framed&baud=921600&timeout_ms=1000"
      max_dropped_percent: 1
  positioner:
    plugin: modbus-positioner
    settings:
      uri: "modbus+tcp://127.0.0.1:1502?unit=1&timeout_ms=1000&retries=2"
      clamp_theta_deg: 35               # the clamp on the stage; Method 3 turns only alpha
  environment:
    plugin: modbus-environment
    settings:
      uri: "modbus+tcp://127.0.0.1:1502?unit=1&timeout_ms=1000&retries=2"
