#pragma once
// The example DUTs of examples/duts/, as the host parses them, for tests that do not link the
// host's loaders. Tests switch noise and quantization off where they need exact values.
#include "triaxcal/dut.hpp"

namespace triaxcal::sim::testing {

/// examples/duts/mems-sim.yaml
inline dut_description mems_sim() {
    dut_description d;
    d.id = "MEMS-SIM-0001";
    d.model = "simulated 3-axis MEMS, digital output";
    d.output = output_kind::digital;
    d.unit = "m/s^2";
    d.dc_response = true;
    d.nominal_sensitivity = 1.0;
    d.range_mps2 = 39.2;
    d.sample_rate_hz = 1000;
    dut_truth t;
    t.sensitivity = {{{1.012, 0.011, -0.006}, {-0.008, 0.987, 0.014}, {0.005, -0.012, 1.021}}};
    t.offset = {0.12, -0.08, 0.25};
    t.noise_rms = 0.02;
    t.quantization_step = 0.0012;
    d.simulation = t;
    return d;
}

/// examples/duts/mems-own-clock.yaml
inline dut_description mems_own_clock() {
    dut_description d;
    d.id = "MEMS-SIM-USB-0002";
    d.model = "simulated 3-axis MEMS on USB, own clock";
    d.output = output_kind::digital;
    d.unit = "m/s^2";
    d.dc_response = true;
    d.range_mps2 = 39.2;
    d.sample_rate_hz = 400;
    dut_truth t;
    t.sensitivity = {{{0.995, -0.009, 0.012}, {0.006, 1.018, -0.010}, {-0.011, 0.007, 0.979}}};
    t.offset = {-0.05, 0.18, -0.21};
    t.noise_rms = 0.02;
    t.quantization_step = 0.0012;
    t.synchronized = false;
    t.clock_error_ppm = 45;
    t.clock_offset_s = 0.0123;
    d.simulation = t;
    return d;
}

/// examples/duts/piezo-sim.yaml
inline dut_description piezo_sim() {
    dut_description d;
    d.id = "PIEZO-SIM-0003";
    d.model = "simulated tri-axial piezoelectric, analog output";
    d.output = output_kind::analog;
    d.unit = "mV";
    d.dc_response = false;
    d.nominal_sensitivity = 10.0;
    d.range_mps2 = 50;
    dut_truth t;
    t.sensitivity = {{{10.12, 0.08, -0.05}, {-0.06, 9.91, 0.11}, {0.04, -0.09, 10.23}}};
    t.offset = {0, 0, 0};
    t.noise_rms = 0.05;
    t.highpass_hz = 0.08;
    d.simulation = t;
    return d;
}

inline dut_description noise_free(dut_description d) {
    d.simulation->noise_rms = 0;
    d.simulation->quantization_step = 0;
    return d;
}

}  // namespace triaxcal::sim::testing
