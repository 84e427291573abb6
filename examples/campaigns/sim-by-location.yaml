# The same qualification as sim-qualification.yaml, its DUTs found by a query (every DUT asset
# at location "sim bench" that is not retired, in id order) and their DUT files by model.
format: triaxcal-campaign/1
id: SIM-QUAL-BY-LOCATION
name: Every simulated sensor of the sim bench
duts:
  query: {location: sim bench}
dut_files:
  "MEMS-3A (simulated)": ../duts/mems-sim.yaml
  "PZ-3 (simulated)": ../duts/piezo-sim.yaml
procedure: qualification-sweep.yaml
bench: ../benches/sim.yaml
limits:
  main_tolerance_percent: 3
  transverse_max_percent: 2.5
  offset_max: 0.5                # |q_i| at most 0.5 output units (where the method fits offsets)
  decision_rule: guarded
  guard_factor: 1
