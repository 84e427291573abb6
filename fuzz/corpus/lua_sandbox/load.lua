local f = load("return ...", "c", "t", {})
return f(1, 2), utf8.char(72, 228), os.date("!%Y")
