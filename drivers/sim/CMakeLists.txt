# drivers/sim: the simulated bench's physical model (see drivers/sim/README.md)
