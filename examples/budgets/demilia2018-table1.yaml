# The uncertainty budget of D'Emilia et al. (J. Sens. Sens. Syst. 7, 2018, Part 2), Table 1:
# the bench's Type B contributions per method as the paper states them (relative variability
# range in %, distribution, divisor), the angle tolerances, the transverse bound and the offset
# range. The angle rows are NOT typed in: `triaxcal budget` propagates the tolerances through
# each method's estimator at the mountings listed here. Format: docs/uncertainty.md.
format: triaxcal-budget/1
name: D'Emilia et al. 2018, Table 1 (APS 113 long-stroke bench, LDV reference)
source: "J. Sens. Sens. Syst. 7, 2018, Part 2, Table 1"
coverage_probability: 0.9545
methods:
  axis-by-axis:                       # Method 1
    contributions:
      - {source: repeatability,           distribution: normal,      relative_range_percent: 0.050}
      - {source: reproducibility,         distribution: normal,      relative_range_percent: 0.20}
      - {source: bench transverse motion, distribution: rectangular, relative_range_percent: 0.15}
      - {source: distortion,              distribution: normal,      relative_range_percent: 0.060}
      - {source: conditioner stability,   distribution: rectangular, relative_range_percent: 0.060}
      - {source: velocity error,          distribution: normal,      relative_range_percent: 0.15}
      - {source: voltage,                 distribution: normal,      relative_range_percent: 0.040}
      - {source: amplifier noise,         distribution: normal,      relative_range_percent: 0.10}
      - {source: temperature,             distribution: normal,      relative_range_percent: 0.080}
    # The 90° axis mountings: the paper finds their angle uncertainty negligible (no angle rows).
    mountings:
      - {fixture: axis, axis: x, up: z}
      - {fixture: axis, axis: y, up: z}
      - {fixture: axis, axis: z, up: x}
  tilted-clamp:                       # Method 2
    contributions: &clamp_bench
      - {source: repeatability,           distribution: normal,      relative_range_percent: 0.20}
      - {source: reproducibility,         distribution: normal,      relative_range_percent: 0.80}
      - {source: bench transverse motion, distribution: rectangular, relative_range_percent: 0.10}
      - {source: distortion,              distribution: normal,      relative_range_percent: 0.060}
      - {source: conditioner stability,   distribution: rectangular, relative_range_percent: 0.060}
      - {source: velocity error,          distribution: normal,      relative_range_percent: 0.030}
      - {source: voltage,                 distribution: normal,      relative_range_percent: 0.30}
      - {source: amplifier noise,         distribution: normal,      relative_range_percent: 0.050}
      - {source: temperature,             distribution: normal,      relative_range_percent: 0.060}
    angles:
      alpha: {tolerance_deg: 1.2}     # rectangular, half-width
      theta: {tolerance_deg: 0.30}
    # Eq. 19: the undetermined transverse sensitivities bias each main one by up to 2 %.
    transverse: {distribution: normal, relative_range_percent: 2.0, divisor: 1}
    mountings:
      - {fixture: clamp, theta_deg: 35, alpha_deg: 45}
  matrix-lsq:                         # Method 3
    contributions: *clamp_bench
    angles:
      # The paper's 1.0° is already the tolerance after the compensation of four positions
      # (Sect. 3); `bound` applies it at every position in the pattern each sensitivity is most
      # sensitive to, which is how the paper applies it.
      alpha: {tolerance_deg: 1.0, between_mountings: bound}
      theta: {tolerance_deg: 0.30, between_mountings: common}   # one clamp for all positions
    offset: {distribution: rectangular, relative_range_percent: 1.0}
    mountings:
      - {fixture: clamp, theta_deg: 35, alpha_deg: 45}
      - {fixture: clamp, theta_deg: 35, alpha_deg: 135}
      - {fixture: clamp, theta_deg: 35, alpha_deg: 225}
      - {fixture: clamp, theta_deg: 35, alpha_deg: 315}
