format: triaxcal-plugin/1
id: matrix-lsq
kind: method
version: 1.0.0
abi: "2.0"
library: triaxcal_matrix_lsq
description: "Method 3 (D'Emilia et al. 2018, Eqs. 7-10): sensitivity matrix S and offsets q by weighted least squares over 4+ positions"
mountings:
  min: 4
  motion_rank: 3
  max_condition: 100
parameters:
  estimator:
    type: string
    choices: [sine-fit, dft-hann, dft-flattop, dft-rectangular]
    default: sine-fit
    description: amplitude estimator applied to the reference and the DUT channels
  max_condition:
    type: number
    unit: ""
    min: 1
    default: 100
    description: refuse positions whose motion directions are worse conditioned than this
