// The online model (issue 12): the active structure re-identified on a sliding window of
// the live record. On the embedded controller's `linear:` profile without noise it must
// converge to the true transfer function; windows it cannot use are skipped with a reason.
// Every wait is bounded; the controller is the embedded one (no sockets).
#include "ident/estimator.h"
#include "ident/transfer_function.h"
#include "protocol/contract.h"
#include "session/app_session.h"
#include "session/online_model.h"
#include "support/wait.h"

#include <gtest/gtest.h>

#include <QElapsedTimer>
#include <QTemporaryDir>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

using namespace piezo;
using namespace piezo::session;
using test::waitUntil;

namespace {

// Codes -> counts: DC gain 0.65 / 0.5 = 1.3 counts per code, poles -0.5 and -1 1/s (time
// constants 2 s and 1 s), a zero at -2 1/s. A 60 s window at 100 Hz holds 30 of the slow
// time constant.
constexpr const char* kPlant = "0.325,0.65/1,1.5,0.5";
constexpr double kTrueDcGain = 1.3;
constexpr double kTruePole = -0.5;

QString simAddress(int speed) {
    return QStringLiteral("sim?profile=linear:%1&speed=%2&noise=0").arg(kPlant).arg(speed);
}

bool connectSession(AppSession& s, const QString& address) {
    if (!s.connectTo(address))
        return false;
    return waitUntil([&] { return s.connected() && s.hasControl(); }, 5000);
}

// Records what the model says.
struct Recorder {
    std::vector<OnlineFit> fits;
    std::vector<QString> skips;
    explicit Recorder(OnlineModel& m) {
        QObject::connect(&m, &OnlineModel::fitted,
                         [this](const OnlineFit& f) { fits.push_back(f); });
        QObject::connect(&m, &OnlineModel::skipped,
                         [this](const QString& r) { skips.push_back(r); });
    }
    std::string skipText() const {
        std::string s;
        for (const auto& r : skips)
            s += r.toStdString() + "\n";
        return s;
    }
};

// The buffer of a session that is not connected, written by the test as the live stream
// would (AppSession hands it out read-only; it owns it non-const, so the cast is defined).
data::SampleBuffer& writable(AppSession& s, int channel) {
    return const_cast<data::SampleBuffer&>(s.buffer(channel));
}

// The plant's response to a staircase of DAC codes (5 s per level, 20 .. 100 V up and down)
// at 100 Hz from rest at 0 V, as the device's records would carry it.
std::vector<data::Sample> staircaseRecord(double seconds) {
    const double ts = 0.01;
    const auto n = static_cast<Eigen::Index>(std::lround(seconds / ts));
    std::string error;
    const auto g = ident::parseTransferFunction(kPlant, &error);
    EXPECT_TRUE(g) << error;
    const double levels[] = {20, 40, 60, 80, 100, 80, 60, 40, 20};
    Eigen::VectorXd u(n);
    for (Eigen::Index k = 0; k < n; ++k) {
        const double t = k * ts;
        u[k] = t < 5 ? 0 : protocol::voltsToCode(levels[static_cast<int>((t - 5) / 5) % 9]);
    }
    const Eigen::VectorXd y = ident::simulate(*g, u, ts, 0.0);
    std::vector<data::Sample> out(static_cast<std::size_t>(n));
    for (Eigen::Index k = 0; k < n; ++k) {
        auto& s = out[static_cast<std::size_t>(k)];
        s.t = k * ts;
        s.volts = protocol::codeToVolts(static_cast<std::int32_t>(u[k]));
        s.counts = std::round(y[k]);
        s.positionNm = 0.25 * s.counts;
    }
    return out;
}

// Appends record[from, to) to the session's buffer in batches of one second, as the live
// stream does, each followed by samplesArrived; waits (bounded) for each fit to end
// before the next batch when `settle`.
void feed(AppSession& s, OnlineModel& m, const std::vector<data::Sample>& record, std::size_t from,
          std::size_t to, bool settle = true) {
    data::SampleBuffer& buf = writable(s, 1);
    for (std::size_t k = from; k < to;) {
        const std::size_t end = std::min(to, k + 100);
        for (; k < end; ++k)
            buf.append(record[k]);
        Q_EMIT s.samplesArrived(1);
        if (settle) {
            ASSERT_TRUE(waitUntil([&] { return !m.fitting(); }, 10000));
        }
    }
}

}  // namespace

// The paper profile's online fits: a 600 s window holds the 2p1z's slowest time constant
// (73 s) eight times; a fit whose slowest pole sits near 0 (DC gain 10 counts/code in a
// screenshot run) holds it less than once, and a pole on the right is no time constant.
TEST(OnlineFit, TheWindowPinsTheDcGainOnlyWhenItHoldsThreeSlowestTimeConstants) {
    using piezo::session::OnlineFit;
    using piezo::session::timeConstantsIn;
    EXPECT_NEAR(timeConstantsIn(600, {-0.0137, 0.0141}), 8.22, 1e-9);
    EXPECT_NEAR(timeConstantsIn(600, {-0.0001, 0}), 0.06, 1e-12);
    EXPECT_EQ(timeConstantsIn(600, {0.01, 0}), 0.0);
    EXPECT_EQ(timeConstantsIn(600, {0, 0}), 0.0);
    EXPECT_TRUE(std::isinf(timeConstantsIn(600, {}, false)));
    OnlineFit f;
    f.windowTimeConstants = timeConstantsIn(600, {-0.0137, 0.0141});
    EXPECT_TRUE(f.dcGainPinned());
    EXPECT_TRUE(f.usableForControl());
    // A start that leaves the window (ident's startBeyondRecord) is no measurement either.
    f.model.startBeyondRecord = true;
    EXPECT_FALSE(f.startWithinWindow());
    EXPECT_FALSE(f.usableForControl());
    f.model.startBeyondRecord = false;
    f.windowTimeConstants = timeConstantsIn(600, {-0.004, 0});  // 2.4 time constants
    EXPECT_FALSE(f.dcGainPinned());
    EXPECT_FALSE(f.usableForControl());
}

TEST(OnlineModel, ValidateNamesTheBadField) {
    AppSession session;  // live rate 100 Hz
    OnlineModel model(session);
    EXPECT_TRUE(model.validate(OnlineModelOptions{}).isEmpty());
    auto with = [](auto change) {
        OnlineModelOptions o;
        change(o);
        return o;
    };
    const QString shortWindow = model.validate(with([](auto& o) { o.windowS = 0.1; }));
    EXPECT_TRUE(shortWindow.contains("window")) << shortWindow.toStdString();
    EXPECT_TRUE(shortWindow.contains("20 samples")) << shortWindow.toStdString();
    EXPECT_TRUE(model.validate(with([](auto& o) { o.windowS = std::nan(""); })).contains("window"));
    EXPECT_TRUE(model.validate(with([](auto& o) { o.windowS = 1e9; })).contains("window"));
    EXPECT_TRUE(model.validate(with([](auto& o) { o.periodS = 0; })).contains("period"));
    EXPECT_TRUE(model.validate(with([](auto& o) { o.periodS = -1; })).contains("period"));
    EXPECT_TRUE(model.validate(with([](auto& o) {
                         o.structure = {0, 0, false};
                     }))
                    .contains("structure"));
    EXPECT_TRUE(model.validate(with([](auto& o) {
                         o.structure = {2, 2, false};
                     }))
                    .contains("structure"));
    // 0.2 s holds exactly 20 samples at 100 Hz.
    EXPECT_TRUE(model.validate(with([](auto& o) { o.windowS = 0.2; })).isEmpty());

    // Refused options keep the previous ones; the reason is in the event log.
    OnlineModelOptions good;
    good.windowS = 30;
    good.periodS = 5;
    model.setOptions(good);
    EXPECT_EQ(model.options().windowS, 30);
    model.setOptions(with([](auto& o) { o.periodS = 0; }));
    EXPECT_EQ(model.options().windowS, 30);
    EXPECT_EQ(model.options().periodS, 5);
    ASSERT_FALSE(session.events().empty());
    EXPECT_TRUE(session.events().back().text.contains("period"));

    QString error;
    EXPECT_FALSE(model.start(0, &error));
    EXPECT_TRUE(error.contains("channel")) << error.toStdString();
    EXPECT_FALSE(model.running());
}

TEST(OnlineModel, ConvergesToTheTrueTransferFunctionOnALinearProfile) {
    AppSession session;
    ASSERT_TRUE(connectSession(session, simAddress(50)));
    OnlineModel model(session);
    Recorder rec(model);
    QString error;
    ASSERT_TRUE(model.start(1, &error)) << error.toStdString();
    // Host-side refusals send nothing.
    EXPECT_FALSE(model.excite(Excitation::Staircase, -1, 100, 45, 1, &error));
    EXPECT_TRUE(error.contains("0..150")) << error.toStdString();
    EXPECT_FALSE(model.excite(Excitation::Staircase, 100, 20, 45, 1, &error));
    EXPECT_TRUE(error.contains("below")) << error.toStdString();
    EXPECT_FALSE(model.excite(Excitation::Sine, 20, 100, 0, 1, &error));
    EXPECT_TRUE(error.contains("period")) << error.toStdString();
    EXPECT_FALSE(model.excite(Excitation::Sine, 20, 100, 10, 0, &error));
    EXPECT_TRUE(error.contains("cycle")) << error.toStdString();
    EXPECT_FALSE(model.exciting());
    // Nine levels of 5 s per 45 s cycle: the run below lasts about three cycles, so the
    // staircase is restarted on the device's DONE at least twice (8 leave room for skips).
    ASSERT_TRUE(model.excite(Excitation::Staircase, 20, 100, 45, 8, &error)) << error.toStdString();
    EXPECT_TRUE(model.exciting());

    QElapsedTimer wall;
    wall.start();
    ASSERT_TRUE(waitUntil([&] { return rec.fits.size() >= 6; }, 20000))
        << rec.fits.size() << " fits; skipped:\n"
        << rec.skipText();
    const double wallS = wall.elapsed() / 1000.0;
    EXPECT_TRUE(model.exciting()) << "the staircase's cycles were not chained";
    ASSERT_EQ(model.history().size(), rec.fits.size());

    std::vector<double> fitMs;
    for (std::size_t i = 0; i < rec.fits.size(); ++i) {
        const OnlineFit& f = rec.fits[i];
        fitMs.push_back(f.model.wallMs);
        std::printf(
            "fit %zu: t = %.2f s, %d samples, fit %.4f%%, DC gain %.5f, dominant pole "
            "%.5f%+.5fi, %s, %.1f ms\n",
            i, f.deviceTime, f.samples, f.fitPercent, f.dcGain, f.dominantPole.real(),
            f.dominantPole.imag(), f.model.model.toString().c_str(), f.model.wallMs);
        EXPECT_EQ(f.model.structure, (ident::Structure{2, 1, false}));
        // The last 60 s, opened at the end of a held level with a quarter left at least.
        EXPECT_GE(f.samples, 1500);
        EXPECT_LE(f.samples, 6001);
        EXPECT_NEAR(f.deviceTime - f.startTime, (f.samples - 1) * 0.01, 1e-6);
        // One attempt per 10 s of device time, at the first batch (about 1 s of device
        // time at speed 50) that reaches it.
        if (i > 0) {
            EXPECT_GT(f.deviceTime, rec.fits[i - 1].deviceTime + 8.0);
        }
    }
    // After a few fits (the first window holds the rest before the staircase too), every
    // window's fit is the true transfer function.
    for (std::size_t i = 2; i < rec.fits.size(); ++i) {
        const OnlineFit& f = rec.fits[i];
        EXPECT_GE(f.fitPercent, 99.0) << "fit " << i;
        EXPECT_NEAR(f.dcGain / kTrueDcGain, 1.0, 0.01) << "fit " << i;
        EXPECT_NEAR(f.dominantPole.real() / kTruePole, 1.0, 0.03) << "fit " << i;
        EXPECT_NEAR(f.dominantPole.imag(), 0.0, 0.02) << "fit " << i;
        EXPECT_TRUE(f.usableForControl()) << "fit " << i << ": " << f.windowTimeConstants;
    }
    std::sort(fitMs.begin(), fitMs.end());
    std::printf(
        "online fit of a 60 s window at 100 Hz (2p1z): median %.1f ms, max "
        "%.1f ms over %zu fits; %.1f s wall for the run\n",
        fitMs[fitMs.size() / 2], fitMs.back(), fitMs.size(), wallS);

    // stop() ends the excitation on the device too: the staircase is aborted (or, when
    // stop() met a cycle's last tick, DONE) and is not chained again afterwards.
    model.stop();
    EXPECT_FALSE(model.running());
    EXPECT_FALSE(model.exciting());
    auto deviceState = [&] {
        QString state;
        session.controller().sequenceState(
            1, [&](std::optional<device::SequenceState> st, const QString&) {
                state = st ? st->status : QStringLiteral("?");
            });
        EXPECT_TRUE(waitUntil([&] { return !state.isEmpty(); }, 3000));
        return state;
    };
    const QString state = deviceState();
    EXPECT_TRUE(state == "ABORTED" || state == "DONE") << state.toStdString();
    waitUntil([] { return false; }, 500);  // 25 s of device time at 50x: a restart would show
    EXPECT_EQ(deviceState(), state);
}

// A paused excitation (the operator's, or a staircase whose next cycle the host started
// late: seen on a loaded CI machine at 50x, where 0.6 s of wall clock held a level for 30 s
// of device time) gives a window that opens 5 s after a step and holds that level for more
// than its first quarter. Opened at its first sample, the device's record was fitted at
// 98.2% with the slow pole 97% off (on this exact simulation it is fitted either way);
// the windows of that run that opened at the end of a held level were all fitted within
// 1e-4. So the window opens at the end of the held level when half the window follows it.
TEST(OnlineModel, AWindowThatOpensInAPausedExcitationIsFittedFromTheEndOfThePause) {
    const ident::TransferFunction plant{{0.325, 0.65}, {1, 1.5, 0.5}, 0.0};
    const double ts = 0.01;
    const double levels[] = {20, 40, 60, 80, 100, 80, 60, 40, 20};
    // The CI run's record: a cycle's last level (20 V) starts at 25.2 s; the next cycle
    // starts late, so 20 V is held until 54.3 s, where its second level (40 V) begins.
    const Eigen::Index n = 12000;
    Eigen::VectorXd u(n);
    for (Eigen::Index k = 0; k < n; ++k) {
        const double t = k * ts;
        const double v = t < 25.2   ? levels[static_cast<int>((t + 14.8) / 5) % 9]
                         : t < 54.3 ? 20.0
                                    : levels[(1 + static_cast<int>((t - 54.3) / 5)) % 9];
        u[k] = protocol::voltsToCode(v);
    }
    const Eigen::VectorXd y = ident::simulate(plant, u, ts, 0.0);
    // The window of the CI run's fit 3: 30.16 .. 90.16 s.
    std::vector<data::Sample> window;
    for (Eigen::Index k = 3016; k <= 9016; ++k) {
        data::Sample s;
        s.t = k * ts;
        s.volts = protocol::codeToVolts(static_cast<std::int32_t>(u[k]));
        s.counts = std::round(y[k]);
        window.push_back(s);
    }
    QString why;
    std::size_t first = 0;
    const auto d = windowRecord(window, &why, &first);
    ASSERT_TRUE(d) << why.toStdString();
    // It opens at the last sample of the held level (54.29 s).
    EXPECT_NEAR(window[first].t, 54.29, 0.005);
    const ident::IdentifiedModel m = ident::estimate(*d, {2, 1, false}, onlineEstimationOptions());
    EXPECT_GE(m.figures.fitPercent, 99.9);
    EXPECT_NEAR(m.model.dcGain() / kTrueDcGain, 1.0, 0.01);
    EXPECT_NEAR(dominantPole(m.model).real() / kTruePole, 1.0, 0.03);
}

TEST(OnlineModel, AWindowAcrossASegmentChangeIsSkippedWithAReason) {
    AppSession session;  // not connected: the test feeds the buffer
    OnlineModel model(session);
    Recorder rec(model);
    ASSERT_TRUE(model.start(1));
    auto record = staircaseRecord(140);
    // A gap in the trace at 65 s: a new segment from there on.
    for (auto& s : record)
        s.segment = s.t >= 65.0 - 1e-9 ? 1 : 0;

    feed(session, model, record, 0, 6001);  // up to t = 60 s: the first whole window
    ASSERT_EQ(rec.fits.size(), 1u) << rec.skipText();
    EXPECT_NEAR(rec.fits[0].deviceTime, 60.0, 1e-9);
    EXPECT_GE(rec.fits[0].fitPercent, 99.0);
    EXPECT_TRUE(rec.skips.empty()) << rec.skipText();

    // Windows ending at 70 ... 120 s hold the gap at 65 s; the one ending at 130 s does not.
    feed(session, model, record, 6001, 12501);
    EXPECT_EQ(rec.fits.size(), 1u);
    ASSERT_EQ(rec.skips.size(), 6u) << rec.skipText();
    for (const auto& r : rec.skips) {
        EXPECT_TRUE(r.contains("gap")) << r.toStdString();
        EXPECT_TRUE(r.contains("65.00 s")) << r.toStdString();
    }
    feed(session, model, record, 12501, 13101);
    ASSERT_EQ(rec.fits.size(), 2u) << rec.skipText();
    EXPECT_NEAR(rec.fits[1].deviceTime, 130.0, 1e-9);
    EXPECT_GE(rec.fits[1].fitPercent, 99.0);
    EXPECT_NEAR(rec.fits[1].dcGain / kTrueDcGain, 1.0, 0.01);

    // A reset of the buffer (the controller restarted) is said at once; the next fit waits
    // for a whole window of new data.
    writable(session, 1).clear();
    Q_EMIT session.bufferReset(1);
    ASSERT_EQ(rec.skips.size(), 7u);
    EXPECT_TRUE(rec.skips.back().contains("reset")) << rec.skips.back().toStdString();
    feed(session, model, record, 0, 5000);
    EXPECT_EQ(rec.fits.size(), 2u);
    EXPECT_EQ(rec.skips.size(), 7u) << rec.skipText();
    feed(session, model, record, 5000, 6001);
    EXPECT_EQ(rec.fits.size(), 3u) << rec.skipText();
}

TEST(OnlineModel, UnusableWindowsAreSkippedWithTheirReason) {
    AppSession session;
    OnlineModel model(session);
    OnlineModelOptions o;
    o.windowS = 20;
    o.periodS = 5;
    model.setOptions(o);
    Recorder rec(model);
    ASSERT_TRUE(model.start(1));
    auto record = staircaseRecord(100);

    // 0 V until 5 s: the first window (0 .. 4 s of data, then 20 s) is checked at 20 s
    // and has a moving input; a constant input is refused before anything is fitted.
    std::vector<data::Sample> still(record.begin(), record.begin() + 2001);
    for (auto& s : still)
        s.volts = 10.0;
    feed(session, model, still, 0, still.size());
    ASSERT_EQ(rec.skips.size(), 1u) << rec.skipText();
    EXPECT_TRUE(rec.skips[0].contains("constant")) << rec.skips[0].toStdString();
    EXPECT_TRUE(rec.fits.empty());

    // Two periods' worth at once, without the event loop in between: the second period
    // comes while the first fit runs.
    model.stop();
    writable(session, 1).clear();
    rec.skips.clear();
    ASSERT_TRUE(model.start(1));
    feed(session, model, record, 0, 2001, false);
    feed(session, model, record, 2001, 2601, false);
    ASSERT_EQ(rec.skips.size(), 1u) << rec.skipText();
    EXPECT_TRUE(rec.skips[0].contains("still running")) << rec.skips[0].toStdString();
    ASSERT_TRUE(waitUntil([&] { return !model.fitting(); }, 10000));
    ASSERT_EQ(rec.fits.size(), 1u);

    // The record rate changes (the live rate, an experiment's decimation): 20 ms steps.
    data::SampleBuffer& buf = writable(session, 1);
    const double t0 = record[2600].t;
    for (int k = 1; k <= 600; ++k) {
        data::Sample s = record[static_cast<std::size_t>(2600 + k)];
        s.t = t0 + 0.02 * k;
        buf.append(s);
        if (k % 50 == 0)
            Q_EMIT session.samplesArrived(1);
    }
    ASSERT_TRUE(waitUntil([&] { return !model.fitting(); }, 10000));
    ASSERT_FALSE(rec.skips.empty());
    EXPECT_TRUE(rec.skips.back().contains("not evenly sampled")) << rec.skipText();

    // stop() drops a fit in flight: no signal after it.
    const std::size_t fits = rec.fits.size(), skips = rec.skips.size();
    model.stop();
    buf.clear();
    ASSERT_TRUE(model.start(1));
    feed(session, model, record, 0, 2001, false);
    ASSERT_TRUE(model.fitting());
    model.stop();
    EXPECT_FALSE(model.fitting());
    waitUntil([] { return false; }, 300);
    EXPECT_EQ(rec.fits.size(), fits);
    EXPECT_EQ(rec.skips.size(), skips);

    // Nothing to excite without a device.
    QString error;
    EXPECT_FALSE(model.excite(Excitation::Staircase, 20, 100, 45, 1, &error));
    EXPECT_TRUE(error.contains("not connected")) << error.toStdString();
}

TEST(OnlineModel, AControllerRestartIsSkippedWithAReason) {
    AppSession session;
    ASSERT_TRUE(connectSession(session, simAddress(50)));
    OnlineModel model(session);
    OnlineModelOptions o;
    o.windowS = 5;
    o.periodS = 2;
    model.setOptions(o);
    Recorder rec(model);
    ASSERT_TRUE(model.start(1));
    ASSERT_TRUE(model.excite(Excitation::Sine, 20, 60, 4, 100));
    ASSERT_TRUE(waitUntil([&] { return rec.fits.size() >= 2; }, 10000)) << rec.skipText();
    ASSERT_TRUE(waitUntil([&] { return session.deviceSeconds() > 20; }, 10000));
    // A new connection to the embedded controller is a new controller: its clock starts
    // again at 0, the buffer is reset.
    session.disconnectDevice();
    EXPECT_FALSE(model.exciting());
    rec.skips.clear();
    ASSERT_TRUE(connectSession(session, simAddress(50)));
    ASSERT_TRUE(waitUntil([&] { return !rec.skips.empty(); }, 5000));
    EXPECT_TRUE(rec.skips.front().contains("reset")) << rec.skipText();
    EXPECT_TRUE(rec.skips.front().contains("restarted")) << rec.skipText();
}

TEST(OnlineModel, ExcitationIsRefusedWhileAnExperimentRunsOnTheChannel) {
    QTemporaryDir dir;  // outlives the session and its store
    AppSession session;
    ASSERT_TRUE(connectSession(session, simAddress(5)));
    QString error;
    ASSERT_TRUE(session.openSession(dir.filePath("s.db"), &error)) << error.toStdString();
    OnlineModel model(session);
    ASSERT_TRUE(model.start(1));
    ASSERT_TRUE(session.startExperiment("step", 1, experiment::defaultValues("step"), &error))
        << error.toStdString();
    EXPECT_FALSE(model.excite(Excitation::Staircase, 20, 100, 45, 1, &error));
    EXPECT_TRUE(error.contains("running")) << error.toStdString();
    EXPECT_FALSE(model.exciting());
    bool ended = false;
    QObject::connect(&session, &AppSession::experimentEnded, [&] { ended = true; });
    session.cancelAll();
    ASSERT_TRUE(waitUntil([&] { return ended; }, 5000));
}
