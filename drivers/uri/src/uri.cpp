#include "triaxcal/drivers/uri.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

namespace triaxcal::drivers {

namespace {

bool is_alpha(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

char lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

bool iequal(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(),
                                              [](char x, char y) { return lower(x) == lower(y); });
}

int hex_value(char c) {
    if (is_digit(c)) return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

std::string quoted(std::string_view s) { return '"' + std::string(s) + '"'; }

std::string join(std::initializer_list<std::string_view> items) {
    std::string out;
    for (auto it = items.begin(); it != items.end(); ++it)
        out += (it == items.begin() ? "" : ", ") + std::string(*it);
    return out;
}

std::string key_part(std::string_view key) { return "query parameter '" + std::string(key) + "'"; }

}  // namespace

uri_error::uri_error(std::string uri, std::string part, const std::string& message)
    : error("connection URI " + quoted(uri) + ": " + part + ": " + message),
      uri_(std::move(uri)),
      part_(std::move(part)) {}

uri_error::~uri_error() = default;

uri_error connection_uri::fail(const std::string& part, const std::string& message) const {
    return uri_error(text_, part, message);
}

namespace {

/// Decodes %XX escapes; throws naming `part` on a malformed escape.
std::string percent_decode(const connection_uri& u, std::string_view s, const std::string& part) {
    std::string out;
    out.reserve(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] != '%') {
            out += s[i];
            continue;
        }
        const int hi = i + 1 < s.size() ? hex_value(s[i + 1]) : -1;
        const int lo = i + 2 < s.size() ? hex_value(s[i + 2]) : -1;
        if (hi < 0 || lo < 0)
            throw u.fail(part, "malformed percent-escape " + quoted(s.substr(i, 3)) +
                                   " (expected % and two hex digits)");
        out += static_cast<char>(hi * 16 + lo);
        i += 2;
    }
    return out;
}

}  // namespace

connection_uri connection_uri::parse(std::string_view text) {
    connection_uri u;
    u.text_ = std::string(text);
    for (const char c : text)
        if (static_cast<unsigned char>(c) <= 0x20 || c == 0x7f)
            throw u.fail("syntax", "contains a space or control character");

    const auto colon = text.find(':');
    if (colon == std::string_view::npos || text.substr(colon, 3) != "://")
        throw u.fail("scheme", "expected scheme://..., e.g. modbus+tcp://host:502");
    const std::string_view scheme = text.substr(0, colon);
    if (scheme.empty() || !is_alpha(scheme.front()) ||
        !std::all_of(scheme.begin(), scheme.end(), [](char c) {
            return is_alpha(c) || is_digit(c) || c == '+' || c == '-' || c == '.';
        }))
        throw u.fail("scheme",
                     "expected a letter followed by letters, digits, '+', '-' or '.', got " +
                         quoted(scheme));
    for (const char c : scheme) u.scheme_ += lower(c);

    std::string_view rest = text.substr(colon + 3);
    if (const auto hash = rest.find('#'); hash != std::string_view::npos)
        throw u.fail("fragment", "a fragment ('#...') is not allowed");
    std::string_view query;
    if (const auto q = rest.find('?'); q != std::string_view::npos) {
        query = rest.substr(q + 1);
        rest = rest.substr(0, q);
    }
    const auto slash = rest.find('/');
    const std::string_view authority = rest.substr(0, slash);
    if (slash != std::string_view::npos) u.path_ = percent_decode(u, rest.substr(slash), "path");

    if (authority.find('@') != std::string_view::npos)
        throw u.fail("host", "user information ('user@') is not supported");
    std::string_view host = authority;
    std::string_view port;
    bool has_port = false;
    if (!authority.empty() && authority.front() == '[') {
        const auto close = authority.find(']');
        if (close == std::string_view::npos)
            throw u.fail("host", "unterminated '[' in an IPv6 address");
        host = authority.substr(1, close - 1);
        const std::string_view after = authority.substr(close + 1);
        if (!after.empty() && after.front() != ':')
            throw u.fail("host", "unexpected " + quoted(after) + " after the IPv6 address");
        has_port = !after.empty();
        if (has_port) port = after.substr(1);
        if (host.empty()) throw u.fail("host", "empty IPv6 address");
    } else if (const auto pc = authority.find(':'); pc != std::string_view::npos) {
        host = authority.substr(0, pc);
        port = authority.substr(pc + 1);
        has_port = true;
        if (host.empty()) throw u.fail("host", "a port without a host");
    }
    for (const char c : host)
        if (!(is_alpha(c) || is_digit(c) || c == '-' || c == '.' || c == '_' ||
              (c == ':' && authority.front() == '[')))
            throw u.fail("host",
                         "unexpected character '" + std::string(1, c) + "' in " + quoted(host));
    u.host_ = std::string(host);
    if (has_port) {
        int value = 0;
        const auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), value);
        if (port.empty() || ec != std::errc() || end != port.data() + port.size() || value < 1 ||
            value > 65535)
            throw u.fail("port", "expected an integer in [1, 65535], got " + quoted(port));
        u.port_ = value;
    }

    if (!query.empty()) {
        std::size_t start = 0;
        while (start <= query.size()) {
            const auto amp = std::min(query.find('&', start), query.size());
            const std::string_view item = query.substr(start, amp - start);
            start = amp + 1;
            if (item.empty()) throw u.fail("query", "empty parameter (stray '&')");
            const auto eq = item.find('=');
            if (eq == std::string_view::npos)
                throw u.fail("query", "expected key=value, got " + quoted(item));
            std::string key = percent_decode(u, item.substr(0, eq), "query");
            if (key.empty()) throw u.fail("query", "parameter without a name in " + quoted(item));
            std::string value = percent_decode(u, item.substr(eq + 1), key_part(key));
            for (const auto& [k, v] : u.query_)
                if (k == key) throw u.fail(key_part(key), "given more than once");
            u.query_.emplace_back(std::move(key), std::move(value));
            if (amp == query.size()) break;
        }
    } else if (!text.empty() && text.back() == '?') {
        throw u.fail("query", "empty query after '?'");
    }
    return u;
}

void connection_uri::require_scheme(std::initializer_list<std::string_view> schemes) const {
    for (const auto s : schemes)
        if (scheme_ == s) return;
    throw fail("scheme", "expected " + join(schemes) + ", got " + quoted(scheme_));
}

void connection_uri::require_host() const {
    if (host_.empty()) throw fail("host", "a host is required (" + scheme_ + "://HOST[:PORT])");
}

void connection_uri::forbid_authority() const {
    if (!host_.empty() || port_)
        throw fail("host", "no host or port is expected, the device is the path (" + scheme_ +
                               ":///dev/...)");
}

void connection_uri::require_path() const {
    if (path_.empty() || path_ == "/")
        throw fail("path", "a device path is required (" + scheme_ + ":///dev/...)");
}

void connection_uri::forbid_path() const {
    if (!path_.empty() && path_ != "/") throw fail("path", "unexpected path " + quoted(path_));
}

void connection_uri::allow_keys(std::initializer_list<std::string_view> keys) const {
    for (const auto& [k, v] : query_) {
        if (std::find(keys.begin(), keys.end(), k) == keys.end())
            throw fail(key_part(k),
                       "unknown parameter for " + scheme_ + " (accepted: " + join(keys) + ")");
    }
}

std::optional<std::string> connection_uri::value(std::string_view key) const {
    for (const auto& [k, v] : query_)
        if (k == key) return v;
    return std::nullopt;
}

std::string connection_uri::text_or(std::string_view key, std::string_view fallback) const {
    auto v = value(key);
    return v ? *v : std::string(fallback);
}

long long connection_uri::integer_or(std::string_view key, long long fallback, long long min,
                                     long long max) const {
    const auto v = value(key);
    if (!v) return fallback;
    long long out = 0;
    const auto [end, ec] = std::from_chars(v->data(), v->data() + v->size(), out);
    if (v->empty() || ec != std::errc() || end != v->data() + v->size() || out < min || out > max)
        throw fail(key_part(key), "expected an integer in [" + std::to_string(min) + ", " +
                                      std::to_string(max) + "], got " + quoted(*v));
    return out;
}

double connection_uri::number_or(std::string_view key, double fallback, double min,
                                 double max) const {
    const auto v = value(key);
    if (!v) return fallback;
    double out = 0;
    const auto [end, ec] = std::from_chars(v->data(), v->data() + v->size(), out);
    if (v->empty() || ec != std::errc() || end != v->data() + v->size() || !std::isfinite(out) ||
        out < min || out > max) {
        std::ostringstream range;
        range << "expected a number in [" << min << ", " << max << "], got " << quoted(*v);
        throw fail(key_part(key), range.str());
    }
    return out;
}

std::string connection_uri::choice_or(std::string_view key, std::string_view fallback,
                                      std::initializer_list<std::string_view> choices) const {
    const auto v = value(key);
    if (!v) return std::string(fallback);
    for (const auto c : choices)
        if (iequal(*v, c)) return std::string(c);
    throw fail(key_part(key), "expected one of " + join(choices) + ", got " + quoted(*v));
}

}  // namespace triaxcal::drivers
