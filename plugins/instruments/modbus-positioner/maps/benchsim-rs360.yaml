# Register map of the emulated rotary stage "benchsim RS-360" carrying the inclined clamp
# (triaxcal-benchsim, docs/benchsim.md).
format: triaxcal-register-map/1
model: benchsim RS-360 rotary stage
word_order: big
registers:
  target_alpha: {table: holding, address: 200, type: f32}   # deg
  move:         {table: holding, address: 202, type: u16}   # write go to move to the target
  status:       {table: input, address: 200, type: u16}
  actual_alpha: {table: input, address: 201, type: f32}     # deg
  clamp_theta:  {table: input, address: 203, type: f32}     # deg, the clamp's fixed inclination
  model:        {table: input, address: 208, type: ascii, words: 8}
  serial:       {table: input, address: 216, type: u32}
  firmware:     {table: input, address: 218, type: u16, scale: 100}
values:
  move: {go: 1}
  status: {in_position: 0, moving: 1}
