# emulated.yaml with another exciter: a 33500-style function generator driving the shaker's
# power amplifier over SCPI (scpi-generator), instead of the Modbus shaker controller. Served by
# triaxcal-benchsim with its defaults (docs/benchsim.md): the generator and the digitizer share
# its SCPI socket; the amplifier gives 2 m/s^2 per volt and soft-starts in 2 s.
#
#     build/bin/triaxcal-benchsim --dut examples/duts/mems-own-clock.yaml --seed 1
#     build/bin/triaxcal run procedures/method3-matrix.yaml --bench examples/benches/emulated-generator.yaml \
#         --dut examples/duts/mems-own-clock.yaml --seed 1 --yes
format: triaxcal-bench/1
id: benchsim-lf-bench-generator
description: Emulated long-stroke shaker driven by a SCPI function generator through its amplifier, laser vibrometer into a SCPI digitizer, MEMS on a serial link, motorised clamp
budget: ../budgets/sim-bench.yaml
lab: ../lab.yaml   # the laboratory of certificates from this bench (docs/bench-format.md)
roles:
  exciter:
    plugin: scpi-generator
    limits:
      stroke_m: 0.30
      velocity_mps: 0.8
      acceleration_mps2: 30
      frequency_hz: [0.1, 50]
    ramp_s: 2.0
    settings:
      uri: "scpi+tcp://127.0.0.1:5025?timeout_ms=2000"
      model: keysight-33500             # plugins/instruments/scpi-generator/models/
      scale_mps2_per_v: 2.0             # amplifier and shaker: m/s^2 peak per V peak
      output_ramp_s: 2.0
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
      scale_per_v: 1.0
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
      clamp_theta_deg: 35
  environment:
    plugin: modbus-environment
    settings:
      uri: "modbus+tcp://127.0.0.1:1502?unit=1&timeout_ms=1000&retries=2"
