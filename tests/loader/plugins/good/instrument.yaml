format: triaxcal-plugin/1
id: good-instrument
kind: instrument
version: 1.0.0
abi: "1.0"
library: triaxcal_loader_good_instrument
description: loader test - a well-formed instrument
roles: [positioner]
parameters:
  serial: {type: string, default: "0000"}
