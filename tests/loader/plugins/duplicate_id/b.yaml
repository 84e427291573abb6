format: triaxcal-plugin/1
id: twin
kind: method
version: 1.0.0
abi: "1.0"
library: triaxcal_loader_twin_b
description: loader test - one of two plugins claiming the id twin
