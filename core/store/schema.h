#pragma once
// The session database's schema as an ordered list of migrations, and the connection
// settings every connection to a session file uses. SessionStore applies the migrations;
// they are public so tests can build a file of an older version and check it upgrades.
//
// Rule for maintainers: a released migration is never edited. A schema change is a new
// entry at the end of migrations() with the next version number.
#include <QSqlDatabase>
#include <QString>

#include <vector>

namespace piezo::store {

// One step of the schema: its statements run in one transaction, then a row
// (version, applied_at, description) is added to schema_version.
struct Migration {
    int version;
    const char* description;
    std::vector<const char*> statements;
};

const std::vector<Migration>& migrations();
// The version this build writes: the last migration's.
int currentSchemaVersion();

// The schema version of an open database: 0 for an empty file (no tables at all), -1 with
// *error for a file that is not a session database (foreign tables, not SQLite).
int schemaVersionOf(QSqlDatabase& db, QString* error);
// Applies the migrations after the file's version up to `targetVersion`, each in its own
// transaction, so a failure leaves the file at the last complete version.
bool migrate(QSqlDatabase& db, int targetVersion, QString* error);

// Adds and opens a QSQLITE connection named `connectionName` in the calling thread (QtSql
// connections must be used only by the thread that opened them), with the settings that
// the crash-safety guarantee relies on: WAL journal, synchronous=NORMAL (a commit is in
// the WAL, in the OS's hands, when COMMIT returns: it survives kill -9, not power loss),
// a 5 s busy timeout (the writer thread and the owner commit to the same file).
// On failure the connection is removed again and *error says why.
bool openConnection(const QString& path, const QString& connectionName, bool readOnly,
                    QString* error);
// Runs one statement; on failure *error = "what: driver message".
bool execSql(QSqlDatabase& db, const QString& sql, const char* what, QString* error);

}  // namespace piezo::store
