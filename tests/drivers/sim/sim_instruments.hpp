#pragma once
// The simulated bench of examples/benches/sim.yaml made of the plugin classes, as the host
// builds it: one instrument_context per role, settings with the manifests' defaults filled in.
#include <memory>
#include <string>

#include "operator_prompt.hpp"
#include "sim_daq.hpp"
#include "sim_dut.hpp"
#include "sim_exciter.hpp"
#include "sim_positioner.hpp"
#include "sim_vibrometer.hpp"
#include "test_host.hpp"

namespace triaxcal::sim::testing {

/// Settings of examples/benches/sim.yaml (limits as the host passes them).
struct bench_settings {
    parameter_map exciter, reference, daq, positioner;
    bench_settings() {
        exciter.set("limit.stroke_m", 0.30);
        exciter.set("limit.velocity_mps", 0.8);
        exciter.set("limit.acceleration_mps2", 30.0);
        exciter.set("limit.min_frequency_hz", 0.1);
        exciter.set("limit.max_frequency_hz", 50.0);
        exciter.set("distortion_percent", 0.5);
        exciter.set("transverse_percent", 0.1);
        reference.set("noise_rms_mps", 2.0e-6);
        daq.set("sample_rate_hz", 1000.0);
        daq.set("bits", 24.0);
        daq.set("range_v", 10.0);
        daq.set("scale_v_per_mps", 1.0);  // manifest default
        positioner.set("angle_tolerance_deg", 0.05);
    }
};

inline instrument_context context(const std::string& role, const std::string& bench_id,
                                  const parameter_map& settings, unsigned long long seed,
                                  const dut_description* dut, host_services* host) {
    instrument_context c;
    c.role = role;
    c.bench_id = bench_id;
    c.settings = settings;
    c.dut = dut;
    c.seed = seed;
    c.host = host;
    return c;
}

/// All five roles of one simulated bench, opened in the host's order.
struct sim_instruments {
    sim_instruments(const std::string& bench_id, const dut_description& d, unsigned long long seed,
                    const bench_settings& s = {})
        : dut_description_(d),
          exciter(context("exciter", bench_id, s.exciter, seed, &dut_description_, &host)),
          reference(context("reference", bench_id, s.reference, seed, &dut_description_, &host)),
          daq(context("daq", bench_id, s.daq, seed, &dut_description_, &host)),
          dut(context("dut", bench_id, {}, seed, &dut_description_, &host)),
          positioner(
              context("positioner", bench_id, s.positioner, seed, &dut_description_, &host)) {
        exciter.open();
        reference.open();
        daq.open();
        dut.open();
        positioner.open();
    }
    ~sim_instruments() {
        positioner.close();
        dut.close();
        daq.close();
        reference.close();
        exciter.close();
    }
    /// One acquisition as the sequencer makes it: arm both, wait, fetch both.
    std::pair<daq_block, dut_block> acquire(double duration_s) {
        daq.arm(duration_s);
        dut.arm(duration_s);
        host.wait(duration_s);
        daq_block r = daq.fetch();
        return {std::move(r), dut.fetch()};
    }

    test_host host;
    dut_description dut_description_;
    instruments::sim_exciter exciter;
    instruments::sim_vibrometer reference;
    instruments::sim_daq daq;
    instruments::sim_dut dut;
    instruments::sim_positioner positioner;
};

}  // namespace triaxcal::sim::testing
