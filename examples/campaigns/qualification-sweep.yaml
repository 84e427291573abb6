# The procedure of the example campaigns: Method 3 (four clamp positions) at two frequencies, a
# short sweep so a campaign of several DUTs runs in seconds on the simulated bench. The campaign
# gives each DUT and the limits (docs/campaigns.md). Format: docs/procedure-format.md.
format: triaxcal-procedure/1
name: Qualification sweep - sensitivity matrix at 2 and 6 Hz, 4 clamp positions
method: matrix-lsq
method_parameters:
  estimator: sine-fit
bench: ../benches/sim.yaml
dut: ../duts/mems-sim.yaml
mountings:
  - {fixture: clamp, theta_deg: 35, alpha_deg: 45}
  - {fixture: clamp, theta_deg: 35, alpha_deg: 135}
  - {fixture: clamp, theta_deg: 35, alpha_deg: 225}
  - {fixture: clamp, theta_deg: 35, alpha_deg: 315}
excitation:
  frequencies_hz: [2, 6]
  amplitude: {acceleration_mps2: 1.0}
  settle_periods: 3
  acquire_periods: 10
  repeats: 1
reports: [json]
