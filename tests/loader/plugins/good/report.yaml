format: triaxcal-plugin/1
id: good-report
kind: report
version: 1.0.0
abi: "1.0"
library: triaxcal_loader_good_report
description: loader test - a well-formed report
parameters:
  file_name: {type: string, default: loader-report.txt}
