#pragma once
/// The lab store (docs/lab-store.md): one schema on SQLite (a file, the default) or PostgreSQL
/// (a server shared by several benches), reached through SOCI with one code path. Every value
/// goes into SQL as a bound parameter; every change of more than one row runs in a transaction.
/// SOCI's headers stay in the .cpp files: this header only names soci::session.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "triaxcal/error.hpp"

namespace soci {
class session;
class row;
}  // namespace soci

namespace triaxcal::store {

enum class engine { sqlite, postgresql };
const char* to_string(engine e);

/// The store could not be opened, read or written; the message names the database (a
/// PostgreSQL URL with its password masked) and what the engine said.
class store_error : public error {
public:
    using error::error;
    ~store_error() override;
};

/// Where the store is: `--db`, else $TRIAXCAL_DB, else $XDG_DATA_HOME/triaxcal/lab.db (or
/// ~/.local/share/triaxcal/lab.db). A locator starting with postgresql:// or postgres:// is a
/// PostgreSQL connection URL (libpq syntax); anything else is a SQLite file path.
std::string default_locator();
std::string resolve_locator(const std::string& given);
/// `locator` with the password of a URL replaced by "***", for messages.
std::string printable_locator(const std::string& locator);

/// How open() treats the schema it finds.
enum class schema_check {
    current,  ///< a new, empty store is migrated; an older or newer schema is refused
    none,     ///< no check (`db migrate`, `db status`)
};

/// Whether open() may create the store: a command that only reads (asset list, history, due,
/// db status) leaves a store that does not exist — or a PostgreSQL database with no triaxcal
/// schema — as it is and says so instead.
enum class creation { allowed, refused };

class database {
public:
    /// Opens the store at `locator` (see resolve_locator). A SQLite file that is not a SQLite
    /// database, a PostgreSQL server that cannot be reached, a schema newer than this program
    /// (and, with schema_check::current, an older one) are each a store_error; nothing is written.
    /// With creation::refused, a SQLite file that does not exist (and, with schema_check::current,
    /// a store with no schema) is a store_error too, and nothing is created.
    static std::unique_ptr<database> open(const std::string& locator,
                                          schema_check check = schema_check::current,
                                          creation create = creation::allowed);
    ~database();
    database(const database&) = delete;
    database& operator=(const database&) = delete;

    engine kind() const { return engine_; }
    const std::string& locator() const { return locator_; }
    soci::session& session() { return *session_; }

private:
    database(engine e, std::string locator, std::unique_ptr<soci::session> s);
    engine engine_;
    std::string locator_;
    std::unique_ptr<soci::session> session_;
};

/// A transaction on `db`, rolled back unless commit() is called. On SQLite it takes the write
/// lock at once (BEGIN IMMEDIATE), so two writers queue on the busy timeout instead of failing.
class transaction {
public:
    explicit transaction(database& db);
    ~transaction();
    transaction(const transaction&) = delete;
    transaction& operator=(const transaction&) = delete;
    void commit();

private:
    database& db_;
    bool open_ = true;
};

/// Runs `body` and turns SOCI's errors into store_error naming the database and `what`.
template <class F>
auto guarded(database& db, const std::string& what, F&& body) -> decltype(body());
[[noreturn]] void rethrow_as_store_error(const database& db, const std::string& what);

template <class F>
auto guarded(database& db, const std::string& what, F&& body) -> decltype(body()) {
    try {
        return body();
    } catch (const error&) {
        throw;
    } catch (...) {
        rethrow_as_store_error(db, what);
    }
}

/// Engine-neutral column readers: SQLite and PostgreSQL give integers and reals in different
/// C++ types (int, long long, double); these accept any of them. Null gives the fallback.
std::string column_text(const soci::row& r, std::size_t i, const std::string& fallback = "");
long long column_integer(const soci::row& r, std::size_t i, long long fallback = 0);
std::optional<double> column_real(const soci::row& r, std::size_t i);

/// The current UTC time, ISO 8601 with seconds ("2026-12-20T06:10:00Z").
std::string now_utc();

}  // namespace triaxcal::store
