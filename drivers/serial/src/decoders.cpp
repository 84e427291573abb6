#include "triaxcal/serial/decoders.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace triaxcal::serial {

namespace {

constexpr std::size_t max_line_bytes = 4096;

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
        s.remove_suffix(1);
    return s;
}

std::vector<std::string_view> split(std::string_view line, char delimiter) {
    std::vector<std::string_view> fields;
    std::size_t start = 0;
    while (true) {
        const auto at = line.find(delimiter, start);
        fields.push_back(trim(line.substr(start, at - start)));
        if (at == std::string_view::npos) return fields;
        start = at + 1;
    }
}

bool parse_number(std::string_view field, double& out) {
    if (!field.empty() && field.front() == '+') field.remove_prefix(1);
    const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), out);
    return !field.empty() && ec == std::errc() && end == field.data() + field.size() &&
           std::isfinite(out);
}

}  // namespace

sample_decoder::~sample_decoder() = default;

csv_decoder::csv_decoder(csv_layout layout) : layout_(std::move(layout)) {
    const char* roles[4] = {"t", "ax", "ay", "az"};
    for (int r = 0; r < 4; ++r) {
        const auto& cols = layout_.columns;
        if (std::count(cols.begin(), cols.end(), roles[r]) != 1)
            throw std::invalid_argument(std::string("CSV layout: '") + roles[r] +
                                        "' must name exactly one column");
        role_column_[r] =
            static_cast<std::size_t>(std::find(cols.begin(), cols.end(), roles[r]) - cols.begin());
    }
}

void csv_decoder::reset() noexcept {
    line_.clear();
    overflow_ = false;
}

void csv_decoder::feed(std::span<const std::uint8_t> bytes, std::vector<stream_sample>& out) {
    stats_.bytes += bytes.size();
    for (const std::uint8_t byte : bytes) {
        if (byte == '\n') {
            line_complete(out);
            continue;
        }
        if (line_.size() < max_line_bytes) {
            line_ += static_cast<char>(byte);
        } else {
            if (!overflow_) stats_.skipped_bytes += line_.size();
            overflow_ = true;  // a runaway line: wait for its end and drop it whole
            ++stats_.skipped_bytes;
        }
    }
}

void csv_decoder::line_complete(std::vector<stream_sample>& out) {
    const std::string text = std::move(line_);
    const std::size_t length = text.size() + 1;  // with its '\n'
    const std::string_view line = trim(text);
    const bool overflowed = overflow_;
    reset();
    if (overflowed) {
        ++stats_.skipped_bytes;
        ++stats_.malformed_lines;
        return;
    }
    if (line.empty() || line.front() == '#') {  // blank or comment: not a sample, not an error
        stats_.skipped_bytes += length;
        return;
    }
    const auto fields = split(line, layout_.delimiter);
    stream_sample s;
    bool ok = fields.size() == layout_.columns.size();
    for (int r = 0; ok && r < 4; ++r)
        ok = parse_number(fields[role_column_[r]], r == 0 ? s.t : s.xyz[r - 1]);
    if (ok) {
        ++stats_.frames;
        ++stats_.samples;
        out.push_back(s);
        return;
    }
    stats_.skipped_bytes += length;
    const bool header = fields.size() == layout_.columns.size() &&
                        std::equal(fields.begin(), fields.end(), layout_.columns.begin());
    if (!header) ++stats_.malformed_lines;
}

framed_decoder::framed_decoder() : frames_(sample_payload_bytes, sample_payload_bytes) {}

void framed_decoder::feed(std::span<const std::uint8_t> bytes, std::vector<stream_sample>& out) {
    frames_.feed(bytes, [&out](const frame_view& f) {
        out.push_back(decode_sample_payload(f.payload.first<sample_payload_bytes>()));
    });
}

stream_statistics framed_decoder::statistics() const noexcept {
    stream_statistics s = frames_.statistics();
    s.samples = s.frames;  // every accepted frame has a sample's length
    return s;
}

std::unique_ptr<sample_decoder> make_decoder(const options& o) {
    if (o.format == stream_format::framed) return std::make_unique<framed_decoder>();
    return std::make_unique<csv_decoder>(o.csv);
}

std::string format_csv_line(const stream_sample& s, const csv_layout& layout) {
    std::string line;
    char buffer[32];
    for (std::size_t c = 0; c < layout.columns.size(); ++c) {
        const auto& name = layout.columns[c];
        const double v = name == "t"    ? s.t
                         : name == "ax" ? s.xyz[0]
                         : name == "ay" ? s.xyz[1]
                         : name == "az" ? s.xyz[2]
                                        : 0.0;
        const auto [end, ec] =
            std::to_chars(buffer, buffer + sizeof buffer, v);  // shortest round trip
        if (c) line += layout.delimiter;
        line.append(buffer, end);
    }
    return line + "\n";
}

}  // namespace triaxcal::serial
