#pragma once
/// Versioned schema migrations of the lab store (docs/lab-store.md). Version N's statements turn
/// a schema at N-1 into N; the versions applied are rows of schema_migrations. A store whose
/// schema is newer than the latest this program knows is refused, naming both versions.
#include <string>
#include <vector>

#include "store/database.hpp"

namespace triaxcal::store {

struct migration {
    int version = 0;
    std::string description;
};

/// Every migration this program knows, in order.
const std::vector<migration>& known_migrations();
int latest_schema_version();

/// The store's schema version: the highest applied migration, 0 for an empty store.
int schema_version(database& db);

struct schema_status {
    int version = 0;                 ///< the store's
    int latest = 0;                  ///< this program's
    std::vector<migration> pending;  ///< in order
};
schema_status status(database& db);

/// Applies every pending migration in one transaction (a concurrent migrate by another
/// process waits: a PostgreSQL advisory lock, SQLite's write lock). Returns those applied.
/// Throws store_error when the schema is newer than this program's. `up_to` (tests of an
/// upgrade) stops after that version; 0: every version.
std::vector<migration> migrate(database& db, int up_to = 0);

/// Throws store_error unless the store's schema is exactly this program's (an older one: "run
/// triaxcal db migrate"; a newer one: names both versions).
void require_current(database& db);

}  // namespace triaxcal::store
