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
using piezo::device::Controller;
using piezo::device::Reply;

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

// Runs one asynchronous call to its callback in a local event loop (the client's own
// timeouts bound it), as a command-line tool may.
Reply waitReply(const std::function<void(Controller::Done)>& call) {
    Reply out;
    bool done = false;
    QEventLoop loop;
    call([&](const Reply& r) {
        out = r;
        done = true;
        loop.quit();
    });
    if (!done)
        loop.exec();
    return out;
}

template <typename T>
std::pair<std::optional<T>, QString> waitValue(
    const std::function<void(Controller::Value<T>)>& call) {
    std::pair<std::optional<T>, QString> out;
    bool done = false;
    QEventLoop loop;
    call([&](std::optional<T> v, const QString& why) {
        out = {v, why};
        done = true;
        loop.quit();
    });
    if (!done)
        loop.exec();
    return out;
}

// A whole number from an option's text, or nullopt.
std::optional<qint64> wholeNumber(const QString& text) {
    bool ok = false;
    const qint64 v = text.toLongLong(&ok);
    return ok ? std::optional<qint64>(v) : std::nullopt;
}

std::optional<double> number(const QString& text) {
    bool ok = false;
    const double v = text.toDouble(&ok);
    return ok && std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

QString axisName(int channel) {
    return QStringLiteral("coarse axis %1 (%2)")
        .arg(channel)
        .arg(piezo::session::channelName(channel));
}

int runCoarse(const QStringList& args, piezoctl::CommandIo& io) {
    piezoctl::CommandOptions opt;
    if (const auto rc = piezoctl::readCommandOptions(
            "coarse", kUsage, args,
            {{"device", "channel", "steps", "frequency", "amplitude", "timeout"}, {"zero", "true"}},
            io, &opt))
        return *rc;
    auto bad = [&io](const QString& why) { return io.fail(why, 2); };

    // Everything is checked before the device is opened: nothing moves on bad input.
    if (!opt.has("channel"))
        return bad(
            QStringLiteral("--channel N is required (1..%1)").arg(piezo::protocol::kChannelCount));
    const auto channelValue = wholeNumber(opt.text("channel"));
    if (!channelValue || *channelValue < 1 || *channelValue > piezo::protocol::kChannelCount)
        return bad(QStringLiteral("--channel '%1' must be a whole number 1..%2")
                       .arg(opt.text("channel"))
                       .arg(piezo::protocol::kChannelCount));
    const int channel = static_cast<int>(*channelValue);
    std::optional<qint64> steps;
    if (opt.has("steps")) {
        steps = wholeNumber(opt.text("steps"));
        if (!steps || std::abs(*steps) > piezo::protocol::kCoarseMaxSteps)
            return bad(QStringLiteral("--steps '%1' must be a whole number -%2..%2")
                           .arg(opt.text("steps"))
                           .arg(piezo::protocol::kCoarseMaxSteps));
    }
    std::optional<double> frequency;
    if (opt.has("frequency")) {
        frequency = number(opt.text("frequency"));
        if (!frequency || *frequency < piezo::protocol::kCoarseMinFrequencyHz)
            return bad(QStringLiteral("--frequency '%1' must be a number of Hz, at least %2 "
                                      "(at most half the controller's servo rate)")
                           .arg(opt.text("frequency"))
                           .arg(piezo::protocol::kCoarseMinFrequencyHz));
    }
    std::optional<double> amplitude;
    if (opt.has("amplitude")) {
        amplitude = number(opt.text("amplitude"));
        if (!amplitude || *amplitude < piezo::protocol::kCoarseMinAmplitudeVolts ||
            *amplitude > piezo::protocol::kCoarseMaxAmplitudeVolts)
            return bad(QStringLiteral("--amplitude '%1' must be a number of volts in 0..150")
                           .arg(opt.text("amplitude")));
    }
    std::optional<double> timeoutS;
    if (opt.has("timeout")) {
        timeoutS = number(opt.text("timeout"));
        if (!timeoutS || *timeoutS <= 0 || *timeoutS > 1e6)
            return bad(QStringLiteral("--timeout '%1' must be a number of seconds > 0")
                           .arg(opt.text("timeout")));
    }
    const QString device = opt.has("device") ? opt.text("device") : QStringLiteral("sim");
    QString error;
    if (!piezo::link::DeviceAddress::parse(device, &error))
        return bad(QStringLiteral("--device: %1").arg(error));

    auto client = piezoctl::connectDevice(device, io);
    if (!client)
        return 1;
    Controller dev(*client);
    const bool moves = steps || frequency || amplitude || opt.has("zero");
    auto fail = [&](const QString& why) { return io.fail(why, 1); };
    // The lock for the run, handed back however the command ends (a connection that
    // closes holding it makes the controller ramp every output to 0 V).
    bool locked = false;
    struct Unlock {
        std::function<void()> run;
        ~Unlock() { run(); }
    } unlock{[&] {
        if (locked)
            waitReply([&](auto done) { dev.setLock(false, done); });
    }};
    if (moves) {
        const Reply lock = waitReply([&](auto done) { dev.setLock(true, done); });
        if (!lock.ok)
            return fail(lock.deviceError == -203
                            ? QStringLiteral("another host holds control of the controller")
                            : lock.error);
        locked = true;
    }
    if (frequency) {
        // The highest frequency is this controller's: half its servo rate.
        const auto rate = waitValue<double>([&](auto done) { dev.servoRate(done); });
        if (!rate.first)
            return fail(rate.second);
        const double max = piezo::protocol::coarseMaxFrequencyHz(*rate.first);
        if (*frequency > max)
            return bad(QStringLiteral("--frequency %1 Hz is above this controller's %2 Hz (half "
                                      "its %3 Hz servo rate)")
                           .arg(*frequency)
                           .arg(max)
                           .arg(*rate.first));
        const Reply r =
            waitReply([&](auto done) { dev.setCoarseFrequency(channel, *frequency, done); });
        if (!r.ok)
            return fail(r.error);
    }
    if (amplitude) {
        const Reply r =
            waitReply([&](auto done) { dev.setCoarseAmplitude(channel, *amplitude, done); });
        if (!r.ok)
            return fail(r.error);
    }
    if (opt.has("zero")) {
        const Reply r = waitReply([&](auto done) { dev.coarseZero(channel, done); });
        if (!r.ok)
            return fail(r.error);
    }
    const auto settings =
        waitValue<CoarseSettings>([&](auto done) { dev.coarseSettings(channel, done); });
    if (!settings.first)
        return fail(settings.second);

    int rc = 0;
    if (steps) {
        const auto start =
            waitValue<qint64>([&](auto done) { dev.coarseStepAt(channel, *steps, done); });
        if (!start.first)
            return fail(start.second);
        // Wait for the run: poll its state; Ctrl-C or the time limit stop the axis.
        const double runS = static_cast<double>(std::abs(*steps)) / settings.first->frequencyHz;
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
            const Reply stop = waitReply([&](auto done) { dev.coarseStop(channel, done); });
            io.err << "piezoctl coarse: " << stoppedBy
                   << (stop.ok ? QStringLiteral(": the axis was stopped")
                               : QStringLiteral(": stopping the axis failed: %1").arg(stop.error))
                   << "\n";
        }
        const auto count = waitValue<qint64>([&](auto done) { dev.coarseCount(channel, done); });
        if (!count.first)
            return fail(count.second);
        const qint64 made = *count.first - *start.first;
        io.out << axisName(channel) << ": " << made << " of " << *steps << " steps made"
               << (made == *steps ? QString() : QStringLiteral(" (stopped early)")) << "; count "
               << *count.first << "; " << QString::number(settings.first->frequencyHz, 'f', 3)
               << " Hz, " << QString::number(settings.first->amplitudeVolts, 'f', 3) << " V\n";
        if (made != *steps && idle) {
            rc = 1;
            io.err << "piezoctl coarse: the controller ended the run early (E-stop, watchdog, "
                      "*RST or another host)\n";
        }
    } else {
        const auto st = waitValue<CoarseState>([&](auto done) { dev.coarseState(channel, done); });
        const auto count = waitValue<qint64>([&](auto done) { dev.coarseCount(channel, done); });
        if (!st.first)
            return fail(st.second);
        if (!count.first)
            return fail(count.second);
        io.out << axisName(channel) << ": "
               << (st.first->moving
                       ? QStringLiteral("MOVING, %1 steps left").arg(st.first->stepsLeft)
                       : QStringLiteral("IDLE"))
               << "; count " << *count.first << "; "
               << QString::number(settings.first->frequencyHz, 'f', 3) << " Hz, "
               << QString::number(settings.first->amplitudeVolts, 'f', 3) << " V\n";
    }
    if (opt.has("true")) {
        const auto truth =
            waitValue<double>([&](auto done) { dev.simulatedCoarseTruePosition(channel, done); });
        if (!truth.first)
            return fail(QStringLiteral("--true: %1").arg(truth.second));
        io.out << "simulator only (no real controller measures it): true position "
               << QString::number(*truth.first, 'f', 3) << " nm\n";
    }
    return rc;
}

const piezoctl::CommandRegistrar registrar{
    "coarse", "step a coarse stick-slip axis open loop; read or zero its count", runCoarse};

}  // namespace
