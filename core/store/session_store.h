#pragma once
// A session database: one SQLite file per session (docs/data.md, "Session store").
//
// The owner (the GUI, `piezoctl run`) opens the file with SessionStore, which creates or
// migrates the schema, takes the file's lock (FILE.lock: one owner process at a time) and
// marks every run it finds still 'running' as 'interrupted' - its process died, because a
// live owner would hold the lock. Experiments then:
//
//   piezo::store::SessionStore store;
//   if (!store.open(path)) fail(store.lastError());      // one line naming the file
//   auto writer = store.createWriter();                  // bulk samples, any thread
//   const auto run = store.beginRun({"sweep", params, client.identity()});
//   writer->append(*run, samples);  store.logEvent({...});  // or writer->logEvent
//   store.setRunResult(*run, result);  store.addCalibration({...});
//   writer->flush();  store.finishRun(*run, RunStatus::Completed);
//
// A SessionStore is used by the thread that opened it (QtSql's rule); only SessionWriter
// is for other threads. Its own writes (runs, events, models...) commit immediately.
// Every method that can fail returns false / std::nullopt / -1 and leaves one line in
// lastError(): "FILE: what failed: why". The list readers (channels(), runs(), events()...)
// return an empty list for "none" too: they clear lastError() first, so a non-empty
// lastError() after one tells a read failure apart.
#include "store/records.h"
#include "store/session_writer.h"

#include <QJsonObject>
#include <QLockFile>
#include <QSqlQuery>
#include <QString>
#include <QVariant>

#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace piezo::store {

// How SessionStore::open treats the file.
struct StoreOpenOptions {
    // Create the file (and its folder) when missing; otherwise a missing file is an error.
    bool create = true;
    // When another live process owns the file, open it anyway as a reader (piezoctl runs
    // and export during a run): no migration, no recovery, isOwner() false, writes refused.
    bool allowShared = false;
};

// Per-channel sample count of one run.
struct ChannelSampleCount {
    int channel = 1;
    qint64 samples = 0;
};

// The owner's connection to a session file and the typed API over its tables.
class SessionStore {
public:
    SessionStore();
    ~SessionStore();  // close()
    SessionStore(const SessionStore&) = delete;
    SessionStore& operator=(const SessionStore&) = delete;

    // QStandardPaths::AppDataLocation/sessions/session-YYYYMMDD-HHMMSS.sqlite (nothing is
    // created until open()).
    static QString defaultPath();

    bool open(const QString& path, const StoreOpenOptions& options = {});
    // Runs stay as they are: a 'running' run left by close() without finishRun() is found
    // interrupted by the next open, as after a crash.
    void close();
    bool isOpen() const { return open_; }
    bool isOwner() const { return owner_; }
    const QString& path() const { return path_; }
    int schemaVersion() const { return schemaVersion_; }
    // Runs that this open() found 'running' and marked 'interrupted'.
    const std::vector<qint64>& recoveredRuns() const { return recovered_; }
    const QString& lastError() const { return lastError_; }

    // A writer on this file, started (nullptr and lastError() when it cannot start).
    // Stop or destroy it before close(): the lock must not be given up while it writes.
    std::unique_ptr<SessionWriter> createWriter(const SessionWriterOptions& options = {});

    // --- channels and calibration
    bool setChannel(const ChannelInfo& channel);  // insert or replace; sets updatedAt
    std::vector<ChannelInfo> channels();
    std::optional<ChannelInfo> channel(int channel);
    std::optional<qint64> addCalibration(const CalibrationRecord& calibration);
    std::vector<CalibrationRecord> calibrations(int channel = 0);  // 0: all; oldest first
    std::optional<CalibrationRecord> latestCalibration(int channel, const QString& kind);

    // --- runs
    std::optional<qint64> beginRun(const NewRun& run);
    // Running -> Completed, Cancelled or Failed; sets ended_at. Anything else is refused.
    bool finishRun(qint64 id, RunStatus status, const QString& message = {});
    bool setRunResult(qint64 id, const QJsonObject& result);
    // Interrupted -> Running again, so new samples append to it; counts the resumption.
    bool resumeRun(qint64 id);
    std::optional<RunInfo> run(qint64 id);  // nullopt with lastError() for an unknown id
    std::vector<RunInfo> runs();            // oldest first

    // --- samples: bulk data should go through a SessionWriter; this is for imports, tests
    // and small runs (one transaction, synchronous).
    bool appendSamples(qint64 runId, const std::vector<SampleRecord>& samples);
    qint64 sampleCount(qint64 runId, int channel = 0);  // 0: all channels; -1 on error
    std::vector<ChannelSampleCount> sampleCounts(qint64 runId);
    // Calls `visit` for each sample of the run (channel 0: all) in insertion order, without
    // loading them all; `visit` returns false to stop. False on a database error.
    bool forEachSample(qint64 runId, int channel,
                       const std::function<bool(const SampleRecord&)>& visit);
    std::vector<SampleRecord> samples(qint64 runId, int channel = 0);

    // --- models, PID trials, output events
    std::optional<qint64> addModel(const ModelRecord& model);
    std::vector<ModelRecord> models(std::optional<qint64> runId = std::nullopt);
    std::optional<qint64> addPidTrial(const PidTrialRecord& trial);
    std::vector<PidTrialRecord> pidTrials(std::optional<qint64> runId = std::nullopt);
    // --- named positions of the manipulators
    /// Stores a position under its (manipulator, name), replacing one of the same name;
    /// the id of the row. Refuses a manipulator outside 1..4, an empty name, a coordinate
    /// that is not finite.
    std::optional<qint64> savePosition(const PositionRecord& position);
    /// The manipulator's positions (0: all), by manipulator, then in the order first saved.
    std::vector<PositionRecord> positions(int manipulator = 0);
    /// Renames a position; refused (and nothing changes) when the manipulator already has
    /// a position of that name.
    bool renamePosition(qint64 id, const QString& name);
    bool deletePosition(qint64 id);

    std::optional<qint64> logEvent(const EventRecord& event);
    std::vector<EventRecord> events(std::optional<qint64> runId = std::nullopt);

private:
    bool fail(const QString& what, const QString& why);
    // A query on this store's connection.
    QSqlQuery query() const;
    // Prepares `sql` with `binds` bound in order and runs it into q; false and lastError()
    // "what: driver message" when it fails.
    bool execute(QSqlQuery& q, const QString& sql, const QVariantList& binds, const QString& what);
    // Runs an INSERT: the new row's id, or nullopt and lastError() "what: driver message".
    std::optional<qint64> insert(const QString& sql, const QVariantList& binds,
                                 const QString& what);
    // The INSERT of a row that may belong to a run: refused (nullopt, lastError() "what: why")
    // when the store is not writable or runId names no run.
    std::optional<qint64> insertOfRun(const char* what, std::optional<qint64> runId,
                                      const QString& sql, const QVariantList& binds);
    // A list reader: clears lastError(), then the rows of `select` (with `binds`) read by
    // `row`; empty with lastError() "notOpen: the session is not open" or "what: driver
    // message" when it cannot read.
    template <typename Row>
    std::vector<Row> selectRows(const QString& notOpen, const QString& what, const QString& select,
                                const QVariantList& binds,
                                const std::function<Row(const QSqlQuery&)>& row);
    // Rows of one table, all of them or those of one run, read by `row`.
    template <typename Row>
    std::vector<Row> selectByRun(const char* what, const QString& select,
                                 std::optional<qint64> runId,
                                 const std::function<Row(const QSqlQuery&)>& row);
    bool requireOpen(const QString& what);  // false and "what: the session is not open"
    bool requireWritable(const char* what);
    bool prepareSchema();  // version check, migration, recovery on the new connection
    bool recoverInterruptedRuns();
    QString connectionName_;
    QString path_;
    std::unique_ptr<QLockFile> lock_;
    bool open_ = false;
    bool owner_ = false;
    int schemaVersion_ = 0;
    std::vector<qint64> recovered_;
    QString lastError_;
};

}  // namespace piezo::store
