#include "triaxcal/scpi/server.hpp"

#include <atomic>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/read_until.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/streambuf.hpp>
#include <boost/asio/write.hpp>
#include <thread>

#include "triaxcal/scpi/errors.hpp"

namespace triaxcal::scpi {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;

namespace {

/// One client connection: read a line, ask the handler, answer (perhaps late), repeat.
class session : public std::enable_shared_from_this<session> {
public:
    session(tcp::socket socket, const line_handler& handler, std::atomic<std::uint64_t>& lines)
        : socket_(std::move(socket)),
          timer_(socket_.get_executor()),
          handler_(handler),
          lines_(lines) {}

    void read_next() {
        asio::async_read_until(
            socket_, input_, '\n',
            [self = shared_from_this()](const boost::system::error_code& ec, std::size_t n) {
                if (!ec) self->on_line(n);
            });
    }

private:
    void on_line(std::size_t n) {
        std::string line(asio::buffers_begin(input_.data()),
                         asio::buffers_begin(input_.data()) + n);
        input_.consume(n);
        while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
        if (line.empty()) return read_next();
        ++lines_;
        server_response response;
        try {
            response = handler_(line);
        } catch (...) {  // a broken handler must not take the server thread down
            response.drop_connection = true;
        }
        if (response.drop_connection) {
            boost::system::error_code ignored;
            socket_.close(ignored);
            return;
        }
        if (!response.reply) return read_next();
        output_ = std::move(*response.reply) + "\n";
        timer_.expires_after(response.delay);
        timer_.async_wait([self = shared_from_this()](const boost::system::error_code& ec) {
            if (ec) return;
            asio::async_write(self->socket_, asio::buffer(self->output_),
                              [self](const boost::system::error_code& e, std::size_t) {
                                  if (!e) self->read_next();
                              });
        });
    }

    tcp::socket socket_;
    asio::steady_timer timer_;
    asio::streambuf input_{1u << 20};
    std::string output_;
    const line_handler& handler_;
    std::atomic<std::uint64_t>& lines_;
};

}  // namespace

struct server::impl {
    asio::io_context io;  // first: destroyed last, after every socket
    tcp::acceptor acceptor{io};
    line_handler handler;
    std::string host;
    int port = 0;
    std::atomic<std::uint64_t> n_connections{0};
    std::atomic<std::uint64_t> n_lines{0};
    std::thread thread;

    void accept_next() {
        acceptor.async_accept([this](const boost::system::error_code& ec, tcp::socket socket) {
            if (ec) return;
            ++n_connections;
            socket.set_option(tcp::no_delay(true));
            std::make_shared<session>(std::move(socket), handler, n_lines)->read_next();
            accept_next();
        });
    }
};

server::server(line_handler handler, std::string host, int port) : impl_(std::make_unique<impl>()) {
    auto& s = *impl_;
    s.handler = std::move(handler);
    s.host = std::move(host);
    try {
        const tcp::endpoint endpoint(asio::ip::make_address(s.host),
                                     static_cast<unsigned short>(port));
        s.acceptor.open(endpoint.protocol());
        s.acceptor.set_option(tcp::acceptor::reuse_address(true));
        s.acceptor.bind(endpoint);
        s.acceptor.listen();
        s.port = s.acceptor.local_endpoint().port();
    } catch (const boost::system::system_error& e) {
        throw connection_error("scpi+tcp://" + s.host + ":" + std::to_string(port), "listen",
                               e.code().message());
    }
    s.accept_next();
    s.thread = std::thread([&s] { s.io.run(); });
}

server::~server() {
    impl_->io.stop();
    impl_->thread.join();
}

int server::port() const noexcept { return impl_->port; }

std::string server::uri(const std::string& query) const {
    const std::string u = "scpi+tcp://" + impl_->host + ":" + std::to_string(port());
    return query.empty() ? u : u + "?" + query;
}

std::uint64_t server::connections() const noexcept { return impl_->n_connections; }
std::uint64_t server::lines() const noexcept { return impl_->n_lines; }

}  // namespace triaxcal::scpi
