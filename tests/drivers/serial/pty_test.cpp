// End to end over a pseudo-terminal: a writer thread streams into one end, the Asio serial
// port reader decodes the other, as a DUT on a USB serial adapter would be read.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "triaxcal/serial/frame.hpp"
#include "triaxcal/serial/port.hpp"
#include "triaxcal/serial/pseudo_terminal.hpp"

namespace {

using namespace triaxcal::serial;
using namespace std::chrono_literals;
using steady = std::chrono::steady_clock;

stream_sample sample_number(int i) { return {0.001 * i, {0.5 * i, -0.25 * i, 9.75}}; }

/// Streams `bytes` in 256-byte writes, like a sensor sending as it samples. Joined on
/// destruction; a write that cannot complete within 1 s fails the test instead of hanging it.
std::jthread stream_in(pseudo_terminal& pt, std::vector<std::uint8_t> bytes) {
    return std::jthread([&pt, bytes = std::move(bytes)] {
        try {
            for (std::size_t i = 0; i < bytes.size(); i += 256)
                pt.write_all(
                    std::span(bytes).subspan(i, std::min<std::size_t>(256, bytes.size() - i)),
                    1000ms);
        } catch (const std::exception& e) {
            ADD_FAILURE() << "writer: " << e.what();
        }
    });
}

TEST(SerialPty, FramedStreamWithACorruptFrame) {
    pseudo_terminal pt;
    sample_stream dut("serial://" + pt.device_path() +
                      "?format=framed&baud=921600&timeout_ms=1500");
    dut.open();
    frame_encoder enc;
    std::vector<std::uint8_t> bytes;
    for (int i = 0; i < 300; ++i) enc.encode(sample_number(i), bytes);
    bytes[100 * 39 + 10] ^= 0x80;                                // frame 100 damaged in transit
    bytes.insert(bytes.begin() + 200 * 39, {0x00, 0xA5, 0x17});  // noise before frame 200
    auto writer = stream_in(pt, bytes);
    const auto got = dut.read(299);
    writer.join();
    ASSERT_EQ(got.size(), 299u);
    for (int k = 0; k < 299; ++k) {
        const int i = k < 100 ? k : k + 1;             // frame 100 is the one missing
        ASSERT_EQ(got[k].t, sample_number(i).t) << k;  // exact: binary64 bits carried verbatim
        ASSERT_EQ(got[k].xyz, sample_number(i).xyz) << k;
    }
    const auto st = dut.statistics();
    EXPECT_EQ(st.lost_frames, 1u);
    EXPECT_EQ(st.crc_errors, 1u);
    EXPECT_EQ(st.skipped_bytes, 39u + 3u);
}

TEST(SerialPty, CsvStream) {
    pseudo_terminal pt;
    sample_stream dut("serial://" + pt.device_path() + "?columns=n,t,ax,ay,az&timeout_ms=1500");
    dut.open();
    std::string text = "n,t,ax,ay,az\n";
    for (int i = 0; i < 50; ++i)
        text +=
            std::to_string(i) + "," + std::to_string(i) + ".5,1,2," + std::to_string(-i) + "\r\n";
    auto writer = stream_in(pt, {text.begin(), text.end()});
    const auto got = dut.read(50);
    writer.join();
    ASSERT_EQ(got.size(), 50u);
    EXPECT_EQ(got[49].t, 49.5);
    EXPECT_EQ(got[49].xyz[2], -49.0);
    EXPECT_EQ(dut.statistics().malformed_lines, 0u);
}

TEST(SerialPty, SilentSensorTimesOut) {
    pseudo_terminal pt;
    sample_stream dut("serial://" + pt.device_path() + "?format=framed");
    dut.open();
    EXPECT_TRUE(dut.poll(50ms).empty());  // nothing came: not an error for poll
    const auto t0 = steady::now();
    try {
        dut.read(10, 120ms);
        FAIL() << "no timeout";
    } catch (const timeout_error& e) {
        EXPECT_NE(std::string(e.what()).find("0 of 10 samples within 120 ms"), std::string::npos)
            << e.what();
        EXPECT_EQ(e.instrument(), "serial://" + pt.device_path() + "?format=framed");
    }
    const double ms = std::chrono::duration<double, std::milli>(steady::now() - t0).count();
    EXPECT_GE(ms, 115.0);  // waited the whole timeout, and not much longer (loaded 2-core box)
    EXPECT_LT(ms, 700.0);
}

TEST(SerialPty, DiscardDropsWhatCameBefore) {
    pseudo_terminal pt;
    sample_stream dut("serial://" + pt.device_path() + "?format=framed&timeout_ms=1500");
    dut.open();
    frame_encoder enc;
    std::vector<std::uint8_t> stale;
    for (int i = 0; i < 20; ++i) enc.encode(sample_number(-1 - i), stale);  // t < 0
    pt.write_all(stale, 1000ms);
    std::this_thread::sleep_for(100ms);  // let the kernel move them to the reader's queue
    dut.discard();
    std::vector<std::uint8_t> fresh;
    for (int i = 0; i < 10; ++i) enc.encode(sample_number(i), fresh);
    pt.write_all(fresh, 1000ms);
    const auto got = dut.read(10);
    EXPECT_EQ(got.front().t, 0.0);
    EXPECT_EQ(got.back().t, sample_number(9).t);
}

TEST(SerialPty, DeviceGoneIsAConnectionError) {
    auto pt = std::make_unique<pseudo_terminal>();
    const std::string path = pt->device_path();
    sample_stream dut("serial://" + path + "?format=framed&timeout_ms=500");
    dut.open();
    pt.reset();  // the emulator stopped
    EXPECT_THROW(dut.read(1), connection_error);
    EXPECT_FALSE(dut.is_open());
    sample_stream missing("serial:///dev/triaxcal-no-such-tty");
    try {
        missing.open();
        FAIL() << "opened a missing device";
    } catch (const connection_error& e) {
        EXPECT_NE(std::string(e.what()).find("cannot open /dev/triaxcal-no-such-tty"),
                  std::string::npos)
            << e.what();
    }
}

}  // namespace
