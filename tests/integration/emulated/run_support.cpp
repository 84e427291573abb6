#include "run_support.hpp"

#include <sstream>

namespace triaxcal::emulated {

std::vector<std::string> method3_command(const fs::path& bench, const fs::path& out) {
    return {program("triaxcal"),
            "run",
            source("procedures/method3-matrix.yaml"),
            "--bench",
            bench,
            "--dut",
            source(own_clock_dut),
            "--out",
            out.string(),
            "--seed",
            "1",
            "--yes",
            "--quiet"};
}

emulated_run run_method3(const std::vector<std::string>& emulator_args, double timeout_s,
                         const std::string& bench) {
    emulator e(emulator_args);
    const fs::path dir = fresh_dir("method3");
    emulated_run r;
    r.out = dir / "run";
    r.host = run_program(method3_command(e.bench_file(dir, bench), r.out), timeout_s);
    e.stop();
    r.emulator_err = e.stderr_text();
    return r;
}

emulated_run run_procedure(const std::vector<std::string>& emulator_args,
                           const std::string& procedure, const std::string& bench,
                           const std::string& dut, double timeout_s) {
    emulator e(emulator_args, dut);
    const fs::path dir = fresh_dir("procedure");
    emulated_run r;
    r.out = dir / "run";
    r.host = run_program(
        {program("triaxcal"), "run", procedure, "--bench", e.bench_file(dir, bench).string(),
         "--dut", source(dut), "--out", r.out.string(), "--seed", "1", "--yes", "--quiet"},
        timeout_s);
    e.stop();
    r.emulator_err = e.stderr_text();
    return r;
}

int records_on_disk(const fs::path& run) {
    int n = 0;
    if (!fs::exists(run / "records")) return 0;
    for (const auto& f : fs::directory_iterator(run / "records"))
        if (f.path().string().ends_with("-ref.csv")) ++n;
    return n;
}

std::vector<std::string> closed_roles(const fs::path& run) {
    std::vector<std::string> roles;
    std::istringstream in(read_text(run / "journal.log"));
    for (std::string line; std::getline(in, line);) {
        std::istringstream words(line);
        std::string time, verb, role;
        words >> time >> verb >> role;
        if (verb == "close") roles.push_back(role);
    }
    return roles;
}

nlohmann::json results(const fs::path& run) {
    return nlohmann::json::parse(read_text(run / "results.json"));
}

}  // namespace triaxcal::emulated
