#include "sequencer/console_host.hpp"

#include <csignal>
#include <istream>
#include <ostream>
#include <thread>

#include "triaxcal/error.hpp"

namespace triaxcal::sequencer {

std::atomic<bool>& interrupt_flag() {
    static std::atomic<bool> flag{false};
    return flag;
}

namespace {
using handler_t = void (*)(int);
handler_t previous_int = SIG_DFL;
handler_t previous_term = SIG_DFL;
extern "C" void on_signal(int) { interrupt_flag().store(true); }
}  // namespace

signal_guard::signal_guard() {
    interrupt_flag().store(false);
    previous_int = std::signal(SIGINT, on_signal);
    previous_term = std::signal(SIGTERM, on_signal);
}

signal_guard::~signal_guard() {
    std::signal(SIGINT, previous_int);
    std::signal(SIGTERM, previous_term);
}

console_host::console_host(console_options o, std::istream& in, std::ostream& out,
                           std::ostream& err)
    : options_(o), in_(in), out_(out), err_(err) {}

void console_host::check_interrupt() const {
    if (interrupt_flag().load()) throw aborted("interrupted by signal");
}

void console_host::wait(double seconds) {
    check_interrupt();
    if (seconds <= 0) return;
    if (options_.realtime) {
        // Sleep in short slices so an interrupt is noticed within 50 ms.
        const auto end = std::chrono::steady_clock::now() +
                         std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                             std::chrono::duration<double>(seconds));
        while (std::chrono::steady_clock::now() < end) {
            check_interrupt();
            const std::chrono::steady_clock::duration left = end - std::chrono::steady_clock::now();
            const std::chrono::steady_clock::duration slice = std::chrono::milliseconds(50);
            std::this_thread::sleep_for(std::min(slice, left));
        }
    }
    now_ += seconds;
    check_interrupt();
}

void console_host::prompt(const std::string& text) {
    check_interrupt();
    out_ << ">>> " << text << '\n';
    if (options_.assume_yes) {
        out_ << "    (answered yes: --yes)\n";
        return;
    }
    out_ << "    press Enter when done, or type 'abort': " << std::flush;
    std::string line;
    if (!std::getline(in_, line)) throw aborted("no operator answer (end of input) at: " + text);
    check_interrupt();
    if (line == "abort" || line == "a" || line == "q") throw aborted("operator aborted at: " + text);
}

void console_host::log_info(const std::string& text) {
    if (!options_.quiet) out_ << text << '\n';
}

void console_host::log_warning(const std::string& text) { err_ << "warning: " << text << '\n'; }

}  // namespace triaxcal::sequencer
