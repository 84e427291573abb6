// triaxcal's Modbus driver against an independent peer: a Modbus TCP server from the npm
// package modbus-serial (server.js). Starts the server on a free loopback port, waits for its
// "ready" line, reads and writes registers and coils, checks an exception reply and a unit the
// peer ignores, then ends the server. Exit status 0 only if every check passed.
//
// Usage: driver_modbus_peer_client NODE SERVER_JS
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "triaxcal/modbus/client.hpp"

extern char** environ;

namespace {

using namespace std::chrono_literals;
namespace mb = triaxcal::modbus;

/// A loopback port nobody listens on right now (the peer cannot be told to pick one: it treats
/// port 0 as "default 502"). Taken again by another process before node binds it is possible,
/// hence the retries in main().
int free_port() {
    const int s = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof a;
    if (s < 0 || ::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
        ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &len) != 0)
        throw std::runtime_error("cannot find a free loopback port");
    ::close(s);
    return ntohs(a.sin_port);
}

/// The node server as a child process: its stdin is a pipe we hold, so it also exits if this
/// program dies; the destructor closes it, then escalates to SIGTERM and SIGKILL.
class node_server {
public:
    node_server(const std::string& node, const std::string& script, int port) {
        int in[2], out[2];
        if (::pipe2(in, O_CLOEXEC) != 0 || ::pipe2(out, O_CLOEXEC) != 0)
            throw std::runtime_error("pipe failed");
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_adddup2(&actions, in[0], 0);
        posix_spawn_file_actions_adddup2(&actions, out[1], 1);
        const std::string port_text = std::to_string(port);
        std::vector<char*> argv{const_cast<char*>(node.c_str()), const_cast<char*>(script.c_str()),
                                const_cast<char*>(port_text.c_str()), nullptr};
        const int rc = ::posix_spawnp(&pid_, node.c_str(), &actions, nullptr, argv.data(), environ);
        posix_spawn_file_actions_destroy(&actions);
        ::close(in[0]);
        ::close(out[1]);
        stdin_ = in[1];
        stdout_ = out[0];
        if (rc != 0) {
            pid_ = -1;
            throw std::runtime_error("cannot start " + node);
        }
    }

    ~node_server() { stop(); }

    /// Waits up to `timeout` for "ready <port>"; false if the server exited or said nothing.
    bool wait_ready(std::chrono::milliseconds timeout) {
        const auto until = std::chrono::steady_clock::now() + timeout;
        std::string text;
        while (text.find("ready") == std::string::npos) {
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                until - std::chrono::steady_clock::now());
            pollfd p{stdout_, POLLIN, 0};
            if (left.count() <= 0 || ::poll(&p, 1, static_cast<int>(left.count())) <= 0)
                return false;
            char buffer[256];
            const auto n = ::read(stdout_, buffer, sizeof buffer);
            if (n <= 0) return false;  // exited (e.g. the port was taken meanwhile)
            text.append(buffer, static_cast<std::size_t>(n));
        }
        return true;
    }

    /// Ends the server; true if it exited by itself once its stdin closed.
    bool stop() {
        if (pid_ < 0) return true;
        ::close(stdin_);
        ::close(stdout_);
        bool clean = false;
        for (int i = 0; i < 100 && !clean; ++i) {  // up to 5 s
            int status = 0;
            if (::waitpid(pid_, &status, WNOHANG) == pid_) {
                clean = true;
                break;
            }
            ::usleep(50'000);
        }
        if (!clean) {
            ::kill(pid_, SIGKILL);
            ::waitpid(pid_, nullptr, 0);
        }
        pid_ = -1;
        return clean;
    }

private:
    pid_t pid_ = -1;
    int stdin_ = -1;
    int stdout_ = -1;
};

int failures = 0;

void check(bool ok, const std::string& what) {
    std::printf("%s: %s\n", ok ? "ok" : "FAIL", what.c_str());
    if (!ok) ++failures;
}

void exchange(int port) {
    const std::string base =
        "modbus+tcp://127.0.0.1:" + std::to_string(port) + "?unit=1&timeout_ms=1000";
    mb::client c(base);
    const std::array<std::uint16_t, 3> block{1, 65535, 4242};
    c.write_registers(10, block);
    check(c.read_holding_registers(10, 3) == std::vector<std::uint16_t>{1, 65535, 4242},
          "write multiple registers (0x10) then read them back (0x03)");
    c.write_register(0, 0xBEEF);
    check(c.read_holding_registers(0, 1).at(0) == 0xBEEF, "write single register (0x06)");
    check(c.read_input_registers(5, 3) == std::vector<std::uint16_t>{1005, 1006, 1007},
          "read input registers (0x04)");
    // Laid out by Node's IEEE-754 encoder, high word first: bit-exact.
    check(c.read_float(mb::register_table::holding, 40) == -9.80665f,
          "float in two registers, big word order");
    check(c.read_int32(mb::register_table::holding, 42) == -123456789,
          "int32 in two registers, big word order");
    c.write_coil(3, true);
    c.write_coils(4, {true, false, true});
    check(c.read_coils(3, 4) == std::vector<bool>{true, true, false, true},
          "write coils (0x05, 0x0F), read (0x01)");
    try {
        c.read_holding_registers(99, 2);
        check(false, "exception reply for a read past the peer's map");
    } catch (const mb::exception_error& e) {
        check(e.exception_code() == 2 && e.attempts() == 1,
              std::string("exception reply: ") + e.what());
    }
    mb::client stranger("modbus+tcp://127.0.0.1:" + std::to_string(port) +
                        "?unit=2&timeout_ms=200&retries=0");
    try {
        stranger.read_holding_registers(0, 1);
        check(false, "the peer ignores unit 2: a timeout is expected");
    } catch (const mb::timeout_error& e) {
        check(true, std::string("unit the peer ignores times out: ") + e.what());
    }
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: %s NODE SERVER_JS\n", argv[0]);
        return 2;
    }
    ::signal(SIGPIPE, SIG_IGN);
    for (int attempt = 1; attempt <= 3; ++attempt) {
        const int port = free_port();
        node_server server(argv[1], argv[2], port);
        if (!server.wait_ready(15s)) {
            std::fprintf(stderr, "modbus-serial server on port %d not ready (attempt %d)\n", port,
                         attempt);
            continue;
        }
        try {
            exchange(port);
        } catch (const std::exception& e) {
            check(false, std::string("unexpected error: ") + e.what());
        }
        check(server.stop(), "the peer server exited when the test closed its stdin");
        std::printf("%s\n", failures == 0 ? "all checks passed" : "some checks FAILED");
        return failures == 0 ? 0 : 1;
    }
    std::fprintf(
        stderr,
        "FAIL: could not start the modbus-serial peer server (is node_modules installed?)\n");
    return 1;
}
