#include "triaxcal/modbus/server.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <modbus.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

namespace triaxcal::modbus {

namespace {

modbus_mapping_t* map_of(void* p) { return static_cast<modbus_mapping_t*>(p); }

template <class T>
T& at(T* table, int size, int address, const char* what) {
    if (address < 0 || address >= size)
        throw std::out_of_range(std::string(what) + " address " + std::to_string(address) +
                                " outside the map (size " + std::to_string(size) + ")");
    return table[address];
}

/// Request fields from a received ADU; `h` is the header length (7 on TCP: MBAP).
server_request decode(const std::uint8_t* q, int h) {
    server_request r;
    r.unit = q[h - 1];
    r.function = q[h];
    r.address = (q[h + 1] << 8) | q[h + 2];
    switch (r.function) {
        case MODBUS_FC_WRITE_SINGLE_COIL:
        case MODBUS_FC_WRITE_SINGLE_REGISTER:
            r.count = 1;
            break;
        case MODBUS_FC_READ_COILS:
        case MODBUS_FC_READ_DISCRETE_INPUTS:
        case MODBUS_FC_READ_HOLDING_REGISTERS:
        case MODBUS_FC_READ_INPUT_REGISTERS:
        case MODBUS_FC_WRITE_MULTIPLE_COILS:
        case MODBUS_FC_WRITE_MULTIPLE_REGISTERS:
            r.count = (q[h + 3] << 8) | q[h + 4];
            break;
        default:
            r.count = 0;
            break;
    }
    return r;
}

}  // namespace

std::uint16_t register_access::holding_register(int a) const {
    auto* m = map_of(mapping_);
    return at(m->tab_registers, m->nb_registers, a, "holding register");
}
void register_access::set_holding_register(int a, std::uint16_t v) {
    auto* m = map_of(mapping_);
    at(m->tab_registers, m->nb_registers, a, "holding register") = v;
}
std::uint16_t register_access::input_register(int a) const {
    auto* m = map_of(mapping_);
    return at(m->tab_input_registers, m->nb_input_registers, a, "input register");
}
void register_access::set_input_register(int a, std::uint16_t v) {
    auto* m = map_of(mapping_);
    at(m->tab_input_registers, m->nb_input_registers, a, "input register") = v;
}
bool register_access::coil(int a) const {
    auto* m = map_of(mapping_);
    return at(m->tab_bits, m->nb_bits, a, "coil") != 0;
}
void register_access::set_coil(int a, bool v) {
    auto* m = map_of(mapping_);
    at(m->tab_bits, m->nb_bits, a, "coil") = v ? 1 : 0;
}
bool register_access::discrete_input(int a) const {
    auto* m = map_of(mapping_);
    return at(m->tab_input_bits, m->nb_input_bits, a, "discrete input") != 0;
}
void register_access::set_discrete_input(int a, bool v) {
    auto* m = map_of(mapping_);
    at(m->tab_input_bits, m->nb_input_bits, a, "discrete input") = v ? 1 : 0;
}

struct tcp_server::impl {
    std::string host;
    int port = 0;
    modbus_t* ctx = nullptr;
    modbus_mapping_t* mapping = nullptr;
    int listen_fd = -1;
    int wake[2] = {-1, -1};  // a byte on wake[1] ends the poll() of the server thread

    mutable std::mutex map_mutex;
    std::mutex hook_mutex;
    request_filter filter;
    request_observer observer;
    std::mutex stop_mutex;
    std::condition_variable stop_cv;  // cuts a filter-requested delay short on shutdown
    std::atomic<bool> stopping{false};
    std::atomic<std::uint64_t> n_requests{0};
    std::atomic<std::uint64_t> n_connections{0};
    std::thread thread;

    ~impl() {
        if (ctx) {
            modbus_set_socket(ctx, -1);  // client sockets are closed by serve(), not by libmodbus
            modbus_free(ctx);
        }
        if (mapping) modbus_mapping_free(mapping);
        for (const int fd : {listen_fd, wake[0], wake[1]})
            if (fd >= 0) ::close(fd);
    }

    /// Answers one request on `fd`; false when the connection is to be closed.
    bool handle(int fd, std::vector<std::uint8_t>& query) {
        modbus_set_socket(ctx, fd);
        const int n = modbus_receive(ctx, query.data());
        if (n == 0) return true;  // not for us (libmodbus filtered it)
        if (n < 0) return false;  // closed by the client, or garbled
        ++n_requests;
        const server_request req = decode(query.data(), modbus_get_header_length(ctx));
        request_filter f;
        request_observer o;
        {
            std::lock_guard lock(hook_mutex);
            f = filter;
            o = observer;
        }
        server_action a;
        try {
            if (f) a = f(req);
        } catch (...) {  // a broken filter must not take the server thread down
            a = server_action{};
            a.exception_code = MODBUS_EXCEPTION_SLAVE_OR_SERVER_FAILURE;
        }
        if (a.drop_connection) return false;
        if (a.delay.count() > 0) {
            std::unique_lock lock(stop_mutex);
            if (stop_cv.wait_for(lock, a.delay, [&] { return stopping.load(); })) return false;
        }
        if (a.no_reply) return true;
        if (a.exception_code != 0)
            return modbus_reply_exception(ctx, query.data(),
                                          static_cast<unsigned>(a.exception_code)) != -1;
        std::lock_guard lock(map_mutex);
        if (modbus_reply(ctx, query.data(), n, mapping) == -1) return false;
        if (o) {
            register_access access(mapping);
            try {
                o(req, access);
            } catch (...) {  // the answer is sent; the observer's failure is its own
            }
        }
        return true;
    }

    void serve() {
        std::vector<int> clients;
        std::vector<std::uint8_t> query(MODBUS_TCP_MAX_ADU_LENGTH);
        std::vector<pollfd> fds;
        while (!stopping) {
            fds.assign({{wake[0], POLLIN, 0}, {listen_fd, POLLIN, 0}});
            for (const int c : clients) fds.push_back({c, POLLIN, 0});
            if (::poll(fds.data(), fds.size(), -1) < 0) {
                if (errno == EINTR) continue;
                break;
            }
            if (fds[0].revents != 0) break;
            std::vector<int> kept;
            for (std::size_t i = 2; i < fds.size(); ++i) {
                const int c = fds[i].fd;
                if (fds[i].revents == 0 || handle(c, query)) {
                    kept.push_back(c);
                } else {
                    ::close(c);
                }
            }
            if (fds[1].revents & POLLIN) {
                const int c = ::accept4(listen_fd, nullptr, nullptr, SOCK_CLOEXEC);
                if (c >= 0) {
                    kept.push_back(c);
                    ++n_connections;
                }
            }
            clients.swap(kept);
        }
        for (const int c : clients) ::close(c);
    }
};

tcp_server::tcp_server(register_map_size size, std::string host, int port)
    : impl_(std::make_unique<impl>()) {
    auto& s = *impl_;
    s.host = std::move(host);
    const request listening{0, function::connect, 0, 0};
    const std::string uri = "modbus+tcp://" + s.host + ":" + std::to_string(port);
    s.ctx = modbus_new_tcp(s.host.c_str(), port);
    s.mapping = modbus_mapping_new(size.coils, size.discrete_inputs, size.holding_registers,
                                   size.input_registers);
    if (!s.ctx || !s.mapping)
        throw connection_error(uri, listening,
                               std::string("cannot create the server: ") + modbus_strerror(errno));
    modbus_set_indication_timeout(s.ctx, 1, 0);  // a request started must complete within 1 s
    s.listen_fd = modbus_tcp_listen(s.ctx, 16);
    if (s.listen_fd < 0)
        throw connection_error(uri, listening,
                               std::string("cannot listen: ") + modbus_strerror(errno));
    sockaddr_in bound{};
    socklen_t len = sizeof bound;
    if (::getsockname(s.listen_fd, reinterpret_cast<sockaddr*>(&bound), &len) != 0 ||
        ::pipe2(s.wake, O_CLOEXEC) != 0)
        throw connection_error(uri, listening,
                               std::string("cannot listen: ") + modbus_strerror(errno));
    s.port = ntohs(bound.sin_port);
    s.thread = std::thread([&s] { s.serve(); });
}

tcp_server::~tcp_server() {
    auto& s = *impl_;
    {
        std::lock_guard lock(s.stop_mutex);
        s.stopping = true;
    }
    s.stop_cv.notify_all();
    const char byte = 1;
    [[maybe_unused]] const auto written = ::write(s.wake[1], &byte, 1);
    s.thread.join();
}

const std::string& tcp_server::host() const noexcept { return impl_->host; }
int tcp_server::port() const noexcept { return impl_->port; }

std::string tcp_server::uri(const std::string& query) const {
    std::string u = "modbus+tcp://" + impl_->host + ":" + std::to_string(impl_->port) + "?unit=1";
    return query.empty() ? u : u + "&" + query;
}

void tcp_server::set_filter(request_filter filter) {
    std::lock_guard lock(impl_->hook_mutex);
    impl_->filter = std::move(filter);
}

void tcp_server::set_observer(request_observer observer) {
    std::lock_guard lock(impl_->hook_mutex);
    impl_->observer = std::move(observer);
}

#define TRIAXCAL_LOCKED_ACCESS(getter, setter, type)            \
    type tcp_server::getter(int address) const {                \
        std::lock_guard lock(impl_->map_mutex);                 \
        return register_access(impl_->mapping).getter(address); \
    }                                                           \
    void tcp_server::setter(int address, type value) {          \
        std::lock_guard lock(impl_->map_mutex);                 \
        register_access(impl_->mapping).setter(address, value); \
    }
TRIAXCAL_LOCKED_ACCESS(holding_register, set_holding_register, std::uint16_t)
TRIAXCAL_LOCKED_ACCESS(input_register, set_input_register, std::uint16_t)
TRIAXCAL_LOCKED_ACCESS(coil, set_coil, bool)
TRIAXCAL_LOCKED_ACCESS(discrete_input, set_discrete_input, bool)
#undef TRIAXCAL_LOCKED_ACCESS

std::uint64_t tcp_server::requests() const noexcept { return impl_->n_requests; }
std::uint64_t tcp_server::connections() const noexcept { return impl_->n_connections; }

}  // namespace triaxcal::modbus
