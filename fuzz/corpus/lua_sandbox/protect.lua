local ok, e = pcall(setmetatable, string, {})
rawset(math, "pi", 3)
