#include "triaxcal/serial/pseudo_terminal.hpp"

#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "triaxcal/serial/errors.hpp"

namespace triaxcal::serial {

namespace {
const char* const who = "pseudo-terminal";
std::string reason(const char* step) {
    return std::string(step) + " failed (" + std::strerror(errno) + ")";
}
}  // namespace

pseudo_terminal::pseudo_terminal() {
    master_ = ::posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
    if (master_ < 0) throw connection_error(who, reason("posix_openpt"));
    char name[128];
    if (::grantpt(master_) != 0 || ::unlockpt(master_) != 0 ||
        ::ptsname_r(master_, name, sizeof name) != 0) {
        const auto why = reason("grantpt/unlockpt/ptsname");
        ::close(master_);
        throw connection_error(who, why);
    }
    path_ = name;
    device_ = ::open(name, O_RDWR | O_NOCTTY | O_CLOEXEC);
    termios raw{};
    if (device_ < 0 || ::tcgetattr(device_, &raw) != 0) {
        const auto why = reason(("open " + path_).c_str());
        if (device_ >= 0) ::close(device_);
        ::close(master_);
        throw connection_error(who, why);
    }
    ::cfmakeraw(&raw);  // bytes pass untouched: no echo, no CR/LF translation, no line editing
    ::tcsetattr(device_, TCSANOW, &raw);
    ::fcntl(master_, F_SETFL, ::fcntl(master_, F_GETFL) | O_NONBLOCK);
}

pseudo_terminal::~pseudo_terminal() {
    ::close(device_);
    ::close(master_);
}

std::size_t pseudo_terminal::write_some(std::span<const std::uint8_t> bytes) {
    const auto n = ::write(master_, bytes.data(), bytes.size());
    if (n >= 0) return static_cast<std::size_t>(n);
    if (errno == EAGAIN || errno == EINTR) return 0;
    throw connection_error(who + (": " + path_), reason("write"));
}

void pseudo_terminal::write_all(std::span<const std::uint8_t> bytes,
                                std::chrono::milliseconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    std::size_t done = 0;
    while (done < bytes.size()) {
        done += write_some(bytes.subspan(done));
        if (done == bytes.size()) return;
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
            until - std::chrono::steady_clock::now());
        pollfd p{master_, POLLOUT, 0};
        if (left.count() <= 0 || ::poll(&p, 1, static_cast<int>(left.count())) == 0)
            throw timeout_error(who + (": " + path_),
                                "wrote " + std::to_string(done) + " of " +
                                    std::to_string(bytes.size()) + " bytes within " +
                                    std::to_string(timeout.count()) + " ms (nobody reads)");
    }
}

}  // namespace triaxcal::serial
