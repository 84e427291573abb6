format: triaxcal-plugin/1
id: bad-magic
kind: method
version: 1.0.0
abi: "1.0"
library: triaxcal_loader_bad_magic
description: loader test - a symbol of the right name that is not a triaxcal descriptor
