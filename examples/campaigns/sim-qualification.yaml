# A qualification campaign on the simulated bench (docs/campaigns.md): the two simulated DUT
# assets of examples/assets/assets.csv, each with its DUT file, judged against the limits below.
#
#   triaxcal asset import examples/assets/assets.csv
#   triaxcal campaign run examples/campaigns/sim-qualification.yaml --yes
format: triaxcal-campaign/1
id: SIM-QUAL-1
name: Qualification of the simulated sensors
duts:
  - {asset: MEMS-SIM-0001, dut: ../duts/mems-sim.yaml}
  - {asset: PIEZO-SIM-0001, dut: ../duts/piezo-sim.yaml}
procedure: qualification-sweep.yaml
bench: ../benches/sim.yaml
limits:
  main_tolerance_percent: 3      # every S_ii within ±3 % of the DUT's nominal sensitivity
  transverse_max_percent: 2.5    # every |S_ij / S_jj| at most 2.5 %
  decision_rule: simple          # conditional verdicts where value ± U straddles a limit
reports: [json, csv]
