// The framed stream format, byte by byte, and its decoder on exact byte streams: garbage,
// corrupted CRCs, sequence gaps, wrap-around and arbitrary chunking.
#include "triaxcal/serial/frame.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "triaxcal/serial/decoders.hpp"

namespace {

using namespace triaxcal::serial;
using bytes = std::vector<std::uint8_t>;

stream_sample sample_number(int i) {
    // Values exact in binary64, so decoded samples compare exactly.
    return {0.001 * i, {0.5 * i, -0.25 * i, 9.75}};
}

bytes frames(int first, int count, std::uint16_t first_sequence) {
    frame_encoder enc(first_sequence);
    bytes out;
    for (int i = first; i < first + count; ++i) enc.encode(sample_number(i), out);
    return out;
}

std::vector<stream_sample> decode_all(framed_decoder& d, const bytes& in) {
    std::vector<stream_sample> out;
    d.feed(in, out);
    return out;
}

void expect_samples(const std::vector<stream_sample>& got, const std::vector<int>& numbers) {
    ASSERT_EQ(got.size(), numbers.size());
    for (std::size_t k = 0; k < got.size(); ++k) {
        const auto want = sample_number(numbers[k]);
        EXPECT_EQ(got[k].t, want.t) << "sample " << k;  // exact: bit patterns carried verbatim
        EXPECT_EQ(got[k].xyz, want.xyz) << "sample " << k;
    }
}

TEST(SerialFrame, CrcCheckValue) {
    const std::string check = "123456789";
    EXPECT_EQ(crc16_ccitt({reinterpret_cast<const std::uint8_t*>(check.data()), check.size()}),
              0x29B1);
}

TEST(SerialFrame, LayoutByteByByte) {
    frame_encoder enc(0x1234);
    bytes out;
    const bytes payload{0x01, 0x02, 0x03};
    enc.encode(payload, out);
    // sync, sequence 0x1234 little-endian, length 3, payload, CRC-16/CCITT-FALSE of
    // 34 12 03 01 02 03 = 0x9D09 little-endian (computed independently of this code).
    EXPECT_EQ(out, (bytes{0xA5, 0x5A, 0x34, 0x12, 0x03, 0x01, 0x02, 0x03, 0x09, 0x9D}));
    EXPECT_EQ(enc.next_sequence(), 0x1235);
}

TEST(SerialFrame, SamplePayloadIsFourLittleEndianDoubles) {
    const auto p = encode_sample_payload({1.5, {-9.80665, 0.0, 1e-300}});
    // 1.5 = 0x3FF8000000000000, -9.80665 = 0xC0239D013A92A305.
    EXPECT_EQ(bytes(p.begin(), p.begin() + 16), (bytes{0, 0, 0, 0, 0, 0, 0xF8, 0x3F, 0x05, 0xA3,
                                                       0x92, 0x3A, 0x01, 0x9D, 0x23, 0xC0}));
    const auto s = decode_sample_payload(p);
    EXPECT_EQ(s.t, 1.5);
    EXPECT_EQ(s.xyz[0], -9.80665);
    EXPECT_EQ(s.xyz[2], 1e-300);
    EXPECT_EQ(frames(0, 1, 0).size(), frame_overhead_bytes + sample_payload_bytes);
}

TEST(SerialFrame, CleanStream) {
    framed_decoder d;
    expect_samples(decode_all(d, frames(0, 10, 0)), {0, 1, 2, 3, 4, 5, 6, 7, 8, 9});
    const auto st = d.statistics();
    EXPECT_EQ(st.samples, 10u);
    EXPECT_EQ(st.bytes, 390u);
    EXPECT_EQ(st.skipped_bytes, 0u);
    EXPECT_EQ(st.crc_errors, 0u);
    EXPECT_EQ(st.lost_frames, 0u);
}

TEST(SerialFrame, AnyChunkingGivesTheSameSamples) {
    const bytes stream = frames(0, 20, 7);
    for (const std::size_t chunk : {1u, 2u, 5u, 38u, 39u, 40u, 1000u}) {
        framed_decoder d;
        std::vector<stream_sample> got;
        for (std::size_t i = 0; i < stream.size(); i += chunk)
            d.feed(std::span(stream).subspan(i, std::min(chunk, stream.size() - i)), got);
        ASSERT_EQ(got.size(), 20u) << "chunk " << chunk;
        EXPECT_EQ(got[19].t, sample_number(19).t);
        EXPECT_EQ(d.statistics().skipped_bytes, 0u);
    }
}

TEST(SerialFrame, ResynchronisesAfterGarbage) {
    bytes stream{0x00, 0xFF, 0xA5, 0x13, 0x5A};  // 5 bytes of noise, a lone sync byte among them
    const bytes a = frames(0, 2, 0);
    stream.insert(stream.end(), a.begin(), a.end());
    // A false sync announcing a 32-byte payload: it swallows the start of the next real frame
    // and fails its CRC, after which the decoder rescans byte by byte and finds that frame.
    const bytes fake{0xA5, 0x5A, 0x00, 0x00, 0x20, 0x11, 0x22};
    stream.insert(stream.end(), fake.begin(), fake.end());
    const bytes b = frames(2, 2, 2);
    stream.insert(stream.end(), b.begin(), b.end());
    stream.insert(stream.end(), {0x42, 0x43, 0x44});  // trailing noise
    framed_decoder d;
    expect_samples(decode_all(d, stream), {0, 1, 2, 3});
    const auto st = d.statistics();
    EXPECT_EQ(st.skipped_bytes, 5u + 7u + 3u);  // exactly the injected garbage
    EXPECT_EQ(st.crc_errors, 1u);               // the false sync
    EXPECT_EQ(st.lost_frames, 0u);              // no frame of the sender is missing
}

TEST(SerialFrame, CorruptedCrcDropsOneFrameAndCountsIt) {
    bytes stream = frames(0, 6, 0);
    stream[3 * 39 + 20] ^= 0x01;  // one bit of frame 3's payload
    framed_decoder d;
    expect_samples(decode_all(d, stream), {0, 1, 2, 4, 5});
    const auto st = d.statistics();
    EXPECT_EQ(st.crc_errors, 1u);
    EXPECT_EQ(st.lost_frames, 1u);  // seen again as the sequence gap 2 -> 4
    EXPECT_EQ(st.skipped_bytes, 39u);
}

TEST(SerialFrame, SequenceGapCountsDroppedFrames) {
    const bytes all = frames(0, 6, 100);
    bytes stream(all.begin(), all.begin() + 2 * 39);               // frames 0, 1
    stream.insert(stream.end(), all.begin() + 5 * 39, all.end());  // frame 5: 2, 3, 4 never came
    framed_decoder d;
    expect_samples(decode_all(d, stream), {0, 1, 5});
    EXPECT_EQ(d.statistics().lost_frames, 3u);
    EXPECT_EQ(d.statistics().crc_errors, 0u);
}

TEST(SerialFrame, CounterWrapsAndRestarts) {
    framed_decoder d;
    decode_all(d, frames(0, 4, 65534));  // 65534, 65535, 0, 1: no gap across the wrap
    EXPECT_EQ(d.statistics().lost_frames, 0u);
    decode_all(d, frames(4, 2, 0));  // the sender restarted at 0: not 65534 lost frames
    EXPECT_EQ(d.statistics().lost_frames, 0u);
    EXPECT_EQ(d.statistics().sequence_restarts, 1u);
    EXPECT_EQ(d.statistics().samples, 6u);
}

TEST(SerialFrame, PartialFrameWaitsForItsEnd) {
    const bytes f = frames(0, 1, 0);
    framed_decoder d;
    std::vector<stream_sample> got;
    d.feed(std::span(f).first(38), got);
    EXPECT_TRUE(got.empty());
    d.feed(std::span(f).last(1), got);
    expect_samples(got, {0});
}

TEST(SerialFrame, GenericDecoderCarriesAnyLength) {
    frame_encoder enc;
    bytes stream;
    enc.encode(bytes{}, stream);
    enc.encode(bytes(255, 0xA5), stream);  // sync bytes inside a payload are only data
    frame_decoder d;
    std::vector<std::size_t> lengths;
    d.feed(stream, [&](const frame_view& f) { lengths.push_back(f.payload.size()); });
    EXPECT_EQ(lengths, (std::vector<std::size_t>{0, 255}));
    EXPECT_THROW(enc.encode(bytes(256, 0), stream), std::length_error);
}

}  // namespace
