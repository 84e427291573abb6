#include "lab/due.hpp"

#include <nlohmann/json.hpp>
#include <soci/soci.h>

#include <algorithm>
#include <set>

#include "lab/assets.hpp"
#include "lab/history.hpp"
#include "lab/intervals.hpp"

namespace triaxcal::lab {

namespace {

using store::column_integer;
using store::column_text;

/// `s` as a LIKE pattern matching itself anywhere, with \ as the escape.
std::string like_anywhere(const std::string& s) {
    std::string p = "%";
    for (char c : s) {
        if (c == '%' || c == '_' || c == '\\') p += '\\';
        p += c;
    }
    return p + "%";
}

bool names_asset(const std::string& instruments_json, const std::string& id) {
    const auto ids = instrument_asset_ids(instruments_json);
    return std::find(ids.begin(), ids.end(), id) != ids.end();
}

/// The runs recorded after `after_utc` (calibrations of other assets) that name `id` among
/// their instruments.
std::vector<usage_run> usage_of(store::database& db, const std::string& id,
                                const std::string& after_utc) {
    std::vector<usage_run> out;
    const std::string pattern = like_anywhere(id);
    soci::rowset<soci::row> rows =
        (db.session().prepare << "SELECT started_utc, finished_utc, instruments FROM calibrations "
                                 "WHERE finished_utc > :after AND asset_id <> :id AND "
                                 "instruments LIKE :pattern ESCAPE '\\'",
         soci::use(after_utc), soci::use(id), soci::use(pattern));
    for (const auto& r : rows) {
        if (!names_asset(column_text(r, 2), id)) continue;  // LIKE only narrows it down
        usage_run u;
        u.started_s = utc_seconds(column_text(r, 0));
        u.finished_s = utc_seconds(column_text(r, 1));
        out.push_back(u);
    }
    return out;
}

/// The asset's calibrations, oldest first, as much of them as policy `k` reads: the last one
/// (fixed, in use), every one without points (staircase), every one with its points (control
/// chart) — so recording into a long history stays cheap.
std::vector<calibration_record> history_for(store::database& db, const std::string& asset_id,
                                            policy_kind k) {
    if (k == policy_kind::control_chart) return calibrations_of(db, asset_id);
    const bool last_only = k != policy_kind::staircase;
    std::vector<calibration_record> out;
    soci::rowset<soci::row> rows =
        (db.session().prepare << std::string("SELECT id, state, verdict, started_utc, finished_utc, "
                                             "certificate_number FROM calibrations WHERE asset_id = :a ") +
                                     (last_only ? "ORDER BY finished_utc DESC, id DESC LIMIT 1"
                                                : "ORDER BY finished_utc, id"),
         soci::use(asset_id));
    for (const auto& r : rows) {
        calibration_record c;
        c.id = column_integer(r, 0);
        c.asset_id = asset_id;
        c.state = column_text(r, 1);
        c.verdict = column_text(r, 2);
        c.started_utc = column_text(r, 3);
        c.finished_utc = column_text(r, 4);
        c.certificate_number = column_text(r, 5);
        out.push_back(std::move(c));
    }
    return out;
}

std::optional<due_entry> newest_row_of(store::database& db, const std::string& asset_id) {
    soci::rowset<soci::row> rows =
        (db.session().prepare << "SELECT id, due_utc, policy, reason, calibration_id, set_utc "
                                 "FROM due_dates WHERE asset_id = :a "
                                 "ORDER BY set_utc DESC, id DESC LIMIT 1",
         soci::use(asset_id));
    for (const auto& r : rows) {
        due_entry e;
        e.id = column_integer(r, 0);
        e.asset_id = asset_id;
        e.due_utc = column_text(r, 1);
        e.policy = column_text(r, 2);
        e.reason = column_text(r, 3);
        e.calibration_id = column_integer(r, 4);
        e.set_utc = column_text(r, 5);
        return e;
    }
    return std::nullopt;
}

/// The asset's policy. A stored policy that no longer parses (written before policies were
/// checked, or edited by hand) does not stop a calibration being recorded: the asset's
/// interval_days stands in, and `note` says why.
std::optional<interval_policy> policy_of(const asset& a, std::string& note) {
    try {
        return parse_interval_policy(a.interval_policy, a.interval_days);
    } catch (const error& e) {
        note = e.what();
        return parse_interval_policy("", a.interval_days);
    }
}

std::string derived_reason(long long days, const std::string& last_utc) {
    return "fixed: no due date stored; " + std::to_string(days) +
           " d (the asset's interval_days) after the calibration of " + last_utc;
}

}  // namespace

std::vector<std::string> instrument_asset_ids(const std::string& instruments_json) {
    std::vector<std::string> ids;
    const nlohmann::json j = nlohmann::json::parse(instruments_json, nullptr, false);
    if (!j.is_object()) return ids;
    for (const auto& [role, v] : j.items()) {
        if (!v.is_string()) continue;
        const std::string s = v.get<std::string>();
        if (s.empty()) continue;
        ids.push_back(s);
        if (const auto colon = s.rfind(": "); colon != std::string::npos && colon + 2 < s.size())
            ids.push_back(s.substr(colon + 2));
    }
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    return ids;
}

std::optional<due_entry> newest_due_entry(store::database& db, const std::string& asset_id) {
    return store::guarded(db, "reading the due dates of " + asset_id,
                          [&] { return newest_row_of(db, asset_id); });
}

std::optional<due_entry> current_due(store::database& db, const std::string& asset_id) {
    return store::guarded(db, "reading the due date of " + asset_id, [&]() -> std::optional<due_entry> {
        if (auto e = newest_row_of(db, asset_id)) return e;
        long long days = 0, cal = 0;
        soci::indicator days_ind = soci::i_null, cal_ind = soci::i_null;
        std::string finished;
        db.session() << "SELECT a.interval_days, c.id, c.finished_utc FROM assets a "
                        "JOIN calibrations c ON c.asset_id = a.id WHERE a.id = :a "
                        "ORDER BY c.finished_utc DESC, c.id DESC LIMIT 1",
            soci::use(asset_id), soci::into(days, days_ind), soci::into(cal, cal_ind),
            soci::into(finished);
        if (!db.session().got_data() || days_ind == soci::i_null || cal_ind == soci::i_null)
            return std::nullopt;
        due_entry e;
        e.asset_id = asset_id;
        e.due_utc = utc_text(utc_seconds(finished) + static_cast<double>(days) * 86400);
        e.policy = "fixed";
        e.reason = derived_reason(days, finished);
        e.calibration_id = cal;
        e.stored = false;
        return e;
    });
}

std::optional<due_entry> store_due(store::database& db, const std::string& asset_id) {
    const asset a = require_asset(db, asset_id);
    std::string note;
    const std::optional<interval_policy> p = policy_of(a, note);
    if (!p) return std::nullopt;
    return store::guarded(db, "storing the due date of " + asset_id, [&]() -> std::optional<due_entry> {
        // The asset's row first: on PostgreSQL a second bench recording this asset waits here
        // until the first commits, then reads a history that holds the first one's calibration
        // (SQLite's BEGIN IMMEDIATE serialises writers anyway).
        db.session() << "UPDATE assets SET current_due_id = current_due_id WHERE id = :a",
            soci::use(asset_id);
        const std::vector<calibration_record> history = history_for(db, asset_id, p->kind);
        if (history.empty()) return std::nullopt;
        std::vector<usage_run> usage;
        if (p->kind == policy_kind::in_use) usage = usage_of(db, asset_id, history.back().finished_utc);
        const std::optional<due_decision> d = compute_due(*p, a.interval_days, history, usage);
        if (!d) return std::nullopt;
        due_entry e;
        e.asset_id = asset_id;
        e.due_utc = utc_text(d->due_s);
        e.policy = d->policy;
        e.reason = note.empty() ? d->reason
                                : d->reason + " (the stored policy is not valid, interval_days "
                                              "stands in: " + note + ")";
        e.calibration_id = d->calibration_id;
        e.set_utc = store::now_utc();
        long long cal = e.calibration_id;
        soci::indicator cal_ind = cal > 0 ? soci::i_ok : soci::i_null;
        db.session() << "INSERT INTO due_dates (asset_id, due_utc, policy, reason, calibration_id, "
                        "set_utc) VALUES (:a, :due, :policy, :reason, :cal, :set) RETURNING id",
            soci::use(asset_id), soci::use(e.due_utc), soci::use(e.policy), soci::use(e.reason),
            soci::use(cal, cal_ind), soci::use(e.set_utc), soci::into(e.id);
        // The current one is the newest by (set_utc, id): this row, unless another bench with
        // a clock ahead of ours wrote a later set_utc.
        const std::optional<due_entry> newest = newest_row_of(db, asset_id);
        db.session() << "UPDATE assets SET current_due_id = :id, current_due_utc = :due WHERE id = :a",
            soci::use(newest->id), soci::use(newest->due_utc), soci::use(asset_id);
        return e;
    });
}

std::optional<due_entry> recompute_due(store::database& db, const std::string& asset_id) {
    store::transaction t(db);
    auto e = store_due(db, asset_id);
    t.commit();
    return e;
}

void schedule_after_calibration(store::database& db, const calibration_record& c) {
    store_due(db, c.asset_id);
    for (const std::string& id : instrument_asset_ids(c.instruments)) {
        if (id == c.asset_id) continue;
        const std::optional<asset> a = find_asset(db, id);
        if (!a || a->retired || a->interval_policy.empty()) continue;
        std::string note;
        const auto p = policy_of(*a, note);
        if (p && p->kind == policy_kind::in_use) store_due(db, id);
    }
}

std::vector<due_item> due_assets(store::database& db, std::chrono::sys_seconds now,
                                 std::chrono::seconds within) {
    const double now_s = static_cast<double>(now.time_since_epoch().count());
    const double limit_s = now_s + static_cast<double>(within.count());
    const std::string limit = utc_text(limit_s);
    return store::guarded(db, "selecting the assets due", [&] {
        std::vector<due_item> out;
        auto last_of = [](const soci::row& r, std::size_t i, due_item& it) {
            if (r.get_indicator(i) == soci::i_null) return;
            it.calibration_id = column_integer(r, i);
            it.last_finished_utc = column_text(r, i + 1);
            it.last_state = column_text(r, i + 2);
            it.last_verdict = column_text(r, i + 3);
            it.last_certificate = column_text(r, i + 4);
        };
        // The assets with a current due date in the window: an index range on
        // (retired, current_due_utc), then a primary-key lookup of the row and its calibration.
        // Fetched in bulk (arrays of rows): SOCI's per-row dynamic type handling would cost more
        // than the query itself.
        const std::string now_text = utc_text(now_s);
        constexpr std::size_t batch = 1024;
        std::vector<std::string> id(batch), kind(batch), model(batch), serial(batch), due_utc(batch),
            policy(batch), reason(batch), finished(batch), state(batch), verdict(batch), cert(batch);
        std::vector<long long> cal(batch);
        std::vector<soci::indicator> cal_ind(batch), finished_ind(batch), state_ind(batch),
            verdict_ind(batch), cert_ind(batch);
        soci::statement st =
            (db.session().prepare
                 << "SELECT a.id, a.kind, a.model, a.serial, d.due_utc, d.policy, d.reason, "
                    "c.id, c.finished_utc, c.state, c.verdict, c.certificate_number "
                    "FROM assets a JOIN due_dates d ON d.id = a.current_due_id "
                    "LEFT JOIN calibrations c ON c.id = d.calibration_id "
                    "WHERE a.retired = 0 AND a.current_due_utc <= :limit",
             soci::use(limit), soci::into(id), soci::into(kind), soci::into(model),
             soci::into(serial), soci::into(due_utc), soci::into(policy), soci::into(reason),
             soci::into(cal, cal_ind), soci::into(finished, finished_ind),
             soci::into(state, state_ind), soci::into(verdict, verdict_ind),
             soci::into(cert, cert_ind));
        st.execute();
        while (st.fetch()) {
            for (std::size_t k = 0; k < id.size(); ++k) {
                due_item it;
                it.asset_id = std::move(id[k]);
                it.kind = std::move(kind[k]);
                it.model = std::move(model[k]);
                it.serial = std::move(serial[k]);
                it.due_utc = std::move(due_utc[k]);
                it.policy = std::move(policy[k]);
                it.reason = std::move(reason[k]);
                if (cal_ind[k] != soci::i_null) {
                    it.calibration_id = cal[k];
                    it.last_finished_utc = std::move(finished[k]);
                    it.last_state = std::move(state[k]);
                    it.last_verdict = std::move(verdict[k]);
                    if (cert_ind[k] != soci::i_null) it.last_certificate = std::move(cert[k]);
                }
                it.overdue = it.due_utc < now_text;  // one format: the text orders as the time
                out.push_back(std::move(it));
            }
            id.resize(batch), kind.resize(batch), model.resize(batch), serial.resize(batch);
            due_utc.resize(batch), policy.resize(batch), reason.resize(batch), cal.resize(batch);
            finished.resize(batch), state.resize(batch), verdict.resize(batch), cert.resize(batch);
            cal_ind.resize(batch), finished_ind.resize(batch), state_ind.resize(batch);
            verdict_ind.resize(batch), cert_ind.resize(batch);
        }
        // The assets without one (current_due_utc IS NULL: the same index): derived from the
        // last calibration and interval_days, or never calibrated.
        soci::rowset<soci::row> rest =
            (db.session().prepare
                 << "SELECT a.id, a.kind, a.model, a.serial, a.interval_days, a.interval_policy, "
                    "c.id, c.finished_utc, c.state, c.verdict, c.certificate_number "
                    "FROM assets a LEFT JOIN calibrations c ON c.id = (SELECT c2.id FROM "
                    "calibrations c2 WHERE c2.asset_id = a.id "
                    "ORDER BY c2.finished_utc DESC, c2.id DESC LIMIT 1) "
                    "WHERE a.retired = 0 AND a.current_due_utc IS NULL");
        for (const auto& r : rest) {
            due_item it;
            it.asset_id = column_text(r, 0);
            it.kind = column_text(r, 1);
            it.model = column_text(r, 2);
            it.serial = column_text(r, 3);
            const bool has_days = r.get_indicator(4) != soci::i_null;
            const long long days = column_integer(r, 4);
            const bool has_policy = !column_text(r, 5).empty();
            last_of(r, 6, it);
            it.stored = false;
            if (it.calibration_id == 0) {
                if (!has_days && !has_policy) continue;  // no interval: not scheduled
                it.overdue = true;
                it.policy = has_policy ? "" : "fixed";
                it.reason = "no calibration recorded in the store: due now";
                if (has_policy) {
                    asset a;
                    a.interval_policy = column_text(r, 5);
                    if (has_days) a.interval_days = days;
                    std::string note;
                    const auto p = policy_of(a, note);
                    if (!p) continue;  // an invalid policy and no interval_days: no interval
                    it.policy = to_string(p->kind);
                }
                out.push_back(std::move(it));
                continue;
            }
            if (!has_days) continue;  // a calibration, no stored due date, no interval_days
            const double due_s = utc_seconds(it.last_finished_utc) + static_cast<double>(days) * 86400;
            if (due_s > limit_s) continue;
            it.due_utc = utc_text(due_s);
            it.policy = "fixed";
            it.reason = derived_reason(days, it.last_finished_utc);
            it.overdue = due_s < now_s;
            out.push_back(std::move(it));
        }
        std::sort(out.begin(), out.end(), [](const due_item& a, const due_item& b) {
            return a.due_utc != b.due_utc ? a.due_utc < b.due_utc : a.asset_id < b.asset_id;
        });
        return out;
    });
}

}  // namespace triaxcal::lab
