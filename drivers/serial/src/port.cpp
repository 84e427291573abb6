#include "triaxcal/serial/port.hpp"

#include <termios.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/serial_port.hpp>
#include <boost/asio/write.hpp>
#include <deque>

namespace triaxcal::serial {

namespace asio = boost::asio;
using clock = std::chrono::steady_clock;

struct port::impl {
    options opts;
    asio::io_context io;
    asio::serial_port line{io};

    explicit impl(options o) : opts(std::move(o)) {}

    /// Runs the operation `start` launches until it completes or `until` passes (then cancels
    /// it and returns asio::error::timed_out).
    template <class Start>
    std::pair<boost::system::error_code, std::size_t> run(clock::time_point until, Start start) {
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
        boost::system::error_code ignored;
        line.cancel(ignored);
        io.restart();
        io.run();                 // the cancelled handler runs at once
        if (!ec) return {ec, n};  // completed just as the deadline passed
        return {asio::error::timed_out, n};
    }

    [[noreturn]] void lost(const boost::system::error_code& ec) {
        boost::system::error_code ignored;
        line.close(ignored);
        throw connection_error(
            opts.uri, "read from " + opts.device + " failed (" +
                          (ec == asio::error::eof ? std::string("device closed") : ec.message()) +
                          ")");
    }
};

port::port(options settings) : impl_(std::make_unique<impl>(std::move(settings))) {}
port::~port() = default;
port::port(port&&) noexcept = default;
port& port::operator=(port&&) noexcept = default;

void port::open() {
    auto& s = *impl_;
    if (s.line.is_open()) return;
    using sp = asio::serial_port_base;
    boost::system::error_code ec;
    s.line.open(s.opts.device, ec);
    if (ec)
        throw connection_error(s.opts.uri,
                               "cannot open " + s.opts.device + " (" + ec.message() + ")");
    const auto parity = s.opts.parity == 'E'   ? sp::parity::even
                        : s.opts.parity == 'O' ? sp::parity::odd
                                               : sp::parity::none;
    const auto flow = s.opts.flow == flow_control::hardware   ? sp::flow_control::hardware
                      : s.opts.flow == flow_control::software ? sp::flow_control::software
                                                              : sp::flow_control::none;
    const auto stop = s.opts.stop_bits == 2 ? sp::stop_bits::two : sp::stop_bits::one;
    try {
        s.line.set_option(sp::baud_rate(static_cast<unsigned>(s.opts.baud)));
        s.line.set_option(sp::parity(parity));
        s.line.set_option(sp::character_size(static_cast<unsigned>(s.opts.data_bits)));
        s.line.set_option(sp::stop_bits(stop));
        s.line.set_option(sp::flow_control(flow));
    } catch (const boost::system::system_error& e) {
        close();
        throw connection_error(
            s.opts.uri, "cannot configure " + s.opts.device + " (" + e.code().message() + ")");
    }
}

void port::close() noexcept {
    boost::system::error_code ignored;
    impl_->line.close(ignored);
}

bool port::is_open() const noexcept { return impl_->line.is_open(); }
const options& port::settings() const noexcept { return impl_->opts; }

std::size_t port::read_some(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) {
    auto& s = *impl_;
    if (!s.line.is_open()) throw connection_error(s.opts.uri, s.opts.device + " is not open");
    const auto [ec, n] = s.run(clock::now() + timeout, [&](auto handler) {
        s.line.async_read_some(asio::buffer(buffer.data(), buffer.size()), handler);
    });
    if (ec && ec != asio::error::timed_out) s.lost(ec);
    return n;
}

void port::write(std::span<const std::uint8_t> bytes, std::chrono::milliseconds timeout) {
    auto& s = *impl_;
    if (!s.line.is_open()) throw connection_error(s.opts.uri, s.opts.device + " is not open");
    const auto [ec, n] = s.run(clock::now() + timeout, [&](auto handler) {
        asio::async_write(s.line, asio::buffer(bytes.data(), bytes.size()), handler);
    });
    if (ec == asio::error::timed_out)
        throw timeout_error(s.opts.uri, "wrote " + std::to_string(n) + " of " +
                                            std::to_string(bytes.size()) + " bytes to " +
                                            s.opts.device + " within " +
                                            std::to_string(timeout.count()) + " ms");
    if (ec) s.lost(ec);
}

void port::discard_input() noexcept {
    if (impl_->line.is_open()) ::tcflush(impl_->line.native_handle(), TCIFLUSH);
}

struct sample_stream::impl {
    port line;
    std::unique_ptr<sample_decoder> decoder;
    std::deque<stream_sample> held;  // decoded, not yet returned
    std::vector<std::uint8_t> buffer = std::vector<std::uint8_t>(4096);
    std::vector<stream_sample> decoded;

    explicit impl(options o) : line(std::move(o)), decoder(make_decoder(line.settings())) {}

    /// Reads what comes within `timeout` (at most one read) into `held`.
    void pull(std::chrono::milliseconds timeout) {
        const std::size_t n = line.read_some(buffer, timeout);
        decoded.clear();
        decoder->feed(std::span(buffer).first(n), decoded);
        held.insert(held.end(), decoded.begin(), decoded.end());
    }
};

sample_stream::sample_stream(options settings)
    : impl_(std::make_unique<impl>(std::move(settings))) {}
sample_stream::sample_stream(std::string_view uri) : sample_stream(parse_options(uri)) {}
sample_stream::~sample_stream() = default;
sample_stream::sample_stream(sample_stream&&) noexcept = default;
sample_stream& sample_stream::operator=(sample_stream&&) noexcept = default;

void sample_stream::open() { impl_->line.open(); }
void sample_stream::close() noexcept { impl_->line.close(); }
bool sample_stream::is_open() const noexcept { return impl_->line.is_open(); }
stream_statistics sample_stream::statistics() const noexcept {
    return impl_->decoder->statistics();
}
const options& sample_stream::settings() const noexcept { return impl_->line.settings(); }

std::vector<stream_sample> sample_stream::poll(std::chrono::milliseconds timeout) {
    auto& s = *impl_;
    const auto until = clock::now() + timeout;
    if (s.held.empty()) {
        do {
            s.pull(std::chrono::duration_cast<std::chrono::milliseconds>(until - clock::now()));
        } while (s.held.empty() && clock::now() < until);
    }
    std::vector<stream_sample> out(s.held.begin(), s.held.end());
    s.held.clear();
    return out;
}

std::vector<stream_sample> sample_stream::read(std::size_t count, timeout_override timeout) {
    auto& s = *impl_;
    const auto budget = timeout.value_or(s.line.settings().timeout);
    const auto until = clock::now() + budget;
    while (s.held.size() < count) {
        const auto left =
            std::chrono::duration_cast<std::chrono::milliseconds>(until - clock::now());
        if (left.count() <= 0)
            throw timeout_error(s.line.settings().uri,
                                std::to_string(s.held.size()) + " of " + std::to_string(count) +
                                    " samples within " + std::to_string(budget.count()) + " ms");
        s.pull(left);
    }
    std::vector<stream_sample> out(s.held.begin(),
                                   s.held.begin() + static_cast<std::ptrdiff_t>(count));
    s.held.erase(s.held.begin(), s.held.begin() + static_cast<std::ptrdiff_t>(count));
    return out;
}

void sample_stream::discard() noexcept {
    impl_->line.discard_input();
    impl_->held.clear();
    impl_->decoder->reset();
}

}  // namespace triaxcal::serial
