// Pure parsers and encoders of IEEE 488.2 / SCPI reply formats.
#include <charconv>
#include <stdexcept>

#include "triaxcal/scpi/client.hpp"

namespace triaxcal::scpi {

namespace {
std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() &&
           (s.back() == ' ' || s.back() == '\t' || s.back() == '\r' || s.back() == '\n'))
        s.remove_suffix(1);
    return s;
}
}  // namespace

std::optional<identity> parse_identity(std::string_view reply) {
    std::string_view fields[4];
    std::string_view rest = trim(reply);
    for (int i = 0; i < 4; ++i) {
        const auto comma = rest.find(',');
        if ((i < 3) == (comma == std::string_view::npos)) return std::nullopt;  // not four fields
        fields[i] = trim(rest.substr(0, comma));
        rest = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 1);
    }
    if (fields[0].empty() || fields[1].empty()) return std::nullopt;
    return identity{std::string(fields[0]), std::string(fields[1]), std::string(fields[2]),
                    std::string(fields[3])};
}

std::optional<error_entry> parse_error_entry(std::string_view reply) {
    const std::string_view s = trim(reply);
    const auto comma = s.find(',');
    std::string_view number = trim(s.substr(0, comma));
    if (!number.empty() && number.front() == '+') number.remove_prefix(1);
    error_entry e;
    const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), e.code);
    if (number.empty() || ec != std::errc() || end != number.data() + number.size())
        return std::nullopt;
    if (comma == std::string_view::npos) return e;  // a bare code, as some instruments send "0"
    const std::string_view text = trim(s.substr(comma + 1));
    if (text.empty() || text.front() != '"') {
        e.message = std::string(text);
        return e;
    }
    for (std::size_t i = 1; i < text.size(); ++i) {
        if (text[i] != '"') {
            e.message += text[i];
        } else if (i + 1 < text.size() && text[i + 1] == '"') {
            e.message += '"';
            ++i;
        } else {
            return i + 1 == text.size() ? std::optional<error_entry>(e) : std::nullopt;
        }
    }
    return std::nullopt;  // unterminated quote
}

std::string encode_block(std::string_view bytes) {
    // The header's one length-of-length digit allows at most 9 digits.
    if (bytes.size() > 999'999'999u)
        throw std::length_error("a definite-length block holds at most 999999999 bytes");
    const std::string length = std::to_string(bytes.size());
    return "#" + std::to_string(length.size()) + length + std::string(bytes);
}

}  // namespace triaxcal::scpi
