#include "lab/assets.hpp"

#include <nlohmann/json.hpp>
#include <soci/soci.h>

#include "lab/intervals.hpp"
#include "triaxcal/yaml_check.hpp"

namespace triaxcal::lab {

namespace {

constexpr const char* asset_columns =
    "id, serial, model, kind, manufacturer, owner, location, interval_days, interval_policy, "
    "limits, nominal_sensitivity, sensitivity_unit, retired, retired_utc, retired_reason, "
    "created_utc";

asset from_row(const soci::row& r) {
    using store::column_integer;
    using store::column_text;
    asset a;
    a.id = column_text(r, 0);
    a.serial = column_text(r, 1);
    a.model = column_text(r, 2);
    a.kind = column_text(r, 3);
    a.manufacturer = column_text(r, 4);
    a.owner = column_text(r, 5);
    a.location = column_text(r, 6);
    if (r.get_indicator(7) != soci::i_null) a.interval_days = column_integer(r, 7);
    a.interval_policy = column_text(r, 8);
    a.limits = column_text(r, 9);
    a.nominal_sensitivity = store::column_real(r, 10);
    a.sensitivity_unit = column_text(r, 11);
    a.retired = column_integer(r, 12) != 0;
    a.retired_utc = column_text(r, 13);
    a.retired_reason = column_text(r, 14);
    a.created_utc = column_text(r, 15);
    return a;
}

bool is_json(const std::string& text) {
    return nlohmann::json::accept(text);
}

void insert(store::database& db, const asset& a) {
    long long interval = a.interval_days.value_or(0);
    soci::indicator interval_ind = a.interval_days ? soci::i_ok : soci::i_null;
    double nominal = a.nominal_sensitivity.value_or(0);
    soci::indicator nominal_ind = a.nominal_sensitivity ? soci::i_ok : soci::i_null;
    std::string policy = a.interval_policy, limits = a.limits, unit = a.sensitivity_unit;
    soci::indicator policy_ind = policy.empty() ? soci::i_null : soci::i_ok;
    soci::indicator limits_ind = limits.empty() ? soci::i_null : soci::i_ok;
    soci::indicator unit_ind = unit.empty() ? soci::i_null : soci::i_ok;
    const std::string created = store::now_utc();
    db.session() << "INSERT INTO assets (id, serial, model, kind, manufacturer, owner, location, "
                    "interval_days, interval_policy, limits, nominal_sensitivity, "
                    "sensitivity_unit, retired, created_utc) VALUES (:id, :serial, :model, "
                    ":kind, :manufacturer, :owner, :location, :interval, :policy, :limits, "
                    ":nominal, :unit, 0, :created)",
        soci::use(a.id), soci::use(a.serial), soci::use(a.model), soci::use(a.kind),
        soci::use(a.manufacturer), soci::use(a.owner), soci::use(a.location),
        soci::use(interval, interval_ind), soci::use(policy, policy_ind),
        soci::use(limits, limits_ind), soci::use(nominal, nominal_ind), soci::use(unit, unit_ind),
        soci::use(created);
}

bool exists(store::database& db, const std::string& id) {
    long long n = 0;
    db.session() << "SELECT count(*) FROM assets WHERE id = :id", soci::use(id), soci::into(n);
    return n > 0;
}

}  // namespace

std::string asset_problem(const asset& a, std::string* field) {
    auto bad = [&](const char* f, std::string why) {
        if (field) *field = f;
        return why;
    };
    const std::pair<const char*, const std::string*> required[] = {
        {"id", &a.id},       {"serial", &a.serial}, {"model", &a.model},
        {"kind", &a.kind},   {"manufacturer", &a.manufacturer},
        {"owner", &a.owner}, {"location", &a.location}};
    for (const auto& [name, value] : required)
        if (value->empty()) return bad(name, "must not be empty");
    for (char c : a.id)
        if (static_cast<unsigned char>(c) <= ' ' || c == '/' || c == '\\')
            return bad("id", "\"" + a.id + "\": an id has no spaces, control characters or slashes");
    if (a.kind != "dut" && a.kind != "reference")
        return bad("kind", "expected dut or reference, got \"" + a.kind + "\"");
    if (a.interval_days && *a.interval_days <= 0)
        return bad("interval_days", "must be a positive number of days");
    // The schedules' policy (lab/intervals.hpp): its kind, its fields and their ranges.
    if (const std::string p = interval_policy_problem(a.interval_policy, a.interval_days); !p.empty())
        return bad("interval_policy", p);
    if (!a.limits.empty() && !is_json(a.limits)) return bad("limits", "is not JSON text");
    return "";
}

void add_asset(store::database& db, asset a) { add_assets(db, {std::move(a)}); }

void add_assets(store::database& db, std::vector<asset> assets) {
    for (const auto& a : assets) {
        std::string field;
        if (const std::string p = asset_problem(a, &field); !p.empty())
            throw error("asset " + (a.id.empty() ? std::string("(no id)") : a.id) + ": " + field +
                        ": " + p);
    }
    store::guarded(db, "adding assets", [&] {
        store::transaction t(db);
        for (const auto& a : assets) {
            if (exists(db, a.id)) throw error("asset " + a.id + " exists already; nothing added");
            insert(db, a);
        }
        t.commit();
    });
}

std::optional<asset> find_asset(store::database& db, const std::string& id) {
    return store::guarded(db, "reading asset " + id, [&]() -> std::optional<asset> {
        soci::rowset<soci::row> rows =
            (db.session().prepare << "SELECT " << asset_columns << " FROM assets WHERE id = :id",
             soci::use(id));
        for (const auto& r : rows) return from_row(r);
        return std::nullopt;
    });
}

asset require_asset(store::database& db, const std::string& id) {
    if (auto a = find_asset(db, id)) return *a;
    std::vector<std::string> ids;
    store::guarded(db, "listing asset ids", [&] {
        soci::rowset<std::string> rows = (db.session().prepare << "SELECT id FROM assets");
        for (const auto& s : rows) ids.push_back(s);
    });
    const std::string s = yaml_check::closest(id, ids);
    throw error("no asset \"" + id + "\" in the store" +
                (s.empty() ? std::string() : "; did you mean \"" + s + "\"?"));
}

std::vector<asset> list_assets(store::database& db, const asset_filter& f) {
    // The WHERE clause is made of fixed fragments chosen by which filters are set; every value
    // is a bound parameter.
    std::string where = f.include_retired ? "1 = 1" : "retired = 0";
    if (!f.model.empty()) where += " AND model = :model";
    if (!f.owner.empty()) where += " AND owner = :owner";
    if (!f.location.empty()) where += " AND location = :location";
    if (!f.kind.empty()) where += " AND kind = :kind";
    return store::guarded(db, "listing assets", [&] {
        std::vector<asset> out;
        soci::statement st(db.session());
        soci::row r;
        st.exchange(soci::into(r));
        if (!f.model.empty()) st.exchange(soci::use(f.model, "model"));
        if (!f.owner.empty()) st.exchange(soci::use(f.owner, "owner"));
        if (!f.location.empty()) st.exchange(soci::use(f.location, "location"));
        if (!f.kind.empty()) st.exchange(soci::use(f.kind, "kind"));
        st.alloc();
        st.prepare(std::string("SELECT ") + asset_columns + " FROM assets WHERE " + where +
                   " ORDER BY id");
        st.define_and_bind();
        st.execute(false);
        while (st.fetch()) out.push_back(from_row(r));
        return out;
    });
}

void retire_asset(store::database& db, const std::string& id, const std::string& reason) {
    const asset a = require_asset(db, id);
    if (a.retired) throw error("asset " + id + " was retired already (" + a.retired_utc + ")");
    store::guarded(db, "retiring asset " + id, [&] {
        const std::string now = store::now_utc();
        std::string why = reason;
        soci::indicator why_ind = why.empty() ? soci::i_null : soci::i_ok;
        db.session() << "UPDATE assets SET retired = 1, retired_utc = :t, retired_reason = :r "
                        "WHERE id = :id AND retired = 0",
            soci::use(now), soci::use(why, why_ind), soci::use(id);
    });
}

}  // namespace triaxcal::lab
