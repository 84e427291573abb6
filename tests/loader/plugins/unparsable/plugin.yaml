# A YAML syntax error (the flow sequence opened with [ is closed by }).
format: triaxcal-plugin/1
id: unparsable
kind: method
version: 1.0.0
abi: "1.0"
library: triaxcal_loader_unparsable
parameters:
  gain: {type: number, min: 1, max: [2}
