#include "store/session_writer.h"

#include "store/schema.h"
#include "store/store_sql.h"

#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>

#include <algorithm>
#include <atomic>
#include <future>
#include <unordered_map>

namespace piezo::store {

namespace {

QString nextConnectionName() {
    static std::atomic<int> counter{0};
    return QStringLiteral("piezo-store-writer-%1").arg(++counter);
}

double msBetween(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}

}  // namespace

// The writer thread's prepared statements; they live and die on that thread.
struct SessionWriterStatements {
    QSqlQuery insertSample;
    QSqlQuery insertEvent;
    QSqlQuery touchRun;
    QSqlQuery findRun;
};

SessionWriter::SessionWriter(QString path, SessionWriterOptions options)
    : path_(std::move(path)), options_(options), connectionName_(nextConnectionName()) {}

SessionWriter::~SessionWriter() {
    stop();
}

bool SessionWriter::start(QString* error) {
    if (thread_.joinable()) {
        if (error)
            *error = path_ + QStringLiteral(": the writer is already started");
        return false;
    }
    std::promise<QString> opened;
    std::future<QString> outcome = opened.get_future();
    {
        std::lock_guard lock(mutex_);
        stopRequested_ = false;
    }
    thread_ = std::thread([this, &opened] {
        QString err;
        bool ok = openConnection(path_, connectionName_, false, &err);
        if (ok) {
            QSqlDatabase db = QSqlDatabase::database(connectionName_, false);
            const int version = schemaVersionOf(db, &err);
            if (version >= 0 && version != currentSchemaVersion()) {
                err = QStringLiteral(
                          "schema version %1, the writer needs %2 (open the file "
                          "with SessionStore first)")
                          .arg(version)
                          .arg(currentSchemaVersion());
            }
            ok = version == currentSchemaVersion();
            // Checkpoints are the checkpoint thread's job, never a commit's.
            if (ok)
                ok = execSql(db, QStringLiteral("PRAGMA wal_autocheckpoint = 0"),
                             "cannot turn off automatic checkpoints", &err);
            if (!ok) {
                db.close();
                db = QSqlDatabase();
                QSqlDatabase::removeDatabase(connectionName_);
            }
        }
        if (!ok) {
            opened.set_value(path_ + QStringLiteral(": ") + err);
            return;
        }
        {
            std::lock_guard lock(mutex_);
            running_ = true;
        }
        opened.set_value({});
        threadMain();
    });
    QString err = outcome.get();
    if (!err.isEmpty()) {
        thread_.join();
        if (error)
            *error = err;
        setError(err);
        return false;
    }
    std::promise<QString> checkpointerOpened;
    std::future<QString> checkpointerOutcome = checkpointerOpened.get_future();
    checkpointThread_ = std::thread([this, &checkpointerOpened] {
        const QString name = connectionName_ + QStringLiteral("-checkpoint");
        QString why;
        if (!openConnection(path_, name, false, &why)) {
            checkpointerOpened.set_value(path_ + QStringLiteral(": ") + why);
            return;
        }
        checkpointerOpened.set_value({});
        checkpointMain();
        QSqlDatabase::database(name, false).close();
        QSqlDatabase::removeDatabase(name);
    });
    err = checkpointerOutcome.get();
    if (!err.isEmpty()) {
        // Without it the WAL would grow for as long as the writer runs.
        checkpointThread_.join();
        stop();
        if (error)
            *error = err;
        setError(err);
        return false;
    }
    return true;
}

bool SessionWriter::isRunning() const {
    std::lock_guard lock(mutex_);
    return running_;
}

bool SessionWriter::append(qint64 runId, const SampleRecord& sample) {
    const auto now = std::chrono::steady_clock::now();
    std::lock_guard lock(mutex_);
    if (!running_ || stopRequested_ || queue_.size() + retained_ >= options_.maxPending) {
        ++stats_.dropped;
        return false;
    }
    queue_.push_back({runId, sample, now});
    ++appendSeq_;
    ++stats_.appended;
    return true;
}

std::size_t SessionWriter::append(qint64 runId, const std::vector<SampleRecord>& samples) {
    const auto now = std::chrono::steady_clock::now();
    std::lock_guard lock(mutex_);
    std::size_t room = 0;
    if (running_ && !stopRequested_ && queue_.size() + retained_ < options_.maxPending)
        room = options_.maxPending - queue_.size() - retained_;
    const std::size_t accepted = std::min(room, samples.size());
    for (std::size_t i = 0; i < accepted; ++i)
        queue_.push_back({runId, samples[i], now});
    appendSeq_ += accepted;
    stats_.appended += accepted;
    stats_.dropped += samples.size() - accepted;
    return accepted;
}

bool SessionWriter::logEvent(const EventRecord& event) {
    const auto now = std::chrono::steady_clock::now();
    EventRecord e = event;
    if (!e.at.isValid())
        e.at = QDateTime::currentDateTimeUtc();
    std::lock_guard lock(mutex_);
    if (!running_ || stopRequested_)
        return false;
    eventQueue_.push_back({std::move(e), now});
    ++appendSeq_;
    return true;
}

bool SessionWriter::flush(std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    const std::uint64_t target = appendSeq_;
    const std::uint64_t failuresBefore = failureCount_;
    if (committedSeq_ >= target)
        return true;
    if (!running_)
        return false;
    flushRequested_ = true;
    wake_.notify_all();
    committed_.wait_for(lock, timeout, [&] {
        return committedSeq_ >= target || failureCount_ != failuresBefore || !running_;
    });
    return committedSeq_ >= target;
}

void SessionWriter::stop() {
    {
        std::lock_guard lock(mutex_);
        stopRequested_ = true;
    }
    wake_.notify_all();
    checkpointWake_.notify_all();
    if (thread_.joinable())
        thread_.join();
    if (checkpointThread_.joinable())
        checkpointThread_.join();
}

SessionWriterStats SessionWriter::stats() const {
    std::lock_guard lock(mutex_);
    return stats_;
}

QString SessionWriter::lastError() const {
    std::lock_guard lock(mutex_);
    return lastError_;
}

void SessionWriter::setError(const QString& error) {
    std::lock_guard lock(mutex_);
    lastError_ = error;
}

void SessionWriter::threadMain() {
    {
        QSqlDatabase db = QSqlDatabase::database(connectionName_, false);
        SessionWriterStatements st{QSqlQuery(db), QSqlQuery(db), QSqlQuery(db), QSqlQuery(db)};
        st.insertSample.prepare(QLatin1String(sql::kInsertSample));
        st.insertEvent.prepare(QLatin1String(sql::kInsertEvent));
        st.touchRun.prepare(QStringLiteral("UPDATE runs SET last_write_at = ? WHERE id = ?"));
        st.findRun.prepare(QStringLiteral("SELECT 1 FROM runs WHERE id = ?"));
        statements_ = &st;

        std::vector<QueuedSample> batch;
        std::vector<QueuedEvent> events;
        auto next = std::chrono::steady_clock::now() + options_.commitInterval;
        bool stopping = false;
        while (!stopping) {
            {
                std::unique_lock lock(mutex_);
                wake_.wait_until(lock, next, [&] { return stopRequested_ || flushRequested_; });
                stopping = stopRequested_;
                flushRequested_ = false;
                // What failed last time stays first: the database receives samples in the
                // order they were appended.
                batch.insert(batch.end(), std::make_move_iterator(queue_.begin()),
                             std::make_move_iterator(queue_.end()));
                queue_.clear();
                events.insert(events.end(), std::make_move_iterator(eventQueue_.begin()),
                              std::make_move_iterator(eventQueue_.end()));
                eventQueue_.clear();
                retained_ = batch.size();
            }
            // The next deadline counts from this wake-up, not from the end of the commit:
            // a slow commit shortens the wait instead of stretching the loss window.
            next = std::chrono::steady_clock::now() + options_.commitInterval;
            if (!batch.empty() || !events.empty()) {
                const bool ok = commitBatch(batch, events);
                if (!ok && stopping) {
                    // One more attempt for the last batch, then it is counted as lost.
                    if (!commitBatch(batch, events)) {
                        std::lock_guard lock(mutex_);
                        stats_.dropped += batch.size();
                    }
                }
            }
            committed_.notify_all();
        }
        statements_ = nullptr;
    }
    {
        QSqlDatabase db = QSqlDatabase::database(connectionName_, false);
        db.close();
    }
    QSqlDatabase::removeDatabase(connectionName_);
    {
        std::lock_guard lock(mutex_);
        running_ = false;
        retained_ = 0;
    }
    committed_.notify_all();
}

void SessionWriter::checkpointMain() {
    QSqlDatabase db =
        QSqlDatabase::database(connectionName_ + QStringLiteral("-checkpoint"), false);
    for (;;) {
        {
            std::unique_lock lock(mutex_);
            checkpointWake_.wait_for(lock, options_.checkpointInterval,
                                     [&] { return stopRequested_; });
            if (stopRequested_)
                break;
        }
        // PASSIVE copies what it can without taking the write lock: commits go on meanwhile.
        const auto began = std::chrono::steady_clock::now();
        QSqlQuery q(db);
        const bool ok = q.exec(QStringLiteral("PRAGMA wal_checkpoint(PASSIVE)"));
        const double ms = msBetween(began, std::chrono::steady_clock::now());
        std::lock_guard lock(mutex_);
        if (ok) {
            ++stats_.checkpoints;
            stats_.maxCheckpointMs = std::max(stats_.maxCheckpointMs, ms);
        } else {
            lastError_ = path_ + QStringLiteral(": checkpoint failed: ") + q.lastError().text();
        }
    }
}

bool SessionWriter::commitBatch(std::vector<QueuedSample>& samples,
                                std::vector<QueuedEvent>& events) {
    SessionWriterStatements& st = *statements_;
    QSqlDatabase db = QSqlDatabase::database(connectionName_, false);
    const auto began = std::chrono::steady_clock::now();

    auto fail = [&](const QString& what, const QString& why) {
        QString ignored;
        execSql(db, QStringLiteral("ROLLBACK"), "rollback", &ignored);
        std::lock_guard lock(mutex_);
        ++stats_.failedCommits;
        ++failureCount_;
        lastError_ = QStringLiteral("%1: %2: %3").arg(path_, what, why);
        return false;
    };

    // Which run ids exist: one query per id not seen before.
    std::unordered_map<qint64, bool> exists;
    auto known = [&](qint64 id) {
        if (knownRuns_.count(id))
            return true;
        const auto it = exists.find(id);
        if (it != exists.end())
            return it->second;
        st.findRun.addBindValue(id);
        const bool found = st.findRun.exec() && st.findRun.next();
        st.findRun.finish();
        if (found)
            knownRuns_.insert(id);
        exists[id] = found;
        return found;
    };

    QString err;
    if (!execSql(db, QStringLiteral("BEGIN IMMEDIATE"), "cannot start a transaction", &err))
        return fail(QStringLiteral("commit"), err);

    std::uint64_t written = 0, rejected = 0;
    std::vector<qint64> touched;
    auto oldest = began;
    for (const QueuedSample& q : samples) {
        oldest = std::min(oldest, q.queuedAt);
        if (!known(q.runId)) {
            ++rejected;
            continue;
        }
        sql::bindSample(st.insertSample, q.runId, q.sample);
        if (!st.insertSample.exec())
            return fail(QStringLiteral("inserting samples"), st.insertSample.lastError().text());
        ++written;
        if (std::find(touched.begin(), touched.end(), q.runId) == touched.end())
            touched.push_back(q.runId);
    }
    for (const QueuedEvent& q : events) {
        oldest = std::min(oldest, q.queuedAt);
        EventRecord e = q.event;
        // An output change is never thrown away; a wrong run id is kept as a note.
        if (e.runId && !known(*e.runId)) {
            e.detail.insert(QStringLiteral("unknown_run_id"), *e.runId);
            e.runId.reset();
        }
        sql::bindEvent(st.insertEvent, e);
        if (!st.insertEvent.exec())
            return fail(QStringLiteral("inserting events"), st.insertEvent.lastError().text());
    }
    const QString now = sql::timeText(QDateTime::currentDateTimeUtc());
    for (qint64 id : touched) {
        st.touchRun.addBindValue(now);
        st.touchRun.addBindValue(id);
        if (!st.touchRun.exec())
            return fail(QStringLiteral("updating runs"), st.touchRun.lastError().text());
    }
    if (!execSql(db, QStringLiteral("COMMIT"), "cannot commit", &err))
        return fail(QStringLiteral("commit"), err);

    const auto ended = std::chrono::steady_clock::now();
    std::lock_guard lock(mutex_);
    committedSeq_ += samples.size() + events.size();
    stats_.committed += written;
    stats_.rejected += rejected;
    stats_.eventsCommitted += events.size();
    ++stats_.commits;
    stats_.lastCommitMs = msBetween(began, ended);
    stats_.maxCommitMs = std::max(stats_.maxCommitMs, stats_.lastCommitMs);
    stats_.maxLatencyMs = std::max(stats_.maxLatencyMs, msBetween(oldest, ended));
    if (rejected > 0) {
        QStringList ids;
        for (const auto& [id, found] : exists)
            if (!found)
                ids << QString::number(id);
        lastError_ = QStringLiteral("%1: %2 samples rejected: no run %3 in the database")
                         .arg(path_)
                         .arg(rejected)
                         .arg(ids.join(QStringLiteral(", ")));
    }
    samples.clear();
    events.clear();
    retained_ = 0;
    return true;
}

}  // namespace piezo::store
