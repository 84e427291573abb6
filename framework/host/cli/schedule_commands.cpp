#include "cli/schedule_commands.hpp"

#include <nlohmann/json.hpp>

#include <iomanip>
#include <ostream>

#include "cli/arguments.hpp"
#include "cli/command_specs.hpp"
#include "cli/commands.hpp"
#include "lab/due.hpp"
#include "lab/intervals.hpp"
#include "sequencer/run.hpp"
#include "store/database.hpp"

namespace triaxcal::cli {

namespace {

constexpr long long longest_within_days = 36525;  // a hundred years

std::string cell(std::string s, std::size_t w) {
    if (s.size() > w) s = s.substr(0, w - 1) + "~";
    return s;
}

nlohmann::json item_json(const lab::due_item& it) {
    nlohmann::json j = {{"asset", it.asset_id},
                        {"kind", it.kind},
                        {"model", it.model},
                        {"serial", it.serial},
                        {"due_utc", it.due_utc.empty() ? nlohmann::json(nullptr) : nlohmann::json(it.due_utc)},
                        {"overdue", it.overdue},
                        {"policy", it.policy},
                        {"reason", it.reason},
                        {"stored", it.stored}};
    if (it.calibration_id == 0)
        j["last"] = nullptr;
    else
        j["last"] = {{"calibration_id", it.calibration_id},
                     {"finished_utc", it.last_finished_utc},
                     {"state", it.last_state},
                     {"verdict", it.last_verdict},
                     {"certificate_number", it.last_certificate.empty()
                                                ? nlohmann::json(nullptr)
                                                : nlohmann::json(it.last_certificate)}};
    return j;
}

}  // namespace

std::chrono::seconds parse_within(const std::string& text) {
    const std::string expected =
        "--within: expects a whole number of days or weeks such as 30d, 12w or 0d, got \"" + text + "\"";
    if (text.size() < 2) throw usage_error(expected);
    const char unit = text.back();
    if (unit != 'd' && unit != 'w') throw usage_error(expected);
    const std::string digits = text.substr(0, text.size() - 1);
    const long long per = unit == 'w' ? 7 : 1;
    const std::string problem =
        count_problem(digits, 0, static_cast<std::uint64_t>(longest_within_days / per));
    if (!problem.empty())
        throw usage_error(expected + (problem.find("range") != std::string::npos ||
                                              problem.find("too large") != std::string::npos
                                          ? " (at most 100 years)"
                                          : ""));
    return std::chrono::seconds(static_cast<long long>(std::stoull(digits)) * per * 86400);
}

int due(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    return with_arguments(specs::due(), args, out, err, [&](const arguments& a) {
        const std::string within_text = a.option("within", "0d");
        const std::chrono::seconds within = parse_within(within_text);  // before the store opens
        auto db = store::database::open(a.option("db"), store::schema_check::current,
                                        store::creation::refused);
        const auto now = std::chrono::floor<std::chrono::seconds>(std::chrono::system_clock::now());
        const std::vector<lab::due_item> items = lab::due_assets(*db, now, within);
        const std::string limit =
            lab::utc_text(static_cast<double>((now + within).time_since_epoch().count()));
        std::size_t overdue = 0;
        for (const auto& it : items) overdue += it.overdue ? 1 : 0;
        if (a.option("format") == "json") {
            nlohmann::json j = {{"now_utc", lab::utc_text(static_cast<double>(now.time_since_epoch().count()))},
                                {"due_by_utc", limit},
                                {"assets", nlohmann::json::array()}};
            for (const auto& it : items) j["assets"].push_back(item_json(it));
            out << j.dump(2) << '\n';
            return static_cast<int>(sequencer::exit_pass);
        }
        if (!items.empty())
            out << std::left << std::setw(20) << "asset" << std::setw(10) << "kind" << std::setw(22)
                << "due" << std::setw(9) << "" << "last calibration\n";
        for (const auto& it : items) {
            std::string last = "none";
            if (it.calibration_id != 0)
                last = it.last_finished_utc + " " + it.last_state + " " + it.last_verdict + " " +
                       (it.last_certificate.empty() ? "(no certificate)" : it.last_certificate);
            out << std::setw(20) << cell(it.asset_id, 19) << std::setw(10) << it.kind
                << std::setw(22) << (it.due_utc.empty() ? "now" : it.due_utc) << std::setw(9)
                << (it.overdue ? "OVERDUE" : "due") << last << '\n'
                << "    " << it.reason << '\n';
        }
        out << items.size() << (items.size() == 1 ? " asset" : " assets") << " due by " << limit
            << " (" << overdue << " overdue) in " << store::printable_locator(db->locator()) << '\n';
        return static_cast<int>(sequencer::exit_pass);
    });
}

}  // namespace triaxcal::cli
