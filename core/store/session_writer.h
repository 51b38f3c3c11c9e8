#pragma once
// The crash-safe path for bulk data: samples (and output events) are appended from any
// thread into a queue; the writer's own thread, on its own QtSql connection, commits what
// is queued in one transaction at least every commitInterval. So a kill -9 of the process
// loses at most what arrived in the last interval plus one commit's duration (0.1 s +
// a few ms by default; the guarantee is 0.5 s), and what was committed is intact.
// A second thread checkpoints the WAL into the database file: checkpoints fsync, and an
// fsync on a busy disk can take longer than the whole budget, so it must never hold up a
// commit.
//
// Usage (experiments, the recorder pull):
//   SessionStore store;  store.open(path);           // creates/migrates, takes the lock
//   auto run = store.beginRun({"sweep", params, client.identity()});
//   auto writer = store.createWriter();              // started, or nullptr + lastError()
//   writer->append(*run, samples);                   // any thread, never blocks on I/O
//   ...
//   writer->flush();                                 // everything appended is committed
//   store.finishRun(*run, RunStatus::Completed);
#include "store/records.h"

#include <QString>

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <unordered_set>
#include <vector>

namespace piezo::store {

// The writer thread's prepared statements (defined in the .cpp: QtSql stays out of here).
struct SessionWriterStatements;

// How often the writer commits and how much it may hold.
struct SessionWriterOptions {
    // Committing every 0.1 s leaves 0.4 s of the 0.5 s budget for a commit delayed by a
    // loaded disk or CPU; at 12 kS/s that is 1200 rows (about 6 ms) per transaction.
    std::chrono::milliseconds commitInterval{100};
    // How often the checkpoint thread moves committed pages from the WAL into the file,
    // which keeps the WAL (and the time to open the file after a crash) small.
    std::chrono::milliseconds checkpointInterval{1000};
    // Samples queued or awaiting a retry beyond this are dropped and counted (a full disk
    // must not exhaust memory): 4 M samples are almost 6 minutes of 12 channels x 1 kHz.
    std::size_t maxPending = std::size_t{1} << 22;
};

// What the writer has done; a snapshot, safe to read from any thread.
struct SessionWriterStats {
    std::uint64_t appended = 0;   ///< samples accepted into the queue
    std::uint64_t committed = 0;  ///< samples in the database
    std::uint64_t dropped = 0;    ///< samples refused: queue full or writer stopped
    std::uint64_t rejected = 0;   ///< samples for a run id that does not exist
    std::uint64_t eventsCommitted = 0;
    std::uint64_t commits = 0;        ///< transactions committed
    std::uint64_t failedCommits = 0;  ///< transactions rolled back (retried next time)
    double lastCommitMs = 0;          ///< duration of the last commit
    double maxCommitMs = 0;
    double maxLatencyMs = 0;  ///< longest time from an append to its commit: the crash loss
    std::uint64_t checkpoints = 0;
    double maxCheckpointMs = 0;
};

// Thread-safe queue plus committer thread for one session file.
class SessionWriter {
public:
    // Does not open anything yet; call start().
    explicit SessionWriter(QString path, SessionWriterOptions options = {});
    // stop(): commits what is queued, then closes the connection.
    ~SessionWriter();
    SessionWriter(const SessionWriter&) = delete;
    SessionWriter& operator=(const SessionWriter&) = delete;

    // Starts the thread and opens its connection there; waits for the outcome. Fails when
    // the file is not a session database of the current schema version (open it with
    // SessionStore first: that creates and migrates it).
    bool start(QString* error = nullptr);
    bool isRunning() const;

    // Any thread. Returns false (and counts the sample as dropped) when the writer is not
    // running or maxPending samples are already waiting. Never waits for the disk.
    bool append(qint64 runId, const SampleRecord& sample);
    // Returns how many were accepted (all or, when the queue fills up, a prefix).
    std::size_t append(qint64 runId, const std::vector<SampleRecord>& samples);
    // Any thread; committed with the next batch. An invalid `at` becomes the append time.
    bool logEvent(const EventRecord& event);

    // Blocks until everything appended before the call is committed, or the timeout.
    // False on timeout or when a commit failed meanwhile (see lastError()).
    bool flush(std::chrono::milliseconds timeout = std::chrono::seconds(10));
    // Commits what is queued and ends the thread. Appends after stop() are dropped.
    void stop();

    SessionWriterStats stats() const;
    // The last failure of the writer thread (failed commit, rejected run id); empty if none.
    QString lastError() const;
    const QString& path() const { return path_; }

private:
    // A sample waiting for the next commit, stamped to measure its commit latency.
    struct QueuedSample {
        qint64 runId;
        SampleRecord sample;
        std::chrono::steady_clock::time_point queuedAt;
    };
    // An output event waiting for the next commit.
    struct QueuedEvent {
        EventRecord event;
        std::chrono::steady_clock::time_point queuedAt;
    };
    void threadMain();
    void checkpointMain();
    // Writes one batch in one transaction; false leaves it for the next attempt.
    bool commitBatch(std::vector<QueuedSample>& samples, std::vector<QueuedEvent>& events);
    void setError(const QString& error);

    const QString path_;
    const SessionWriterOptions options_;
    const QString connectionName_;

    mutable std::mutex mutex_;
    std::condition_variable wake_;            // writer thread: stop or flush requested
    std::condition_variable committed_;       // flush(): a commit happened
    std::condition_variable checkpointWake_;  // checkpoint thread: stop requested
    std::vector<QueuedSample> queue_;
    std::vector<QueuedEvent> eventQueue_;
    std::size_t retained_ = 0;  // samples held by the writer thread after a failed commit
    bool running_ = false;
    bool stopRequested_ = false;
    bool flushRequested_ = false;
    std::uint64_t appendSeq_ = 0;     // samples + events accepted
    std::uint64_t committedSeq_ = 0;  // samples + events committed (or rejected)
    std::uint64_t failureCount_ = 0;
    SessionWriterStats stats_;
    QString lastError_;
    std::thread thread_;
    std::thread checkpointThread_;

    // Writer thread only: run ids known to exist, so the per-batch check is one query
    // per new run rather than a foreign-key lookup per row.
    std::unordered_set<qint64> knownRuns_;
    SessionWriterStatements* statements_ = nullptr;
};

}  // namespace piezo::store
