# The out-of-tree single-axis-ratio method on the simulated bench: each DUT axis in turn along
# the table's motion, main sensitivities only. Build the plugin first (README.md), then
#   TRIAXCAL_PLUGIN_PATH=<build>/lib/triaxcal/plugins triaxcal run procedure.yaml --yes
format: triaxcal-procedure/1
name: Single-axis ratio - out-of-tree example plugin
method: single-axis-ratio
bench: ../../benches/sim.yaml
dut: ../../duts/mems-sim.yaml
mountings:
  - {fixture: axis, axis: x, up: z}
  - {fixture: axis, axis: y, up: z}
  - {fixture: axis, axis: z, up: x}
excitation:
  frequencies_hz: [1, 2, 6]
  amplitude: {acceleration_mps2: 1.0}
  settle_periods: 3
  acquire_periods: 10
  repeats: 1
reports: [json, csv]
limits:
  main_tolerance_percent: 5
