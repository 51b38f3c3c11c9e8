// piezoctl move: a closed-loop move of one fine axis, or a straight-line move of a
// manipulator's three, through device::Controller (the calls the GUI makes); with --wait
// it reports the device's own arrival event (trajectory time and on-target time, device
// seconds).
#include "cli_device.h"
#include "cli_options.h"
#include "device/controller.h"
#include "protocol/contract.h"

#include <QElapsedTimer>
#include <QRegularExpression>
#include <QThread>

#include <cmath>

namespace {

constexpr const char* kUsage =
    "usage: piezoctl move --device ADDR (--channel N --to NM | --manipulator M --to X,Y,Z)\n"
    "                     [--velocity NM/S] [--acceleration NM/S2] [--wait] [--timeout S]\n"
    "  Moves in closed loop along the controller's trajectory (SERV:POS or MAN:MOVE); the\n"
    "  loops must be on. --velocity / --acceleration set the channel's limits first (0 = a\n"
    "  step / unlimited). --wait waits (at most --timeout wall seconds, default 600) for the\n"
    "  controller's on-target event and prints the trajectory's arrival and the on-target\n"
    "  time in device seconds, and the position reached.\n";
const piezoctl::OptionSpec kOptions{
    {"device", "channel", "manipulator", "to", "velocity", "acceleration", "timeout"}, {"wait"}};

int runMove(piezoctl::CommandOptions& options, piezoctl::CommandIo& io) {
    const bool wait = options.flags.count("wait") > 0;
    std::map<std::string, std::string>& values = options.values;
    std::string error;
    const bool byManipulator = values.count("manipulator") > 0;
    if (byManipulator == (values.count("channel") > 0))
        return io.fail(QStringLiteral("give --channel N or --manipulator M"), 2);
    if (!values.count("to"))
        return io.fail(QStringLiteral("--to is missing"), 2);
    double index = 0, timeout = 600, velocity = -1, acceleration = -1;
    if (!piezoctl::numberOption(values, byManipulator ? "manipulator" : "channel", 0, &index,
                                &error) ||
        !piezoctl::numberOption(values, "timeout", 600, &timeout, &error, "s") ||
        !piezoctl::numberOption(values, "velocity", -1, &velocity, &error, "nm/s") ||
        !piezoctl::numberOption(values, "acceleration", -1, &acceleration, &error, "nm/s^2"))
        return io.fail(QString::fromStdString(error), 2);
    const int maxIndex =
        byManipulator ? piezo::protocol::kChannelCount / 3 : piezo::protocol::kChannelCount;
    if (index != std::floor(index) || index < 1 || index > maxIndex)
        return io.fail(
            QStringLiteral("--%1 %2 outside 1..%3")
                .arg(byManipulator ? QStringLiteral("manipulator") : QStringLiteral("channel"))
                .arg(index)
                .arg(maxIndex),
            2);
    if (timeout <= 0)
        return io.fail(QStringLiteral("--timeout must be > 0 s"), 2);
    const QStringList to = QString::fromStdString(values["to"]).split(QLatin1Char(','));
    std::array<double, 3> target{};
    if (to.size() != (byManipulator ? 3 : 1))
        return io.fail(byManipulator ? QStringLiteral("--to needs X,Y,Z in nm for a manipulator")
                                     : QStringLiteral("--to needs one position in nm"),
                       2);
    for (int i = 0; i < to.size(); ++i) {
        bool ok = false;
        target[static_cast<std::size_t>(i)] = to[i].toDouble(&ok);
        if (!ok || !std::isfinite(target[static_cast<std::size_t>(i)]))
            return io.fail(QStringLiteral("--to: '%1' is not a number").arg(to[i]), 2);
    }
    const int n = static_cast<int>(index);
    auto client = piezoctl::connectDevice(options.device(), io);
    if (!client)
        return piezoctl::connectFailure(options.device());
    piezo::device::Controller controller(*client);
    QStringList events;
    QObject::connect(client.get(), &piezo::device::DeviceClient::message,
                     [&events](const QString& m) { events << m; });
    const piezoctl::ControlLease lease(controller);
    if (!lease.reply().ok)
        return io.fail(lease.reply().error, 1);
    const int first = byManipulator ? 3 * n - 2 : n, count = byManipulator ? 3 : 1;
    const bool newVelocity = values.count("velocity") > 0,
               newAcceleration = values.count("acceleration") > 0;
    if (newVelocity || newAcceleration) {
        for (int ch = first; ch < first + count; ++ch) {
            QString why;
            auto s = piezoctl::awaitValue<piezo::device::PositioningSettings>(
                [&](auto d) { controller.positioning(ch, d); }, &why);
            if (!s)
                return io.fail(why, 1);
            if (newVelocity)
                s->velocityNmPerS = velocity;
            if (newAcceleration)
                s->accelerationNmPerS2 = acceleration;
            if (const auto r =
                    piezoctl::awaitReply([&](auto d) { controller.setPositioning(ch, *s, d); });
                !r.ok)
                return io.fail(r.error, 2);
        }
    }
    // Events queued before the move are not this move's.
    piezoctl::runCommand(*client, QStringLiteral("SYST:ERR:ALL?"));
    const auto moved = piezoctl::awaitReply([&](auto d) {
        if (byManipulator)
            controller.moveManipulator(n, target, d);
        else
            controller.moveTo(n, target[0], d);
    });
    if (!moved.ok)
        return io.fail(moved.error, moved.deviceError || moved.refused ? 2 : 1);
    const QString what = byManipulator ? QStringLiteral("manipulator %1").arg(n)
                                       : QStringLiteral("channel %1").arg(n);
    io.out << what << ": moving to " << values["to"].c_str() << " nm\n";
    if (!wait)
        return 0;
    // The controller queues an event when the move is on target: read the queue until it
    // comes (the polling also feeds the watchdog).
    const QRegularExpression arrived(QStringLiteral(
        "203,\"On target; ([^\"]*trajectory ([0-9.]+) s, on target ([0-9.]+) s[^\"]*)\""));
    QElapsedTimer clock;
    clock.start();
    QString detail, trajectoryS, onTargetS;
    while (detail.isEmpty()) {
        const auto q = piezoctl::runCommand(*client, QStringLiteral("SYST:ERR:ALL?"));
        if (!q.ok)
            return io.fail(q.error, 1);
        for (auto it = arrived.globalMatch(q.text); it.hasNext();) {
            const auto m = it.next();
            if (m.captured(1).startsWith(byManipulator ? QStringLiteral("manipulator %1 ").arg(n)
                                                       : QStringLiteral("channel %1 ").arg(n))) {
                detail = m.captured(1);
                trajectoryS = m.captured(2);
                onTargetS = m.captured(3);
            }
        }
        if (detail.isEmpty() && q.text.contains(QLatin1String("Emergency stop")))
            return io.fail(QStringLiteral("the move ended in an emergency stop"), 1);
        if (detail.isEmpty() && clock.elapsed() > timeout * 1000)
            return io.fail(QStringLiteral("not on target within %1 s").arg(timeout), 1);
        if (detail.isEmpty())
            QThread::msleep(20);
    }
    QString position, why;
    if (byManipulator) {
        const auto p = piezoctl::awaitValue<std::array<double, 3>>(
            [&](auto d) { controller.manipulatorPosition(n, d); }, &why);
        position = p ? QStringLiteral("%1,%2,%3")
                           .arg((*p)[0], 0, 'f', 1)
                           .arg((*p)[1], 0, 'f', 1)
                           .arg((*p)[2], 0, 'f', 1)
                     : why;
    } else {
        const auto p =
            piezoctl::awaitValue<double>([&](auto d) { controller.position(n, d); }, &why);
        position = p ? QString::number(*p, 'f', 1) : why;
    }
    io.out << what << ": trajectory arrived after " << trajectoryS << " s, on target after "
           << onTargetS << " s (device time); position " << position << " nm\n";
    return 0;
}

const piezoctl::CommandRegistrar registrar{"move", "closed-loop move of a channel or manipulator",
                                           kUsage, kOptions, runMove};

}  // namespace
