#pragma once
// Child processes for the emulated-bench tests: the emulator (started on free ports with a
// unique serial link, waited for until it prints `ready`) and the triaxcal host, each bounded
// in wall-clock time and killed at the end, so no test can hang.
#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace triaxcal::emulated {

namespace fs = std::filesystem;

std::string source(const std::string& relative);  ///< a path in the source tree
std::string program(const std::string& name);     ///< build/bin/NAME
fs::path fresh_dir(const std::string& name);      ///< a new empty temporary directory
std::string read_text(const fs::path& file);

/// A running program with its standard output and error in files.
class child {
public:
    child(const std::vector<std::string>& argv, const fs::path& out, const fs::path& err);
    ~child();  ///< SIGKILL if still running
    child(const child&) = delete;
    child& operator=(const child&) = delete;
    /// The exit code (128 + signal if killed), or nullopt if still running after `timeout_s`.
    std::optional<int> wait(double timeout_s);
    void signal(int sig);
    pid_t pid() const { return pid_; }

private:
    pid_t pid_ = -1;
    std::optional<int> code_;
};

struct finished {
    int code = -1;  ///< -1: killed at the timeout
    std::string out, err;
    double seconds = 0;
};

/// Runs `argv` to its end within `timeout_s` (then SIGKILL and code -1).
finished run_program(const std::vector<std::string>& argv, double timeout_s);

/// triaxcal-benchsim on free ports, its pty linked at a unique path.
class emulator {
public:
    /// Starts it with `args` (faults, seed…) and waits up to 15 s for `ready`; throws
    /// std::runtime_error with its standard error otherwise.
    explicit emulator(const std::vector<std::string>& args,
                      const std::string& dut = "examples/duts/mems-own-clock.yaml");
    ~emulator();  ///< SIGTERM, at most 5 s for it to exit, then SIGKILL
    int modbus_port() const { return modbus_port_; }
    int scpi_port() const { return scpi_port_; }
    const std::string& serial_link() const { return link_; }
    /// examples/benches/`name` with the emulator's endpoints, written into `dir`.
    fs::path bench_file(const fs::path& dir, const std::string& name = "emulated.yaml") const;
    /// SIGTERM and the exit code (within 5 s); its standard error is then in stderr_text().
    int stop();
    void signal(int sig) { process_->signal(sig); }
    std::string stderr_text() const { return read_text(dir_ / "emulator.err"); }

private:
    fs::path dir_;
    std::string link_;
    int modbus_port_ = 0, scpi_port_ = 0;
    std::optional<child> process_;
};

}  // namespace triaxcal::emulated
