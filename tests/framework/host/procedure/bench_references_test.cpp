// The reference roles of bench.yaml (docs/bench-format.md): `asset` (a lab-store asset id) and
// `certificate` (its own calibration certificate) read on reference, daq and environment,
// refused elsewhere, every problem at its file:line:col.
#include <gtest/gtest.h>

#include "procedure/loader.hpp"
#include "test_support.hpp"

namespace triaxcal::procedure {
namespace {

using testing::contains;
using testing::diagnostics_of;

std::string joined(const std::vector<std::string>& d) {
    std::string s;
    for (const auto& x : d) s += x + "\n";
    return s;
}

const std::string head =
    "format: triaxcal-bench/1\n"
    "id: b\n"
    "roles:\n"
    "  exciter:\n"
    "    plugin: sim-exciter\n"
    "    limits: {stroke_m: 0.3, velocity_mps: 0.8, acceleration_mps2: 30, frequency_hz: [0.1, "
    "50]}\n"
    "  dut: {plugin: sim-dut}\n";

class bench_references : public ::testing::Test {
protected:
    testing::temp_dir dir;
    std::unique_ptr<registry::plugin_registry> plugins = testing::mirror_registry(dir);
    std::string write(const std::string& roles) { return dir.write("b.yaml", head + roles); }
    std::string file() const { return (dir.path() / "b.yaml").string(); }
};

TEST_F(bench_references, an_asset_and_a_certificate_per_reference_role) {
    const bench_description b = load_bench(
        write("  reference:\n"
              "    plugin: sim-vibrometer\n"
              "    asset: LDV-0001\n"
              "    certificate:\n"
              "      number: PTB-1.71-2026-0815\n"
              "      issued_by: PTB\n"
              "      date: \"2026-03-02\"\n"
              "      traceable_to: the SI\n"
              "  daq: {plugin: sim-daq, asset: DAQ-0007}\n"),
        *plugins);
    const role_binding& r = b.roles.at("reference");
    EXPECT_EQ(r.asset, "LDV-0001");
    EXPECT_EQ(r.asset_where.line, 10);
    EXPECT_EQ(r.asset_where.column, 12);
    ASSERT_TRUE(r.certificate);
    EXPECT_EQ(r.certificate->number, "PTB-1.71-2026-0815");
    EXPECT_EQ(r.certificate->issued_by, "PTB");
    EXPECT_EQ(r.certificate->date, "2026-03-02");
    EXPECT_EQ(r.certificate->traceable_to, "the SI");
    EXPECT_EQ(b.roles.at("daq").asset, "DAQ-0007");
    EXPECT_FALSE(b.roles.at("daq").certificate);
    EXPECT_TRUE(b.roles.at("dut").asset.empty());
}

TEST_F(bench_references, bad_assets_and_certificates_are_each_reported_at_their_place) {
    write("  reference:\n"
          "    plugin: sim-vibrometer\n"
          "    asset: \"LDV 0001\"\n"
          "    certificate: {number: \"\", issued_by: PTB, date: 2026-02-30, traceble_to: SI}\n"
          "  daq: {plugin: sim-daq, asset: [1], certificate: PTB-1}\n");
    const auto d = diagnostics_of([&] { load_bench(file(), *plugins); });
    const std::string f = file();
    EXPECT_TRUE(contains(d, f + ":10:12: roles.reference.asset: an asset id has no spaces or "
                                "control characters, got \"LDV 0001\"")) << joined(d);
    EXPECT_TRUE(contains(d, f + ":11:65: roles.reference.certificate.traceble_to: unknown key "
                                "'traceble_to'; did you mean 'traceable_to'?")) << joined(d);
    EXPECT_TRUE(contains(d, f + ":11:27: roles.reference.certificate.number: must not be empty"))
        << joined(d);
    EXPECT_TRUE(contains(d, f + ":11:53: roles.reference.certificate.date: expected a date "
                                "yyyy-mm-dd, got \"2026-02-30\"")) << joined(d);
    bool daq_asset = false, daq_cert = false;
    for (const auto& s : d) {
        daq_asset = daq_asset || s.find(":12:33: roles.daq.asset:") != std::string::npos;
        daq_cert = daq_cert || s.find(":12:51: roles.daq.certificate:") != std::string::npos;
    }
    EXPECT_TRUE(daq_asset && daq_cert) << joined(d);
}

TEST_F(bench_references, only_reference_instruments_name_an_asset) {
    dir.write("b.yaml",
              "format: triaxcal-bench/1\n"
              "id: b\n"
              "roles:\n"
              "  exciter:\n"
              "    plugin: sim-exciter\n"
              "    asset: SHAKER-1\n"
              "    limits: {stroke_m: 0.3, velocity_mps: 0.8, acceleration_mps2: 30, frequency_hz: "
              "[0.1, 50]}\n"
              "  reference: {plugin: sim-vibrometer}\n"
              "  daq: {plugin: sim-daq}\n"
              "  dut: {plugin: sim-dut, asset: MEMS-1}\n");
    const auto d = diagnostics_of([&] { load_bench(file(), *plugins); });
    ASSERT_EQ(d.size(), 2u) << joined(d);
    EXPECT_TRUE(contains(d, file() + ":6:12: roles.exciter.asset: only the reference instruments "
                                     "(roles reference, daq, environment) name a lab-store asset "
                                     "or a certificate; the exciter is not one"))
        << joined(d);
    EXPECT_TRUE(contains(d, file() + ":10:33: roles.dut.asset: only the reference instruments "
                                     "(roles reference, daq, environment) name a lab-store asset "
                                     "or a certificate; the DUT is the item calibrated"))
        << joined(d);
}

}  // namespace
}  // namespace triaxcal::procedure
