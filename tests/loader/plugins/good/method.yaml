format: triaxcal-plugin/1
id: good-method
kind: method
version: 2.3.4
abi: "1.0"
library: triaxcal_loader_good_method
description: loader test - a well-formed method
parameters:
  gain: {type: number, default: 1}
