format: triaxcal-plugin/1
id: no-library
kind: report
version: 0.9.0
abi: "1.0"
library: triaxcal_loader_never_built
description: loader test - a manifest whose library was never built
