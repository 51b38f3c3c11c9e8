// AppSession on its own, headless, against the embedded controller (and piezosim where
// the controller must go away): what every page relies on without a widget in between.
// Connecting takes the control lock and fills the live buffers; a controller that restarts
// starts the trace again and says so; a design applied is read back as sent, kept as a
// trial and is what servoDesign() says the channel runs; a failed Apply puts back the
// design that ran, in the inverse's form it ran in; an experiment starts, holds its
// channel, ends and is stored.
#include "control/pid.h"
#include "control/prandtl_ishlinskii.h"
#include "experiment/kinds.h"
#include "session/app_session.h"
#include "store/session_store.h"
#include "support/device_helpers.h"
#include "support/piezosim_process.h"
#include "support/wait.h"

#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <memory>

namespace {

using piezo::session::AppSession;
using piezo::test::waitUntil;

std::vector<piezo::data::Sample> samplesOf(const piezo::data::SampleBuffer& b) {
    std::vector<piezo::data::Sample> out;
    b.copySince(0, out);
    return out;
}

bool logged(const AppSession& s, const QString& text) {
    for (const auto& e : s.events())
        if (e.text.contains(text))
            return true;
    return false;
}

// What the controller reads back as channel `ch`'s servo design (readServoDesign, waited
// for); nullopt when it answered none or did not answer within 5 s.
std::optional<piezo::session::ServoDesign> readDesign(AppSession& s, int ch) {
    std::optional<piezo::session::ServoDesign> back;
    bool read = false;
    s.readServoDesign(ch, [&](std::optional<piezo::session::ServoDesign> r, const QString&) {
        back = r;
        read = true;
    });
    return waitUntil([&] { return read; }, 5000) ? back : std::nullopt;
}

// Connected to the embedded controller with the control lock and a session file.
struct Connected {
    QTemporaryDir dir;
    AppSession session;
    bool ok = false;
    Connected() {
        QString error;
        ok = session.openSession(dir.filePath(QStringLiteral("s.sqlite")), &error) &&
             session.connectTo(QStringLiteral("sim?speed=50&seed=5")) &&
             waitUntil([this] { return session.connected() && session.hasControl(); }, 5000);
    }
};

TEST(AppSession, ConnectsTakesTheLockAndFillsTheLiveBuffers) {
    Connected c;
    ASSERT_TRUE(c.ok);
    AppSession& s = c.session;
    EXPECT_FALSE(s.identity().isEmpty());
    int arrived = 0;
    QObject::connect(&s, &AppSession::samplesArrived, [&](int ch) { arrived += ch == 1; });
    ASSERT_TRUE(waitUntil([&] { return s.buffer(1).size() > 20; }, 5000));
    EXPECT_GT(arrived, 0);
    EXPECT_TRUE(s.liveChannels().contains(s.channel()));
    // Samples come in device-time order, in one segment.
    const auto samples = samplesOf(s.buffer(1));
    for (std::size_t i = 1; i < samples.size(); ++i) {
        EXPECT_GT(samples[i].t, samples[i - 1].t);
        EXPECT_EQ(samples[i].segment, samples.front().segment);
    }
    s.setChannel(2);
    EXPECT_EQ(s.channel(), 2);
    EXPECT_TRUE(s.liveChannels().contains(2));
    s.disconnectDevice();
    EXPECT_TRUE(waitUntil([&] { return !s.connected(); }, 3000));
}

TEST(AppSession, ARestartedControllerStartsTheTraceAgain) {
    // A fast controller whose clock runs far ahead, then a slow one on the same port whose
    // clock starts again at 0: the session sees the clock go back.
    auto sim = std::make_unique<piezo::test::PiezosimProcess>(QStringList{"--speed", "1000"});
    ASSERT_TRUE(sim->ok());
    const quint16 port = sim->port();
    AppSession s;
    int resets = 0;
    QObject::connect(&s, &AppSession::bufferReset, [&](int ch) { resets += ch == 1; });
    ASSERT_TRUE(s.connectTo(sim->address()));
    ASSERT_TRUE(waitUntil([&] { return s.connected() && s.buffer(1).size() > 20; }, 5000));
    ASSERT_TRUE(waitUntil([&] { return samplesOf(s.buffer(1)).back().t > 500.0; }, 10000));
    sim.reset();
    sim = std::make_unique<piezo::test::PiezosimProcess>(QStringList{"--speed", "1"}, port);
    ASSERT_TRUE(sim->ok());
    ASSERT_TRUE(waitUntil([&] { return resets > 0; }, 15000)) << "no reset of the buffer";
    EXPECT_TRUE(logged(s, QStringLiteral("the controller restarted")));
    ASSERT_TRUE(waitUntil([&] { return s.buffer(1).size() > 5; }, 5000));
    EXPECT_LT(samplesOf(s.buffer(1)).front().t, 500.0) << "the old trace is gone";
}

TEST(AppSession, ADesignAppliedIsReadBackAndKeptAsATrial) {
    Connected c;
    ASSERT_TRUE(c.ok);
    AppSession& s = c.session;
    piezo::session::ServoDesign d;
    d.gains.kp = 0.287643;
    d.gains.ki = 0.006314;
    d.gains.kd = 5.209889;
    d.gains.n = 0.55211;
    d.gains.c = 1;
    EXPECT_FALSE(s.servoDesign(1)) << "nothing known before it is read or applied";
    int changed = 0;
    QObject::connect(&s, &AppSession::servoDesignChanged, [&](int ch) { changed += ch == 1; });
    int signalled = 0;
    QObject::connect(
        &s, &AppSession::pidApplied,
        [&](int ch, const piezo::session::ServoDesign&, qint64) { signalled += ch == 1; });
    bool done = false, ok = false;
    qint64 trial = -1;
    QString why;
    s.applyServoDesign(1, d, QJsonObject{{"settling_time_s", 500.0}},
                       [&](bool good, const QString& w, qint64 id) {
                           done = true;
                           ok = good;
                           why = w;
                           trial = id;
                       });
    ASSERT_TRUE(waitUntil([&] { return done; }, 5000));
    ASSERT_TRUE(ok) << why.toStdString();
    EXPECT_GE(trial, 0);
    EXPECT_EQ(signalled, 1);
    // The one source of what the servo runs knows it before the pages hear of it.
    EXPECT_EQ(changed, 1);
    ASSERT_TRUE(s.servoDesign(1));
    EXPECT_TRUE(piezo::control::samePidGains(s.servoDesign(1)->gains, d.gains));

    const auto back = readDesign(s, 1);
    ASSERT_TRUE(back);
    EXPECT_EQ(changed, 2) << "what was read back is kept too";
    EXPECT_TRUE(piezo::control::samePidGains(back->gains, d.gains));
    EXPECT_TRUE(back->reference.empty());

    const auto last = s.lastAppliedDesign(1);
    ASSERT_TRUE(last);
    EXPECT_TRUE(piezo::control::samePidGains(last->gains, d.gains));
    EXPECT_FALSE(s.lastAppliedDesign(2));
    const auto trials = s.store()->pidTrials();
    ASSERT_EQ(trials.size(), 1u);
    EXPECT_EQ(trials[0].predicted[QLatin1String("settling_time_s")].toDouble(), 500.0);
}

TEST(AppSession, AnExperimentHoldsItsChannelEndsAndIsStored) {
    Connected c;
    ASSERT_TRUE(c.ok);
    AppSession& s = c.session;
    piezo::experiment::Experiment* started = nullptr;
    piezo::experiment::Experiment* ended = nullptr;
    QObject::connect(&s, &AppSession::experimentStarted, [&](auto* e) { started = e; });
    QObject::connect(&s, &AppSession::experimentEnded, [&](auto* e) { ended = e; });
    const QString init = piezo::experiment::kindName(piezo::experiment::Kind::Init);
    QString error;
    auto* e = s.startExperiment(init, 1, {{QStringLiteral("samples"), 20}}, &error);
    ASSERT_NE(e, nullptr) << error.toStdString();
    EXPECT_EQ(started, e);
    EXPECT_EQ(s.runningExperiment(1), e);
    EXPECT_TRUE(s.anyExperimentRunning());
    // The channel is busy: a second run on it is refused and says why.
    EXPECT_EQ(s.startExperiment(init, 1, {}, &error), nullptr);
    EXPECT_FALSE(error.isEmpty());
    // Bad values are refused naming the key, before anything starts.
    EXPECT_EQ(
        s.startExperiment(init, 2, {{QStringLiteral("samples"), QStringLiteral("x")}}, &error),
        nullptr);
    EXPECT_TRUE(error.contains(QLatin1String("samples")));
    ASSERT_TRUE(waitUntil([&] { return ended == e; }, 20000));
    EXPECT_EQ(e->status(), piezo::experiment::Status::Completed)
        << e->failureReason().toStdString();
    EXPECT_EQ(s.runningExperiment(1), nullptr);
    const auto run = s.store()->run(e->runId());
    ASSERT_TRUE(run);
    EXPECT_EQ(run->type, init);
    EXPECT_EQ(run->status, piezo::store::RunStatus::Completed);
    EXPECT_FALSE(piezo::experiment::runSummary(*run).isEmpty());
}

}  // namespace

// A failed Apply puts the design that ran back as it ran: a channel whose PI inverse was
// joined to the servo in the cascade form gets the cascade form back, not the feedforward
// form every host design is sent in (the new design's reference path cannot be read back,
// so the Apply fails after everything was sent).
TEST(AppSession, AFailedApplyPutsBackTheInversesCascadeForm) {
    Connected c;
    ASSERT_TRUE(c.ok);
    AppSession& s = c.session;
    auto ask = [&s](const QString& line) { return piezo::test::askDevice(s.client(), line).text; };
    bool sent = false;
    s.controller().setHysteresisModel(
        1, piezo::control::PrandtlIshlinskii({0, 4000, 12000}, {0.9, 0.25, 0.1}, 0),
        [&](const piezo::device::Reply& r) {
            EXPECT_TRUE(r.ok) << r.error.toStdString();
            sent = true;
        });
    ASSERT_TRUE(waitUntil([&] { return sent; }, 3000));
    ASSERT_EQ(ask(QStringLiteral("SERV1:HYST:MODE CASCADE;:HYST1:STAT ON;:SERV1:HYST:MODE?")),
              QStringLiteral("CASCADE"));
    const auto running = readDesign(s, 1);
    ASSERT_TRUE(running && running->inverseOn.value_or(false) && running->inverseCascade);

    piezo::session::ServoDesign next;
    next.gains = running->gains;
    next.gains.kp += 0.1;
    next.gains.ki += 0.01;
    next.reference.setpoint.num = {0.5};
    next.reference.setpoint.den = {1, 0.5};
    next.reference.feedforward.num = {1 / 1.3};
    next.reference.feedforward.den = {1};
    next.reference.impulses = {{0.0, 0.5}, {2.0, 0.5}};
    next.inverseOn = true;
    int refused = 0;
    ASSERT_TRUE(piezo::test::failQueries(s.client(), "REF:FILT?", &refused));
    bool done = false, ok = true;
    QString why;
    s.applyServoDesign(1, next, QJsonObject{}, [&](bool good, const QString& w, qint64) {
        done = true;
        ok = good;
        why = w;
    });
    ASSERT_TRUE(waitUntil([&] { return done; }, 5000));
    piezo::test::failQueries(s.client(), {}, &refused);
    EXPECT_FALSE(ok);
    EXPECT_GE(refused, 1);
    EXPECT_TRUE(why.contains(QStringLiteral("previous design was restored"))) << why.toStdString();
    EXPECT_EQ(ask(QStringLiteral("SERV1:HYST:MODE?")), QStringLiteral("CASCADE"));
    EXPECT_EQ(ask(QStringLiteral("HYST1:STAT?")), QStringLiteral("1"));
    std::optional<piezo::control::PidGains> gains;
    s.controller().pidGains(
        1, [&](std::optional<piezo::control::PidGains> v, const QString&) { gains = v; });
    ASSERT_TRUE(waitUntil([&] { return gains.has_value(); }, 3000));
    EXPECT_TRUE(piezo::control::samePidGains(*gains, running->gains));
}
