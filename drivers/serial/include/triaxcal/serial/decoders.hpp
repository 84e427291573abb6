#pragma once
/// Sample decoders: pure byte-stream parsers turning a DUT stream into samples, fed in any
/// chunking and testable without a port. One per stream_format.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "triaxcal/serial/frame.hpp"
#include "triaxcal/serial/options.hpp"

namespace triaxcal::serial {

class TRIAXCAL_API sample_decoder {
public:
    virtual ~sample_decoder();
    /// Appends the samples completed by `bytes` to `out`.
    virtual void feed(std::span<const std::uint8_t> bytes, std::vector<stream_sample>& out) = 0;
    virtual stream_statistics statistics() const noexcept = 0;
    /// Forgets any partial line or frame (statistics are kept).
    virtual void reset() noexcept = 0;
};

/// One sample per line ("\n" or "\r\n"). Blank lines, lines starting with '#' and a header
/// line repeating the column names are passed over; any other line that is not a sample
/// (wrong field count, a field that is not a finite number, longer than 4096 bytes, a partial
/// first line) counts as malformed and is skipped, so the next line resynchronises.
class TRIAXCAL_API csv_decoder final : public sample_decoder {
public:
    /// Throws std::invalid_argument unless t, ax, ay and az each name one column.
    explicit csv_decoder(csv_layout layout = {});
    void feed(std::span<const std::uint8_t> bytes, std::vector<stream_sample>& out) override;
    stream_statistics statistics() const noexcept override { return stats_; }
    void reset() noexcept override;

private:
    void line_complete(std::vector<stream_sample>& out);
    csv_layout layout_;
    std::size_t role_column_[4];  // column of t, ax, ay, az
    std::string line_;
    bool overflow_ = false;
    stream_statistics stats_;
};

/// Framed samples (frame.hpp): frames whose payload is exactly 32 bytes.
class TRIAXCAL_API framed_decoder final : public sample_decoder {
public:
    framed_decoder();
    void feed(std::span<const std::uint8_t> bytes, std::vector<stream_sample>& out) override;
    stream_statistics statistics() const noexcept override;
    void reset() noexcept override { frames_.reset(); }

private:
    frame_decoder frames_;
};

/// The decoder for `o.format` (and `o.csv`).
TRIAXCAL_API std::unique_ptr<sample_decoder> make_decoder(const options& o);

/// One CSV line for `s` in `layout` (ignored columns written as 0), ending in "\n", with
/// round-trip precision: for an emulator or a test.
TRIAXCAL_API std::string format_csv_line(const stream_sample& s, const csv_layout& layout = {});

}  // namespace triaxcal::serial
