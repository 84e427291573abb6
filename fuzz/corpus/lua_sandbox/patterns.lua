-- Pattern matching runs outside the instruction hook: ordinary calls work, a pathological one
-- is refused by its worst-case estimate before it starts.
local line = "theta_deg = 35, alpha_deg = 45"
for k, v in line:gmatch("(%w+)%s*=%s*(%w+)") do assert(tonumber(v)) end
assert(("a,b,,c"):gsub(",+", ";") == "a;b;c")
assert(("[x]"):find("%b[]") == 1)
assert(("x"):find("%f[%w]x") == 1)
local ok, err = pcall(string.find, string.rep("a", 4000), ".-.-.-.-b")
assert(not ok and err:find("beyond the limit"))
ok = pcall(string.match, string.rep("a", 100000), "(a*)*b")
return (string.rep("ab", 1000):find("ba", 1, true))
