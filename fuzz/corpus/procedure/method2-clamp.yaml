# Method 2: one inclined-clamp mounting excites all three axes at once (theta 35 deg, alpha 45 deg).
# Transverse sensitivities are not determined; they bias the main ones (paper Eq. 19).
format: triaxcal-procedure/1
name: Method 2 - single inclined clamp
method: tilted-clamp
bench: ../examples/benches/sim.yaml
dut: ../examples/duts/mems-sim.yaml
mountings:
  - {fixture: clamp, theta_deg: 35, alpha_deg: 45}
excitation:
  frequencies_hz: [0.5, 1, 2, 6]
  amplitude: {acceleration_mps2: 1.0}
  settle_periods: 3
  acquire_periods: 10
  repeats: 3
reports: [json, csv]
