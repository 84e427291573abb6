-- Method 2: one inclined-clamp mounting excites all three axes at once (theta 35 deg, alpha 45
-- deg); transverse sensitivities are not determined and bias the main ones (paper Eq. 19).
-- The twin of method2-clamp.yaml (same seed, same results.json). API: docs/lua-procedures.md.
procedure{
  name = "Method 2 - single inclined clamp",
  method = "tilted-clamp",
  bench = "../examples/benches/sim.yaml",
  dut = "../examples/duts/mems-sim.yaml",
  reports = {"json", "csv"},
}

local sweep = include "lib/sweep.lua"

mount{fixture = "clamp", theta_deg = 35, alpha_deg = 45}
sweep{frequencies_hz = {0.5, 1, 2, 6}, acceleration_mps2 = 1.0, settle_periods = 3,
      periods = 10, repeats = 3}
