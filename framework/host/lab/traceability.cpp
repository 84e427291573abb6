#include "lab/traceability.hpp"

#include <nlohmann/json.hpp>
#include <soci/soci.h>

#include <cstdio>
#include <ctime>
#include <algorithm>
#include <regex>

#include "lab/due.hpp"
#include "triaxcal/yaml_check.hpp"

namespace triaxcal::lab {

namespace {

std::string format_utc(std::time_t t) {
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buf;
}

bool parse_utc(const std::string& utc, std::time_t& out) {
    std::tm tm{};
    if (std::sscanf(utc.c_str(), "%4d-%2d-%2dT%2d:%2d:%2dZ", &tm.tm_year, &tm.tm_mon, &tm.tm_mday,
                    &tm.tm_hour, &tm.tm_min, &tm.tm_sec) != 6)
        return false;
    tm.tm_year -= 1900;
    tm.tm_mon -= 1;
    out = timegm(&tm);
    return true;
}

std::string date_of(const std::string& utc) { return utc.substr(0, 10); }

/// "calibration #4 of 2026-03-02T10:00:00Z (certificate TXC-2026-000004, verdict pass)" or
/// "certificate PTB-1234 of 2026-03-02 (issued by PTB, stated in the bench file)".
std::string describe(const last_calibration& l) {
    if (!l.from_store)
        return "certificate " + l.certificate_number + " of " + date_of(l.utc) + " (issued by " +
               l.issued_by + ", stated in the bench file)";
    return "calibration #" + std::to_string(l.id) + " of " + l.utc + " (" +
           (l.certificate_number.empty() ? std::string("no certificate number")
                                         : "certificate " + l.certificate_number) +
           ", verdict " + l.verdict + ")";
}

}  // namespace

std::vector<bench_reference> bench_references(const procedure::bench_description& b) {
    std::vector<bench_reference> out;
    for (const char* role : {"reference", "daq", "environment"}) {
        const auto it = b.roles.find(role);
        if (it == b.roles.end()) continue;
        const procedure::role_binding& r = it->second;
        if (r.asset.empty() && !r.certificate) continue;
        out.push_back({r.role, r.plugin, r.asset, r.asset_where, r.certificate});
    }
    return out;
}

std::string normalised_utc(const std::string& text, bool end_of_day) {
    static const std::regex date(R"((\d{4})-(\d{2})-(\d{2}))");
    static const std::regex time(R"((\d{4}-\d{2}-\d{2})[T ](\d{2}:\d{2}:\d{2})(\.\d+)?(Z|\+00:?00)?)");
    std::smatch m;
    std::string candidate;
    if (std::regex_match(text, m, date))
        candidate = text + (end_of_day ? "T23:59:59Z" : "T00:00:00Z");
    else if (std::regex_match(text, m, time))
        candidate = m[1].str() + "T" + m[2].str() + "Z";
    else
        return "";
    // A real moment of the calendar: it reads back as itself.
    std::time_t t = 0;
    if (!parse_utc(candidate, t) || format_utc(t) != candidate) return "";
    return candidate;
}

std::string add_days(const std::string& utc, long long days) {
    std::time_t t = 0;
    if (!parse_utc(utc, t)) return "";
    return format_utc(t + static_cast<std::time_t>(days) * 86400);
}

const char* to_string(reference_problem p) {
    switch (p) {
        case reference_problem::none: return "none";
        case reference_problem::unknown: return "unknown asset";
        case reference_problem::retired: return "retired";
        case reference_problem::no_valid_calibration: return "no valid calibration";
        case reference_problem::overdue: return "past its due date";
    }
    return "none";
}

bool valid_verdict(const std::string& verdict) {
    return verdict != "fail" && verdict != "conditional-fail";
}

reference_check judge_reference(const bench_reference& ref, const std::optional<asset>& found,
                                const std::vector<calibration_record>& calibrations,
                                const std::optional<due_row>& due, const std::string& now_utc,
                                const std::string& store_name) {
    reference_check c;
    c.ref = ref;
    c.found = found;
    if (!found) {
        c.problem = reference_problem::unknown;
        c.message = ref.asset + " is not an asset of " + store_name;
        return c;
    }
    if (found->retired) {
        c.problem = reference_problem::retired;
        c.message = ref.asset + " was retired on " + found->retired_utc +
                    (found->retired_reason.empty() ? "" : " (" + found->retired_reason + ")");
        return c;
    }
    // The last calibration: the store's newest (oldest first, by finished_utc then id) or the
    // bench file's certificate, whichever is later (the store's on a tie: it says more).
    std::optional<last_calibration> last;
    if (!calibrations.empty()) {
        const calibration_record& n = calibrations.back();
        last_calibration l;
        l.from_store = true;
        l.id = n.id;
        l.utc = normalised_utc(n.finished_utc, false);
        if (l.utc.empty()) l.utc = n.finished_utc;
        l.verdict = n.verdict;
        l.certificate_number = n.certificate_number;
        l.bench_id = n.bench_id;
        l.issued_by = "this laboratory (lab store calibration #" + std::to_string(n.id) +
                      (n.bench_id.empty() ? "" : ", bench " + n.bench_id) + ")";
        last = l;
    }
    if (ref.certificate) {
        last_calibration l;
        l.utc = ref.certificate->date + "T00:00:00Z";
        l.certificate_number = ref.certificate->number;
        l.issued_by = ref.certificate->issued_by;
        l.traceable_to = ref.certificate->traceable_to;
        if (!last || l.utc > last->utc) last = l;
    }
    c.last = last;
    if (last && !last->from_store && calibrations.empty())
        c.note = ref.asset + ": no calibration of it is recorded in " + store_name +
                 "; the bench file's certificate " + last->certificate_number + " of " +
                 date_of(last->utc) + " is taken as its calibration (`triaxcal due` reads the "
                 "store alone and lists it as due)";
    if (!last) {
        c.problem = reference_problem::no_valid_calibration;
        c.message = ref.asset + " has no valid calibration: none in " + store_name +
                    ", and the bench file states no certificate for it";
        return c;
    }
    if (last->from_store && !valid_verdict(last->verdict)) {
        c.problem = reference_problem::no_valid_calibration;
        c.message = ref.asset + " has no valid calibration: its last, " + describe(*last) +
                    ", did not pass";
        return c;
    }
    if (due) {
        c.due.utc = normalised_utc(due->due_utc, true);
        c.due.basis = "due_dates row " + std::to_string(due->id) + ", policy " + due->policy +
                      ", set " + due->set_utc + (due->reason.empty() ? "" : ": " + due->reason);
        if (c.due.utc.empty()) {
            // A due date that is not a time cannot be shown to lie ahead.
            c.problem = reference_problem::overdue;
            c.message = ref.asset + " has a due date that is not a date (\"" + due->due_utc +
                        "\", " + c.due.basis + "); last calibrated: " + describe(*last);
            return c;
        }
    } else if (found->interval_days) {
        c.due.utc = add_days(last->utc, *found->interval_days);
        c.due.basis = "last calibration " + date_of(last->utc) + " + interval of " +
                      std::to_string(*found->interval_days) + " days";
    }
    if (c.due.utc.empty()) {
        c.note += (c.note.empty() ? "" : "; ") + ref.asset +
                  " has no due date (no due_dates row, no interval_days); last calibrated: " +
                  describe(*last);
        return c;
    }
    if (now_utc > c.due.utc) {
        c.problem = reference_problem::overdue;
        c.message = ref.asset + " is past its due date: due " + c.due.utc + " (" + c.due.basis +
                    "); last calibrated: " + describe(*last);
    }
    return c;
}

std::optional<due_row> newest_due_row(store::database& db, const std::string& asset_id) {
    // The one reading of the due dates (lab/due.cpp), as the schedules keep them.
    const std::optional<due_entry> e = newest_due_entry(db, asset_id);
    if (!e) return std::nullopt;
    return due_row{e->id, e->due_utc, e->policy, e->reason, e->set_utc};
}

std::vector<reference_check> check_references(store::database& db,
                                              const std::vector<bench_reference>& refs,
                                              const std::string& now_utc) {
    const std::string name = store::printable_locator(db.locator());
    std::vector<reference_check> out;
    for (const bench_reference& ref : refs) {
        if (ref.asset.empty()) continue;
        const std::optional<asset> found = find_asset(db, ref.asset);
        std::vector<calibration_record> cals;
        std::optional<due_row> due;
        if (found) {
            cals = calibrations_of(db, ref.asset);
            due = newest_due_row(db, ref.asset);
        }
        reference_check c = judge_reference(ref, found, cals, due, now_utc, name);
        if (c.problem == reference_problem::unknown) {
            asset_filter all;
            all.include_retired = true;
            std::vector<std::string> ids;
            for (const auto& a : list_assets(db, all)) ids.push_back(a.id);
            const std::string s = yaml_check::closest(ref.asset, ids);
            if (!s.empty()) c.message += "; did you mean " + s + "?";
        }
        out.push_back(std::move(c));
    }
    return out;
}

std::string override_note(const traceability_override& o) {
    std::string assets;
    for (const reference_check* c : o.assets)
        assets += (assets.empty() ? "" : "; ") + c->ref.asset + " (" + c->ref.role + "): " +
                  to_string(c->problem);
    return "traceability guard overridden by " + o.operator_name + " at " + o.utc + ": \"" +
           o.reason + "\" — " + assets;
}

std::string traceability_json(const std::string& bench_id, const std::vector<bench_reference>& refs,
                              const std::vector<reference_check>* checks, const std::string& store,
                              const std::string& checked_utc,
                              const std::optional<traceability_override>& o) {
    nlohmann::json j;
    j["format"] = traceability_format;
    j["bench"] = bench_id;
    j["store"] = store.empty() ? nlohmann::json(nullptr) : nlohmann::json(store);
    j["checked_utc"] = checks ? nlohmann::json(checked_utc) : nlohmann::json(nullptr);
    j["references"] = nlohmann::json::array();
    for (const bench_reference& ref : refs) {
        const reference_check* check = nullptr;
        if (checks)
            for (const auto& c : *checks)
                if (c.ref.role == ref.role) check = &c;
        nlohmann::json e;
        e["role"] = ref.role;
        e["plugin"] = ref.plugin;
        e["asset"] = ref.asset.empty() ? nlohmann::json(nullptr) : nlohmann::json(ref.asset);
        if (check && check->found)
            e["instrument"] = {{"model", check->found->model},
                               {"serial", check->found->serial},
                               {"manufacturer", check->found->manufacturer}};
        else
            e["instrument"] = nullptr;
        // The certificate the statement cites: the last calibration the guard found, else the
        // bench file's.
        nlohmann::json cert = nullptr;
        if (check && check->last) {
            const last_calibration& l = *check->last;
            cert = {{"number", l.certificate_number},
                    {"issued_by", l.issued_by},
                    {"date", date_of(l.utc)},
                    {"traceable_to", l.traceable_to},
                    {"source", l.from_store ? "lab store" : "bench file"}};
            if (l.from_store) cert["calibration_id"] = l.id;
        } else if (ref.certificate) {
            cert = {{"number", ref.certificate->number},
                    {"issued_by", ref.certificate->issued_by},
                    {"date", ref.certificate->date},
                    {"traceable_to", ref.certificate->traceable_to},
                    {"source", "bench file"}};
        }
        e["certificate"] = cert;
        nlohmann::json status;
        if (ref.asset.empty()) {
            status = {{"status", "no asset named"}};
        } else if (!check) {
            status = {{"status", "not checked"}};
        } else {
            const bool overridden =
                check->problem != reference_problem::none && o &&
                std::find(o->assets.begin(), o->assets.end(), check) != o->assets.end();
            status = {{"status", check->problem == reference_problem::none ? "in calibration"
                                 : overridden                              ? "overridden"
                                                                           : "refused"},
                      {"problem", check->problem == reference_problem::none
                                      ? nlohmann::json(nullptr)
                                      : nlohmann::json(to_string(check->problem))},
                      {"message", check->message.empty() ? check->note : check->message},
                      {"due_utc", check->due.utc.empty() ? nlohmann::json(nullptr)
                                                         : nlohmann::json(check->due.utc)},
                      {"due_basis", check->due.basis}};
        }
        e["check"] = status;
        j["references"].push_back(e);
    }
    if (o) {
        nlohmann::json assets = nlohmann::json::array();
        for (const reference_check* c : o->assets) assets.push_back(c->ref.asset);
        j["override"] = {{"reason", o->reason},
                         {"operator", o->operator_name},
                         {"utc", o->utc},
                         {"assets", assets}};
    } else {
        j["override"] = nullptr;
    }
    return j.dump(2) + "\n";
}

std::optional<recorded_override> read_override(const std::string& text, const std::string& source) {
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
        throw error(source + ": not JSON: " + e.what());
    }
    if (!j.is_object() || j.value("format", "") != traceability_format)
        throw error(source + ": not a " + std::string(traceability_format) + " record");
    const auto o = j.find("override");
    if (o == j.end() || o->is_null()) return std::nullopt;
    recorded_override r;
    try {
        r.reason = o->at("reason").get<std::string>();
        r.operator_name = o->at("operator").get<std::string>();
        r.utc = o->at("utc").get<std::string>();
        for (const auto& a : o->at("assets")) r.assets.push_back(a.get<std::string>());
    } catch (const nlohmann::json::exception& e) {
        throw error(source + ": override: " + e.what());
    }
    return r;
}

}  // namespace triaxcal::lab
