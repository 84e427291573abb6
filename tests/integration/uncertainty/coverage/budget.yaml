# The budget of the coverage study's bench: the sim-positioner rotates each mounting within
# ±0.05° about each DUT axis, drawn anew at each mounting; everything else is the records' noise,
# which the data give.
format: triaxcal-budget/1
name: coverage study bench
methods:
  axis-by-axis: {angles: {misalignment: {tolerance_deg: 0.05}}}
  tilted-clamp: {angles: {misalignment: {tolerance_deg: 0.05}}}
  matrix-lsq: {angles: {misalignment: {tolerance_deg: 0.05}}}
