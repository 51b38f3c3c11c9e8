// A session file written by main on 2026-12-20 (data/session-main.sqlite: the screenshot
// day's session of that build, its samples thinned to 1500 per run after the sweep and
// vacuumed, nothing else changed) must still open and read as it did: every run with its
// kind's summary, the PID trials as designs, the named positions, the active model, the
// sweep's inverse and the step record. A change to the schema, the stored keys or their
// readers that forgets the files already written fails here.
#include "experiment/kinds.h"
#include "experiment/stored_runs.h"
#include "session/servo_design.h"
#include "store/session_store.h"

#include <QFile>
#include <QJsonArray>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace piezo;

class OldSession : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(dir_.isValid());
        // A copy: opening a session for writing converts it to WAL and marks recoveries.
        path_ = dir_.filePath(QStringLiteral("old.sqlite"));
        ASSERT_TRUE(QFile::copy(
            QStringLiteral(PIEZO_SOURCE_DIR "/tests/store/data/session-main.sqlite"), path_));
        QFile::setPermissions(path_, QFile::ReadOwner | QFile::WriteOwner);
        ASSERT_TRUE(store_.open(path_)) << store_.lastError().toStdString();
    }
    QTemporaryDir dir_;
    QString path_;
    store::SessionStore store_;
};

TEST_F(OldSession, OpensWithEveryRunAndItsSummary) {
    EXPECT_EQ(store_.schemaVersion(), 3);
    const auto runs = store_.runs();
    ASSERT_EQ(runs.size(), 6u);
    const char* kinds[] = {"init", "sweep", "step", "verify", "closed-loop", "closed-loop"};
    for (std::size_t i = 0; i < runs.size(); ++i) {
        SCOPED_TRACE(runs[i].type.toStdString());
        EXPECT_EQ(runs[i].type, QLatin1String(kinds[i]));
        EXPECT_EQ(runs[i].status, store::RunStatus::Completed);
        ASSERT_NE(experiment::findKind(runs[i].type), nullptr);
        EXPECT_FALSE(experiment::runSummary(runs[i]).isEmpty());
        EXPECT_GT(store_.sampleCount(runs[i].id), 0);
    }
    EXPECT_TRUE(experiment::runSummary(runs[4]).startsWith(QLatin1String("settling")));
}

TEST_F(OldSession, ClosedLoopFiguresReadBack) {
    const auto run = store_.run(5);
    ASSERT_TRUE(run);
    for (const char* part : {"measured", "predicted"}) {
        const control::StepMetrics m =
            experiment::stepMetricsFromJson(run->result[QLatin1String(part)].toObject(), 0.25);
        EXPECT_TRUE(std::isfinite(m.settlingTime)) << part;
        EXPECT_TRUE(std::isfinite(m.riseTime)) << part;
        EXPECT_GE(m.timeInSaturation, 0.0) << part;
    }
}

TEST_F(OldSession, TrialsReadAsDesigns) {
    const auto trials = store_.pidTrials();
    ASSERT_EQ(trials.size(), 14u);
    int applied = 0, measured = 0;
    for (const store::PidTrialRecord& t : trials) {
        bool pathRead = false;
        const session::ServoDesign d = session::trialDesign(t, &pathRead);
        EXPECT_TRUE(pathRead) << "trial " << t.id;
        EXPECT_GT(d.gains.kp, 0.0) << "trial " << t.id;
        EXPECT_DOUBLE_EQ(d.gains.c, 1.0) << "trial " << t.id;
        if (session::isAppliedTrial(t)) {
            ++applied;
            ASSERT_TRUE(d.inverseOn.has_value()) << "trial " << t.id;
            EXPECT_FALSE(*d.inverseOn);
            EXPECT_FALSE(t.runId.has_value());
        } else {
            ++measured;
            EXPECT_TRUE(t.runId.has_value());
            EXPECT_FALSE(t.measured.isEmpty());
        }
    }
    EXPECT_EQ(applied, 12);
    EXPECT_EQ(measured, 2);
}

TEST_F(OldSession, PositionsAndTheModelAreKept) {
    const auto positions = store_.positions();
    ASSERT_EQ(positions.size(), 9u);
    EXPECT_EQ(positions.front().manipulator, 1);
    EXPECT_EQ(store_.positions(1).size(), 3u);
    const auto model = store_.latestCalibration(1, QStringLiteral("model"));
    ASSERT_TRUE(model);
    EXPECT_EQ(model->values[QLatin1String("den")].toArray().size(), 3);
}

TEST_F(OldSession, TheSweepStillGivesVerifyItsInverse) {
    const auto inverse = experiment::lastSweepInverse(store_, 1);
    ASSERT_TRUE(inverse);
    EXPECT_EQ(inverse->runId, 2);
    EXPECT_FALSE(inverse->coefficients.empty());
    const experiment::VerifyInverse v = experiment::verifyInverse(false, false, 0, &store_, 1);
    EXPECT_EQ(v.from, experiment::VerifyInverse::From::LastSweep);
}

}  // namespace
