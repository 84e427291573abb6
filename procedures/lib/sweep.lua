-- The sweep helpers of the procedure library (docs/lua-procedures.md), built on excite{} and
-- acquire{} alone:
--
--   local sweep = include "lib/sweep.lua"      -- or include "sweep.lua" from anywhere
--   sweep{frequencies_hz = {0.5, 1, 2}, acceleration_mps2 = 1, settle_periods = 3,
--         periods = 10, repeats = 2}
--
-- sweep{...} does within the current mounting what a YAML procedure's `excitation:` does: each
-- frequency in turn, excited and settled, then `repeats` acquisitions.

local sweep = {}

local known = {
  frequencies_hz = true, from_hz = true, to_hz = true, points = true, spacing = true,
  acceleration_mps2 = true, velocity_mps = true, displacement_m = true,
  settle_periods = true, settle_s = true, periods = true, seconds = true, repeats = true,
  on_limit = true, on_point = true,
}

local function check_keys(t, level)
  if type(t) ~= "table" then error("sweep: expected a table of settings, got a " .. type(t), level + 1) end
  for k in pairs(t) do
    if not known[k] then error("sweep: unknown key '" .. tostring(k) .. "'", level + 1) end
  end
end

--- The frequencies of a YAML `sweep:` {from_hz, to_hz, points, spacing = "log" | "linear"}:
--- both ends included, the same numbers as the YAML loader computes.
function sweep.frequencies(t)
  local lo, hi, n, spacing = t.from_hz, t.to_hz, t.points, t.spacing or "log"
  if type(lo) ~= "number" or type(hi) ~= "number" or lo <= 0 or hi <= 0 or lo == hi then
    error("sweep.frequencies: from_hz and to_hz must be different positive numbers", 2)
  end
  if math.type(n) ~= "integer" or n < 2 then
    error("sweep.frequencies: points must be an integer >= 2", 2)
  end
  if spacing ~= "log" and spacing ~= "linear" then
    error("sweep.frequencies: spacing must be \"log\" or \"linear\"", 2)
  end
  local out = {}
  for k = 0, n - 1 do
    local x = k / (n - 1)
    if k + 1 == n then out[#out + 1] = hi
    elseif spacing == "log" then out[#out + 1] = lo * (hi / lo) ^ x
    else out[#out + 1] = lo + (hi - lo) * x end
  end
  return out
end

--- The largest peak acceleration (m/s^2) every limit of the bench allows at frequency f.
function sweep.max_acceleration(f)
  local l, w = bench.limits, 2 * math.pi * f
  return math.min(l.stroke_m / 2 * w * w, l.velocity_mps * w, l.acceleration_mps2)
end

--- Whether f is within the exciter's frequency range.
function sweep.reachable(f)
  return f >= bench.limits.min_frequency_hz and f <= bench.limits.max_frequency_hz
end

--- Excite each frequency and acquire at it; on_point(point, records), if given, is called after
--- each frequency with what excite{} and each acquire{} returned.
function sweep.run(t)
  check_keys(t, 2)
  local frequencies = t.frequencies_hz or sweep.frequencies(t)
  for _, f in ipairs(frequencies) do
    local point = excite{
      frequency_hz = f,
      acceleration_mps2 = t.acceleration_mps2,
      velocity_mps = t.velocity_mps,
      displacement_m = t.displacement_m,
      settle_periods = t.settle_periods,
      settle_s = t.settle_s,
      on_limit = t.on_limit,
    }
    local records = {}
    for r = 1, t.repeats or 1 do
      records[r] = acquire{periods = t.periods, seconds = t.seconds}
    end
    if t.on_point then t.on_point(point, records) end
  end
end

return setmetatable(sweep, { __call = function(_, t) return sweep.run(t) end })
