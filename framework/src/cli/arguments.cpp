#include "cli/arguments.hpp"

#include <algorithm>

#include "input/yaml_check.hpp"
#include "triaxcal/error.hpp"

namespace triaxcal::cli {

std::string arguments::option(const std::string& name, const std::string& fallback) const {
    const auto it = options.find(name);
    return it == options.end() || it->second.empty() ? fallback : it->second.back();
}

const std::vector<std::string>& arguments::all(const std::string& name) const {
    static const std::vector<std::string> none;
    const auto it = options.find(name);
    return it == options.end() ? none : it->second;
}


arguments parse_arguments(const std::vector<std::string>& args, const std::set<std::string>& options,
                          const std::set<std::string>& flags) {
    arguments out;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a.rfind("--", 0) != 0 || a == "--") {
            out.positional.push_back(a);
            continue;
        }
        std::string name = a.substr(2), value;
        const auto eq = name.find('=');
        const bool inline_value = eq != std::string::npos;
        if (inline_value) {
            value = name.substr(eq + 1);
            name = name.substr(0, eq);
        }
        if (flags.count(name) && !inline_value) {
            out.flags.insert(name);
        } else if (options.count(name)) {
            if (!inline_value) {
                if (i + 1 >= args.size()) throw error("option --" + name + " needs a value");
                value = args[++i];
            }
            out.options[name].push_back(value);
        } else {
            std::vector<std::string> known(options.begin(), options.end());
            known.insert(known.end(), flags.begin(), flags.end());
            const std::string s = yaml_check::closest(name, known);
            throw error("unknown option --" + name + (s.empty() ? "" : "; did you mean --" + s + "?"));
        }
    }
    return out;
}

}  // namespace triaxcal::cli
