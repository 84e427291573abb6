#include "triaxcal/scpi/client.hpp"

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/read_until.hpp>
#include <boost/asio/streambuf.hpp>
#include <boost/asio/write.hpp>
#include <charconv>
#include <cmath>
#include <tuple>

namespace triaxcal::scpi {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;
using clock = std::chrono::steady_clock;

namespace {
/// A reply line longer than this is not SCPI; refusing it bounds the read buffer.
constexpr std::size_t max_line_bytes = 1u << 20;

std::string printable(std::string_view s) {
    std::string out;
    for (const char c : s.substr(0, 60)) out += (c >= 0x20 && c < 0x7f) ? c : '.';
    return s.size() > 60 ? out + "..." : out;
}
}  // namespace

struct client::impl {
    options opts;
    asio::io_context io;
    tcp::socket socket{io};
    asio::streambuf input{max_line_bytes + opts.max_block_bytes + 64};

    explicit impl(options o) : opts(std::move(o)) {}

    void disconnect() noexcept {
        boost::system::error_code ignored;
        socket.close(ignored);
        input.consume(input.size());
    }

    std::chrono::milliseconds budget{0};  // of the operation in progress, for messages

    clock::time_point deadline(timeout_override t) {
        budget = t.value_or(opts.timeout);
        return clock::now() + budget;
    }

    /// Runs the asynchronous operation `start` launches until it completes or `until` passes;
    /// returns its error (asio::error::timed_out if the deadline passed) and byte count.
    template <class Start>
    std::pair<boost::system::error_code, std::size_t> run_raw(clock::time_point until,
                                                              Start start) {
        bool done = false;
        boost::system::error_code ec;
        std::size_t n = 0;
        start([&](const boost::system::error_code& e, std::size_t k) {
            done = true;
            ec = e;
            n = k;
        });
        io.restart();
        io.run_until(until);
        if (done) return {ec, n};
        disconnect();  // cancels the operation, whose handler then runs at once
        io.restart();
        io.run();
        return {asio::error::timed_out, 0};
    }

    /// run_raw, closing the connection and throwing the typed error on failure. `waiting_for`
    /// completes the timeout message: "no complete reply", "could not send".
    template <class Start>
    std::size_t run(std::string_view command, const char* waiting_for, clock::time_point until,
                    Start start) {
        const auto [ec, n] = run_raw(until, start);
        if (!ec) return n;
        disconnect();
        const std::string cmd(command);
        if (ec == asio::error::timed_out)
            throw timeout_error(
                opts.uri, cmd,
                std::string(waiting_for) + " within " + std::to_string(budget.count()) + " ms");
        if (ec == asio::error::not_found)
            throw protocol_error(opts.uri, cmd, "reply line too long");
        if (ec == asio::error::eof)
            throw connection_error(opts.uri, cmd, "connection closed by the instrument");
        throw connection_error(opts.uri, cmd, "connection lost (" + ec.message() + ")");
    }

    void ensure_connected(clock::time_point until) {
        if (socket.is_open()) return;
        const std::string where = opts.host + ":" + std::to_string(opts.port);
        tcp::resolver resolver(io);
        tcp::resolver::results_type endpoints;
        auto [ec, n] = run_raw(until, [&](auto handler) {
            resolver.async_resolve(
                opts.host, std::to_string(opts.port),
                [&, handler](const boost::system::error_code& e, tcp::resolver::results_type r) {
                    endpoints = std::move(r);
                    handler(e, 0);
                });
        });
        if (!ec) {
            std::tie(ec, n) = run_raw(until, [&](auto handler) {
                asio::async_connect(socket, endpoints,
                                    [handler](const boost::system::error_code& e,
                                              const tcp::endpoint&) { handler(e, 0); });
            });
        }
        if (ec == asio::error::timed_out)
            throw timeout_error(
                opts.uri, "connect",
                "no connection to " + where + " within " + std::to_string(budget.count()) + " ms");
        if (ec) {
            disconnect();
            throw connection_error(opts.uri, "connect",
                                   "cannot connect to " + where + " (" + ec.message() + ")");
        }
        socket.set_option(tcp::no_delay(true));  // small commands, answered at once: no Nagle delay
    }

    void send(std::string_view command, clock::time_point until) {
        ensure_connected(until);
        std::string bytes(command);
        bytes += opts.terminator;
        run(command, "could not send", until,
            [&](auto handler) { asio::async_write(socket, asio::buffer(bytes), handler); });
    }

    std::string receive_line(std::string_view command, clock::time_point until) {
        ensure_connected(until);
        const std::size_t n = run(command, "no complete reply", until, [&](auto handler) {
            asio::async_read_until(socket, input, '\n', handler);
        });
        std::string line(asio::buffers_begin(input.data()), asio::buffers_begin(input.data()) + n);
        input.consume(n);
        while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
        return line;
    }

    /// Makes at least `count` bytes available in `input`.
    void fill(std::string_view command, std::size_t count, clock::time_point until) {
        if (input.size() >= count) return;
        const std::size_t missing = count - input.size();
        run(command, "no complete reply", until, [&](auto handler) {
            asio::async_read(socket, input, asio::transfer_at_least(missing), handler);
        });
    }

    char byte_at(std::size_t i) const {
        return *(asio::buffers_begin(input.data()) + static_cast<std::ptrdiff_t>(i));
    }

    [[noreturn]] void malformed(std::string_view command, const std::string& reason) {
        disconnect();  // the rest of the stream cannot be trusted
        throw protocol_error(opts.uri, std::string(command), reason);
    }

    std::vector<std::uint8_t> receive_block(std::string_view command, clock::time_point until) {
        ensure_connected(until);
        fill(command, 2, until);
        if (byte_at(0) != '#') {
            std::string head(asio::buffers_begin(input.data()), asio::buffers_end(input.data()));
            malformed(command, "expected a definite-length block #<n><length>..., got \"" +
                                   printable(head) + "\"");
        }
        const char digits = byte_at(1);
        if (digits == '0') malformed(command, "an indefinite-length block (#0) is not supported");
        if (digits < '1' || digits > '9')
            malformed(command, std::string("block header: expected a digit 1-9 after '#', got '") +
                                   printable({&digits, 1}) + "'");
        const std::size_t header = 2 + static_cast<std::size_t>(digits - '0');
        fill(command, header, until);
        std::string length_text(asio::buffers_begin(input.data()) + 2,
                                asio::buffers_begin(input.data()) + header);
        std::size_t length = 0;
        const auto [end, ec] =
            std::from_chars(length_text.data(), length_text.data() + length_text.size(), length);
        if (ec != std::errc() || end != length_text.data() + length_text.size())
            malformed(command,
                      "block header: length \"" + printable(length_text) + "\" is not a number");
        if (length > opts.max_block_bytes)
            malformed(command, "block of " + std::to_string(length) +
                                   " bytes exceeds max_block_bytes = " +
                                   std::to_string(opts.max_block_bytes));
        fill(command, header + length + 1, until);  // the data and the first terminator byte
        std::vector<std::uint8_t> data(
            asio::buffers_begin(input.data()) + static_cast<std::ptrdiff_t>(header),
            asio::buffers_begin(input.data()) + static_cast<std::ptrdiff_t>(header + length));
        std::size_t used = header + length;
        if (byte_at(used) == '\r') {
            fill(command, used + 2, until);
            ++used;
        }
        if (byte_at(used) != '\n')
            malformed(command, "block of " + std::to_string(length) +
                                   " bytes is not followed by the terminator");
        input.consume(used + 1);
        return data;
    }
};

client::client(options settings) : impl_(std::make_unique<impl>(std::move(settings))) {}
client::client(std::string_view uri) : client(parse_options(uri)) {}
client::~client() = default;
client::client(client&&) noexcept = default;
client& client::operator=(client&&) noexcept = default;

void client::connect() { impl_->ensure_connected(impl_->deadline({})); }
void client::close() noexcept { impl_->disconnect(); }
bool client::connected() const noexcept { return impl_->socket.is_open(); }
const options& client::settings() const noexcept { return impl_->opts; }
void client::set_timeout(std::chrono::milliseconds timeout) noexcept {
    impl_->opts.timeout = timeout;
}

void client::write(std::string_view command) { impl_->send(command, impl_->deadline({})); }

std::string client::read_line(timeout_override timeout) {
    return impl_->receive_line("(read)", impl_->deadline(timeout));
}

std::string client::query(std::string_view command, timeout_override timeout) {
    const auto until = impl_->deadline(timeout);
    impl_->send(command, until);
    return impl_->receive_line(command, until);
}

double client::query_number(std::string_view command, timeout_override timeout) {
    const std::string reply = query(command, timeout);
    std::string_view s = reply;
    while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);  // from_chars takes no '+'
    double value = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(value))
        throw protocol_error(impl_->opts.uri, std::string(command),
                             "expected a number, got \"" + printable(reply) + "\"");
    return value;
}

std::vector<std::uint8_t> client::query_block(std::string_view command, timeout_override timeout) {
    const auto until = impl_->deadline(timeout);
    impl_->send(command, until);
    return impl_->receive_block(command, until);
}

identity client::identify() {
    const std::string reply = query("*IDN?");
    auto id = parse_identity(reply);
    if (!id)
        throw protocol_error(
            impl_->opts.uri, "*IDN?",
            "expected manufacturer,model,serial,firmware, got \"" + printable(reply) + "\"");
    return *id;
}

void client::wait_complete(timeout_override timeout) {
    const std::string reply = query("*OPC?", timeout);
    if (reply != "1" && reply != "+1")
        throw protocol_error(impl_->opts.uri, "*OPC?",
                             "expected 1, got \"" + printable(reply) + "\"");
}

std::vector<error_entry> client::read_errors() {
    std::vector<error_entry> errors;
    for (int i = 0; i < 32; ++i) {
        const std::string reply = query("SYST:ERR?");
        auto e = parse_error_entry(reply);
        if (!e)
            throw protocol_error(impl_->opts.uri, "SYST:ERR?",
                                 "expected <code>,\"<message>\", got \"" + printable(reply) + "\"");
        if (e->code == 0) return errors;
        errors.push_back(std::move(*e));
    }
    throw protocol_error(impl_->opts.uri, "SYST:ERR?",
                         "the error queue was not empty after 32 reads");
}

void client::send_checked(std::string_view command) {
    write(command);
    auto errors = read_errors();
    if (!errors.empty())
        throw command_error(impl_->opts.uri, std::string(command), std::move(errors));
}

}  // namespace triaxcal::scpi
