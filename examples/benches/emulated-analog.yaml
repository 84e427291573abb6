# emulated.yaml for an analog DUT (a piezoelectric accelerometer with charge amplifier): the
# digitizer reads the reference on channel 1 and the DUT's x, y, z on channels 2-4 of the same
# acquisition (scpi-digitizer in both the daq and the dut role). Start the emulator with the
# analog DUT (it then opens no serial link):
#
#     build/bin/triaxcal-benchsim --dut examples/duts/piezo-sim.yaml --seed 1
#     build/bin/triaxcal run procedures/method2-clamp.yaml --bench examples/benches/emulated-analog.yaml \
#         --dut examples/duts/piezo-sim.yaml --seed 1 --yes
#
# Otherwise as emulated.yaml: the simulated bench of sim.yaml behind real protocols.
# Format: docs/bench-format.md. Same physics and budget as sim.yaml.
format: triaxcal-bench/1
id: benchsim-lf-bench-analog
description: Emulated long-stroke shaker (Modbus controller), laser vibrometer and an analog DUT into a SCPI digitizer, motorised clamp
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
    plugin: scpi-digitizer              # the same digitizer, the DUT's channels
    settings:
      uri: "scpi+tcp://127.0.0.1:5025?timeout_ms=2000"
      model: benchsim-dig4
      sample_rate_hz: 1000
      dut_channels: [2, 3, 4]
  positioner:
    plugin: modbus-positioner
    settings:
      uri: "modbus+tcp://127.0.0.1:1502?unit=1&timeout_ms=1000&retries=2"
      clamp_theta_deg: 35               # the clamp on the stage; Method 3 turns only alpha
  environment:
    plugin: modbus-environment
    settings:
      uri: "modbus+tcp://127.0.0.1:1502?unit=1&timeout_ms=1000&retries=2"
