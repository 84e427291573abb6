-- Method 3 (D'Emilia et al. 2018): sensitivity matrix and offsets by linear least squares over
-- four positions of the inclined clamp. The twin of method3-matrix.yaml (same seed, same
-- results.json). API: docs/lua-procedures.md.
procedure{
  name = "Method 3 - sensitivity matrix and offsets, 4 clamp positions",
  method = "matrix-lsq",
  method_parameters = {estimator = "sine-fit"},
  bench = "../examples/benches/sim.yaml",
  dut = "../examples/duts/mems-sim.yaml",
  reports = {"json", "csv"},
  limits = {main_tolerance_percent = 5, transverse_max_percent = 5},
}

local sweep = include "lib/sweep.lua"

for _, alpha in ipairs{45, 135, 225, 315} do
  mount{fixture = "clamp", theta_deg = 35, alpha_deg = alpha}
  -- 0.2 Hz at 1 m/s^2 needs 0.63 m: clipped to the stroke, and said so.
  sweep{frequencies_hz = {0.2, 0.5, 1, 2, 6}, acceleration_mps2 = 1.0, settle_periods = 3,
        periods = 10, on_limit = "clip"}
end
