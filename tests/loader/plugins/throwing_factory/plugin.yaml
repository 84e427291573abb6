format: triaxcal-plugin/1
id: throwing-factory
kind: instrument
version: 1.0.0
abi: "1.0"
library: triaxcal_loader_throwing_factory
description: loader test - an instrument whose constructor throws
roles: [dut]
