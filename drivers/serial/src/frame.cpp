#include "triaxcal/serial/frame.hpp"

#include <algorithm>
#include <bit>
#include <stdexcept>

namespace triaxcal::serial {

namespace {

constexpr std::array<std::uint16_t, 256> make_crc_table() {
    std::array<std::uint16_t, 256> table{};
    for (unsigned i = 0; i < 256; ++i) {
        auto crc = static_cast<std::uint16_t>(i << 8);
        for (int bit = 0; bit < 8; ++bit)
            crc = static_cast<std::uint16_t>((crc & 0x8000u) ? (crc << 1) ^ 0x1021u : crc << 1);
        table[i] = crc;
    }
    return table;
}
constexpr auto crc_table = make_crc_table();

void put_u64(std::uint8_t* out, std::uint64_t v) {
    for (int i = 0; i < 8; ++i) out[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
std::uint64_t get_u64(const std::uint8_t* in) {
    std::uint64_t v = 0;
    for (int i = 7; i >= 0; --i) v = (v << 8) | in[i];
    return v;
}

}  // namespace

std::uint16_t crc16_ccitt(std::span<const std::uint8_t> bytes, std::uint16_t crc) noexcept {
    for (const std::uint8_t b : bytes)
        crc = static_cast<std::uint16_t>((crc << 8) ^ crc_table[((crc >> 8) ^ b) & 0xFFu]);
    return crc;
}

std::array<std::uint8_t, sample_payload_bytes> encode_sample_payload(
    const stream_sample& s) noexcept {
    std::array<std::uint8_t, sample_payload_bytes> p{};
    put_u64(p.data(), std::bit_cast<std::uint64_t>(s.t));
    for (int i = 0; i < 3; ++i)
        put_u64(p.data() + 8 * (i + 1), std::bit_cast<std::uint64_t>(s.xyz[i]));
    return p;
}

stream_sample decode_sample_payload(
    std::span<const std::uint8_t, sample_payload_bytes> p) noexcept {
    stream_sample s;
    s.t = std::bit_cast<double>(get_u64(p.data()));
    for (int i = 0; i < 3; ++i) s.xyz[i] = std::bit_cast<double>(get_u64(p.data() + 8 * (i + 1)));
    return s;
}

void frame_encoder::encode(std::span<const std::uint8_t> payload, std::vector<std::uint8_t>& out) {
    if (payload.size() > 255) throw std::length_error("a frame payload holds at most 255 bytes");
    const std::size_t start = out.size();
    out.push_back(frame_sync_1);
    out.push_back(frame_sync_2);
    out.push_back(static_cast<std::uint8_t>(next_ & 0xFFu));
    out.push_back(static_cast<std::uint8_t>(next_ >> 8));
    out.push_back(static_cast<std::uint8_t>(payload.size()));
    out.insert(out.end(), payload.begin(), payload.end());
    const std::uint16_t crc = crc16_ccitt(std::span(out).subspan(start + 2));
    out.push_back(static_cast<std::uint8_t>(crc & 0xFFu));
    out.push_back(static_cast<std::uint8_t>(crc >> 8));
    ++next_;
}

void frame_encoder::encode(const stream_sample& sample, std::vector<std::uint8_t>& out) {
    const auto payload = encode_sample_payload(sample);
    encode(payload, out);
}

frame_decoder::frame_decoder(std::size_t min_payload, std::size_t max_payload)
    : min_payload_(min_payload), max_payload_(std::min<std::size_t>(max_payload, 255)) {}

void frame_decoder::reset() noexcept {
    pending_.clear();
    have_sequence_ = false;
}

void frame_decoder::feed(std::span<const std::uint8_t> bytes, const frame_sink& on_frame) {
    stats_.bytes += bytes.size();
    if (pending_.empty()) {  // the common case: parse in place, keep only an unfinished tail
        const std::size_t used = scan(bytes, on_frame);
        pending_.assign(bytes.begin() + static_cast<std::ptrdiff_t>(used), bytes.end());
        return;
    }
    pending_.insert(pending_.end(), bytes.begin(), bytes.end());
    const std::size_t used = scan(pending_, on_frame);
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(used));
}

/// Consumes accepted frames and garbage from `b`; returns how many bytes it consumed. What is
/// left may be the start of a frame that has not fully arrived.
std::size_t frame_decoder::scan(std::span<const std::uint8_t> b, const frame_sink& on_frame) {
    std::size_t pos = 0;
    while (true) {
        // Find the sync pair; a lone 0xA5 at the very end may be the first half of one.
        std::size_t s = pos;
        while (true) {
            s = static_cast<std::size_t>(
                std::find(b.begin() + static_cast<std::ptrdiff_t>(s), b.end(), frame_sync_1) -
                b.begin());
            if (s + 1 >= b.size() || b[s + 1] == frame_sync_2) break;
            ++s;
        }
        if (s + 1 >= b.size()) {
            stats_.skipped_bytes += s - pos;
            return s;
        }
        stats_.skipped_bytes += s - pos;
        pos = s;
        if (b.size() - pos < frame_header_bytes) return pos;
        const std::size_t length = b[pos + 4];
        if (length < min_payload_ || length > max_payload_) {  // not a header: look further
            ++stats_.skipped_bytes;
            ++pos;
            continue;
        }
        const std::size_t total = frame_overhead_bytes + length;
        if (b.size() - pos < total) return pos;
        const auto sent_crc =
            static_cast<std::uint16_t>(b[pos + 5 + length] | (b[pos + 6 + length] << 8));
        if (crc16_ccitt(b.subspan(pos + 2, 3 + length)) != sent_crc) {
            ++stats_.crc_errors;
            ++stats_.skipped_bytes;
            ++pos;
            continue;
        }
        const auto sequence = static_cast<std::uint16_t>(b[pos + 2] | (b[pos + 3] << 8));
        if (have_sequence_ && sequence != expected_) {
            const auto gap = static_cast<std::uint16_t>(sequence - expected_);
            if (gap < 0x8000u) {
                stats_.lost_frames += gap;
            } else {
                ++stats_.sequence_restarts;
            }
        }
        have_sequence_ = true;
        expected_ = static_cast<std::uint16_t>(sequence + 1);
        ++stats_.frames;
        on_frame(frame_view{sequence, b.subspan(pos + 5, length)});
        pos += total;
    }
}

}  // namespace triaxcal::serial
