// The real piezosim binary on a loopback port, driven by core's DeviceClient over TCP.
#include "device/device_client.h"
#include "support/device_helpers.h"
#include "support/piezosim_process.h"
#include "support/wait.h"

#include <QElapsedTimer>

#include <gtest/gtest.h>

#include <csignal>

using piezo::device::DeviceClient;
using piezo::device::Reply;
using piezo::test::PiezosimProcess;
using piezo::test::waitUntil;

namespace {

std::unique_ptr<DeviceClient> connectTo(const QString& address) {
    return piezo::test::connectClient(address);
}

Reply ask(DeviceClient& c, const QString& cmd, bool write = false) {
    return piezo::test::askDevice(c, cmd, write);
}

}  // namespace

TEST(PiezosimTcp, IdentifiesAndMovesWhenTheVoltageChanges) {
    PiezosimProcess sim({QStringLiteral("--speed"), QStringLiteral("20")});
    ASSERT_TRUE(sim.ok()) << sim.errorOutput().toStdString();
    auto client = connectTo(sim.address());
    EXPECT_TRUE(client->identity().startsWith(QStringLiteral("PiezoDesk,piezosim")));

    const double before = ask(*client, QStringLiteral("MEAS1:POS?")).text.toDouble();
    const Reply set = ask(*client, QStringLiteral("SOUR1:VOLT 40"), true);
    EXPECT_TRUE(set.ok) << set.error.toStdString();
    EXPECT_NEAR(ask(*client, QStringLiteral("SOUR1:VOLT?")).text.toDouble(), 40.0, 0.0012);
    // Over 1 s of wall time (20 s of device time) the stack must have moved far beyond
    // the sensor noise (3 nm RMS).
    QThread::msleep(1000);
    const double after = ask(*client, QStringLiteral("MEAS1:POS?")).text.toDouble();
    EXPECT_GT(std::abs(after - before), 200.0)
        << "before " << before << " nm, after " << after << " nm";
}

TEST(PiezosimTcp, RefusedWriteComesBackAsThatWritesError) {
    PiezosimProcess sim;
    ASSERT_TRUE(sim.ok()) << sim.errorOutput().toStdString();
    auto client = connectTo(sim.address());
    const Reply r = ask(*client, QStringLiteral("SOUR1:VOLT 151"), true);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.deviceError, -222);
    EXPECT_TRUE(r.error.contains(QStringLiteral("151"))) << r.error.toStdString();
    EXPECT_NEAR(ask(*client, QStringLiteral("SOUR1:VOLT?")).text.toDouble(), 0.0, 1e-9);
}

TEST(PiezosimTcp, ManyClientsAtOnceEachGetTheirOwnAnswers) {
    PiezosimProcess sim;
    ASSERT_TRUE(sim.ok());
    std::vector<std::unique_ptr<DeviceClient>> clients;
    for (int i = 0; i < 4; ++i)
        clients.push_back(connectTo(sim.address()));
    for (int i = 0; i < 4; ++i)
        EXPECT_TRUE(
            ask(*clients[i], QStringLiteral("SOUR%1:VOLT %2").arg(i + 1).arg(10 * (i + 1)), true)
                .ok);
    for (int i = 0; i < 4; ++i)
        EXPECT_NEAR(
            ask(*clients[(i + 1) % 4], QStringLiteral("SOUR%1:VOLT?").arg(i + 1)).text.toDouble(),
            10.0 * (i + 1), 0.0012);
}

TEST(PiezosimTcp, KilledControllerIsReportedWithinOneSecondAndReconnectedWhenItReturns) {
    auto sim = std::make_unique<PiezosimProcess>();
    ASSERT_TRUE(sim->ok());
    const quint16 port = sim->port();
    auto client = connectTo(sim->address());
    QString lastMessage;
    QObject::connect(client.get(), &DeviceClient::message,
                     [&](const QString& m) { lastMessage = m; });
    QElapsedTimer t;
    sim->kill();
    t.start();
    EXPECT_TRUE(waitUntil([&] { return client->state() != DeviceClient::State::Connected; }, 1000));
    std::printf("[ figure ] killed piezosim noticed after %lld ms\n",
                static_cast<long long>(t.elapsed()));
    EXPECT_EQ(client->state(), DeviceClient::State::Reconnecting);
    EXPECT_TRUE(lastMessage.contains(QStringLiteral("lost"))) << lastMessage.toStdString();
    EXPECT_FALSE(ask(*client, QStringLiteral("*IDN?")).ok);
    // The controller comes back on the same port: the client finds it by itself.
    sim = std::make_unique<PiezosimProcess>(QStringList{}, port);
    ASSERT_TRUE(sim->ok()) << "port " << port << " not free again";
    EXPECT_TRUE(waitUntil([&] { return client->state() == DeviceClient::State::Connected; }, 6000));
    EXPECT_TRUE(ask(*client, QStringLiteral("*IDN?")).ok);
}

TEST(PiezosimTcp, FrozenControllerWithTheSocketStillOpenIsNoticedByTheHeartbeat) {
    // SIGSTOP: the process neither answers nor closes its socket, as with a pulled
    // network cable: only the heartbeat can tell.
    PiezosimProcess sim;
    ASSERT_TRUE(sim.ok());
    auto client = connectTo(sim.address());
    client->setAutoReconnect(false);
    QElapsedTimer t;
    ::kill(static_cast<pid_t>(sim.pid()), SIGSTOP);
    t.start();
    const bool noticed =
        waitUntil([&] { return client->state() == DeviceClient::State::Disconnected; }, 1500);
    const qint64 ms = t.elapsed();
    ::kill(static_cast<pid_t>(sim.pid()), SIGCONT);
    EXPECT_TRUE(noticed);
    EXPECT_LE(ms, 1000) << "dead link noticed after " << ms << " ms";
    std::printf("[ figure ] frozen piezosim noticed after %lld ms\n", static_cast<long long>(ms));
}

TEST(PiezosimTcp, PiezoctlScpiPrintsTheAnswer) {
    PiezosimProcess sim;
    ASSERT_TRUE(sim.ok());
    QProcess ctl;
    ctl.start(
        QStringLiteral(PIEZO_TEST_BINARY_DIR "/app/piezoctl/piezoctl"),
        {QStringLiteral("scpi"), QStringLiteral("--device"), sim.address(), QStringLiteral("*IDN?"),
         QStringLiteral("SOUR1:VOLT 12.5"), QStringLiteral("SOUR1:VOLT?")});
    ASSERT_TRUE(ctl.waitForFinished(10000));
    EXPECT_EQ(ctl.exitCode(), 0) << ctl.readAllStandardError().toStdString();
    const QStringList lines = QString::fromLatin1(ctl.readAllStandardOutput())
                                  .split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    ASSERT_EQ(lines.size(), 2);
    EXPECT_TRUE(lines[0].startsWith(QStringLiteral("PiezoDesk,piezosim")));
    EXPECT_NEAR(lines[1].toDouble(), 12.5, 0.0012);

    QProcess bad;
    bad.start(QStringLiteral(PIEZO_TEST_BINARY_DIR "/app/piezoctl/piezoctl"),
              {QStringLiteral("scpi"), QStringLiteral("--device"), sim.address(),
               QStringLiteral("SOUR1:VOLT 500")});
    ASSERT_TRUE(bad.waitForFinished(10000));
    EXPECT_EQ(bad.exitCode(), 1);
    EXPECT_TRUE(bad.readAllStandardError().contains("-222"));

    // What a line with a query leaves in the error queue is reported, not lost behind the
    // answer; a query with a parameter is a query; a line that reads the queue itself gets
    // what it asked for (600's entry: 500's went with its own write).
    struct Case {
        QStringList commands;
        QString out;    // stdout, whole
        QString error;  // in stderr ("" : none)
        int rc;
    };
    // A controller of its own without the watchdog: each case is a new connection, and a
    // slow start of one must not ramp the output (or put its event first in the queue).
    PiezosimProcess quiet({QStringLiteral("--watchdog"), QStringLiteral("0")});
    ASSERT_TRUE(quiet.ok());
    QProcess set;
    set.start(QStringLiteral(PIEZO_TEST_BINARY_DIR "/app/piezoctl/piezoctl"),
              {QStringLiteral("scpi"), QStringLiteral("--device"), quiet.address(),
               QStringLiteral("SOUR1:VOLT 12.5;:SOUR1:VOLT?")});
    ASSERT_TRUE(set.waitForFinished(10000));
    const QString volts = QString::fromLatin1(set.readAllStandardOutput()).trimmed();
    ASSERT_NEAR(volts.toDouble(), 12.5, 0.0012) << volts.toStdString();
    for (const Case& k : {
             Case{{QStringLiteral("SOUR1:VOLT 200;:SOUR1:VOLT?")},
                  volts + "\n",
                  QStringLiteral("-222,\"Data out of range; 200"),
                  1},
             Case{{QStringLiteral("SOUR1:VOLT?;:SOUR13:VOLT?")},
                  volts + ";\n",
                  QStringLiteral("-114,"),
                  1},
             Case{{QStringLiteral("*SAV 3"), QStringLiteral("SYST:REG? 3")},
                  QString(),
                  QString(),
                  0},
             Case{{QStringLiteral("SOUR1:VOLT 500"), QStringLiteral("SOUR1:VOLT 600;:SYST:ERR?"),
                   QStringLiteral("SYST:ERR?")},
                  QStringLiteral("-222,\"Data out of range; 600"),
                  QStringLiteral("SOUR1:VOLT 500 refused: -222,"),
                  1},
         }) {
        QProcess p;
        p.start(QStringLiteral(PIEZO_TEST_BINARY_DIR "/app/piezoctl/piezoctl"),
                QStringList{QStringLiteral("scpi"), QStringLiteral("--device"), quiet.address()} +
                    k.commands);
        ASSERT_TRUE(p.waitForFinished(10000));
        const QString out = QString::fromLatin1(p.readAllStandardOutput());
        const QString err = QString::fromLatin1(p.readAllStandardError());
        const std::string what = k.commands.join(QStringLiteral(" | ")).toStdString();
        EXPECT_EQ(p.exitCode(), k.rc) << what << ": " << err.toStdString();
        if (k.commands.contains(QStringLiteral("SYST:REG? 3")))
            EXPECT_TRUE(out.startsWith(QStringLiteral("SOUR1:SLEW ")))
                << what << ": " << out.toStdString();
        else
            EXPECT_TRUE(out.startsWith(k.out)) << what << ": " << out.toStdString();
        if (k.error.isEmpty())
            EXPECT_TRUE(err.isEmpty()) << what << ": " << err.toStdString();
        else
            EXPECT_TRUE(err.contains(k.error)) << what << ": " << err.toStdString();
    }

    QProcess address;
    address.start(QStringLiteral(PIEZO_TEST_BINARY_DIR "/app/piezoctl/piezoctl"),
                  {QStringLiteral("scpi"), QStringLiteral("--device"), QStringLiteral("bogus://x"),
                   QStringLiteral("*IDN?")});
    ASSERT_TRUE(address.waitForFinished(10000));
    EXPECT_EQ(address.exitCode(), 2) << "bad input, as every command's";
    EXPECT_TRUE(address.readAllStandardError().startsWith("piezoctl scpi: --device: "));
}
