// piezoctl move and piezoctl config against the real piezosim (issue 20): a move waited
// for prints the controller's own arrival figures; bad input is refused with the option
// or the limit named, and nothing moves; the settings round-trip through a register.
#include "support/device_helpers.h"
#include "support/piezoctl_process.h"
#include "support/piezosim_process.h"

#include <gtest/gtest.h>

#include <QRegularExpression>
#include <QTemporaryDir>
#include <QThread>

using piezo::test::askDevice;
using piezo::test::connectClient;
using piezo::test::PiezosimProcess;
using piezo::test::runPiezoctl;

namespace {

struct Sim {
    explicit Sim(const QStringList& extra = {})
        : process(QStringList{QStringLiteral("--speed"), QStringLiteral("2000"),
                              QStringLiteral("--watchdog"), QStringLiteral("0"),
                              QStringLiteral("--state"), QStringLiteral("none")} +
                  extra) {}
    QString scpi(const QString& line) {
        const auto r = runPiezoctl(
            {QStringLiteral("scpi"), QStringLiteral("--device"), process.address(), line});
        return QString::fromUtf8(r.out).trimmed() + QString::fromUtf8(r.err).trimmed();
    }
    PiezosimProcess process;
};

TEST(PiezoctlMove, AWaitedMovePrintsTheTrajectoryAndOnTargetTimesAndArrives) {
    Sim sim;
    ASSERT_TRUE(sim.process.ok());
    // The paper's gains, the loop closed at rest at 20 V.
    EXPECT_EQ(sim.scpi(QStringLiteral("SOUR1:VOLT 20")), QString());
    QThread::msleep(500);  // 1000 s of device time: at rest
    EXPECT_EQ(sim.scpi(QStringLiteral("SERV1:PID 0.25,0.005,1;:SERV1:STAT ON")), QString());
    const double start = sim.scpi(QStringLiteral("SERV1:POS?")).toDouble();
    const QString to = QString::number(start + 2000, 'f', 1);
    const auto r = runPiezoctl({"move", "--device", sim.process.address(), "--channel", "1", "--to",
                                to, "--velocity", "50", "--wait", "--timeout", "60"});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QString out = QString::fromUtf8(r.out);
    const auto m = QRegularExpression(
                       "channel 1: trajectory arrived after ([0-9.]+) s, on target after ([0-9.]+) "
                       "s \\(device time\\); position ([-0-9.]+) nm")
                       .match(out);
    ASSERT_TRUE(m.hasMatch()) << out.toStdString();
    // 2000 nm at 50 nm/s and the default 4 nm/s^2: 2000 / 50 + 50 / 4 = 52.5 s.
    EXPECT_NEAR(m.captured(1).toDouble(), 52.5, 0.01);
    EXPECT_GT(m.captured(2).toDouble(), m.captured(1).toDouble());
    EXPECT_NEAR(m.captured(3).toDouble(), start + 2000, 15.0);
    EXPECT_EQ(sim.scpi(QStringLiteral("SERV1:STAT?;VEL?")), QStringLiteral("1;50.000000"))
        << "the loop holds after piezoctl exits; the velocity stays set";
}

TEST(PiezoctlMove, RefusalsNameTheLimitOrTheOptionAndNothingMoves) {
    Sim sim;
    ASSERT_TRUE(sim.process.ok());
    sim.scpi(QStringLiteral("SOUR1:VOLT 10"));
    QThread::msleep(200);
    sim.scpi(QStringLiteral("SERV1:PID 0.25,0.005,1;:SERV1:STAT ON;:SERV1:LIM 0,3000"));
    const QString before = sim.scpi(QStringLiteral("SERV1:POS?;:SERV1:MOV?"));
    auto move = [&](const QStringList& extra) {
        return runPiezoctl(QStringList{"move", "--device", sim.process.address()} + extra);
    };
    const auto beyond = move({"--channel", "1", "--to", "3500"});
    EXPECT_EQ(beyond.exitCode, 2);
    EXPECT_TRUE(beyond.err.contains("beyond its upper limit 3000.0 nm (SERV1:LIM)"))
        << beyond.err.toStdString();
    EXPECT_EQ(sim.scpi(QStringLiteral("SERV1:TARG?;:SERV1:MOV?")).section(';', 1),
              QStringLiteral("0"));
    // Beyond the device's +-1 mm the host refuses before sending: bad input too.
    const auto far = move({"--channel", "1", "--to", "999999999"});
    EXPECT_EQ(far.exitCode, 2);
    EXPECT_TRUE(far.err.contains("not a position within +-1 mm")) << far.err.toStdString();
    const auto five = move({"--manipulator", "5", "--to", "0,0,0"});
    EXPECT_EQ(five.exitCode, 2);
    EXPECT_TRUE(five.err.contains("--manipulator 5 outside 1..4")) << five.err.toStdString();
    const auto open = move({"--manipulator", "1", "--to", "100,100,100"});
    EXPECT_EQ(open.exitCode, 2);
    EXPECT_TRUE(open.err.contains("the loop of channel 2 (M1 Y) is off")) << open.err.toStdString();
    const auto word = move({"--channel", "1", "--to", "far"});
    EXPECT_EQ(word.exitCode, 2);
    EXPECT_TRUE(word.err.contains("--to: 'far' is not a number")) << word.err.toStdString();
    const auto fast = move({"--channel", "1", "--to", "100", "--velocity", "-3"});
    EXPECT_EQ(fast.exitCode, 2);
    EXPECT_TRUE(fast.err.contains("velocity -3 nm/s outside")) << fast.err.toStdString();
    EXPECT_EQ(sim.scpi(QStringLiteral("SERV1:POS?;:SERV1:MOV?")).section(';', 1),
              before.section(';', 1));
}

TEST(PiezoctlConfig, SaveShowRecallRoundTrip) {
    QTemporaryDir dir;
    PiezosimProcess sim({QStringLiteral("--speed"), QStringLiteral("50"), QStringLiteral("--state"),
                         dir.filePath(QStringLiteral("state.txt"))});
    ASSERT_TRUE(sim.ok());
    auto ctl = [&](const QStringList& a) {
        return runPiezoctl(QStringList{"config"} + a + QStringList{"--device", sim.address()});
    };
    auto c = connectClient(sim.address());
    ASSERT_TRUE(askDevice(*c, QStringLiteral("SERV3:LIM -50,9000;:SERV3:VEL 12"), true).ok);
    const auto saved = ctl({"save", "--register", "4"});
    ASSERT_EQ(saved.exitCode, 0) << saved.err.toStdString();
    EXPECT_TRUE(saved.out.contains("saved the settings to register 4"));
    ASSERT_TRUE(askDevice(*c, QStringLiteral("SERV3:LIM 0,1;:SERV3:VEL 99"), true).ok);
    const auto shown = ctl({"show", "--register", "4"});
    ASSERT_EQ(shown.exitCode, 0) << shown.err.toStdString();
    EXPECT_TRUE(shown.out.contains("registers holding settings: 4")) << shown.out.toStdString();
    EXPECT_TRUE(shown.out.contains("  SERV3:LIM -50,9000\n")) << shown.out.toStdString();
    EXPECT_EQ(ctl({"recall", "--register", "4"}).exitCode, 0);
    EXPECT_EQ(askDevice(*c, QStringLiteral("SERV3:LIM?;VEL?")).text,
              QStringLiteral("-50.000,9000.000;12.000000"));
    const auto empty = ctl({"recall", "--register", "7"});
    EXPECT_EQ(empty.exitCode, 1);
    EXPECT_TRUE(empty.err.contains("register 7 is empty")) << empty.err.toStdString();
    EXPECT_EQ(ctl({"recall", "--register", "12"}).exitCode, 2);
}

}  // namespace
