include "../x.lua"
