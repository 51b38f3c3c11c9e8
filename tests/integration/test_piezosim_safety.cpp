// Safety, access control, the recorder and the serial (pty) transport of the real
// piezosim binary, each against a real client over a real link.
#include "device/device_client.h"
#include "firmware/recorder.h"
#include "support/device_helpers.h"
#include "support/piezosim_process.h"
#include "support/wait.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cstring>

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

// A controlling host in another process: socat relays our writes to piezosim, and is
// killed with SIGKILL as a crashed host would die.
class SocatHost {
public:
    explicit SocatHost(quint16 port) {
        p_.start(QStringLiteral("socat"),
                 {QStringLiteral("-"), QStringLiteral("TCP:127.0.0.1:%1").arg(port)});
        started_ = p_.waitForStarted(3000);
    }
    ~SocatHost() { kill(); }
    bool started() const { return started_; }
    void send(const QByteArray& lines) {
        p_.write(lines);
        p_.waitForBytesWritten(1000);
    }
    QByteArray readAll() {
        p_.waitForReadyRead(1000);
        return p_.readAllStandardOutput();
    }
    void kill() {
        if (p_.state() != QProcess::NotRunning) {
            p_.kill();
            p_.waitForFinished(3000);
        }
    }

private:
    QProcess p_;
    bool started_ = false;
};

}  // namespace

TEST(PiezosimSafety, KilledControllingHostLeavesTheOutputAtZeroWithinWatchdogPlusRamp) {
    PiezosimProcess sim({QStringLiteral("--watchdog"), QStringLiteral("1"),
                         QStringLiteral("--slew"), QStringLiteral("1000")});
    ASSERT_TRUE(sim.ok()) << sim.errorOutput().toStdString();
    SocatHost host(sim.port());
    ASSERT_TRUE(host.started()) << "socat is needed (scripts/bootstrap installs it)";
    host.send("SYST:LOCK ON;:SOUR1:VOLT 100;:SOUR2:VOLT 60;:SYST:LOCK?\n");
    ASSERT_TRUE(host.readAll().startsWith("1")) << "the host did not get control";

    auto observer = connectTo(sim.address());
    ASSERT_TRUE(waitUntil(
        [&] { return ask(*observer, QStringLiteral("MEAS1:VOLT?")).text.toDouble() > 99.0; },
        2000));
    EXPECT_FALSE(ask(*observer, QStringLiteral("SOUR1:VOLT 5"), true).ok)
        << "an observer must not move the stack";

    host.kill();
    QElapsedTimer t;
    t.start();
    // Watchdog (1 s) plus one slew-limited ramp (100 V at 1000 V/s = 0.1 s) plus polling slack.
    const bool atZero = waitUntil(
        [&] {
            return ask(*observer, QStringLiteral("MEAS1:VOLT?")).text.toDouble() == 0.0 &&
                   ask(*observer, QStringLiteral("MEAS2:VOLT?")).text.toDouble() == 0.0;
        },
        1400);
    EXPECT_TRUE(atZero) << "outputs still at "
                        << ask(*observer, QStringLiteral("MEAS1:VOLT?")).text.toStdString();
    std::printf("[ figure ] killed host -> 0 V on both channels after %lld ms\n",
                static_cast<long long>(t.elapsed()));
    EXPECT_TRUE(
        ask(*observer, QStringLiteral("SYST:ERR?")).text.startsWith(QStringLiteral("201,")));
}

TEST(PiezosimSafety, SilentControllingHostIsCaughtByTheWatchdog) {
    PiezosimProcess sim({QStringLiteral("--watchdog"), QStringLiteral("0.5")});
    ASSERT_TRUE(sim.ok());
    SocatHost host(sim.port());
    ASSERT_TRUE(host.started());
    host.send("SYST:LOCK ON;:SOUR3:VOLT 50;:SYST:LOCK?\n");
    ASSERT_TRUE(host.readAll().startsWith("1"));
    auto observer = connectTo(sim.address());
    // The host stays connected but says nothing; the observer's polling does not feed
    // the watchdog.
    EXPECT_TRUE(waitUntil(
        [&] {
            return ask(*observer, QStringLiteral("SYST:WDOG:STAT?")).text ==
                   QStringLiteral("TRIPPED");
        },
        1500));
    EXPECT_TRUE(waitUntil(
        [&] { return ask(*observer, QStringLiteral("MEAS3:VOLT?")).text.toDouble() == 0.0; }, 500));
}

TEST(PiezosimSafety, ClientWithoutTheTokenGetsNothingButIdn) {
    PiezosimProcess sim({QStringLiteral("--token"), QStringLiteral("letmein")});
    ASSERT_TRUE(sim.ok());
    auto c = connectTo(sim.address());  // *IDN? works: the client identified the device
    EXPECT_TRUE(c->identity().startsWith(QStringLiteral("PiezoDesk")));
    EXPECT_EQ(ask(*c, QStringLiteral("MEAS1:POS?")).text, QString());
    EXPECT_FALSE(ask(*c, QStringLiteral("SOUR1:VOLT 10"), true).ok);
    ask(*c, QStringLiteral("SYST:AUTH \"letmein\""), true);
    EXPECT_FALSE(ask(*c, QStringLiteral("MEAS1:POS?")).text.isEmpty());
    EXPECT_NEAR(ask(*c, QStringLiteral("SOUR1:VOLT?")).text.toDouble(), 0.0, 1e-9);
}

TEST(PiezosimRecorder, ThreeChannelsAtOneKilohertzForSixtyDeviceSecondsLoseNothing) {
    PiezosimProcess sim({QStringLiteral("--speed"), QStringLiteral("20")});
    ASSERT_TRUE(sim.ok());
    auto c = connectTo(sim.address());
    ASSERT_TRUE(
        ask(*c,
            QStringLiteral("REC:DEC 1;:REC:STAT ON;:SEQ1:SINE 75,50,2,100;:SEQ2:TRI 75,40,3,100"),
            true)
            .ok);
    std::uint64_t next[3] = {0, 0, 0}, total[3] = {0, 0, 0}, lost[3] = {0, 0, 0};
    bool first[3] = {true, true, true};
    bool contiguous = true;
    QElapsedTimer t;
    t.start();
    double deviceTime = 0;
    while (deviceTime < 60.0 && t.elapsed() < 20000) {
        for (int ch = 0; ch < 3; ++ch) {
            const Reply r = ask(*c, QStringLiteral("REC%1:DATA?").arg(ch + 1));
            ASSERT_TRUE(r.ok && r.block.size() >= 16) << r.error.toStdString();
            std::uint64_t firstSeq;
            std::uint32_t count, lostNow;
            std::memcpy(&firstSeq, r.block.constData(), 8);
            std::memcpy(&count, r.block.constData() + 8, 4);
            std::memcpy(&lostNow, r.block.constData() + 12, 4);
            ASSERT_EQ(static_cast<std::size_t>(r.block.size()),
                      16 + count * piezo::firmware::kRecordBytes);
            if (!first[ch] && firstSeq != next[ch])
                contiguous = false;
            first[ch] = false;
            next[ch] = firstSeq + count;
            total[ch] += count;
            lost[ch] += lostNow;
            // Ticks inside the block are consecutive (decimation 1).
            for (std::uint32_t i = 1; i < count; ++i) {
                std::uint64_t a, b;
                std::memcpy(&a, r.block.constData() + 16 + (i - 1) * 24, 8);
                std::memcpy(&b, r.block.constData() + 16 + i * 24, 8);
                if (b != a + 1)
                    contiguous = false;
            }
        }
        deviceTime = ask(*c, QStringLiteral("SYST:TIME?")).text.toDouble();
        QThread::msleep(100);
    }
    ASSERT_GE(deviceTime, 60.0) << "piezosim did not reach 60 s of device time";
    for (int ch = 0; ch < 3; ++ch) {
        EXPECT_EQ(lost[ch], 0u) << "channel " << ch + 1;
        EXPECT_GE(total[ch], 59000u) << "channel " << ch + 1;
    }
    EXPECT_TRUE(contiguous);
    std::printf("[ figure ] recorder: %llu/%llu/%llu records over %.1f device s, 0 lost\n",
                static_cast<unsigned long long>(total[0]),
                static_cast<unsigned long long>(total[1]),
                static_cast<unsigned long long>(total[2]), deviceTime);
}

TEST(PiezosimPty, CoreSerialClientTalksThroughThePseudoTerminal) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString link = dir.filePath(QStringLiteral("ttyPIEZO0"));
    PiezosimProcess sim({QStringLiteral("--pty"), link});
    ASSERT_TRUE(sim.ok()) << sim.errorOutput().toStdString();
    ASSERT_TRUE(QFileInfo(link).isSymLink());
    auto c = connectTo(QStringLiteral("serial:%1?baud=115200").arg(link));
    ASSERT_EQ(c->state(), DeviceClient::State::Connected);
    EXPECT_TRUE(c->identity().startsWith(QStringLiteral("PiezoDesk,piezosim")));
    EXPECT_TRUE(ask(*c, QStringLiteral("SOUR4:VOLT 33.5"), true).ok);
    EXPECT_NEAR(ask(*c, QStringLiteral("SOUR4:VOLT?")).text.toDouble(), 33.5, 0.0012);
    const Reply refused = ask(*c, QStringLiteral("SOUR4:VOLT 999"), true);
    EXPECT_EQ(refused.deviceError, -222);
    // A binary block crosses the serial line intact.
    EXPECT_TRUE(ask(*c, QStringLiteral("REC:STAT ON"), true).ok);
    QThread::msleep(100);
    const Reply block = ask(*c, QStringLiteral("REC4:DATA?"));
    ASSERT_TRUE(block.ok);
    std::uint32_t count = 0;
    std::memcpy(&count, block.block.constData() + 8, 4);
    EXPECT_GT(count, 0u);
    EXPECT_EQ(static_cast<std::size_t>(block.block.size()),
              16 + count * piezo::firmware::kRecordBytes);
}
