local t = {}
for i = 1, 10 do t[#t + 1] = string.format("%d Hz", i) end
print(table.concat(t, ", "))
