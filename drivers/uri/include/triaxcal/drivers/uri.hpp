#pragma once
/// Connection strings as URIs, shared by every protocol driver:
///
///     modbus+tcp://host:502?unit=1
///     modbus+rtu:///dev/ttyUSB0?baud=19200&parity=N&unit=3
///     scpi+tcp://host:5025?timeout_ms=2000
///     serial:///dev/ttyUSB0?baud=115200&format=framed
///
/// `scheme://[host][:port][path][?key=value&...]`, a subset of RFC 3986 without user info or
/// fragment. The parser checks the syntax; each driver then checks its own scheme and keys
/// through the typed accessors below, so every error names the URI and the part that is wrong:
///
///     connection URI "modbus+tcp://bench:50x2": port: expected an integer in [1, 65535], got
///     "50x2"
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "triaxcal/error.hpp"

namespace triaxcal::drivers {

/// A connection URI that does not parse, or whose values a driver refuses. A configuration
/// error, not an instrument fault: nothing was opened.
class TRIAXCAL_API uri_error : public error {
public:
    /// `part` names what is wrong: "scheme", "host", "port", "path", "query parameter 'baud'".
    uri_error(std::string uri, std::string part, const std::string& message);
    ~uri_error() override;
    const std::string& uri() const noexcept { return uri_; }
    const std::string& part() const noexcept { return part_; }

private:
    std::string uri_;
    std::string part_;
};

/// A parsed connection URI. Percent-escapes (`%2F`) are decoded in the path and in query keys
/// and values; the scheme is lower-cased; query keys are unique and keep their order.
class TRIAXCAL_API connection_uri {
public:
    /// Parses `text`; throws uri_error naming the first part that is malformed.
    static connection_uri parse(std::string_view text);

    const std::string& text() const noexcept { return text_; }  ///< as given
    const std::string& scheme() const noexcept { return scheme_; }
    const std::string& host() const noexcept { return host_; }  ///< without IPv6 brackets
    std::optional<int> port() const noexcept { return port_; }
    const std::string& path() const noexcept { return path_; }  ///< "" or starting with '/'
    const std::vector<std::pair<std::string, std::string>>& query() const noexcept {
        return query_;
    }

    /// Throws unless the scheme is one of `schemes`.
    void require_scheme(std::initializer_list<std::string_view> schemes) const;
    /// Throws if the host is empty.
    void require_host() const;
    /// Throws if a host or port is given (device-path URIs such as `serial:///dev/ttyS0`).
    void forbid_authority() const;
    /// Throws if the path is empty.
    void require_path() const;
    /// Throws if there is a path other than "/" (network URIs).
    void forbid_path() const;
    /// Throws on any query key not in `keys`, listing the accepted ones (catches typos).
    void allow_keys(std::initializer_list<std::string_view> keys) const;

    /// The port, or `fallback` when the URI gives none.
    int port_or(int fallback) const noexcept { return port_ ? *port_ : fallback; }
    /// The raw value of query key `key`, if present.
    std::optional<std::string> value(std::string_view key) const;
    /// Query value as text, or `fallback`.
    std::string text_or(std::string_view key, std::string_view fallback) const;
    /// Query value as a decimal integer in [min, max], or `fallback` when absent.
    long long integer_or(std::string_view key, long long fallback, long long min,
                         long long max) const;
    /// Query value as a finite number in [min, max], or `fallback` when absent.
    double number_or(std::string_view key, double fallback, double min, double max) const;
    /// Query value, which must be one of `choices` (compared case-insensitively and returned
    /// as spelled in `choices`), or `fallback` when absent.
    std::string choice_or(std::string_view key, std::string_view fallback,
                          std::initializer_list<std::string_view> choices) const;

    /// A uri_error about this URI.
    uri_error fail(const std::string& part, const std::string& message) const;

private:
    std::string text_;
    std::string scheme_;
    std::string host_;
    std::optional<int> port_;
    std::string path_;
    std::vector<std::pair<std::string, std::string>> query_;
};

}  // namespace triaxcal::drivers
