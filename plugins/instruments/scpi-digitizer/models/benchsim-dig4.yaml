# Command table of the emulated four-channel digitizer "benchsim DIG-4" (triaxcal-benchsim,
# docs/benchsim.md). Another digitizer is another file like this one.
format: triaxcal-scpi-commands/1
model: benchsim DIG-4 four-channel digitizer
commands:
  setup: "*CLS"
  sample_rate: "ACQ:SRAT {sample_rate_hz}"
  range: "SENS:VOLT:RANG {range_v}"
  duration: "ACQ:TIME {duration_s}"
  arm: "INIT"
  complete: "*OPC?"                  # answers 1 once the acquisition is complete
  fetch: "FETC:WAV? {channel}"       # a definite-length block of samples in volts
properties:
  waveform_format: float64-le        # or float32-le
