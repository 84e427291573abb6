format: triaxcal-plugin/1
id: no-factory
kind: method
version: 1.0.0
abi: "1.0"
library: triaxcal_loader_no_factory
description: loader test - a correct descriptor but no factory alias
