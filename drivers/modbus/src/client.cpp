#include "triaxcal/modbus/client.hpp"

#include <modbus.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <thread>

#include "triaxcal/modbus/words.hpp"

namespace triaxcal::modbus {

namespace {

struct context_deleter {
    void operator()(modbus_t* c) const noexcept {
        modbus_close(c);
        modbus_free(c);
    }
};
using context_ptr = std::unique_ptr<modbus_t, context_deleter>;

/// How one attempt ended.
enum class outcome_kind {
    ok,
    connect_failed,
    connection_lost,
    timeout,
    protocol,
    exception,
    invalid
};

struct outcome {
    outcome_kind kind = outcome_kind::ok;
    int err = 0;  ///< errno (or MODBUS_ENOBASE + exception code)
    int rc = 0;
};

int exception_code_of(int err) { return err - MODBUS_ENOBASE; }

outcome classify(int err) {
    if (err >= EMBXILFUN && err <= EMBXGTAR) return {outcome_kind::exception, err};
    if (err == ETIMEDOUT) return {outcome_kind::timeout, err};
    if (err == EMBBADCRC || err == EMBBADDATA || err == EMBBADEXC || err == EMBUNKEXC ||
        err == EMBBADSLAVE)
        return {outcome_kind::protocol, err};
    if (err == EMBMDATA || err == EINVAL) return {outcome_kind::invalid, err};
    return {outcome_kind::connection_lost, err};  // ECONNRESET, EPIPE, EBADF, EIO, …
}

/// Worth another attempt: the same request may well succeed once the link has recovered or the
/// device is no longer busy. Other exceptions are the device's considered answer.
bool transient(const outcome& o) {
    if (o.kind == outcome_kind::exception) {
        const int code = exception_code_of(o.err);
        return code == MODBUS_EXCEPTION_ACKNOWLEDGE ||
               code == MODBUS_EXCEPTION_SLAVE_OR_SERVER_BUSY;
    }
    return o.kind != outcome_kind::invalid;
}

std::string system_message(int err) { return modbus_strerror(err); }

}  // namespace

struct client::impl {
    options opts;
    context_ptr ctx;
    bool is_connected = false;
    bool ever_connected = false;
    link_statistics stats;
    retry_observer observer;

    explicit impl(options o) : opts(std::move(o)) {
        const request r{opts.unit, function::connect, 0, 0};
        if (opts.response_timeout.count() < 1 || opts.retries < 0 || opts.backoff.count() < 0 ||
            opts.backoff_max < opts.backoff)
            throw modbus_error(opts.uri, r,
                               "options: the timeout must be at least 1 ms, retries and back-off "
                               "not negative, backoff_max not below backoff");
        modbus_t* c = nullptr;
        if (const auto* tcp = std::get_if<tcp_endpoint>(&opts.endpoint)) {
            c = modbus_new_tcp_pi(tcp->host.c_str(), std::to_string(tcp->port).c_str());
        } else {
            const auto& rtu = std::get<rtu_endpoint>(opts.endpoint);
            c = modbus_new_rtu(rtu.device.c_str(), rtu.baud, rtu.parity, rtu.data_bits,
                               rtu.stop_bits);
        }
        if (!c)
            throw modbus_error(opts.uri, r,
                               "cannot create a libmodbus context: " + system_message(errno));
        ctx.reset(c);
        if (modbus_set_slave(c, opts.unit) == -1)
            throw modbus_error(opts.uri, r,
                               "unit " + std::to_string(opts.unit) +
                                   " refused by libmodbus: " + system_message(errno));
        const auto ms = opts.response_timeout.count();
        const auto sec = static_cast<std::uint32_t>(ms / 1000);
        const auto usec = static_cast<std::uint32_t>((ms % 1000) * 1000);
        modbus_set_response_timeout(c, sec, usec);
        modbus_set_byte_timeout(c, sec, usec);
        modbus_set_error_recovery(c, MODBUS_ERROR_RECOVERY_NONE);  // recovery is ours, bounded
    }

    std::string where() const {
        if (const auto* tcp = std::get_if<tcp_endpoint>(&opts.endpoint))
            return tcp->host + ":" + std::to_string(tcp->port);
        return std::get<rtu_endpoint>(opts.endpoint).device;
    }
    bool is_tcp() const { return std::holds_alternative<tcp_endpoint>(opts.endpoint); }

    void disconnect() noexcept {
        modbus_close(ctx.get());
        is_connected = false;
    }

    template <class Call>
    outcome attempt(Call& call) {
        if (!is_connected) {
            if (modbus_connect(ctx.get()) == -1) {
                const int err = errno;
                disconnect();
                return {outcome_kind::connect_failed, err};
            }
            is_connected = true;
            if (ever_connected) ++stats.reconnects;
            ever_connected = true;
        }
        const int rc = call(ctx.get());
        if (rc != -1) return {outcome_kind::ok, 0, rc};
        return classify(errno);
    }

    /// Throws the typed error for `o`.
    [[noreturn]] void raise(const request& r, const outcome& o, int attempts) const {
        switch (o.kind) {
            case outcome_kind::exception:
                throw exception_error(opts.uri, r, exception_code_of(o.err), attempts);
            case outcome_kind::timeout:
                throw timeout_error(
                    opts.uri, r,
                    "no reply within " + std::to_string(opts.response_timeout.count()) + " ms",
                    attempts, o.err);
            case outcome_kind::connect_failed:
                throw connection_error(
                    opts.uri, r,
                    "cannot connect to " + where() + " (" + system_message(o.err) + ")", attempts,
                    o.err);
            case outcome_kind::connection_lost:
                throw connection_error(opts.uri, r,
                                       "connection lost (" + system_message(o.err) + ")", attempts,
                                       o.err);
            case outcome_kind::protocol:
                throw protocol_error(opts.uri, r, "invalid reply (" + system_message(o.err) + ")",
                                     attempts, o.err);
            case outcome_kind::invalid:
            case outcome_kind::ok:
                break;
        }
        throw modbus_error(opts.uri, r,
                           "request refused by libmodbus (" + system_message(o.err) + ")", attempts,
                           o.err);
    }

    /// Before a retry: a lost or timed-out TCP connection is re-opened, so a late answer to the
    /// old request cannot be taken for the new one's; a serial line is flushed instead.
    void recover(const outcome& o) {
        switch (o.kind) {
            case outcome_kind::connection_lost:
                disconnect();
                break;
            case outcome_kind::timeout:
            case outcome_kind::protocol:
                if (is_tcp()) {
                    disconnect();
                } else {
                    modbus_flush(ctx.get());
                }
                break;
            default:
                break;
        }
    }

    /// Runs `call` (a libmodbus request returning -1 on failure) with the retry policy.
    template <class Call>
    int run(const request& r, Call&& call) {
        auto pause = opts.backoff;
        const int allowed = 1 + opts.retries;
        for (int n = 1;; ++n) {
            const outcome o = attempt(call);
            if (o.kind == outcome_kind::ok) {
                ++stats.requests;
                return o.rc;
            }
            if (!transient(o) || n == allowed) raise(r, o, n);
            if (observer) {
                try {
                    raise(r, o, n);
                } catch (const modbus_error& e) {
                    observer(e, n);  // may throw (e.g. triaxcal::aborted) to stop retrying
                }
            }
            recover(o);
            ++stats.retries;
            std::this_thread::sleep_for(pause);
            pause = std::min(pause * 2, opts.backoff_max);
        }
    }

    /// Refuses a request the protocol cannot carry, before anything is sent.
    void check(const request& r, int max_count) const {
        if (r.count < 1 || r.count > max_count)
            throw modbus_error(opts.uri, r,
                               "count must be in [1, " + std::to_string(max_count) + "]");
        if (r.address < 0 || r.address + r.count > 65536)
            throw modbus_error(opts.uri, r, "addresses must lie in [0, 65535]");
    }
};

client::client(options settings) : impl_(std::make_unique<impl>(std::move(settings))) {}
client::client(std::string_view uri) : client(parse_options(uri)) {}
client::~client() = default;
client::client(client&&) noexcept = default;
client& client::operator=(client&&) noexcept = default;

void client::connect() {
    impl_->run(request{impl_->opts.unit, function::connect, 0, 0}, [](modbus_t*) { return 0; });
}

void client::close() noexcept { impl_->disconnect(); }
bool client::connected() const noexcept { return impl_->is_connected; }
const options& client::settings() const noexcept { return impl_->opts; }
link_statistics client::statistics() const noexcept { return impl_->stats; }
void client::set_retry_observer(retry_observer observer) { impl_->observer = std::move(observer); }

std::vector<std::uint16_t> client::read_registers(register_table table, int address, int count) {
    const bool holding = table == register_table::holding;
    const request r{impl_->opts.unit,
                    holding ? function::read_holding_registers : function::read_input_registers,
                    address, count};
    impl_->check(r, MODBUS_MAX_READ_REGISTERS);
    std::vector<std::uint16_t> out(static_cast<std::size_t>(count));
    impl_->run(r, [&](modbus_t* c) {
        return holding ? modbus_read_registers(c, address, count, out.data())
                       : modbus_read_input_registers(c, address, count, out.data());
    });
    return out;
}

namespace {
std::vector<bool> to_bools(const std::vector<std::uint8_t>& bits) {
    return std::vector<bool>(bits.begin(), bits.end());
}
}  // namespace

std::vector<bool> client::read_coils(int address, int count) {
    const request r{impl_->opts.unit, function::read_coils, address, count};
    impl_->check(r, MODBUS_MAX_READ_BITS);
    std::vector<std::uint8_t> bits(static_cast<std::size_t>(count));
    impl_->run(r, [&](modbus_t* c) { return modbus_read_bits(c, address, count, bits.data()); });
    return to_bools(bits);
}

std::vector<bool> client::read_discrete_inputs(int address, int count) {
    const request r{impl_->opts.unit, function::read_discrete_inputs, address, count};
    impl_->check(r, MODBUS_MAX_READ_BITS);
    std::vector<std::uint8_t> bits(static_cast<std::size_t>(count));
    impl_->run(r,
               [&](modbus_t* c) { return modbus_read_input_bits(c, address, count, bits.data()); });
    return to_bools(bits);
}

void client::write_register(int address, std::uint16_t value) {
    const request r{impl_->opts.unit, function::write_single_register, address, 1};
    impl_->check(r, 1);
    impl_->run(r, [&](modbus_t* c) { return modbus_write_register(c, address, value); });
}

void client::write_registers(int address, std::span<const std::uint16_t> values) {
    const request r{impl_->opts.unit, function::write_multiple_registers, address,
                    static_cast<int>(values.size())};
    impl_->check(r, MODBUS_MAX_WRITE_REGISTERS);
    impl_->run(
        r, [&](modbus_t* c) { return modbus_write_registers(c, address, r.count, values.data()); });
}

void client::write_coil(int address, bool value) {
    const request r{impl_->opts.unit, function::write_single_coil, address, 1};
    impl_->check(r, 1);
    impl_->run(r, [&](modbus_t* c) { return modbus_write_bit(c, address, value ? 1 : 0); });
}

void client::write_coils(int address, const std::vector<bool>& values) {
    const request r{impl_->opts.unit, function::write_multiple_coils, address,
                    static_cast<int>(values.size())};
    impl_->check(r, MODBUS_MAX_WRITE_BITS);
    const std::vector<std::uint8_t> bits(values.begin(), values.end());
    impl_->run(r, [&](modbus_t* c) { return modbus_write_bits(c, address, r.count, bits.data()); });
}

namespace {
register_pair pair_of(const std::vector<std::uint16_t>& regs) { return {regs[0], regs[1]}; }
}  // namespace

float client::read_float(register_table table, int address) {
    return float_from(pair_of(read_registers(table, address, 2)), impl_->opts.words);
}
std::int32_t client::read_int32(register_table table, int address) {
    return int32_from(pair_of(read_registers(table, address, 2)), impl_->opts.words);
}
std::uint32_t client::read_uint32(register_table table, int address) {
    return uint32_from(pair_of(read_registers(table, address, 2)), impl_->opts.words);
}
void client::write_float(int address, float value) {
    const auto regs = to_registers(value, impl_->opts.words);
    write_registers(address, regs);
}
void client::write_int32(int address, std::int32_t value) {
    const auto regs = to_registers(value, impl_->opts.words);
    write_registers(address, regs);
}
void client::write_uint32(int address, std::uint32_t value) {
    const auto regs = to_registers(value, impl_->opts.words);
    write_registers(address, regs);
}

}  // namespace triaxcal::modbus
