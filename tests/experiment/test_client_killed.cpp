// kill -9 of the operator's client in the middle of a sweep (issue 6): the device ramps
// to 0 V on its own, and the session database keeps every sample but the last 0.5 s at
// most, with the run reopening as interrupted.
#include "store/session_store.h"
#include "support/device_helpers.h"
#include "support/piezoctl_process.h"
#include "support/piezosim_process.h"
#include "support/wait.h"

#include <QProcess>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using piezo::test::askDevice;
using piezo::test::waitUntil;

TEST(ClientKilled, SweepLosesAtMostHalfASecondAndTheDeviceRampsToZero) {
    piezo::test::PiezosimProcess sim({QStringLiteral("--speed"), QStringLiteral("1")});
    ASSERT_TRUE(sim.ok()) << sim.errorOutput().toStdString();
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString db = dir.filePath(QStringLiteral("session.db"));

    // 300 levels of 50 ms: a 15 s sweep, killed after about 3 s.
    QProcess ctl;
    ctl.start(piezo::test::piezoctlPath(),
              {QStringLiteral("run"), QStringLiteral("sweep"), QStringLiteral("--device"),
               sim.address(), QStringLiteral("--channel"), QStringLiteral("1"),
               QStringLiteral("--from"), QStringLiteral("0"), QStringLiteral("--to"),
               QStringLiteral("150"), QStringLiteral("--increment"), QStringLiteral("0.5"),
               QStringLiteral("--dwell"), QStringLiteral("0.05"), QStringLiteral("--direction"),
               QStringLiteral("up"), QStringLiteral("--db"), db});
    ASSERT_TRUE(ctl.waitForStarted(5000));
    auto observer = piezo::test::connectClient(sim.address());
    // Wait until the sweep is under way on the device, then give it 3 s.
    ASSERT_TRUE(waitUntil(
        [&] {
            return askDevice(*observer, QStringLiteral("SEQ1:STAT?")).text ==
                   QStringLiteral("RUNNING");
        },
        10000))
        << ctl.readAllStandardError().toStdString();
    waitUntil([] { return false; }, 3000);
    const double killedAt = askDevice(*observer, QStringLiteral("SYST:TIME?")).text.toDouble();
    ctl.kill();  // SIGKILL: no cleanup of any kind
    ASSERT_TRUE(ctl.waitForFinished(5000));

    // The device noticed its controlling connection die and ramps to 0 V (1000 V/s).
    EXPECT_TRUE(waitUntil(
        [&] { return askDevice(*observer, QStringLiteral("MEAS1:VOLT?")).text.toDouble() == 0.0; },
        1000));
    EXPECT_NE(askDevice(*observer, QStringLiteral("SEQ1:STAT?")).text, QStringLiteral("RUNNING"));

    piezo::store::SessionStore store;
    ASSERT_TRUE(store.open(db)) << store.lastError().toStdString();
    const auto runs = store.runs();
    ASSERT_EQ(runs.size(), 1u);
    EXPECT_EQ(runs[0].status, piezo::store::RunStatus::Interrupted);
    const auto samples = store.samples(runs[0].id, 1);
    ASSERT_GT(samples.size(), 100u) << "the sweep's samples before the kill must be there";
    const double lastStored = samples.back().t;
    const double lostS = killedAt - lastStored;
    std::printf(
        "[ figure ] client killed at device t = %.3f s; last stored sample t = %.3f s: %.0f ms "
        "lost, %zu kept\n",
        killedAt, lastStored, 1000 * lostS, samples.size());
    EXPECT_LE(lostS, 0.5);
    for (std::size_t i = 1; i < samples.size(); ++i)
        ASSERT_GT(samples[i].t, samples[i - 1].t) << "in order, no duplicates";
}
