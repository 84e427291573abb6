format: triaxcal-plugin/1
id: kind-mismatch
kind: report
version: 1.0.0
abi: "1.0"
library: triaxcal_loader_kind_mismatch
description: loader test - the manifest says report, the library is a method
