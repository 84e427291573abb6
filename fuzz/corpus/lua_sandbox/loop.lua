local co = coroutine.wrap(function() while true do coroutine.yield(string.rep("x", 100)) end end)
for i = 1, 1e6 do co() end
