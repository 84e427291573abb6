// serial-mems over a pseudo-terminal: exact samples through the framed stream, the backlog
// dropped at arm, frames lost on the way counted (a warning below the threshold, an error naming
// the instrument above it), and a silent link ending in a bounded wait.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "registry/registry.hpp"
#include "triaxcal/serial/frame.hpp"
#include "triaxcal/serial/pseudo_terminal.hpp"

namespace fs = std::filesystem;
using namespace triaxcal;

namespace {

class recording_host final : public host_services {
public:
    double now() const override { return now_; }
    void wait(double s) override { now_ += s; }
    void prompt(const std::string&) override {}
    void log_info(const std::string& t) override { infos.push_back(t); }
    void log_warning(const std::string& t) override { warnings.push_back(t); }
    bool realtime() const override { return false; }
    std::vector<std::string> infos, warnings;

private:
    double now_ = 0;
};

constexpr double rate_hz = 400;

/// Sample k of the test stream: times on the sensor's clock, values exact in binary64.
serial::stream_sample sample(std::size_t k) {
    const double t = 0.25 + static_cast<double>(k) / rate_hz;
    return {t,
            {std::sin(t), -0.5 * static_cast<double>(k), 9.80665 + 1e-3 * static_cast<double>(k)}};
}

class SerialMems : public ::testing::Test {
protected:
    void SetUp() override {
        registry_.emplace(std::vector<fs::path>{fs::path(TRIAXCAL_BINARY_DIR) /
                                                TRIAXCAL_PLUGIN_SUBDIR / "serial-mems"});
        dut_.id = "MEMS-TEST";
        dut_.model = "test MEMS";
        dut_.sample_rate_hz = rate_hz;
        ctx_.role = "dut";
        ctx_.dut = &dut_;
        ctx_.host = &host_;
        uri_ = "serial://" + pty_.device_path() + "?format=framed&timeout_ms=300";
        ctx_.settings.set("uri", uri_);
        ctx_.settings.set("sample_rate_hz", 0.0);  // from the DUT file
        ctx_.settings.set("max_dropped_percent", 1.0);
        object_ = registry_->make_instrument("serial-mems", ctx_);
        reader_ = dynamic_cast<dut_reader*>(object_.get());
        ASSERT_NE(reader_, nullptr);
        reader_->open();
    }
    void TearDown() override {
        if (writer_.joinable()) writer_.join();
        reader_->close();
    }

    /// Frames for samples [first, first + count), leaving out those `skip` says, written from
    /// another thread (the pty holds only a few kB: the reader must be reading meanwhile).
    template <class Skip>
    void stream(std::size_t first, std::size_t count, Skip skip) {
        std::vector<std::uint8_t> bytes;
        for (std::size_t k = first; k < first + count; ++k) {
            std::vector<std::uint8_t> frame;
            encoder_.encode(sample(k), frame);
            if (!skip(k)) bytes.insert(bytes.end(), frame.begin(), frame.end());
        }
        if (writer_.joinable()) writer_.join();
        writer_ = std::thread(
            [this, bytes = std::move(bytes)] { pty_.write_all(bytes, std::chrono::seconds(10)); });
    }
    void stream(std::size_t first, std::size_t count) {
        stream(first, count, [](std::size_t) { return false; });
    }

    serial::pseudo_terminal pty_;
    serial::frame_encoder encoder_;
    std::optional<registry::plugin_registry> registry_;
    dut_description dut_;
    recording_host host_;
    instrument_context ctx_;
    std::string uri_;
    std::shared_ptr<instrument> object_;
    dut_reader* reader_ = nullptr;
    std::thread writer_;
};

TEST_F(SerialMems, DeliversTheDurationsSamplesExactly) {
    reader_->arm(2.5);  // 2.5 s at 400 Hz: 1000 samples
    stream(0, 1000);
    const dut_block b = reader_->fetch();
    EXPECT_FALSE(b.synchronized);
    ASSERT_EQ(b.t.size(), 1000u);
    for (std::size_t k = 0; k < b.t.size(); ++k) {
        const auto s = sample(k);  // binary64 through the frame: bit for bit
        ASSERT_EQ(b.t[k], s.t);
        for (int i = 0; i < 3; ++i) ASSERT_EQ(b.xyz[i][k], s.xyz[i]);
    }
    EXPECT_TRUE(host_.warnings.empty());
    EXPECT_NE(object_->identity().find("MEMS-TEST"), std::string::npos);
}

TEST_F(SerialMems, DropsTheBacklogAtArm) {
    stream(0, 50);  // streamed before the acquisition: nobody wants these
    writer_.join();
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    reader_->arm(1.0);
    stream(50, 400);
    const dut_block b = reader_->fetch();
    ASSERT_EQ(b.t.size(), 400u);
    EXPECT_EQ(b.t.front(), sample(50).t);
}

TEST_F(SerialMems, CountsLostFramesAndWarnsBelowTheThreshold) {
    reader_->arm(2.5);
    // Frames 100..102 never arrive and frame 500 is corrupted: 4 of 1000 lost, 0.4 % < 1 %.
    std::vector<std::uint8_t> bytes;
    for (std::size_t k = 0; k < 1000; ++k) {
        std::vector<std::uint8_t> frame;
        encoder_.encode(sample(k), frame);
        if (k >= 100 && k <= 102) continue;
        if (k == 500) frame[10] ^= 0x01;
        bytes.insert(bytes.end(), frame.begin(), frame.end());
    }
    writer_ = std::thread([this, bytes] { pty_.write_all(bytes, std::chrono::seconds(10)); });
    const dut_block b = reader_->fetch();
    ASSERT_EQ(b.t.size(), 996u);
    EXPECT_EQ(b.t[100], sample(103).t);  // resynchronised after the gap
    ASSERT_EQ(host_.warnings.size(), 1u);
    EXPECT_NE(host_.warnings[0].find("4 of 1000 frames dropped"), std::string::npos)
        << host_.warnings[0];
}

TEST_F(SerialMems, FailsAboveTheThresholdNamingTheInstrument) {
    reader_->arm(2.5);
    stream(0, 1000, [](std::size_t k) { return k % 50 == 7; });  // 20 of 1000 lost: 2 % > 1 %
    try {
        reader_->fetch();
        FAIL() << "2 % dropped frames accepted";
    } catch (const instrument_error& e) {
        EXPECT_EQ(e.instrument(), "dut (serial-mems, " + uri_ + ")");
        EXPECT_NE(std::string(e.what()).find("20 of 1000 frames dropped"), std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("above max_dropped_percent"), std::string::npos);
    }
}

TEST_F(SerialMems, SilentLinkEndsInTheTimeout) {
    reader_->arm(1.0);
    const auto start = std::chrono::steady_clock::now();
    try {
        reader_->fetch();
        FAIL() << "no samples accepted";
    } catch (const instrument_error& e) {
        EXPECT_NE(std::string(e.what()).find("no samples within 300 ms"), std::string::npos)
            << e.what();
    }
    // timeout_ms = 300 in the URI: the wait is that long, give or take the scheduler.
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
}

}  // namespace
