#include "cli/arguments.hpp"

#include <algorithm>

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

namespace {
std::string closest(const std::string& word, const std::set<std::string>& a, const std::set<std::string>& b) {
    std::string best;
    std::size_t best_d = 3;
    for (const auto* set : {&a, &b})
        for (const auto& c : *set) {
            std::vector<std::size_t> row(c.size() + 1);
            for (std::size_t j = 0; j <= c.size(); ++j) row[j] = j;
            for (std::size_t i = 1; i <= word.size(); ++i) {
                std::size_t prev = row[0];
                row[0] = i;
                for (std::size_t j = 1; j <= c.size(); ++j) {
                    const std::size_t cur = row[j];
                    row[j] = std::min({row[j] + 1, row[j - 1] + 1, prev + (word[i - 1] != c[j - 1])});
                    prev = cur;
                }
            }
            if (row[c.size()] < best_d) {
                best_d = row[c.size()];
                best = c;
            }
        }
    return best;
}
}  // namespace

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
            const std::string s = closest(name, options, flags);
            throw error("unknown option --" + name + (s.empty() ? "" : "; did you mean --" + s + "?"));
        }
    }
    return out;
}

}  // namespace triaxcal::cli
