format: triaxcal-plugin/1
id: no-descriptor
kind: method
version: 1.0.0
abi: "1.0"
library: triaxcal_loader_no_descriptor
description: loader test - a library exporting a factory but no ABI descriptor
