// The host's plan for a rate-limited link (link::planRecorder, docs/protocol.md "The
// serial line's budget"), pure: what TCP and the embedded controller get, how a 115200-
// or 9600-baud line is shared, and the figures the docs quote. The same plan streamed
// over a throttled pty is tests/integration/test_serial_budget.cpp.
#include "link/device_address.h"
#include "link/link_budget.h"

#include <gtest/gtest.h>

#include <cstdio>

using piezo::link::LinkCapacity;
using piezo::link::RecorderPlan;

namespace {

LinkCapacity serialAt(int baud) {
    QString error;
    auto a = piezo::link::DeviceAddress::parse(
        QStringLiteral("serial:/dev/ttyS0?baud=%1").arg(baud), &error);
    EXPECT_TRUE(a) << error.toStdString();
    return piezo::link::linkCapacity(*a);
}

// Bytes one pull round of the plan puts on the line, and the time they take.
double roundSeconds(const RecorderPlan& p) {
    return p.channelReads *
           (p.maxRecordsPerPull * piezo::link::kRecordWireBytes +
            piezo::link::kPullReplyOverheadBytes) /
           p.lineBytesPerS;
}

}  // namespace

TEST(SerialBudget, TcpAndTheEmbeddedControllerAreNotLimited) {
    QString error;
    for (const char* text : {"tcp://127.0.0.1:5025", "sim"}) {
        auto a = piezo::link::DeviceAddress::parse(QString::fromLatin1(text), &error);
        ASSERT_TRUE(a);
        const RecorderPlan p =
            piezo::link::planRecorder(piezo::link::linkCapacity(*a), {3, 1, 1000.0, 1.0, 1000});
        EXPECT_FALSE(p.limited) << text;
        EXPECT_EQ(p.decimation, 1);
        EXPECT_EQ(p.channelReads, 3);
        EXPECT_EQ(p.maxRecordsPerPull, 20000);
        EXPECT_EQ(p.pullIntervalMs, 20);
    }
}

TEST(SerialBudget, At115200BaudTheRecorderFitsSeventyPercentAndEachPullRoundAQuarterOfTheTimeout) {
    const LinkCapacity line = serialAt(115200);
    EXPECT_DOUBLE_EQ(line.bytesPerS, 11520.0);
    for (int channels : {1, 2, 3, 4, 12}) {
        for (int decimation : {1, 10, 1000}) {
            const RecorderPlan p =
                piezo::link::planRecorder(line, {channels, decimation, 1000.0, 1.0, 1000});
            EXPECT_TRUE(p.limited);
            EXPECT_GE(p.decimation, decimation);
            EXPECT_LE(p.plannedBytesPerS, 0.70 * line.bytesPerS + 1e-6) << p.reason.toStdString();
            EXPECT_LE(roundSeconds(p), 0.25 + 1e-9) << p.reason.toStdString();
            EXPECT_GE(p.channelReads, 1);
            EXPECT_LE(p.channelReads, channels);
            // The pull cap keeps up with the record rate (with room to catch up).
            EXPECT_GE(p.maxRecordsPerPull, 2.0 * p.recordRateHz * p.pullIntervalMs / 1000.0)
                << p.reason.toStdString();
            if (decimation == 1000) {
                EXPECT_EQ(p.decimation, 1000) << "a slow request stands";
            }
        }
    }
    const RecorderPlan one = piezo::link::planRecorder(line, {1, 1, 1000.0, 1.0, 1000});
    std::printf("[ figure ] 1 channel at 1 kHz over 115200 baud: %s\n", qPrintable(one.reason));
    EXPECT_EQ(one.decimation, 4);  // 250 records/s: 6.0 kB/s + pulls, 55% of the line
    const RecorderPlan twelve = piezo::link::planRecorder(line, {12, 1, 1000.0, 1.0, 1000});
    std::printf("[ figure ] 12 channels at 1 kHz over 115200 baud: %s\n",
                qPrintable(twelve.reason));
    EXPECT_GE(twelve.recordRateHz, piezo::link::kMinRecordRateHz);
    // A simulator run 3x faster than real time is accounted for.
    const RecorderPlan fast = piezo::link::planRecorder(line, {1, 1, 1000.0, 3.0, 1000});
    EXPECT_EQ(fast.decimation, 10);  // 3000 records/s asked, 326 fit
}

TEST(SerialBudget, SlowLinesDropChannelsRatherThanThinThemBelowTenRecordsPerSecond) {
    const RecorderPlan p = piezo::link::planRecorder(serialAt(9600), {12, 1, 1000.0, 1.0, 1000});
    std::printf("[ figure ] 12 channels at 1 kHz over 9600 baud: %s\n", qPrintable(p.reason));
    EXPECT_LT(p.channelReads, 12);
    EXPECT_GE(p.recordRateHz, piezo::link::kMinRecordRateHz);
    EXPECT_LE(p.plannedBytesPerS, 0.70 * 960.0 + 1e-6);
    EXPECT_TRUE(p.reason.contains(QStringLiteral("9600 baud")));
}
