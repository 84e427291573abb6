format: triaxcal-plugin/1
id: manifest-id
kind: method
version: 1.0.0
abi: "1.0"
library: triaxcal_loader_id_mismatch
description: loader test - the library was built under another id
