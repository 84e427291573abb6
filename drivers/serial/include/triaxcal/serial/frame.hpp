#pragma once
/// The binary framed stream format (docs/drivers.md draws it byte by byte):
///
///     A5 5A | seq lo, seq hi | N | payload (N bytes) | crc lo, crc hi
///
/// Sync bytes 0xA5 0x5A; a 16-bit sequence counter, little-endian, +1 per frame and wrapping;
/// the payload length N (0..255); the payload; CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF,
/// no reflection, no final xor) over the sequence, length and payload bytes, little-endian.
/// A sample payload (N = 32) is t, ax, ay, az as IEEE-754 binary64, little-endian.
#include <array>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "triaxcal/abi.hpp"

namespace triaxcal::serial {

inline constexpr std::uint8_t frame_sync_1 = 0xA5;
inline constexpr std::uint8_t frame_sync_2 = 0x5A;
inline constexpr std::size_t frame_header_bytes = 5;    ///< sync, sequence, length
inline constexpr std::size_t frame_overhead_bytes = 7;  ///< header and CRC
inline constexpr std::size_t sample_payload_bytes = 32;

/// CRC-16/CCITT-FALSE of `bytes` ("123456789" gives 0x29B1).
TRIAXCAL_API std::uint16_t crc16_ccitt(std::span<const std::uint8_t> bytes,
                                       std::uint16_t crc = 0xFFFF) noexcept;

/// One sample of the sensor under test, on the sensor's own clock.
struct stream_sample {
    double t = 0;                 ///< s
    std::array<double, 3> xyz{};  ///< m/s², sensor axes
};

/// What a decoder saw. `lost_frames` is the dropped-frame count (from sequence gaps: it
/// includes frames refused for their CRC and frames that never arrived); `crc_errors` counts
/// refused candidates, which may include a sync pattern met inside garbage.
struct stream_statistics {
    std::uint64_t bytes = 0;          ///< bytes fed
    std::uint64_t frames = 0;         ///< frames (or CSV lines) accepted
    std::uint64_t samples = 0;        ///< samples decoded
    std::uint64_t skipped_bytes = 0;  ///< bytes outside every accepted frame or line
    std::uint64_t crc_errors = 0;
    std::uint64_t lost_frames = 0;
    std::uint64_t sequence_restarts = 0;  ///< backward jumps of the counter (sender restarted)
    std::uint64_t malformed_lines = 0;    ///< CSV lines (or frame payloads) that are no sample
};

/// A frame as the decoder hands it over; `payload` is valid during the callback only.
struct frame_view {
    std::uint16_t sequence = 0;
    std::span<const std::uint8_t> payload;
};

/// The 32-byte payload of one sample, and back.
TRIAXCAL_API std::array<std::uint8_t, sample_payload_bytes> encode_sample_payload(
    const stream_sample& s) noexcept;
TRIAXCAL_API stream_sample
decode_sample_payload(std::span<const std::uint8_t, sample_payload_bytes> p) noexcept;

/// Builds frames: for an emulator, a test, or a sensor simulator.
class TRIAXCAL_API frame_encoder {
public:
    explicit frame_encoder(std::uint16_t first_sequence = 0) : next_(first_sequence) {}
    /// Appends one frame carrying `payload` (at most 255 bytes) to `out`.
    void encode(std::span<const std::uint8_t> payload, std::vector<std::uint8_t>& out);
    void encode(const stream_sample& sample, std::vector<std::uint8_t>& out);
    std::uint16_t next_sequence() const noexcept { return next_; }

private:
    std::uint16_t next_;
};

/// A pure byte-stream parser: bytes in any chunking, frames out. It resynchronises after
/// garbage by searching for the sync bytes; a candidate whose length is out of range or whose
/// CRC fails is dropped one byte at a time, so a good frame inside a bad one is still found.
class TRIAXCAL_API frame_decoder {
public:
    using frame_sink = std::function<void(const frame_view&)>;
    /// Frames whose length is outside [min_payload, max_payload] are not frames.
    explicit frame_decoder(std::size_t min_payload = 0, std::size_t max_payload = 255);
    void feed(std::span<const std::uint8_t> bytes, const frame_sink& on_frame);
    const stream_statistics& statistics() const noexcept { return stats_; }
    /// Forgets buffered bytes and the expected sequence number (statistics are kept).
    void reset() noexcept;

private:
    std::size_t scan(std::span<const std::uint8_t> bytes, const frame_sink& on_frame);
    std::size_t min_payload_;
    std::size_t max_payload_;
    std::vector<std::uint8_t> pending_;
    bool have_sequence_ = false;
    std::uint16_t expected_ = 0;
    stream_statistics stats_;
};

}  // namespace triaxcal::serial
