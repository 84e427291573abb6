#include "lab/campaign_summary.hpp"

#include <cmath>
#include <iomanip>
#include <map>
#include <ostream>
#include <tuple>

#include "triaxcal/output_file.hpp"
#include "triaxcal/results_json.hpp"
#include "triaxcal/yaml_check.hpp"

namespace triaxcal::lab {

namespace fs = std::filesystem;

namespace {

const char* const main_names[] = {"S_xx", "S_yy", "S_zz"};

std::string num(double v, int digits = 6) { return yaml_check::format_significant(v, digits); }

double percent(std::size_t a, std::size_t b) { return b == 0 ? 0.0 : 100.0 * a / b; }

}  // namespace

campaign_summary summarise_campaign(const campaign_row& row) {
    campaign_summary s;
    s.id = row.id;
    s.name = row.name;
    s.status = row.status;
    s.items = row.items.size();
    s.item_list = nlohmann::json::array();
    // (unit, frequency, axis) → values, in the order first met.
    std::map<std::tuple<std::string, double, int>, std::vector<double>> values;
    for (const auto& i : row.items) {
        nlohmann::json j = {{"position", i.position},
                            {"asset", i.asset_id},
                            {"status", i.status},
                            {"verdict", i.verdict},
                            {"calibration_id", i.calibration_id ? nlohmann::json(*i.calibration_id)
                                                                : nlohmann::json(nullptr)},
                            {"run_dir", i.run_dir},
                            {"earlier_run_dirs", i.earlier_run_dirs},
                            {"reasons", nlohmann::json::array()}};
        std::size_t from = 0;
        while (!i.reason.empty() && from <= i.reason.size()) {
            const std::size_t nl = i.reason.find('\n', from);
            j["reasons"].push_back(i.reason.substr(from, nl == std::string::npos ? nl : nl - from));
            if (nl == std::string::npos) break;
            from = nl + 1;
        }
        s.item_list.push_back(j);
        if (i.status != "done") continue;
        ++s.done;
        verdict v = verdict::not_set;
        parse_verdict(i.verdict, v);
        switch (v) {
            case verdict::pass: ++s.pass; break;
            case verdict::conditional_pass: ++s.conditional_pass; break;
            case verdict::inconclusive: ++s.inconclusive; break;
            case verdict::conditional_fail: ++s.conditional_fail; break;
            case verdict::fail: ++s.fail; break;
            case verdict::not_set: ++s.not_set; break;
        }
        const results_document doc = read_results_file(fs::path(i.run_dir) / "results.json");
        for (const auto& p : doc.result.points)
            for (int a = 0; a < 3; ++a)
                if (const auto& v2 = p.sensitivity[a][a])
                    values[{doc.result.unit, p.frequency_hz, a}].push_back(*v2);
    }
    for (const auto& [key, v] : values) {
        sensitivity_distribution d;
        std::tie(d.unit, d.frequency_hz, d.axis) = key;
        d.n = v.size();
        d.min = d.max = v.front();
        double sum = 0;
        for (const double x : v) {
            sum += x;
            d.min = std::min(d.min, x);
            d.max = std::max(d.max, x);
        }
        d.mean = sum / static_cast<double>(d.n);
        double ss = 0;
        for (const double x : v) ss += (x - d.mean) * (x - d.mean);
        d.standard_deviation = d.n > 1 ? std::sqrt(ss / static_cast<double>(d.n - 1)) : 0.0;
        s.distributions.push_back(d);
    }
    return s;
}

nlohmann::json summary_json(const campaign_summary& s) {
    nlohmann::json d = nlohmann::json::array();
    for (const auto& x : s.distributions)
        d.push_back({{"unit", x.unit},
                     {"frequency_hz", x.frequency_hz},
                     {"quantity", main_names[x.axis]},
                     {"n", x.n},
                     {"mean", x.mean},
                     {"standard_deviation", x.standard_deviation},
                     {"min", x.min},
                     {"max", x.max}});
    nlohmann::json failures = nlohmann::json::array();
    for (const auto& i : s.item_list)
        if (i["verdict"] == "fail" || i["verdict"] == "conditional-fail")
            failures.push_back({{"asset", i["asset"]}, {"verdict", i["verdict"]}, {"reasons", i["reasons"]}});
    return {{"format", "triaxcal-campaign-summary/1"},
            {"campaign", s.id},
            {"name", s.name},
            {"status", s.status},
            {"items", s.items},
            {"done", s.done},
            {"verdicts",
             {{"pass", s.pass},
              {"conditional-pass", s.conditional_pass},
              {"inconclusive", s.inconclusive},
              {"not-set", s.not_set},
              {"conditional-fail", s.conditional_fail},
              {"fail", s.fail}}},
            {"yield", s.done == 0 ? nlohmann::json(nullptr)
                                  : nlohmann::json(double(s.pass + s.conditional_pass) / double(s.done))},
            {"yield_pass_only", s.done == 0 ? nlohmann::json(nullptr)
                                            : nlohmann::json(double(s.pass) / double(s.done))},
            {"main_sensitivities", d},
            {"failures", failures},
            {"duts", s.item_list}};
}

fs::path write_campaign_summary(const campaign_summary& s, const fs::path& out_dir) {
    const fs::path file = out_dir / "campaign-summary.json";
    write_file_atomically(file, summary_json(s).dump(2) + "\n");
    return file;
}

void print_campaign_summary(const campaign_summary& s, std::ostream& out) {
    out << "\ncampaign " << s.id << (s.name.empty() ? "" : " \"" + s.name + "\"") << ": " << s.done
        << " of " << s.items << " DUTs done (" << s.status << ")\n";
    out << "  " << std::left << std::setw(4) << "#" << std::setw(20) << "asset" << std::setw(18)
        << "verdict" << std::setw(13) << "calibration"
        << "run\n";
    for (const auto& i : s.item_list) {
        const std::string cal =
            i["calibration_id"].is_null() ? "-" : "#" + std::to_string(i["calibration_id"].get<long long>());
        out << "  " << std::setw(4) << i["position"].get<int>() << std::setw(20)
            << i["asset"].get<std::string>() << std::setw(18)
            << (i["status"] == "done" ? i["verdict"].get<std::string>() : i["status"].get<std::string>())
            << std::setw(13) << cal << i["run_dir"].get<std::string>() << '\n';
    }
    out << std::right;
    if (s.done > 0) {
        char buf[200];
        std::snprintf(buf, sizeof buf,
                      "yield: %zu of %zu (%.1f %%) pass or conditional pass; %zu (%.1f %%) pass\n",
                      s.pass + s.conditional_pass, s.done, percent(s.pass + s.conditional_pass, s.done),
                      s.pass, percent(s.pass, s.done));
        out << buf;
    }
    if (!s.distributions.empty()) {
        out << "main sensitivities over the DUTs (sample standard deviation):\n";
        std::string unit;
        for (const auto& d : s.distributions) {
            if (d.unit != unit) out << "  in " << (unit = d.unit) << ":\n";
            char buf[256];
            std::snprintf(buf, sizeof buf, "    %-5s %8s Hz  n %-3zu mean %-12s sd %-10s min %-12s max %s\n",
                          main_names[d.axis], num(d.frequency_hz, 4).c_str(), d.n,
                          num(d.mean).c_str(), num(d.standard_deviation, 3).c_str(),
                          num(d.min).c_str(), num(d.max).c_str());
            out << buf;
        }
    }
    bool any = false;
    for (const auto& i : s.item_list) {
        if (i["verdict"] != "fail" && i["verdict"] != "conditional-fail") continue;
        if (!any) out << "failures and why:\n";
        any = true;
        out << "  " << i["asset"].get<std::string>() << " (" << i["verdict"].get<std::string>() << "):\n";
        for (const auto& r : i["reasons"]) out << "    " << r.get<std::string>() << '\n';
    }
}

}  // namespace triaxcal::lab
