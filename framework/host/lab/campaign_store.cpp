#include "lab/campaign_store.hpp"

#include <nlohmann/json.hpp>
#include <soci/soci.h>

#include "lab/assets.hpp"

namespace triaxcal::lab {

namespace {

using store::column_integer;
using store::column_text;

std::string dirs_json(const std::vector<std::string>& dirs) { return nlohmann::json(dirs).dump(); }

std::vector<std::string> dirs_of(const std::string& text) {
    std::vector<std::string> v;
    if (text.empty()) return v;
    const auto j = nlohmann::json::parse(text, nullptr, false);
    if (j.is_array())
        for (const auto& e : j)
            if (e.is_string()) v.push_back(e.get<std::string>());
    return v;
}

constexpr const char* campaign_columns =
    "id, name, file, file_sha256, status, started_utc, finished_utc, out_dir, seed";
constexpr const char* item_columns =
    "position, asset_id, dut_file, status, verdict, calibration_id, run_dir, reason, "
    "earlier_run_dirs, started_utc, finished_utc";

campaign_row campaign_from(const soci::row& r) {
    campaign_row c;
    c.id = column_text(r, 0);
    c.name = column_text(r, 1);
    c.file = column_text(r, 2);
    c.file_sha256 = column_text(r, 3);
    c.status = column_text(r, 4);
    c.started_utc = column_text(r, 5);
    c.finished_utc = column_text(r, 6);
    c.out_dir = column_text(r, 7);
    c.seed = static_cast<unsigned long long>(column_integer(r, 8, 1));
    return c;
}

campaign_item_row item_from(const soci::row& r) {
    campaign_item_row i;
    i.position = static_cast<int>(column_integer(r, 0));
    i.asset_id = column_text(r, 1);
    i.dut_file = column_text(r, 2);
    i.status = column_text(r, 3);
    i.verdict = column_text(r, 4);
    if (r.get_indicator(5) != soci::i_null) i.calibration_id = column_integer(r, 5);
    i.run_dir = column_text(r, 6);
    i.reason = column_text(r, 7);
    i.earlier_run_dirs = dirs_of(column_text(r, 8));
    i.started_utc = column_text(r, 9);
    i.finished_utc = column_text(r, 10);
    return i;
}

void load_items(store::database& db, campaign_row& c) {
    soci::rowset<soci::row> rows =
        (db.session().prepare << "SELECT " << item_columns
                              << " FROM campaign_items WHERE campaign_id = :c ORDER BY position",
         soci::use(c.id));
    for (const auto& r : rows) c.items.push_back(item_from(r));
}

soci::indicator null_if_empty(const std::string& s) { return s.empty() ? soci::i_null : soci::i_ok; }

}  // namespace

void create_campaign(store::database& db, const campaign_row& c) {
    if (const auto old = find_campaign(db, c.id))
        throw error("campaign " + c.id + " exists already in " +
                    store::printable_locator(db.locator()) + " (" + old->status + ", started " +
                    old->started_utc + ", output " + old->out_dir + "); " +
                    (old->status == "finished"
                         ? "give the new campaign another id:"
                         : "`triaxcal campaign resume " + c.id + "` continues it, or give the new "
                           "one another id:") +
                    " nothing done");
    for (const auto& i : c.items) require_asset(db, i.asset_id);
    store::guarded(db, "creating campaign " + c.id, [&] {
        store::transaction t(db);
        long long seed = static_cast<long long>(c.seed);
        db.session() << "INSERT INTO campaigns (id, name, file, file_sha256, status, started_utc, "
                        "out_dir, seed) VALUES (:id, :name, :file, :sha, :status, :started, :out, "
                        ":seed)",
            soci::use(c.id), soci::use(c.name), soci::use(c.file), soci::use(c.file_sha256),
            soci::use(c.status), soci::use(c.started_utc), soci::use(c.out_dir), soci::use(seed);
        for (const auto& i : c.items) {
            int position = i.position;
            std::string status = "pending";
            db.session() << "INSERT INTO campaign_items (campaign_id, position, asset_id, status, "
                            "dut_file) VALUES (:c, :p, :a, :s, :d)",
                soci::use(c.id), soci::use(position), soci::use(i.asset_id), soci::use(status),
                soci::use(i.dut_file);
        }
        t.commit();
    });
}

std::optional<campaign_row> find_campaign(store::database& db, const std::string& id) {
    return store::guarded(db, "reading campaign " + id, [&]() -> std::optional<campaign_row> {
        std::optional<campaign_row> found;
        {
            soci::rowset<soci::row> rows =
                (db.session().prepare << "SELECT " << campaign_columns
                                      << " FROM campaigns WHERE id = :id",
                 soci::use(id));
            for (const auto& r : rows) found = campaign_from(r);
        }
        if (found) load_items(db, *found);
        return found;
    });
}

campaign_row require_campaign(store::database& db, const std::string& id) {
    if (auto c = find_campaign(db, id)) return *c;
    throw error("no campaign \"" + id + "\" in " + store::printable_locator(db.locator()) +
                " (`triaxcal campaign list` lists them)");
}

std::vector<campaign_row> list_campaigns(store::database& db) {
    return store::guarded(db, "listing campaigns", [&] {
        std::vector<campaign_row> all;
        {
            soci::rowset<soci::row> rows =
                (db.session().prepare << "SELECT " << campaign_columns
                                      << " FROM campaigns ORDER BY started_utc, id");
            for (const auto& r : rows) all.push_back(campaign_from(r));
        }
        for (auto& c : all) load_items(db, c);
        return all;
    });
}

void set_campaign_status(store::database& db, const std::string& id, const std::string& status) {
    store::guarded(db, "updating campaign " + id, [&] {
        store::transaction t(db);
        std::string finished = status == "running" ? "" : store::now_utc();
        soci::indicator ind = null_if_empty(finished);
        db.session() << "UPDATE campaigns SET status = :s, finished_utc = :f WHERE id = :id",
            soci::use(status), soci::use(finished, ind), soci::use(id);
        t.commit();
    });
}

void start_item(store::database& db, const std::string& campaign, const campaign_item_row& item) {
    store::guarded(db, "starting item " + std::to_string(item.position) + " of campaign " + campaign,
                   [&] {
                       store::transaction t(db);
                       std::string status = "running";
                       std::string dirs = dirs_json(item.earlier_run_dirs);
                       int position = item.position;
                       db.session()
                           << "UPDATE campaign_items SET status = :s, run_dir = :d, "
                              "earlier_run_dirs = :e, started_utc = :t WHERE campaign_id = :c "
                              "AND position = :p",
                           soci::use(status), soci::use(item.run_dir), soci::use(dirs),
                           soci::use(item.started_utc), soci::use(campaign), soci::use(position);
                       t.commit();
                   });
}

void finish_item_in(store::database& db, const std::string& campaign, const campaign_item_row& item) {
    std::string status = "done";
    long long calibration = item.calibration_id.value_or(0);
    soci::indicator cal_ind = item.calibration_id ? soci::i_ok : soci::i_null;
    std::string reason = item.reason;
    soci::indicator reason_ind = null_if_empty(reason);
    int position = item.position;
    db.session() << "UPDATE campaign_items SET status = :s, verdict = :v, calibration_id = :cal, "
                    "reason = :r, finished_utc = :t WHERE campaign_id = :c AND position = :p",
        soci::use(status), soci::use(item.verdict), soci::use(calibration, cal_ind),
        soci::use(reason, reason_ind), soci::use(item.finished_utc), soci::use(campaign),
        soci::use(position);
}

void finish_item_alone(store::database& db, const std::string& campaign,
                       const campaign_item_row& item) {
    store::guarded(db, "finishing item " + std::to_string(item.position) + " of campaign " + campaign,
                   [&] {
                       store::transaction t(db);
                       finish_item_in(db, campaign, item);
                       t.commit();
                   });
}

}  // namespace triaxcal::lab
