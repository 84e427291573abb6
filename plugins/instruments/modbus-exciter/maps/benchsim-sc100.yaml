# Register map of the emulated shaker controller "benchsim SC-100" (triaxcal-benchsim,
# docs/benchsim.md). Another controller is another file like this one.
format: triaxcal-register-map/1
model: benchsim SC-100 shaker controller
word_order: big                 # 32-bit values: high word at the lower address
registers:
  enable:      {table: holding, address: 0, type: u16}              # run the set point / ramp to rest
  estop:       {table: holding, address: 1, type: u16}              # 1: drive removed at once
  frequency:   {table: holding, address: 2, type: u32, scale: 1000} # mHz
  amplitude:   {table: holding, address: 4, type: f32}              # m/s^2 peak
  ramp:        {table: holding, address: 6, type: u16, scale: 10}   # 0.1 s
  status:      {table: input, address: 0, type: u16}
  interlock:   {table: input, address: 1, type: u16}
  fault_code:  {table: input, address: 2, type: u16}
  model:       {table: input, address: 8, type: ascii, words: 8}
  serial:      {table: input, address: 16, type: u32}
  firmware:    {table: input, address: 18, type: u16, scale: 100}
values:
  enable: {on: 1, off: 0}
  estop: {stop: 1}
  status: {at_rest: 0, ramping_up: 1, at_level: 2, ramping_down: 3, fault: 4}
  interlock: {closed: 0}
fault_codes:
  0: no fault
  1: interlock open (door or end-of-stroke switch)
  2: amplifier fault, overcurrent
  3: amplifier fault, overtemperature
  4: set point beyond the shaker's limits
