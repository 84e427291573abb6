# A schedule: the simulated bench's DUTs, each calibrated when it falls due (its interval policy,
# docs/lab-store.md#schedules). `triaxcal schedule run` runs, as one campaign, those the query
# selects that are due (--within); `triaxcal scheduler` does so again every --check-every.
#
#   triaxcal asset import examples/assets/assets.csv
#   triaxcal schedule run examples/campaigns/sim-schedule.yaml --yes
#
# The same format as a campaign (docs/campaigns.md); the campaign of each pass is "<id>-<UTC time>".
format: triaxcal-campaign/1
id: SIM-SCHEDULE
name: Recalibration of the simulated sensors as they fall due
duts: {query: {location: sim bench}}
dut_files:
  "MEMS-3A (simulated)": ../duts/mems-sim.yaml
  "PZ-3 (simulated)": ../duts/piezo-sim.yaml
procedure: qualification-sweep.yaml
bench: ../benches/sim.yaml
limits:
  main_tolerance_percent: 3
  transverse_max_percent: 2.5
  decision_rule: guarded
  guard_factor: 1
reports: [json, csv]
