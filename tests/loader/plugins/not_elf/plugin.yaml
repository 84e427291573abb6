format: triaxcal-plugin/1
id: not-elf
kind: method
version: 1.0.0
abi: "1.0"
library: triaxcal_loader_not_elf
description: loader test - the library file is text, not a shared object
