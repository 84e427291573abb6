#include "lua_run_support.hpp"

#include <unistd.h>

#include <fstream>
#include <sstream>

namespace triaxcal::it {

namespace fs = std::filesystem;

scratch::scratch(const std::string& name) {
    static int counter = 0;
    path_ = fs::temp_directory_path() / ("triaxcal-lua-" + name + "-" + std::to_string(::getpid()) +
                                         "-" + std::to_string(++counter));
    fs::remove_all(path_);
    fs::create_directories(path_);
}

scratch::~scratch() {
    std::error_code ec;
    fs::remove_all(path_, ec);
}

fs::path scratch::write(const std::string& name, const std::string& text) const {
    const fs::path file = path_ / name;
    std::ofstream(file) << text;
    return file;
}

std::string read_text(const fs::path& file) {
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::set<std::string> tree(const fs::path& dir) {
    std::set<std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        out.insert(fs::relative(e.path(), dir).string());
    return out;
}

std::string results_without_run_names(const fs::path& file) {
    std::istringstream in(read_text(file));
    std::string line, out;
    while (std::getline(in, line))
        if (line.find("\"procedure\":") == std::string::npos &&
            line.find("\"started_utc\":") == std::string::npos)
            out += line + "\n";
    return out;
}

std::string safe_state_problem(const std::string& journal) {
    std::size_t pos = 0;
    for (const char* line : {"safe state: ramp down", "safe state: at rest", "close positioner",
                             "close dut", "close daq", "close reference", "close exciter"}) {
        const auto at = journal.find(line, pos);
        if (at == std::string::npos) return std::string("missing or out of order: ") + line;
        pos = at;
    }
    return "";
}

std::string sim_procedure(const std::string& method, const std::string& extra) {
    const std::string src = TRIAXCAL_SOURCE_DIR;
    return "procedure{name = 'test', method = '" + method + "', bench = '" + src +
           "/examples/benches/sim.yaml', dut = '" + src + "/examples/duts/mems-sim.yaml'" +
           (extra.empty() ? "" : ", " + extra) + "}\n";
}

}  // namespace triaxcal::it
