format: triaxcal-plugin/1
id: undefined-symbol
kind: method
version: 1.0.0
abi: "1.0"
library: triaxcal_loader_undefined_symbol
description: loader test - a library needing a function no loaded library defines
