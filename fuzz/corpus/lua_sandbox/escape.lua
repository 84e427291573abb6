os.execute("id")
io.open("/tmp/x", "w")
