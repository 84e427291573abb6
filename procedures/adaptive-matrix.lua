-- Method 3 with an adaptive plan: at each clamp position and frequency, acquire again until the
-- Type A relative uncertainty of the amplitude ratio V_i/a of every axis (which the matrix fit
-- turns into the main sensitivities) is below the target, up to a cap. Then compare its bench
-- time with that of the fixed plan reaching the same target everywhere: the most repeats any
-- point needed, at every point.
--
--   triaxcal run procedures/adaptive-matrix.lua --yes [--set target_percent=0.05]
--       [--set min_repeats=3] [--set max_repeats=12]
--
-- In plan mode (triaxcal validate) the amplitudes are noise-free, so every point stops at
-- min_repeats: the plan shows the shortest run. API: docs/lua-procedures.md.
procedure{
  name = "Adaptive Method 3 - repeats until the Type A uncertainty is below a target",
  method = "matrix-lsq",
  method_parameters = {estimator = "sine-fit"},
  bench = "../examples/benches/sim.yaml",
  dut = "../examples/duts/mems-sim.yaml",
  reports = {"json", "csv"},
  limits = {main_tolerance_percent = 5, transverse_max_percent = 5},
  on_limit = "clip",
}

local target = (params.target_percent or 0.05) / 100  -- relative standard uncertainty
local min_repeats = params.min_repeats or 3           -- s needs a few repeats to mean anything
local max_repeats = params.max_repeats or 12
local periods = 10

local points = {}
for _, alpha in ipairs{45, 135, 225, 315} do
  mount{fixture = "clamp", theta_deg = 35, alpha_deg = alpha}
  for _, f in ipairs{0.2, 0.5, 1, 2, 6} do
    excite{frequency_hz = f, acceleration_mps2 = 1.0, settle_periods = 3}
    local record, worst
    repeat
      record = acquire{periods = periods}
      local a = record.type_a
      worst = a.u_rel and math.max(a.u_rel[1], a.u_rel[2], a.u_rel[3]) or math.huge
    until (a.n >= min_repeats and worst < target) or a.n >= max_repeats
    points[#points + 1] = {alpha = alpha, frequency_hz = f, repeats = record.type_a.n,
                           seconds = record.duration_s, u_rel = worst}
  end
end
ramp_down()
local adaptive_s = bench_time()

-- The fixed plan: every point repeated as often as the most demanding one needed. It differs
-- from this run only in the acquisitions it adds.
local fixed_repeats = 0
for _, p in ipairs(points) do fixed_repeats = math.max(fixed_repeats, p.repeats) end
local fixed_s, reached = adaptive_s, true
for _, p in ipairs(points) do
  fixed_s = fixed_s + (fixed_repeats - p.repeats) * p.seconds
  reached = reached and p.u_rel < target
  log.info(string.format("alpha %3d deg, %4g Hz: %2d repeats, Type A %.4f %%", p.alpha,
                         p.frequency_hz, p.repeats, 100 * p.u_rel))
end
if not reached then
  log.warn(string.format("some points reached the cap of %d repeats before the target", max_repeats))
end
log.info(string.format("target %.4g %%: adaptive plan %.1f s of bench time, fixed plan (%d repeats "
                       .. "everywhere) %.1f s", 100 * target, adaptive_s, fixed_repeats, fixed_s))
