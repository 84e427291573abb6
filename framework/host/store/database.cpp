#include "store/database.hpp"

#include <libpq-fe.h>
#include <soci/postgresql/soci-postgresql.h>
#include <soci/soci.h>
#include <soci/sqlite3/soci-sqlite3.h>

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <system_error>

#include "store/migrations.hpp"

namespace triaxcal::store {

namespace fs = std::filesystem;

store_error::~store_error() = default;

const char* to_string(engine e) { return e == engine::sqlite ? "SQLite" : "PostgreSQL"; }

namespace {

bool is_url(const std::string& s) {
    return s.rfind("postgresql://", 0) == 0 || s.rfind("postgres://", 0) == 0;
}

/// Seconds a SQLite writer waits for another's lock before giving up.
constexpr int sqlite_busy_timeout_s = 60;

std::string sqlite_connect_string(const fs::path& file) {
    // SOCI's sqlite3 backend reads "name=value" pairs separated by spaces; a value in double
    // quotes may hold spaces. A path with a double quote cannot be written that way.
    const std::string p = file.string();
    if (p.find('"') != std::string::npos)
        throw store_error("SQLite store " + p + ": a path with a double quote is not supported");
    return "db=\"" + p + "\" timeout=" + std::to_string(sqlite_busy_timeout_s);
}

/// The URL as libpq keyword=value pairs. SOCI 4.0's postgresql backend rewrites the connection
/// string it is given and mangles a URL (postgresql://u@h/db reaches the server as database
/// "u@h/db="-like garbage), so libpq itself parses the URL (PQconninfoParse) and the pairs are
/// passed on, each value single-quoted with \ and ' escaped.
std::string postgresql_connect_string(const std::string& url) {
    char* message = nullptr;
    PQconninfoOption* options = PQconninfoParse(url.c_str(), &message);
    if (!options) {
        const std::string why = message ? message : "not a valid connection URL";
        if (message) PQfreemem(message);
        throw store_error("PostgreSQL store " + printable_locator(url) + ": " + why);
    }
    std::string out;
    for (PQconninfoOption* o = options; o->keyword; ++o) {
        if (!o->val) continue;
        std::string value;
        for (const char* c = o->val; *c; ++c) {
            if (*c == '\\' || *c == '\'') value += '\\';
            value += *c;
        }
        out += std::string(out.empty() ? "" : " ") + o->keyword + "='" + value + "'";
    }
    PQconninfoFree(options);
    return out;
}

}  // namespace

std::string default_locator() {
    if (const char* env = std::getenv("TRIAXCAL_DB"); env && *env) return env;
    fs::path base;
    if (const char* xdg = std::getenv("XDG_DATA_HOME"); xdg && *xdg && fs::path(xdg).is_absolute())
        base = xdg;
    else if (const char* home = std::getenv("HOME"); home && *home)
        base = fs::path(home) / ".local" / "share";
    else
        throw store_error("no store given (--db), and neither TRIAXCAL_DB nor HOME is set");
    return (base / "triaxcal" / "lab.db").string();
}

std::string resolve_locator(const std::string& given) {
    return given.empty() ? default_locator() : given;
}

std::string printable_locator(const std::string& locator) {
    if (!is_url(locator)) return locator;
    const auto scheme_end = locator.find("://") + 3;
    const auto at = locator.find('@', scheme_end);
    const auto slash = locator.find('/', scheme_end);
    if (at == std::string::npos || (slash != std::string::npos && slash < at)) return locator;
    const auto colon = locator.find(':', scheme_end);
    if (colon == std::string::npos || colon > at) return locator;
    return locator.substr(0, colon + 1) + "***" + locator.substr(at);
}

void rethrow_as_store_error(const database& db, const std::string& what) {
    const std::string where = std::string(to_string(db.kind())) + " store " +
                              printable_locator(db.locator()) + ": " + what + ": ";
    try {
        throw;
    } catch (const soci::soci_error& e) {
        throw store_error(where + e.get_error_message());
    } catch (const std::exception& e) {
        throw store_error(where + e.what());
    }
}

database::database(engine e, std::string locator, std::unique_ptr<soci::session> s)
    : engine_(e), locator_(std::move(locator)), session_(std::move(s)) {}

database::~database() = default;

std::unique_ptr<database> database::open(const std::string& given, schema_check check,
                                         creation create) {
    const std::string locator = resolve_locator(given);
    std::unique_ptr<database> db;
    if (is_url(locator)) {
        std::unique_ptr<soci::session> s;
        try {
            s = std::make_unique<soci::session>(soci::postgresql, postgresql_connect_string(locator));
        } catch (const soci::soci_error& e) {
            throw store_error("PostgreSQL store " + printable_locator(locator) +
                              ": cannot connect: " + e.get_error_message());
        }
        db.reset(new database(engine::postgresql, locator, std::move(s)));
        guarded(*db, "setting up the session", [&] {
            // Messages of the server (NOTICE) stay out of the program's output.
            db->session() << "SET client_min_messages TO WARNING";
        });
    } else {
        const fs::path file(locator);
        std::error_code ec;
        if (create == creation::refused && !fs::exists(file, ec))
            throw store_error("SQLite store " + locator +
                              ": does not exist (nothing has been recorded there yet; `triaxcal "
                              "asset add`, `asset import` or `db migrate` creates it)");
        if (given.empty() && !fs::exists(file, ec))
            fs::create_directories(file.parent_path(), ec);  // the default location, first use
        const fs::path parent = file.has_parent_path() ? file.parent_path() : fs::path(".");
        if (!fs::is_directory(parent, ec))
            throw store_error("SQLite store " + locator + ": directory " + parent.string() +
                              " does not exist");
        if (fs::exists(file, ec) && !fs::is_regular_file(file, ec))
            throw store_error("SQLite store " + locator + ": not a regular file");
        std::unique_ptr<soci::session> s;
        try {
            s = std::make_unique<soci::session>(soci::sqlite3, sqlite_connect_string(file));
        } catch (const soci::soci_error& e) {
            throw store_error("SQLite store " + locator + ": cannot open: " + e.get_error_message());
        }
        db.reset(new database(engine::sqlite, locator, std::move(s)));
        guarded(*db, "not a usable SQLite database", [&] {
            // Reading the schema is where SQLite finds a file that is not a database.
            int tables = 0;
            db->session() << "SELECT count(*) FROM sqlite_master", soci::into(tables);
            db->session() << "PRAGMA foreign_keys = ON";
            // Reads through a memory map (up to 1 GiB of the file) instead of a read() per
            // page: `due` over 10^5 assets visits a few random pages per asset due
            // (docs/performance.md).
            db->session() << "PRAGMA mmap_size = 1073741824";
        });
    }
    if (create == creation::refused && check == schema_check::current && schema_version(*db) == 0)
        throw store_error(std::string(to_string(db->kind())) + " store " +
                          printable_locator(locator) +
                          ": holds no triaxcal schema yet (nothing has been recorded there; "
                          "`triaxcal db migrate` creates it)");
    if (check == schema_check::current) {
        if (schema_version(*db) == 0) migrate(*db);
        require_current(*db);
    } else if (schema_version(*db) > latest_schema_version()) {
        require_current(*db);  // refuses, naming both versions
    }
    return db;
}

transaction::transaction(database& db) : db_(db) {
    guarded(db_, "beginning a transaction", [&] {
        db_.session() << (db_.kind() == engine::sqlite ? "BEGIN IMMEDIATE" : "BEGIN");
    });
}

transaction::~transaction() {
    if (!open_) return;
    try {
        db_.session() << "ROLLBACK";
    } catch (...) {
        // The connection is gone: the server (or SQLite's journal) rolls the transaction back.
    }
}

void transaction::commit() {
    guarded(db_, "committing", [&] { db_.session() << "COMMIT"; });
    open_ = false;
}

std::string column_text(const soci::row& r, std::size_t i, const std::string& fallback) {
    if (r.get_indicator(i) == soci::i_null) return fallback;
    switch (r.get_properties(i).get_data_type()) {
        case soci::dt_string: return r.get<std::string>(i);
        case soci::dt_integer: return std::to_string(r.get<int>(i));
        case soci::dt_long_long: return std::to_string(r.get<long long>(i));
        case soci::dt_unsigned_long_long: return std::to_string(r.get<unsigned long long>(i));
        case soci::dt_double: return std::to_string(r.get<double>(i));
        default: return fallback;
    }
}

long long column_integer(const soci::row& r, std::size_t i, long long fallback) {
    if (r.get_indicator(i) == soci::i_null) return fallback;
    switch (r.get_properties(i).get_data_type()) {
        case soci::dt_integer: return r.get<int>(i);
        case soci::dt_long_long: return r.get<long long>(i);
        case soci::dt_unsigned_long_long: return static_cast<long long>(r.get<unsigned long long>(i));
        case soci::dt_double: return static_cast<long long>(r.get<double>(i));
        case soci::dt_string: return std::stoll(r.get<std::string>(i));
        default: return fallback;
    }
}

std::optional<double> column_real(const soci::row& r, std::size_t i) {
    if (r.get_indicator(i) == soci::i_null) return std::nullopt;
    switch (r.get_properties(i).get_data_type()) {
        case soci::dt_double: return r.get<double>(i);
        case soci::dt_integer: return r.get<int>(i);
        case soci::dt_long_long: return static_cast<double>(r.get<long long>(i));
        case soci::dt_string: return std::stod(r.get<std::string>(i));
        default: return std::nullopt;
    }
}

std::string now_utc() {
    const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buf;
}

}  // namespace triaxcal::store
