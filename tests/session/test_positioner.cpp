// session::Positioner headless on the embedded controller (issue 21): refusals on the host
// send nothing, auto-repeated jogs do not build a backlog past the key's release, a go-to
// runs its stages in the safe order and refuses a stage beyond a limit before anything
// moves, the emergency stop ends it, and every manipulator starts with Park and Work.
#include "control/tuning.h"
#include "session/app_session.h"
#include "session/online_model.h"
#include "session/positioner.h"
#include "support/wait.h"

#include <gtest/gtest.h>

#include <QElapsedTimer>
#include <QTemporaryDir>

#include <algorithm>
#include <cmath>

using piezo::session::AppSession;
using piezo::session::Excitation;
using piezo::session::LoopMode;
using piezo::session::OnlineModel;
using piezo::session::Positioner;
using piezo::test::waitUntil;

namespace {

// A first-order stack (DC gain 1.3 counts per code, 2 s), its ITAE design on the three
// axes of M1 and their loops closed; `velocity` nm/s for every move.
struct Fixture {
    QTemporaryDir dir;
    AppSession session;
    Positioner positioner{session};
    int sent = 0;  // moves that went out on the link
    explicit Fixture(double velocity = 40.0) {
        EXPECT_TRUE(session.openSession(dir.filePath(QStringLiteral("p.sqlite"))));
        EXPECT_TRUE(session.connectTo(
            QStringLiteral("sim?profile=linear:0.65/1,0.5&speed=100&noise=0&state=none")));
        EXPECT_TRUE(waitUntil(
            [&] { return session.hasControl() && session.deviceSettings(3).has_value(); }, 8000));
        QObject::connect(
            &session.client(), &piezo::device::DeviceClient::sent, &session,
            [this](const QString& c, bool) {
                if (c.contains(QStringLiteral(":POS ")) || c.contains(QStringLiteral("MOVE")))
                    ++sent;
            });
        const auto design =
            piezo::control::tunePid(piezo::ident::TransferFunction{{0.65}, {1, 0.5}, 0.0},
                                    piezo::control::TuningMethod::Itae, {});
        EXPECT_TRUE(design.ok);
        int done = 0;
        for (int ch = 1; ch <= 3; ++ch) {
            session.applyPidGains(ch, design.gains, design.reference, {},
                                  [&](bool ok, const QString& why, qint64) {
                                      EXPECT_TRUE(ok) << why.toStdString();
                                      ++done;
                                  });
            auto p = session.deviceSettings(ch)->positioning;
            p.velocityNmPerS = velocity;
            session.setPositioning(ch, p);
        }
        EXPECT_TRUE(waitUntil([&] { return done == 3; }, 5000));
        for (int ch = 1; ch <= 3; ++ch) {
            QString why;
            EXPECT_TRUE(positioner.setLoopMode(ch, LoopMode::Closed, &why)) << why.toStdString();
        }
        EXPECT_TRUE(waitUntil(
            [&] {
                return session.status(1).closedLoop && session.status(2).closedLoop &&
                       session.status(3).closedLoop;
            },
            5000));
    }
    // Waits until the status (polled every 250 ms: it lags) shows M1's three setpoints at
    // the positioner's targets, on target.
    bool arrived(int timeoutMs = 30000) {
        return waitUntil(
            [&] {
                for (int ch = 1; ch <= 3; ++ch) {
                    const auto& s = session.status(ch);
                    if (!s.onTarget || s.moving ||
                        std::abs(s.setpointNm - positioner.target(ch)) > 1e-6)
                        return false;
                }
                return true;
            },
            timeoutMs);
    }
};

}  // namespace

TEST(Positioner, RefusalsNameTheAxisAndTheLimitAndSendNothing) {
    Fixture f;
    QString why;
    // An open loop: the refusal says which mode would move it.
    EXPECT_FALSE(f.positioner.moveAxis(4, 1000, &why));
    EXPECT_TRUE(why.contains(QStringLiteral("loop is open"))) << why.toStdString();
    EXPECT_TRUE(why.contains(QStringLiteral("Tune PID"))) << why.toStdString();
    EXPECT_FALSE(f.positioner.setLoopMode(4, LoopMode::Closed, &why));
    EXPECT_TRUE(why.contains(QStringLiteral("runs no design"))) << why.toStdString();
    EXPECT_FALSE(f.positioner.setLoopMode(4, LoopMode::Inverse, &why));
    EXPECT_TRUE(why.contains(QStringLiteral("no PI model"))) << why.toStdString();
    // Limits: sent, then a target beyond them is refused before anything goes out.
    ASSERT_TRUE(f.positioner.setLimits(1, 0, 3000, &why)) << why.toStdString();
    EXPECT_FALSE(f.positioner.setLimits(1, 3000, 0, &why));
    EXPECT_TRUE(why.contains(QStringLiteral("must be below"))) << why.toStdString();
    ASSERT_TRUE(waitUntil([&] { return f.positioner.limits(1)->second == 3000; }, 3000));
    f.sent = 0;
    EXPECT_FALSE(f.positioner.moveAxis(1, 3000.5, &why));
    EXPECT_TRUE(why.contains(QStringLiteral("above the soft limit 3000.0 nm")))
        << why.toStdString();
    EXPECT_FALSE(f.positioner.moveManipulator(1, {3500, 100, 100}, &why));
    EXPECT_TRUE(why.contains(QStringLiteral("channel 1 (M1 X)"))) << why.toStdString();
    EXPECT_FALSE(f.positioner.moveAxis(1, std::nan(""), &why));
    EXPECT_FALSE(f.positioner.jog(1, 5000, false, &why));
    // A go-to whose X/Y stage is beyond X's limit: nothing moves, not even the retract.
    EXPECT_FALSE(f.positioner.goTo(1, {4000, 100, 100}, &why));
    EXPECT_FALSE(f.positioner.goToRunning(1));
    waitUntil([] { return false; }, 200);
    EXPECT_EQ(f.sent, 0);
}

TEST(Positioner, HeldJogKeysStopWithinOneStepOfTheirRelease) {
    Fixture f(20.0);  // 20 nm/s: a 10 nm step takes half a second of device time
    QString why;
    ASSERT_TRUE(f.positioner.moveAxis(1, 1000, &why)) << why.toStdString();
    ASSERT_TRUE(f.arrived());
    // A key held for 3 s of wall clock (300 s of device time at 100x), auto-repeating at
    // 30 Hz: 90 jogs of 10 nm were asked; the axis moved at its velocity limit instead.
    ASSERT_TRUE(f.positioner.jog(1, 10, false, &why));
    QElapsedTimer held;
    held.start();
    int repeats = 0;
    while (held.elapsed() < 3000) {
        waitUntil([] { return false; }, 33);
        ASSERT_TRUE(f.positioner.jog(1, 10, true, &why)) << why.toStdString();
        ++repeats;
    }
    // Released: the target leads the trajectory by at most one step beyond what the last
    // status (250 ms old at most: 25 s of device time, 500 nm at 20 nm/s) showed.
    const double target = f.positioner.target(1);
    const double setpoint = f.session.status(1).setpointNm;
    EXPECT_LE(target - setpoint, 2 * 10.0 + 1e-9)
        << "target " << target << ", setpoint " << setpoint;
    EXPECT_LT(target - 1000, repeats * 10.0 * 0.9) << "most repeats were dropped";
    ASSERT_TRUE(f.arrived());
    EXPECT_NEAR(f.session.status(1).setpointNm, target, 1e-6);
    // Clicks (not repeats) all count: ten of +10 nm move the target by exactly 100 nm.
    for (int i = 0; i < 10; ++i)
        ASSERT_TRUE(f.positioner.jog(1, 10, false, &why));
    EXPECT_NEAR(f.positioner.target(1), target + 100, 1e-9);
    ASSERT_TRUE(f.arrived());
    EXPECT_NEAR(f.session.status(1).setpointNm, target + 100, 1e-6);
}

TEST(Positioner, GoToRetractsZFirstAndTheEmergencyStopEndsIt) {
    Fixture f;
    QString why;
    // Every manipulator starts with Park and Work.
    const auto positions = f.positioner.positions(3);
    ASSERT_EQ(positions.size(), 2u);
    EXPECT_EQ(positions[0].name, QStringLiteral("Park"));
    EXPECT_EQ(positions[1].name, QStringLiteral("Work"));
    ASSERT_TRUE(f.positioner.moveManipulator(1, {1000, 1000, 3000}, &why)) << why.toStdString();
    ASSERT_TRUE(f.arrived());
    f.positioner.setRetractNm(1000);
    const auto plan = f.positioner.goToPlan(1, {2000, 500, 2500});
    ASSERT_EQ(plan.size(), 3u);
    EXPECT_EQ(plan[0].text, QStringLiteral("retract Z to 2000.0 nm"));
    EXPECT_EQ(plan[1].text, QStringLiteral("X, Y to (2000.0, 500.0) nm, Z held at 2000.0 nm"));
    EXPECT_EQ(plan[2].text, QStringLiteral("Z to 2500.0 nm"));
    std::vector<std::pair<int, QString>> stages;
    QObject::connect(
        &f.positioner, &Positioner::goToStageStarted, &f.session,
        [&](int, int stage, int, const QString& text) { stages.emplace_back(stage, text); });
    bool ended = false, arrived = false;
    QObject::connect(&f.positioner, &Positioner::goToEnded, &f.session,
                     [&](int, bool ok, const QString&) {
                         ended = true;
                         arrived = ok;
                     });
    // While Z retracts, X and Y stay where they were.
    double xDuringRetract = 0;
    QObject::connect(&f.session, &AppSession::statusUpdated, &f.session, [&] {
        if (stages.size() == 1)
            xDuringRetract =
                std::max(xDuringRetract, std::abs(f.session.status(1).setpointNm - 1000));
    });
    ASSERT_TRUE(f.positioner.goTo(1, {2000, 500, 2500}, &why)) << why.toStdString();
    EXPECT_FALSE(f.positioner.goTo(1, {0, 0, 0}, &why)) << "one go-to at a time";
    ASSERT_TRUE(waitUntil([&] { return ended; }, 60000));
    EXPECT_TRUE(arrived);
    ASSERT_TRUE(f.arrived());
    ASSERT_EQ(stages.size(), 3u);
    EXPECT_EQ(stages[0].second, plan[0].text);
    EXPECT_EQ(xDuringRetract, 0.0);
    EXPECT_NEAR(f.session.status(1).setpointNm, 2000, 1e-6);
    EXPECT_NEAR(f.session.status(2).setpointNm, 500, 1e-6);
    EXPECT_NEAR(f.session.status(3).setpointNm, 2500, 1e-6);
    // The controller's arrivals reach the event log as plain notices, not warnings.
    const auto& events = f.session.events();
    const auto onTarget = std::find_if(events.begin(), events.end(), [](const auto& e) {
        return e.text.startsWith(QStringLiteral("controller: On target; channel 3 (M1 Z)"));
    });
    ASSERT_NE(onTarget, events.end());
    EXPECT_TRUE(onTarget->text.endsWith(QStringLiteral("(event 203)")))
        << onTarget->text.toStdString();
    EXPECT_EQ(onTarget->level, piezo::session::Event::Level::Info);

    // A go-to ended by the emergency stop says so; the loops open, the outputs go to 0 V.
    ended = false;
    ASSERT_TRUE(f.positioner.goTo(1, {6000, 6000, 6000}, &why));
    QString text;
    QObject::connect(&f.positioner, &Positioner::goToEnded, &f.session,
                     [&](int, bool, const QString& t) { text = t; });
    waitUntil([] { return false; }, 300);
    f.session.emergencyStop();
    ASSERT_TRUE(ended);
    EXPECT_FALSE(arrived);
    EXPECT_TRUE(text.contains(QStringLiteral("emergency stop"))) << text.toStdString();
    EXPECT_TRUE(waitUntil(
        [&] { return !f.session.status(1).closedLoop && f.session.status(1).volts == 0.0; },
        10000));
}

// After positioning the loops are closed, where the device reads a level as a target in
// nanometres: the online model's excitation is refused and names the loop; once the loop
// is opened, the same excitation starts.
TEST(Positioner, TheOnlineModelDoesNotExciteAClosedLoop) {
    Fixture f;
    OnlineModel model(f.session);
    ASSERT_TRUE(model.start(1));
    QString error;
    EXPECT_FALSE(model.excite(Excitation::Staircase, 20, 100, 45, 1, &error));
    EXPECT_TRUE(error.contains("closed loop")) << error.toStdString();
    EXPECT_FALSE(model.exciting());
    ASSERT_TRUE(f.positioner.setLoopMode(1, LoopMode::Open, &error)) << error.toStdString();
    ASSERT_TRUE(waitUntil([&] { return !f.session.status(1).closedLoop; }, 5000));
    EXPECT_TRUE(model.excite(Excitation::Staircase, 20, 100, 45, 1, &error)) << error.toStdString();
    EXPECT_TRUE(model.exciting());
    model.stopExcitation();
}
