# Command table of a 33500-series function generator (Keysight/Agilent 33500B and the many
# generators that follow its command set). Another generator is another file like this one.
format: triaxcal-scpi-commands/1
model: 33500-style function generator
commands:
  setup: ["FUNC SIN", "VOLT:UNIT VPP", "VOLT:OFFS 0"]
  frequency: "FREQ {frequency_hz}"
  amplitude: "VOLT {amplitude}"      # in amplitude_unit
  output_on: "OUTP ON"
  output_off: "OUTP OFF"
  complete: "*OPC?"
properties:
  amplitude_unit: vpp                # vpp, vpk or vrms
  max_amplitude: 10                  # in amplitude_unit (into 50 ohm)
