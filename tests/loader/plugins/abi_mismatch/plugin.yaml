format: triaxcal-plugin/1
id: abi-mismatch
kind: method
version: 1.0.0
abi: "1.0"
library: triaxcal_loader_abi_mismatch
description: loader test - a library built for plugin ABI 99.0
