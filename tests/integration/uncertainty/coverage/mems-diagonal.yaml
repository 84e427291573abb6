# The coverage study's MEMS for tilted-clamp: examples/duts/mems-sim.yaml without transverse
# sensitivities, the assumption Method 2 makes (with them its estimate has a fixed bias).
format: triaxcal-dut/1
id: MEMS-SIM-DIAGONAL
model: simulated 3-axis MEMS, digital output
output: {kind: digital, unit: m/s^2}
dc_response: true
nominal_sensitivity: 1.0
range_mps2: 39.2
sample_rate_hz: 1000
simulation:
  sensitivity:
    - [1.012, 0, 0]
    - [0, 0.987, 0]
    - [0, 0, 1.021]
  offset: [0.12, -0.08, 0.25]
  noise_rms: 0.02
  quantization_step: 0.0012
