#include "cli/traceability_guard.hpp"

#include <cstdlib>
#include <filesystem>

#include "lab/calibrations.hpp"
#include "lab/traceability.hpp"
#include "store/database.hpp"
#include "triaxcal/error.hpp"

namespace triaxcal::cli {

namespace fs = std::filesystem;

std::string store_in_use(const std::string& db_option) {
    const bool asked = !db_option.empty() || std::getenv("TRIAXCAL_DB");
    std::string locator;
    try {
        locator = store::resolve_locator(db_option);
    } catch (const store::store_error&) {
        return "";  // no store given and nowhere to look for one
    }
    std::error_code ec;
    if (!asked && !fs::exists(locator, ec)) return "";
    return locator;
}

std::string override_reason(const arguments& a) {
    const auto& given = a.all("override");
    if (given.empty()) return "";
    const std::string& reason = given.back();
    if (reason.find_first_not_of(" \t\r\n") == std::string::npos)
        throw usage_error("--override needs a reason: --override \"why the run goes ahead\"");
    return reason;
}

traceability_outcome guard_references(const procedure::bench_description& bench,
                                      const std::string& db_option,
                                      const std::string& reason, guard_mode mode) {
    traceability_outcome out;
    const std::vector<lab::bench_reference> refs = lab::bench_references(bench);
    bool names_asset = false;
    for (const auto& r : refs) names_asset = names_asset || !r.asset.empty();
    const std::string locator = names_asset ? store_in_use(db_option) : std::string();
    const std::string now = store::now_utc();
    if (!names_asset || locator.empty()) {
        if (names_asset)
            out.notes.push_back("no lab store in use: the reference instruments the bench names by "
                                "asset id are not checked (docs/lab-store.md, traceability guard)");
        if (!reason.empty())
            out.notes.push_back("--override given, but the traceability guard did not run: "
                                "nothing overridden");
        if (!refs.empty())
            out.record = lab::traceability_json(bench.id, refs, nullptr, "", now, std::nullopt);
        return out;
    }
    std::vector<lab::reference_check> checks;
    std::string store_name = store::printable_locator(locator);
    std::error_code ec;
    const bool url = locator.rfind("postgresql://", 0) == 0 || locator.rfind("postgres://", 0) == 0;
    if (!url && !fs::exists(locator, ec)) {
        // A store file not made yet holds no asset; the guard does not make it.
        for (const auto& r : refs)
            if (!r.asset.empty())
                checks.push_back(lab::judge_reference(r, std::nullopt, {}, std::nullopt, now,
                                                      store_name + " (no store there yet)"));
    } else {
        try {
            auto db = store::database::open(locator);
            store_name = store::printable_locator(db->locator());
            checks = lab::check_references(*db, refs, now);
        } catch (const error& e) {
            if (mode == guard_mode::validate) {
                out.notes.push_back(std::string("the lab store could not be read (") + e.what() +
                                    "): the reference instruments are not checked");
                out.record = lab::traceability_json(bench.id, refs, nullptr, "", now, std::nullopt);
                return out;
            }
            throw error(std::string("cannot check the bench's reference instruments: ") +
                        e.what() + "; nothing moved");
        }
    }
    std::vector<diagnostic> refused;
    lab::traceability_override o{reason, lab::default_operator(), now, {}};
    for (const auto& c : checks) {
        if (!c.note.empty()) out.notes.push_back(c.note);
        if (c.problem == lab::reference_problem::none) continue;
        o.assets.push_back(&c);
        refused.push_back(
            {c.ref.asset_where, "roles." + c.ref.role + ".asset",
             c.message + (mode == guard_mode::run
                              ? "; `triaxcal run --override \"reason\"` runs anyway and records who "
                                "and why"
                              : "; a run is refused (`triaxcal run --override \"reason\"` runs "
                                "anyway and records who and why)")});
    }
    if (!refused.empty() && (reason.empty() || mode == guard_mode::validate))
        throw validation_error(refused);
    if (refused.empty()) {
        if (!reason.empty())
            out.notes.push_back("--override given, but every reference instrument passed the "
                                "traceability guard: nothing overridden");
        out.record = lab::traceability_json(bench.id, refs, &checks, store_name, now, std::nullopt);
        return out;
    }
    out.override_note = lab::override_note(o);
    out.notes.push_back(out.override_note);
    out.record = lab::traceability_json(bench.id, refs, &checks, store_name, now, o);
    return out;
}

}  // namespace triaxcal::cli
