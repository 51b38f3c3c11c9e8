// kill -9 in the middle of a run, for real: a separate process (store_crash_writer)
// streams 12 channels x 1 kHz into a session and is SIGKILLed at a random moment. The
// reopened file must hold the run as interrupted, every committed sample intact and in
// order, and lose at most 0.5 s of the newest samples.
#include "store/session_export.h"
#include "store/session_store.h"
#include "store_test_util.h"

#include <QDateTime>
#include <QProcess>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <random>
#include <thread>

using namespace piezo::store;
using piezo::store::test::str;

namespace {

constexpr double kRateHz = 1000.0;
constexpr int kChannels = 12;
constexpr int kKills = 5;

TEST(StoreCrash, KillNineLosesAtMostHalfASecondAndTheRunIsInterrupted) {
    std::mt19937 rng(6);
    std::uniform_int_distribution<int> delayMs(700, 1700);
    double worstLossS = 0;
    for (int trial = 0; trial < kKills; ++trial) {
        SCOPED_TRACE("kill " + std::to_string(trial + 1));
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("crash.sqlite"));
        QProcess writer;
        writer.start(QStringLiteral(STORE_CRASH_WRITER),
                     {path, QString::number(kRateHz), QString::number(kChannels)});
        ASSERT_TRUE(writer.waitForStarted(5000));
        QByteArray line;
        while (!line.contains('\n') && writer.waitForReadyRead(10000))
            line += writer.readAllStandardOutput();
        const QList<QByteArray> words = line.trimmed().split(' ');
        ASSERT_EQ(words.size(), 3) << line.constData() << writer.readAllStandardError().constData();
        ASSERT_EQ(words[0], QByteArray("ready"));
        const qint64 run = words[1].toLongLong();
        const qint64 startMs = words[2].toLongLong();

        std::this_thread::sleep_for(std::chrono::milliseconds(delayMs(rng)));
        const qint64 killMs = QDateTime::currentMSecsSinceEpoch();
        writer.kill();  // SIGKILL: no destructor, no flush, no unlock
        ASSERT_TRUE(writer.waitForFinished(5000));
        ASSERT_EQ(writer.exitStatus(), QProcess::CrashExit);

        SessionStore store;
        ASSERT_TRUE(store.open(path)) << str(store.lastError());  // the dead owner's lock is stale
        EXPECT_EQ(store.recoveredRuns(), std::vector<qint64>{run});
        const auto info = store.run(run);
        ASSERT_TRUE(info);
        EXPECT_EQ(info->status, RunStatus::Interrupted);
        EXPECT_TRUE(info->endedAt.isValid());
        EXPECT_EQ(info->deviceIdn, QStringLiteral("PIEZODESK,CRASH-TEST,0,0"));

        // Every channel holds samples 0..n-1, complete and in order: nothing torn.
        const auto counts = store.sampleCounts(run);
        ASSERT_EQ(counts.size(), static_cast<std::size_t>(kChannels));
        const qint64 n = counts.front().samples;
        ASSERT_GT(n, 0);
        for (const ChannelSampleCount& c : counts)
            EXPECT_EQ(c.samples, n) << "channel " << c.channel;
        qint64 expectIndex = 0;
        bool ordered = true;
        store.forEachSample(run, 5, [&](const SampleRecord& s) {
            ordered = ordered && s.t == static_cast<double>(expectIndex) / kRateHz &&
                      s.counts == expectIndex;
            ++expectIndex;
            return ordered;
        });
        EXPECT_TRUE(ordered) << "sample " << expectIndex - 1 << " of channel 5";

        const double lastT = static_cast<double>(n - 1) / kRateHz;
        const double elapsedS = static_cast<double>(killMs - startMs) / 1000.0;
        const double lossS = elapsedS - lastT;
        std::cout << "kill " << trial + 1 << " after " << elapsedS << " s: " << n
                  << " samples per channel kept, newest " << lastT << " s, lost " << lossS * 1000.0
                  << " ms\n";
        EXPECT_GE(lossS, -0.002);  // nothing from the future
        EXPECT_LE(lossS, 0.5);
        worstLossS = std::max(worstLossS, lossS);

        // The interrupted run can be exported and resumed.
        QString err;
        QStringList files;
        ASSERT_TRUE(
            exportRunCsv(store, run, dir.filePath(QStringLiteral("r.csv")), 5, &files, &err))
            << str(err);
        EXPECT_EQ(piezo::store::test::readFile(files[0]).count("\r\n"), n + 1);
        ASSERT_TRUE(store.resumeRun(run)) << str(store.lastError());
        SampleRecord next;
        next.channel = 5;
        next.t = static_cast<double>(n) / kRateHz;
        ASSERT_TRUE(store.appendSamples(run, {next}));
        EXPECT_EQ(store.sampleCount(run, 5), n + 1);
    }
    ::testing::Test::RecordProperty("worst_loss_ms", static_cast<int>(worstLossS * 1000.0));
    std::cout << "worst loss over " << kKills << " kills: " << worstLossS * 1000.0 << " ms\n";
}

}  // namespace
