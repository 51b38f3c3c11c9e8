// The session file itself: schema creation and migration, WAL, refusing files that are not
// ours or are too new, and the one-owner lock.
#include "store/schema.h"
#include "store/session_store.h"
#include "store_test_util.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace piezo::store;
using piezo::store::test::str;

namespace {

// A raw connection for inspecting or preparing a file behind the store's back.
class RawDb {
public:
    explicit RawDb(const QString& path) : name_(QStringLiteral("raw-%1").arg(++counter_)) {
        QString err;
        ok_ = openConnection(path, name_, false, &err);
        EXPECT_TRUE(ok_) << str(err);
    }
    ~RawDb() {
        if (ok_) {
            db().close();
            QSqlDatabase::removeDatabase(name_);
        }
    }
    QSqlDatabase db() const { return QSqlDatabase::database(name_, false); }
    QVariant scalar(const QString& sql) const {
        QSqlQuery q(db());
        EXPECT_TRUE(q.exec(sql)) << str(sql) << ": " << str(q.lastError().text());
        return q.next() ? q.value(0) : QVariant();
    }
    void exec(const QString& sql) const {
        QSqlQuery q(db());
        EXPECT_TRUE(q.exec(sql)) << str(sql) << ": " << str(q.lastError().text());
    }

private:
    static inline int counter_ = 0;
    QString name_;
    bool ok_ = false;
};

TEST(StoreSchema, MigrationsAreNumberedInOrder) {
    int expected = 1;
    for (const Migration& m : migrations()) {
        EXPECT_EQ(m.version, expected++);
        EXPECT_FALSE(m.statements.empty());
    }
    EXPECT_EQ(currentSchemaVersion(), static_cast<int>(migrations().size()));
}

TEST(StoreSchema, NewFileGetsTheCurrentSchemaInWalMode) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("sub/session.sqlite"));
    {
        SessionStore store;
        ASSERT_TRUE(store.open(path)) << str(store.lastError());
        EXPECT_TRUE(store.isOwner());
        EXPECT_EQ(store.schemaVersion(), currentSchemaVersion());
        EXPECT_TRUE(store.recoveredRuns().empty());
    }
    EXPECT_TRUE(QFileInfo::exists(path));
    RawDb raw(path);
    EXPECT_EQ(raw.scalar(QStringLiteral("PRAGMA journal_mode")).toString(), QStringLiteral("wal"));
    EXPECT_EQ(raw.scalar(QStringLiteral("SELECT COUNT(*) FROM schema_version")).toInt(),
              currentSchemaVersion());
    for (const char* table :
         {"channels", "calibrations", "runs", "samples", "models", "pid_trials", "events"})
        EXPECT_EQ(raw.scalar(QStringLiteral("SELECT COUNT(*) FROM sqlite_master WHERE type = "
                                            "'table' AND name = '%1'")
                                 .arg(QLatin1String(table)))
                      .toInt(),
                  1)
            << table;
}

TEST(StoreSchema, Version1FileIsMigratedWithItsDataIntact) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("v1.sqlite"));
    {
        // A file as the first schema wrote it: a run left running, samples, a model, an event.
        RawDb raw(path);
        QSqlDatabase db = raw.db();
        QString err;
        ASSERT_TRUE(migrate(db, 1, &err)) << str(err);
        ASSERT_EQ(schemaVersionOf(db, &err), 1);
        raw.exec(QStringLiteral(
            "INSERT INTO runs (id, type, parameters_json, status, started_at, software_version, "
            "device_idn) VALUES (7, 'sweep', '{\"from\":0,\"to\":150}', 'running', "
            "'2024-05-01T10:00:00.000Z', '0.0.9', 'PIEZODESK,PC104-SIM,SIM0001,0.0.9')"));
        raw.exec(QStringLiteral(
            "INSERT INTO runs (id, type, status, started_at, ended_at, software_version) VALUES "
            "(8, 'init', 'completed', '2024-05-01T11:00:00.000Z', '2024-05-01T11:00:05.000Z', "
            "'0.0.9')"));
        for (int k = 0; k < 10; ++k)
            raw.exec(QStringLiteral("INSERT INTO samples (run_id, channel, t, volts, dac_code, "
                                    "counts, position_nm, mode) VALUES (7, 1, %1, %2, %3, %4, "
                                    "%5, 0)")
                         .arg(k * 0.01)
                         .arg(k * 2.5)
                         .arg(k * 1092)
                         .arg(2000 + k)
                         .arg((2000 + k) * 0.25));
        raw.exec(
            QStringLiteral("INSERT INTO models (run_id, channel, label, recommended, "
                           "model_json, created_at) VALUES (7, 1, '2p1z', 1, "
                           "'{\"poles\":2,\"zeros\":1}', '2024-05-01T10:01:00.000Z')"));
        raw.exec(
            QStringLiteral("INSERT INTO events (at, run_id, channel, who, what, value) "
                           "VALUES ('2024-05-01T10:00:00.500Z', 7, 1, 'operator', "
                           "'voltage', 2.5)"));
    }

    SessionStore store;
    ASSERT_TRUE(store.open(path)) << str(store.lastError());
    EXPECT_EQ(store.schemaVersion(), currentSchemaVersion());
    // The v1 'running' run had no live owner: recovered as interrupted, as after a crash.
    EXPECT_EQ(store.recoveredRuns(), std::vector<qint64>{7});
    const auto run = store.run(7);
    ASSERT_TRUE(run) << str(store.lastError());
    EXPECT_EQ(run->type, QStringLiteral("sweep"));
    EXPECT_EQ(run->status, RunStatus::Interrupted);
    EXPECT_EQ(run->parameters.value(QStringLiteral("to")).toDouble(), 150.0);
    EXPECT_EQ(run->deviceIdn, QStringLiteral("PIEZODESK,PC104-SIM,SIM0001,0.0.9"));
    EXPECT_EQ(run->softwareVersion, QStringLiteral("0.0.9"));
    EXPECT_EQ(run->resumeCount, 0);  // a v2 column, defaulted for old rows
    EXPECT_TRUE(run->result.isEmpty());
    // Without a last commit time (v1 had none) the run's end is taken as its start.
    EXPECT_EQ(run->endedAt, run->startedAt);
    EXPECT_EQ(store.run(8)->status, RunStatus::Completed);

    const auto samples = store.samples(7);
    ASSERT_EQ(samples.size(), 10u);
    EXPECT_DOUBLE_EQ(samples[9].t, 0.09);
    EXPECT_EQ(samples[9].counts, 2009);
    EXPECT_FALSE(samples[9].setpointNm);
    ASSERT_EQ(store.models(7).size(), 1u);
    EXPECT_EQ(store.models(7)[0].model.value(QStringLiteral("poles")).toInt(), 2);
    ASSERT_EQ(store.events(7).size(), 1u);
    EXPECT_EQ(store.events(7)[0].value, 2.5);

    // The v2 columns work on the migrated file.
    EXPECT_TRUE(store.setRunResult(8, QJsonObject{{QStringLiteral("zero_nm"), 500.25}}));
    EXPECT_EQ(store.run(8)->result.value(QStringLiteral("zero_nm")).toDouble(), 500.25);
    EXPECT_TRUE(store.resumeRun(7)) << str(store.lastError());
    EXPECT_EQ(store.run(7)->resumeCount, 1);
}

TEST(StoreSchema, NewerSchemaIsRefused) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("future.sqlite"));
    {
        RawDb raw(path);
        QSqlDatabase db = raw.db();
        QString err;
        ASSERT_TRUE(migrate(db, currentSchemaVersion(), &err)) << str(err);
        raw.exec(QStringLiteral("INSERT INTO schema_version VALUES (%1, '2030-01-01T00:00:00Z', "
                                "'from the future')")
                     .arg(currentSchemaVersion() + 1));
    }
    SessionStore store;
    EXPECT_FALSE(store.open(path));
    EXPECT_NE(store.lastError().indexOf(QStringLiteral("newer PiezoDesk")), -1)
        << str(store.lastError());
    EXPECT_TRUE(store.lastError().startsWith(path));
    EXPECT_FALSE(store.isOpen());
}

TEST(StoreSchema, FilesThatAreNotSessionsAreRefusedAndLeftAlone) {
    QTemporaryDir dir;
    const QString text = dir.filePath(QStringLiteral("notes.sqlite"));
    piezo::store::test::writeFile(text, "t,u,y\n0,1,2\n");
    SessionStore store;
    EXPECT_FALSE(store.open(text));
    EXPECT_NE(store.lastError().indexOf(QStringLiteral("not a session database")), -1)
        << str(store.lastError());
    EXPECT_EQ(piezo::store::test::readFile(text), QByteArray("t,u,y\n0,1,2\n"));

    const QString foreign = dir.filePath(QStringLiteral("other-app.sqlite"));
    {
        RawDb raw(foreign);
        raw.exec(QStringLiteral("CREATE TABLE contacts (name TEXT)"));
    }
    EXPECT_FALSE(store.open(foreign));
    EXPECT_NE(store.lastError().indexOf(QStringLiteral("schema_version")), -1)
        << str(store.lastError());
    RawDb check(foreign);
    EXPECT_EQ(check.scalar(QStringLiteral("SELECT COUNT(*) FROM sqlite_master")).toInt(), 1);
}

TEST(StoreSchema, MissingFileIsAnErrorWhenNotCreating) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("absent.sqlite"));
    SessionStore store;
    EXPECT_FALSE(store.open(path, {/*create=*/false, /*allowShared=*/true}));
    EXPECT_EQ(store.lastError(), path + QStringLiteral(": no such session database"));
    EXPECT_FALSE(QFileInfo::exists(path));
    EXPECT_FALSE(store.open(dir.path()));
    EXPECT_NE(store.lastError().indexOf(QStringLiteral("is a folder")), -1);
}

TEST(StoreSchema, OneOwnerAtATimeReadersSeeLiveRunsAsRunning) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("s.sqlite"));
    SessionStore owner;
    ASSERT_TRUE(owner.open(path)) << str(owner.lastError());
    const auto id = owner.beginRun({QStringLiteral("step"), {}, QStringLiteral("IDN")});
    ASSERT_TRUE(id);

    SessionStore second;
    EXPECT_FALSE(second.open(path));
    EXPECT_NE(second.lastError().indexOf(
                  QStringLiteral("in use by process %1").arg(QCoreApplication::applicationPid())),
              -1)
        << str(second.lastError());

    SessionStore reader;
    ASSERT_TRUE(reader.open(path, {false, true})) << str(reader.lastError());
    EXPECT_FALSE(reader.isOwner());
    EXPECT_TRUE(reader.recoveredRuns().empty());
    ASSERT_TRUE(reader.run(*id));
    EXPECT_EQ(reader.run(*id)->status, RunStatus::Running);  // not marked interrupted
    EXPECT_FALSE(reader.beginRun({QStringLiteral("init"), {}, {}}));
    EXPECT_NE(reader.lastError().indexOf(QStringLiteral("another process owns")), -1);
    EXPECT_EQ(reader.createWriter(), nullptr);

    // Once the owner is gone the file can be owned again, and the run is found interrupted.
    owner.close();
    reader.close();
    ASSERT_TRUE(second.open(path)) << str(second.lastError());
    EXPECT_EQ(second.recoveredRuns(), std::vector<qint64>{*id});
}

TEST(StoreSchema, DefaultPathIsASessionFileInTheAppDataLocation) {
    const QString path = SessionStore::defaultPath();
    const QString base = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    EXPECT_TRUE(path.startsWith(base + QStringLiteral("/sessions/session-"))) << str(path);
    EXPECT_TRUE(path.endsWith(QStringLiteral(".sqlite")));
    EXPECT_FALSE(QFileInfo::exists(path));  // computing it creates nothing
}

}  // namespace
