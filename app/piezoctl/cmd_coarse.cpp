// piezoctl coarse: steps a coarse stick-slip axis open loop and reports the steps made,
// or reads (and zeroes) its state and count; against piezosim also the simulator-only true
// position of the slider.
#include "cli_device.h"
#include "cli_options.h"

#include "device/controller.h"
#include "protocol/coarse_contract.h"
#include "protocol/contract.h"
#include "session/app_session.h"

#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>

#include <cmath>
#include <memory>
#include <optional>

namespace {

using piezo::device::CoarseSettings;
using piezo::device::CoarseState;

const char* const kUsage =
    "usage: piezoctl coarse --channel N [--steps K] [--frequency HZ] [--amplitude V] [--zero]\n"
    "                       [--true] [--timeout S] [--device ADDR]\n"
    "  Steps the coarse stick-slip axis of channel N (1..12: M1 X ... M4 Z) open loop: K\n"
    "  steps (negative: backward), timed by the controller at HZ sawtooth periods per second\n"
    "  (1 Hz to half its servo rate) of V volts (0..150 V; no step below the stick\n"
    "  threshold). Waits for the run, then prints the steps made and the axis's count (the\n"
    "  open-loop estimate). Without --steps it prints the axis's state, count, frequency and\n"
    "  amplitude. --frequency and --amplitude are kept by the axis for later runs. --zero\n"
    "  zeroes the count first. --true also prints where the slider really is: piezosim\n"
    "  only (SIM:COAR:TRUE?); a real controller has no sensor there. --timeout S gives the\n"
    "  run S seconds of wall time (default: its length at the device's pace plus 10 s); then\n"
    "  it is stopped. Ctrl-C stops the axis. The control lock is taken for the run and\n"
    "  handed back.\n"
    "  ADDR: sim[?speed=N&seed=N] (default; an embedded controller of its own),\n"
    "        tcp://HOST[:PORT], serial:/dev/ttyUSB0[?baud=115200]\n"
    "  Exit 0 done, 1 failed or stopped early, 2 bad input.\n";
const piezoctl::OptionSpec kOptions{
    {"device", "channel", "steps", "frequency", "amplitude", "timeout"}, {"zero", "true"}};

QString axisName(int channel) {
    return QStringLiteral("coarse axis %1 (%2)")
        .arg(channel)
        .arg(piezo::session::channelName(channel));
}

int runCoarse(piezoctl::CommandOptions& opt, piezoctl::CommandIo& io) {
    auto bad = [&io](const QString& why) { return io.fail(why, 2); };

    // Everything is checked before the device is opened: nothing moves on bad input.
    if (!opt.has("channel"))
        return bad(
            QStringLiteral("--channel N is required (1..%1)").arg(piezo::protocol::kChannelCount));
    const auto channelValue = piezoctl::wholeNumber(opt.text("channel"));
    if (!channelValue || *channelValue < 1 || *channelValue > piezo::protocol::kChannelCount)
        return bad(QStringLiteral("--channel '%1' must be a whole number 1..%2")
                       .arg(opt.text("channel"))
                       .arg(piezo::protocol::kChannelCount));
    const int channel = static_cast<int>(*channelValue);
    std::optional<qint64> steps;
    if (opt.has("steps")) {
        steps = piezoctl::wholeNumber(opt.text("steps"));
        if (!steps || std::abs(*steps) > piezo::protocol::kCoarseMaxSteps)
            return bad(QStringLiteral("--steps '%1' must be a whole number -%2..%2")
                           .arg(opt.text("steps"))
                           .arg(piezo::protocol::kCoarseMaxSteps));
    }
    std::optional<double> frequency;
    if (opt.has("frequency")) {
        frequency = piezoctl::finiteNumber(opt.text("frequency"));
        if (!frequency || *frequency < piezo::protocol::kCoarseMinFrequencyHz)
            return bad(QStringLiteral("--frequency '%1' must be a number of Hz, at least %2 "
                                      "(at most half the controller's servo rate)")
                           .arg(opt.text("frequency"))
                           .arg(piezo::protocol::kCoarseMinFrequencyHz));
    }
    std::optional<double> amplitude;
    if (opt.has("amplitude")) {
        amplitude = piezoctl::finiteNumber(opt.text("amplitude"));
        if (!amplitude || *amplitude < piezo::protocol::kCoarseMinAmplitudeVolts ||
            *amplitude > piezo::protocol::kCoarseMaxAmplitudeVolts)
            return bad(QStringLiteral("--amplitude '%1' must be a number of volts in 0..150")
                           .arg(opt.text("amplitude")));
    }
    std::optional<double> timeoutS;
    if (opt.has("timeout")) {
        timeoutS = piezoctl::finiteNumber(opt.text("timeout"));
        if (!timeoutS || *timeoutS <= 0 || *timeoutS > 1e6)
            return bad(QStringLiteral("--timeout '%1' must be a number of seconds > 0")
                           .arg(opt.text("timeout")));
    }
    const QString device = opt.device();
    auto client = piezoctl::connectDevice(device, io);
    if (!client)
        return piezoctl::connectFailure(device);
    piezo::device::Controller dev(*client);
    const bool moves = steps || frequency || amplitude || opt.has("zero");
    auto fail = [&](const QString& why) { return io.fail(why, 1); };
    QString why;
    // The lock for a run that moves, handed back however the command ends.
    std::optional<piezoctl::ControlLease> lease;
    if (moves) {
        lease.emplace(dev);
        if (const auto& lock = lease->reply(); !lock.ok)
            return fail(lock.deviceError == -203
                            ? QStringLiteral("another host holds control of the controller")
                            : lock.error);
    }
    if (frequency) {
        // The highest frequency is this controller's: half its servo rate.
        const auto rate =
            piezoctl::awaitValue<double>([&](auto done) { dev.servoRate(done); }, &why);
        if (!rate)
            return fail(why);
        const double max = piezo::protocol::coarseMaxFrequencyHz(*rate);
        if (*frequency > max)
            return bad(QStringLiteral("--frequency %1 Hz is above this controller's %2 Hz (half "
                                      "its %3 Hz servo rate)")
                           .arg(*frequency)
                           .arg(max)
                           .arg(*rate));
        const auto r = piezoctl::awaitReply(
            [&](auto done) { dev.setCoarseFrequency(channel, *frequency, done); });
        if (!r.ok)
            return fail(r.error);
    }
    if (amplitude) {
        const auto r = piezoctl::awaitReply(
            [&](auto done) { dev.setCoarseAmplitude(channel, *amplitude, done); });
        if (!r.ok)
            return fail(r.error);
    }
    if (opt.has("zero")) {
        const auto r = piezoctl::awaitReply([&](auto done) { dev.coarseZero(channel, done); });
        if (!r.ok)
            return fail(r.error);
    }
    const auto settings = piezoctl::awaitValue<CoarseSettings>(
        [&](auto done) { dev.coarseSettings(channel, done); }, &why);
    if (!settings)
        return fail(why);

    int rc = 0;
    if (steps) {
        const auto start = piezoctl::awaitValue<qint64>(
            [&](auto done) { dev.coarseStepAt(channel, *steps, done); }, &why);
        if (!start)
            return fail(why);
        // Wait for the run: poll its state; Ctrl-C or the time limit stop the axis.
        const double runS = static_cast<double>(std::abs(*steps)) / settings->frequencyHz;
        const double limitS = timeoutS ? *timeoutS : runS + 10.0;
        QEventLoop loop;
        QString stoppedBy;
        bool idle = *steps == 0, inFlight = false;
        QTimer poll;
        poll.setInterval(20);
        QObject::connect(&poll, &QTimer::timeout, &loop, [&] {
            if (inFlight)
                return;
            inFlight = true;
            dev.coarseState(channel, [&](std::optional<CoarseState> st, const QString& why) {
                inFlight = false;
                if (!st) {
                    stoppedBy = why;
                    loop.quit();
                } else if (!st->moving) {
                    idle = true;
                    loop.quit();
                }
            });
        });
        QTimer deadline;
        deadline.setSingleShot(true);
        QObject::connect(&deadline, &QTimer::timeout, &loop, [&] {
            stoppedBy = QStringLiteral("no end within %1 s (--timeout)").arg(limitS);
            loop.quit();
        });
        piezoctl::InterruptWatch interrupt([&] {
            stoppedBy = QStringLiteral("interrupted");
            loop.quit();
        });
        if (!idle) {
            poll.start();
            deadline.start(static_cast<int>(std::min(limitS * 1000.0, 2.0e9)));
            loop.exec();
        }
        interrupt.stop();
        poll.stop();
        if (!idle) {
            rc = 1;
            const auto stop =
                piezoctl::awaitReply([&](auto done) { dev.coarseStop(channel, done); });
            io.err << "piezoctl coarse: " << stoppedBy
                   << (stop.ok ? QStringLiteral(": the axis was stopped")
                               : QStringLiteral(": stopping the axis failed: %1").arg(stop.error))
                   << "\n";
        }
        const auto count =
            piezoctl::awaitValue<qint64>([&](auto done) { dev.coarseCount(channel, done); }, &why);
        if (!count)
            return fail(why);
        const qint64 made = *count - *start;
        io.out << axisName(channel) << ": " << made << " of " << *steps << " steps made"
               << (made == *steps ? QString() : QStringLiteral(" (stopped early)")) << "; count "
               << *count << "; " << QString::number(settings->frequencyHz, 'f', 3) << " Hz, "
               << QString::number(settings->amplitudeVolts, 'f', 3) << " V\n";
        if (made != *steps && idle) {
            rc = 1;
            io.err << "piezoctl coarse: the controller ended the run early (E-stop, watchdog, "
                      "*RST or another host)\n";
        }
    } else {
        const auto st = piezoctl::awaitValue<CoarseState>(
            [&](auto done) { dev.coarseState(channel, done); }, &why);
        if (!st)
            return fail(why);
        const auto count =
            piezoctl::awaitValue<qint64>([&](auto done) { dev.coarseCount(channel, done); }, &why);
        if (!count)
            return fail(why);
        io.out << axisName(channel) << ": "
               << (st->moving ? QStringLiteral("MOVING, %1 steps left").arg(st->stepsLeft)
                              : QStringLiteral("IDLE"))
               << "; count " << *count << "; " << QString::number(settings->frequencyHz, 'f', 3)
               << " Hz, " << QString::number(settings->amplitudeVolts, 'f', 3) << " V\n";
    }
    if (opt.has("true")) {
        const auto truth = piezoctl::awaitValue<double>(
            [&](auto done) { dev.simulatedCoarseTruePosition(channel, done); }, &why);
        if (!truth)
            return fail(QStringLiteral("--true: %1").arg(why));
        io.out << "simulator only (no real controller measures it): true position "
               << QString::number(*truth, 'f', 3) << " nm\n";
    }
    return rc;
}

const piezoctl::CommandRegistrar registrar{
    "coarse", "step a coarse stick-slip axis open loop; read or zero its count", kUsage, kOptions,
    runCoarse};

}  // namespace
