// SessionWriter: appends from many threads, commits on its own within the interval without
// being asked, bounds its memory, rejects unknown runs, and commits everything on stop().
#include "store/schema.h"
#include "store/session_store.h"
#include "store/session_writer.h"
#include "store_test_util.h"

#include <QElapsedTimer>
#include <QFileInfo>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <thread>

using namespace piezo::store;
using namespace std::chrono_literals;
using piezo::store::test::fullSample;
using piezo::store::test::str;

namespace {

// A session with one running run and its writer.
class WriterTest : public ::testing::Test {
protected:
    void SetUp() override {
        path_ = dir_.filePath(QStringLiteral("w.sqlite"));
        ASSERT_TRUE(store_.open(path_)) << str(store_.lastError());
        run_ = store_.beginRun({QStringLiteral("sweep"), {}, QStringLiteral("IDN")}).value_or(0);
        ASSERT_GT(run_, 0);
    }
    QTemporaryDir dir_;
    QString path_;
    SessionStore store_;
    qint64 run_ = 0;
};

// How many samples another connection sees: what a crash would leave.
qint64 visibleSamples(const QString& path) {
    static int counter = 0;
    const QString name = QStringLiteral("observer-%1").arg(++counter);
    qint64 n = -1;
    {
        QString err;
        if (!openConnection(path, name, true, &err))
            return -1;
        QSqlQuery q(QSqlDatabase::database(name, false));
        if (q.exec(QStringLiteral("SELECT COUNT(*) FROM samples")) && q.next())
            n = q.value(0).toLongLong();
    }
    QSqlDatabase::database(name, false).close();
    QSqlDatabase::removeDatabase(name);
    return n;
}

TEST_F(WriterTest, SamplesFromManyThreadsAreAllCommittedInOrder) {
    auto writer = store_.createWriter();
    ASSERT_TRUE(writer) << str(store_.lastError());
    constexpr int kThreads = 4, kPerThread = 6000;
    std::vector<std::thread> producers;
    for (int p = 0; p < kThreads; ++p)
        producers.emplace_back([&, p] {
            for (int k = 0; k < kPerThread; k += 12) {
                std::vector<SampleRecord> batch;
                for (int j = 0; j < 12; ++j)
                    batch.push_back(fullSample(p + 1, k + j));
                EXPECT_EQ(writer->append(run_, batch), 12u);
                if (k % 600 == 0)
                    std::this_thread::sleep_for(1ms);
            }
        });
    for (auto& t : producers)
        t.join();
    ASSERT_TRUE(writer->flush()) << str(writer->lastError());
    const SessionWriterStats st = writer->stats();
    EXPECT_EQ(st.appended, static_cast<std::uint64_t>(kThreads * kPerThread));
    EXPECT_EQ(st.committed, st.appended);
    EXPECT_EQ(st.dropped, 0u);
    EXPECT_EQ(st.failedCommits, 0u);
    EXPECT_GE(st.commits, 1u);
    EXPECT_TRUE(writer->lastError().isEmpty()) << str(writer->lastError());

    for (int p = 1; p <= kThreads; ++p) {
        const auto samples = store_.samples(run_, p);
        ASSERT_EQ(samples.size(), static_cast<std::size_t>(kPerThread));
        for (int k = 0; k < kPerThread; ++k)
            ASSERT_EQ(samples[static_cast<std::size_t>(k)].t, k / 1000.0) << "channel " << p;
        EXPECT_EQ(samples.back().counts, fullSample(p, kPerThread - 1).counts);
    }
    EXPECT_TRUE(store_.run(run_)->lastWriteAt.isValid());
}

TEST_F(WriterTest, CommitsOnItsOwnWithinTheInterval) {
    auto writer = store_.createWriter();
    ASSERT_TRUE(writer);
    // Never flush(): the samples must become durable by themselves.
    for (int round = 1; round <= 4; ++round) {
        QElapsedTimer timer;
        timer.start();
        ASSERT_TRUE(writer->append(run_, fullSample(1, round)));
        while (visibleSamples(path_) < round && timer.elapsed() < 2000)
            std::this_thread::sleep_for(5ms);
        const qint64 elapsed = timer.elapsed();
        EXPECT_EQ(visibleSamples(path_), round);
        EXPECT_LE(elapsed, 500) << "round " << round;
        std::this_thread::sleep_for(std::chrono::milliseconds(37 * round));  // vary the phase
    }
    EXPECT_LT(writer->stats().maxLatencyMs, 500.0);
    EXPECT_GT(writer->stats().maxLatencyMs, 0.0);
}

TEST_F(WriterTest, CheckpointsKeepTheWalSmallWhileStreaming) {
    SessionWriterOptions options;
    options.checkpointInterval = 50ms;
    auto writer = store_.createWriter(options);
    ASSERT_TRUE(writer);
    // 10 s of 12 channels x 1 kHz in 1 s chunks: without checkpoints (commits never
    // checkpoint) the WAL would hold all of it.
    for (int second = 0; second < 10; ++second) {
        std::vector<SampleRecord> chunk;
        for (int k = 0; k < 1000; ++k)
            for (int c = 1; c <= 12; ++c)
                chunk.push_back(fullSample(c, second * 1000 + k));
        ASSERT_EQ(writer->append(run_, chunk), chunk.size());
        ASSERT_TRUE(writer->flush());
        std::this_thread::sleep_for(150ms);
    }
    const SessionWriterStats st = writer->stats();
    EXPECT_GE(st.checkpoints, 10u);
    EXPECT_TRUE(writer->lastError().isEmpty()) << str(writer->lastError());
    const qint64 wal = QFileInfo(path_ + QStringLiteral("-wal")).size();
    const qint64 db = QFileInfo(path_).size();
    EXPECT_GT(db, 4 * wal) << "database " << db << " bytes, WAL " << wal << " bytes";
    EXPECT_EQ(store_.sampleCount(run_), 120000);
}

TEST_F(WriterTest, FullQueueDropsAndCountsInsteadOfGrowing) {
    SessionWriterOptions options;
    options.commitInterval = 10s;  // nothing commits unless asked
    options.maxPending = 100;
    auto writer = store_.createWriter(options);
    ASSERT_TRUE(writer);
    std::vector<SampleRecord> batch;
    for (int k = 0; k < 80; ++k)
        batch.push_back(fullSample(1, k));
    EXPECT_EQ(writer->append(run_, batch), 80u);
    EXPECT_EQ(writer->append(run_, batch), 20u);
    EXPECT_FALSE(writer->append(run_, fullSample(1, 200)));
    EXPECT_EQ(visibleSamples(path_), 0);
    ASSERT_TRUE(writer->flush());
    const SessionWriterStats st = writer->stats();
    EXPECT_EQ(st.appended, 100u);
    EXPECT_EQ(st.dropped, 61u);
    EXPECT_EQ(st.committed, 100u);
    EXPECT_EQ(store_.sampleCount(run_), 100);
    // Room again once committed.
    EXPECT_TRUE(writer->append(run_, fullSample(1, 300)));
}

TEST_F(WriterTest, SamplesOfAnUnknownRunAreRejectedOthersKept) {
    auto writer = store_.createWriter();
    ASSERT_TRUE(writer);
    writer->append(run_, fullSample(1, 0));
    writer->append(4711, fullSample(1, 1));
    writer->append(run_, fullSample(1, 2));
    ASSERT_TRUE(writer->flush());
    EXPECT_EQ(store_.sampleCount(run_), 2);
    EXPECT_EQ(writer->stats().rejected, 1u);
    EXPECT_NE(writer->lastError().indexOf(QStringLiteral("no run 4711")), -1)
        << str(writer->lastError());
    // Output events are never thrown away; the bad run id is kept as a note.
    EventRecord e{0,   {}, 4711, 1, QStringLiteral("experiment:sweep"), QStringLiteral("voltage"),
                  1.5, {}};
    ASSERT_TRUE(writer->logEvent(e));
    ASSERT_TRUE(writer->flush());
    const auto events = store_.events();
    ASSERT_EQ(events.size(), 1u);
    EXPECT_FALSE(events[0].runId);
    EXPECT_EQ(events[0].detail.value(QStringLiteral("unknown_run_id")).toInt(), 4711);
}

TEST_F(WriterTest, EventsFromAnotherThreadAreLogged) {
    auto writer = store_.createWriter();
    ASSERT_TRUE(writer);
    std::thread device([&] {
        for (int i = 0; i < 5; ++i)
            writer->logEvent({0,
                              {},
                              run_,
                              2,
                              QStringLiteral("operator"),
                              QStringLiteral("voltage"),
                              10.0 * i,
                              {}});
    });
    device.join();
    ASSERT_TRUE(writer->flush());
    const auto events = store_.events(run_);
    ASSERT_EQ(events.size(), 5u);
    EXPECT_EQ(events[4].value, 40.0);
    EXPECT_TRUE(events[4].at.isValid());
    EXPECT_EQ(writer->stats().eventsCommitted, 5u);
}

TEST_F(WriterTest, StopCommitsWhatIsQueuedAndRefusesMore) {
    SessionWriterOptions options;
    options.commitInterval = 10s;
    auto writer = store_.createWriter(options);
    ASSERT_TRUE(writer);
    for (int k = 0; k < 1000; ++k)
        writer->append(run_, fullSample(3, k));
    writer->stop();
    EXPECT_FALSE(writer->isRunning());
    EXPECT_EQ(store_.sampleCount(run_), 1000);
    EXPECT_FALSE(writer->append(run_, fullSample(3, 1000)));
    EXPECT_FALSE(
        writer->logEvent({0, {}, run_, 3, QStringLiteral("a"), QStringLiteral("b"), {}, {}}));
    EXPECT_EQ(writer->stats().dropped, 1u);
}

TEST(SessionWriterStart, RefusesAFileWithoutTheCurrentSchema) {
    QTemporaryDir dir;
    SessionWriter writer(dir.filePath(QStringLiteral("empty.sqlite")));
    QString err;
    EXPECT_FALSE(writer.start(&err));
    EXPECT_NE(err.indexOf(QStringLiteral("open the file with SessionStore first")), -1) << str(err);
    EXPECT_FALSE(writer.isRunning());
    EXPECT_FALSE(writer.append(1, fullSample(1, 0)));

    piezo::store::test::writeFile(dir.filePath(QStringLiteral("text.sqlite")), "hello");
    SessionWriter second(dir.filePath(QStringLiteral("text.sqlite")));
    EXPECT_FALSE(second.start(&err));
    EXPECT_NE(err.indexOf(QStringLiteral("not a session database")), -1) << str(err);
}

}  // namespace
