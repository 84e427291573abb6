# Register map of the emulated temperature and humidity transmitter "benchsim TH-20"
# (triaxcal-benchsim, docs/benchsim.md).
format: triaxcal-register-map/1
model: benchsim TH-20 temperature and humidity transmitter
registers:
  temperature: {table: input, address: 100, type: i16, scale: 100}   # 0.01 degC
  humidity:    {table: input, address: 101, type: u16, scale: 100}   # 0.01 %RH
  model:       {table: input, address: 108, type: ascii, words: 8}
  serial:      {table: input, address: 116, type: u32}
  firmware:    {table: input, address: 118, type: u16, scale: 100}
