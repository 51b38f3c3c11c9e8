// The experiments of core/experiment against the real piezosim, over TCP and over its
// pty, and `piezoctl run` as a user runs it. Speeds are high so every test is bounded.
#include "experiment/catalog.h"
#include "experiment/procedures.h"
#include "experiment/stored_runs.h"
#include "experiment_support.h"
#include "store/session_store.h"
#include "support/piezosim_process.h"
#include "support/wait.h"

#include "support/piezoctl_process.h"

#include <gtest/gtest.h>

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QProcess>
#include <QTemporaryDir>

#include <cmath>
#include <csignal>

using namespace piezo;
using namespace piezo::experiment;

using test::connect;
using test::reply;
using test::runToEnd;

TEST(Experiment, InitializationOffsetWithinSensorNoiseOverTcp) {
    test::PiezosimProcess sim({"--profile", "paper", "--speed", "50"});
    ASSERT_TRUE(sim.ok());
    auto client = connect(sim.address());
    ASSERT_TRUE(client);
    InitExperiment init(*client, 1);
    ASSERT_TRUE(runToEnd(init, 20000)) << init.failureReason().toStdString();
    const auto& r = init.result();
    EXPECT_EQ(r["samples"].toInt(), 100);
    // 100 samples 50 ms apart span 4.95 s of device time.
    EXPECT_NEAR(r["duration_s"].toDouble(), 4.95, 0.01);
    // The profile's offset is 0 nm at 0 V with 3 nm RMS sensor noise.
    EXPECT_LT(std::abs(r["zero_nm"].toDouble()), 3.0);
    EXPECT_NEAR(r["std_nm"].toDouble(), 3.0, 0.8);
    EXPECT_FALSE(r["drift_warning"].toBool());
    EXPECT_EQ(reply(*client, "SOUR1:VOLT?").toDouble(), 0.0);
}

// After a move the stack creeps back for a while: the initialization says so, keeps
// reading until it is at rest and says how long that took; an initialization begun after
// that wait finds the stack at rest.
TEST(Experiment, AnInitializationAfterAMoveMeasuresTheWaitTheStackNeeded) {
    test::PiezosimProcess sim({"--profile", "paper", "--speed", "50"});
    ASSERT_TRUE(sim.ok());
    auto client = connect(sim.address());
    ASSERT_TRUE(client);
    // 2 s of device time at 30 V, timed by the device's clock (a wall-clock wait under
    // load gave the stack less time there, and so less creep to come back from).
    for (const char* level : {"SOUR1:VOLT 30", "SOUR1:VOLT 0"}) {
        bool written = false;
        client->write(level, [&](const device::Reply& r) { written = r.ok; });
        ASSERT_TRUE(test::waitUntil([&] { return written; }, 3000));
        const double start = reply(*client, "SYST:TIME?").toDouble();
        ASSERT_TRUE(test::waitUntil(
            [&] { return reply(*client, "SYST:TIME?").toDouble() >= start + 2.0; }, 10000));
    }
    InitExperiment first(*client, 1);
    ASSERT_TRUE(runToEnd(first, 60000)) << first.failureReason().toStdString();
    const auto& r = first.result();
    ASSERT_TRUE(r["drift_warning"].toBool()) << "the stack was still creeping";
    ASSERT_TRUE(r["rest_after_s"].isDouble())
        << "no rest within the watch: " << r["still_drifting_nm_per_s"].toDouble() << " nm/s; "
        << first.warnings().join(QStringLiteral("; ")).toStdString();
    const double wait = r["rest_after_s"].toDouble();
    EXPECT_GT(wait, 0.0);
    EXPECT_LT(wait, InitParams{}.restWatchS);
    EXPECT_TRUE(first.warnings().join(' ').contains("came to rest"))
        << first.warnings().join(' ').toStdString();
    // The first initialization read for wait + its window; the stack has rested since.
    // (20 s more of device time first: at the rest criterion's edge a second window can
    // still read a few nm of creep when a loaded machine stretches the samples.)
    const double rested = reply(*client, "SYST:TIME?").toDouble();
    ASSERT_TRUE(test::waitUntil(
        [&] { return reply(*client, "SYST:TIME?").toDouble() >= rested + 20.0; }, 10000));
    InitParams once;
    once.restWatchS = 0;
    InitExperiment second(*client, 1, once);
    ASSERT_TRUE(runToEnd(second, 20000)) << second.failureReason().toStdString();
    EXPECT_FALSE(second.result()["drift_warning"].toBool())
        << second.result()["drift_nm"].toDouble() << " nm over the window";
}

TEST(Experiment, InitializationOverThePty) {
    QTemporaryDir dir;
    const QString path = dir.filePath("ttyPIEZO");
    test::PiezosimProcess sim({"--profile", "paper", "--speed", "50", "--pty", path});
    ASSERT_TRUE(sim.ok());
    auto client = connect("serial:" + path);
    ASSERT_TRUE(client) << "cannot open serial:" << path.toStdString();
    InitExperiment init(*client, 2, InitParams{50, 0.05, 5.0});
    ASSERT_TRUE(runToEnd(init, 20000)) << init.failureReason().toStdString();
    EXPECT_EQ(init.result()["samples"].toInt(), 50);
    EXPECT_LT(std::abs(init.result()["zero_nm"].toDouble()), 3.0);
}

TEST(Experiment, IdentificationRecommends2p1zOverTcp) {
    test::PiezosimProcess sim({"--profile", "paper", "--speed", "100"});
    ASSERT_TRUE(sim.ok());
    auto client = connect(sim.address());
    ASSERT_TRUE(client);
    IdentifyExperiment run(*client, 1);
    double lastProgress = -1;
    bool monotonic = true;
    QObject::connect(&run, &Experiment::progress, [&](double f, double, const QString&) {
        monotonic = monotonic && f >= lastProgress - 1e-9;
        lastProgress = f;
    });
    ASSERT_TRUE(runToEnd(run, 60000)) << run.failureReason().toStdString();
    EXPECT_TRUE(monotonic);
    EXPECT_TRUE(run.result()["step"].toObject()["settled"].toBool());
    ASSERT_TRUE(run.table());
    const auto& t = *run.table();
    ASSERT_GE(t.recommended, 0);
    const auto label = t.models[static_cast<std::size_t>(t.recommended)].structure.label();
    double fit2p1z = -1;
    for (const auto& m : t.models)
        if (m.structure.label() == "2p1z")
            fit2p1z = m.figures.fitPercent;
    const double recommendedFit =
        t.models[static_cast<std::size_t>(t.recommended)].figures.fitPercent;
    EXPECT_TRUE(label == "2p1z" || std::abs(recommendedFit - fit2p1z) <= 4.0) << label;
    // A first step from rest climbs the virgin branch, below eq. (2)'s mean line by at
    // most half the 12 % loop.
    EXPECT_NEAR(run.result()["step"].toObject()["static_gain"].toDouble(), 1.3, 0.1);
}

TEST(Experiment, SweepSlopeWithinOnePercentAndVerificationOverTcp) {
    test::PiezosimProcess sim({"--profile", "paper", "--speed", "1000", "--rate", "100"});
    ASSERT_TRUE(sim.ok());
    auto client = connect(sim.address());
    ASSERT_TRUE(client);
    // Eq. (2) is the line through both branches of an up-down sweep.
    SweepParams sp;
    sp.incrementV = 15.0;
    sp.dwellS = 400.0;  // eq. (1) settles in 322 s
    SweepExperiment sweep(*client, 1, sp);
    ASSERT_TRUE(runToEnd(sweep, 30000)) << sweep.failureReason().toStdString();
    EXPECT_EQ(sweep.points().size(), 21u);
    EXPECT_NEAR(sweep.result()["slope"].toDouble(), 1.3, 0.013) << "eq. (2)";

    // Eqs. (7)-(9): targets approached from 0 V after a full excursion lie on the major
    // loop's ascending branch, so that branch (an up sweep now) is the map to invert.
    SweepParams up = sp;
    up.direction = QStringLiteral("up");
    up.degree = 3;
    SweepExperiment branch(*client, 1, up);
    ASSERT_TRUE(runToEnd(branch, 30000)) << branch.failureReason().toStdString();
    ASSERT_TRUE(branch.fit());
    VerifyParams vp;
    vp.coefficients = branch.fit()->all.coefficients;
    vp.settleS = 400.0;
    VerifyExperiment verify(*client, 1, vp);
    ASSERT_TRUE(runToEnd(verify, 30000)) << verify.failureReason().toStdString();
    const auto pts = verify.result()["points"].toArray();
    ASSERT_EQ(pts.size(), 2);
    for (const auto& p : pts)
        EXPECT_LT(p.toObject()["error_percent_of_range"].toDouble(), 1.0)
            << p.toObject()["target_counts"].toDouble();
}

TEST(Experiment, UpDownSweepHasBothBranchesAndHysteresis) {
    test::PiezosimProcess sim({"--profile", "paper", "--speed", "1000", "--rate", "100"});
    ASSERT_TRUE(sim.ok());
    auto client = connect(sim.address());
    ASSERT_TRUE(client);
    SweepParams sp;
    sp.incrementV = 30.0;
    sp.dwellS = 300.0;
    SweepExperiment sweep(*client, 1, sp);
    ASSERT_TRUE(runToEnd(sweep, 30000)) << sweep.failureReason().toStdString();
    EXPECT_EQ(sweep.points().size(), 11u);  // 6 up, the top once, 5 down
    ASSERT_TRUE(sweep.fit());
    EXPECT_TRUE(sweep.fit()->hasBranches);
    // The profile's loop is 12 % wide.
    EXPECT_NEAR(sweep.fit()->hysteresisPercent, 12.0, 3.0);
}

TEST(Experiment, BadParametersAreRefusedBeforeAnythingMoves) {
    test::PiezosimProcess sim({"--speed", "10"});
    ASSERT_TRUE(sim.ok());
    auto client = connect(sim.address());
    ASSERT_TRUE(client);
    bool written = false;
    client->write("SOUR1:VOLT 10", [&](const device::Reply& r) { written = r.ok; });
    ASSERT_TRUE(test::waitUntil([&] { return written; }, 3000));

    auto refused = [&](Experiment& e, const char* needle) {
        QString reason;
        QObject::connect(&e, &Experiment::failed, [&](const QString& r) { reason = r; });
        EXPECT_FALSE(e.start());
        EXPECT_TRUE(reason.contains(QLatin1String(needle))) << reason.toStdString();
    };
    SweepParams zeroInc;
    zeroInc.incrementV = 0;
    SweepExperiment s1(*client, 1, zeroInc);
    refused(s1, "increment must be at least one DAC code");
    SweepParams beyond;
    beyond.toV = 151;
    SweepExperiment s2(*client, 1, beyond);
    refused(s2, "0..150 V");
    SweepParams negDwell;
    negDwell.dwellS = -1;
    SweepExperiment s3(*client, 1, negDwell);
    refused(s3, "dwell must be more than 0");
    InitExperiment s4(*client, 13);
    refused(s4, "channel must be 1..12");
    // Nothing moved: channel 1 still holds the 10 V set before.
    test::waitUntil([] { return false; }, 200);
    EXPECT_NEAR(reply(*client, "SOUR1:VOLT?").toDouble(), 10.0, 1e-3);
}

TEST(Experiment, CancelLeavesTheChannelSafe) {
    test::PiezosimProcess sim({"--profile", "paper", "--speed", "20"});
    ASSERT_TRUE(sim.ok());
    auto client = connect(sim.address());
    ASSERT_TRUE(client);
    StepExperiment step(*client, 1);
    bool ended = false;
    QObject::connect(&step, &Experiment::failed, [&] { ended = true; });
    ASSERT_TRUE(step.start());
    ASSERT_TRUE(
        test::waitUntil([&] { return reply(*client, "MEAS1:VOLT?").toDouble() > 70.0; }, 10000));
    step.cancel();
    ASSERT_TRUE(test::waitUntil([&] { return ended; }, 3000));
    EXPECT_EQ(step.status(), Status::Cancelled);
    EXPECT_EQ(reply(*client, "SEQ1:STAT?"), QStringLiteral("ABORTED"));
    EXPECT_EQ(reply(*client, "SOUR1:VOLT?").toDouble(), 0.0);
    EXPECT_EQ(reply(*client, "SERV1:STAT?").toInt(), 0);
}

using piezo::test::piezoctlPath;
namespace {
QString piezoctl() {
    return piezoctlPath();
}
}  // namespace

TEST(PiezoctlRun, IdentifyOnTheEmbeddedSimulatorUnderAMinute) {
    QTemporaryDir dir;
    QProcess p;
    QElapsedTimer t;
    t.start();
    p.start(piezoctl(),
            {"run", "identify", "--device", "sim?speed=50", "--db", dir.filePath("x.db")});
    ASSERT_TRUE(p.waitForFinished(60000));
    EXPECT_LT(t.elapsed(), 60000);
    const QString out = QString::fromUtf8(p.readAllStandardOutput());
    EXPECT_EQ(p.exitCode(), 0) << p.readAllStandardError().toStdString();
    EXPECT_TRUE(out.contains("Recommended: #3 2p1z")) << out.toStdString();
    EXPECT_TRUE(out.contains("3p2z+d"));
}

TEST(PiezoctlRun, InitJsonIsStoredAsARun) {
    QTemporaryDir dir;
    QProcess p;
    p.start(piezoctl(), {"run", "init", "--device", "sim?speed=50", "--db", dir.filePath("x.db"),
                         "--format", "json"});
    ASSERT_TRUE(p.waitForFinished(30000));
    ASSERT_EQ(p.exitCode(), 0) << p.readAllStandardError().toStdString();
    const auto doc = QJsonDocument::fromJson(p.readAllStandardOutput());
    EXPECT_EQ(doc.object()["samples"].toInt(), 100);
    QProcess runs;
    runs.start(piezoctl(), {"runs", "--db", dir.filePath("x.db")});
    ASSERT_TRUE(runs.waitForFinished(10000));
    const QString list = QString::fromUtf8(runs.readAllStandardOutput());
    EXPECT_TRUE(list.contains("init") && list.contains("completed")) << list.toStdString();
}

TEST(PiezoctlRun, BadParametersExitTwoWithAClearMessage) {
    QTemporaryDir dir;
    const QString db = dir.filePath("x.db");
    const std::vector<std::pair<QStringList, QString>> cases{
        {{"sweep", "--device", "sim", "--increment", "0"},
         "increment must be at least one DAC code"},
        // A refusal that names a parameter names its option.
        {{"sweep", "--device", "sim", "--to", "200"}, "run: --to must be 0..150 V"},
        {{"sweep", "--device", "sim", "--dwell", "-1"}, "--dwell must be more than 0"},
        {{"step", "--device", "sim", "--band", "2"},
         "--band (the settling band) must be in (0, 1)"},
        {{"step", "--device", "sim", "--sample", "20"}, "--sample must be 0.001..10 s, not 20"},
        {{"init", "--device", "sim", "--rest-watch", "-1"}, "--rest-watch must be 0..3600 s"},
        {{"init", "--device", "sim", "--channel", "13"}, "channel must be 1..12"},
        {{"init", "--device", "tcp:/nowhere"}, "--device"},
    };
    for (const auto& [args, needle] : cases) {
        QProcess p;
        p.start(piezoctl(), QStringList{"run"} + args + QStringList{"--db", db});
        ASSERT_TRUE(p.waitForFinished(10000));
        EXPECT_EQ(p.exitCode(), 2) << args.join(' ').toStdString();
        const QString err = QString::fromUtf8(p.readAllStandardError());
        EXPECT_TRUE(err.contains(needle)) << err.toStdString();
    }
    // Refused before the session file was even created.
    EXPECT_FALSE(QFile::exists(db));
}

TEST(PiezoctlRun, SigintCancelsAndMarksTheRunCancelled) {
    QTemporaryDir dir;
    QProcess p;
    p.start(piezoctl(), {"run", "step", "--device", "sim?speed=5", "--db", dir.filePath("x.db")});
    ASSERT_TRUE(p.waitForStarted());
    // Wait for the first progress line: the step is running.
    ASSERT_TRUE(test::waitUntil(
        [&] { return p.bytesAvailable() > 0 || p.readAllStandardError().contains("%"); }, 10000));
    ::kill(static_cast<pid_t>(p.processId()), SIGINT);
    ASSERT_TRUE(p.waitForFinished(10000));
    EXPECT_EQ(p.exitCode(), 1);
    QProcess runs;
    runs.start(piezoctl(), {"runs", "--db", dir.filePath("x.db")});
    ASSERT_TRUE(runs.waitForFinished(10000));
    const QString list = QString::fromUtf8(runs.readAllStandardOutput());
    EXPECT_TRUE(list.contains("cancelled")) << list.toStdString();
}

// An up-down sweep with too few levels for the PI model says what to change (the levels it
// has, the levels the model needs, an increment that gives them), not "need more samples
// than operators".
TEST(Experiment, ASweepWithTooFewLevelsForThePiModelSaysWhichIncrementWould) {
    QTemporaryDir dir;
    store::SessionStore store;
    ASSERT_TRUE(store.open(dir.filePath(QStringLiteral("s.sqlite"))));
    const auto id = store.beginRun({QStringLiteral("sweep"),
                                    QJsonObject{{"from", 0.0}, {"to", 150.0}, {"increment", 30.0}},
                                    QStringLiteral("IDN")});
    ASSERT_TRUE(id);
    QJsonArray points;  // 6 levels up, 6 down: 12 points
    for (int i = 0; i < 12; ++i) {
        const double code = (i < 6 ? i : 11 - i) * 13107.0;
        points.append(QJsonArray{code, 0.0, 1.3 * code + (i < 6 ? -500 : 500)});
    }
    ASSERT_TRUE(store.setRunResult(
        *id, QJsonObject{{"levels", 12},
                         {"has_branches", true},
                         {"points", points},
                         {"fit", QJsonObject{{"coefficients", QJsonArray{1.3, 0.0}}}}}));
    ASSERT_TRUE(store.finishRun(*id, store::RunStatus::Completed));
    QString error;
    const auto inverse = sweepInverse(store, *id, &error);
    ASSERT_TRUE(inverse) << error.toStdString();
    EXPECT_EQ(inverse->hysteresis.operators(), 0);
    EXPECT_EQ(inverse->hysteresisError,
              QStringLiteral("sweep run %1 has 12 levels (both branches); a 10-operator hysteresis "
                             "model needs at least 22: run the sweep again with a smaller "
                             "increment, for example 15 V over 0..150 V")
                  .arg(*id));
}
