// The serial line's budget (docs/protocol.md, "The serial line's budget") live: a live
// view plus a step test streamed for 60 s of device time over a pty that piezosim
// throttles to a real 115200-baud line (the plan itself: tests/link/test_link_budget.cpp).
#include "device/controller.h"
#include "device/device_client.h"
#include "device/recorder_stream.h"
#include "link/device_address.h"
#include "link/link_budget.h"
#include "support/device_helpers.h"
#include "support/piezosim_process.h"
#include "support/wait.h"

#include <QElapsedTimer>
#include <QFileInfo>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cstdio>

using piezo::device::DeviceClient;
using piezo::device::RecorderStream;
using piezo::link::LinkCapacity;
using piezo::link::RecorderPlan;
using piezo::link::RecorderRequest;

TEST(SerialBudget, LiveViewAndStepTestOverAThrottled115200BaudPtyForSixtyDeviceSeconds) {
    constexpr double kSpeed = 3.0;  // 60 device seconds in 20 wall seconds
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString link = dir.filePath(QStringLiteral("ttyPIEZO115200"));
    piezo::test::PiezosimProcess sim({QStringLiteral("--pty"), link, QStringLiteral("--baud"),
                                      QStringLiteral("115200"), QStringLiteral("--speed"),
                                      QString::number(kSpeed), QStringLiteral("--watchdog"),
                                      QStringLiteral("0")});
    ASSERT_TRUE(sim.ok()) << sim.errorOutput().toStdString();
    ASSERT_TRUE(QFileInfo(link).isSymLink());
    auto client = piezo::test::connectClient(QStringLiteral("serial:%1?baud=115200").arg(link));
    ASSERT_EQ(client->state(), DeviceClient::State::Connected);
    int stateChanges = 0;
    QStringList messages;
    QObject::connect(client.get(), &DeviceClient::stateChanged,
                     [&](DeviceClient::State) { ++stateChanges; });
    QObject::connect(client.get(), &DeviceClient::message,
                     [&](const QString& m) { messages << m; });
    piezo::device::Controller device(*client);

    // The GUI's live view (about 200 records/s asked) of channel 2 and a step test's own
    // stream (the paper's 10 ms) of channel 1, sharing the line. (Two streams of one
    // client on the same channel would share its read cursor: each would get part of
    // the records.)
    RecorderStream live(*client, {2}, 5);
    RecorderStream step(*client, {1}, 10);
    QStringList failures, plans;
    for (RecorderStream* s : {&live, &step}) {
        s->setDeviceSpeed(kSpeed);
        QObject::connect(s, &RecorderStream::failed, [&](const QString& why) { failures << why; });
        QObject::connect(s, &RecorderStream::planChosen, [&](const QString& why) { plans << why; });
    }
    live.start();
    ASSERT_TRUE(piezo::test::waitUntil([&] { return plans.size() >= 1; }, 3000));
    step.start();
    ASSERT_TRUE(piezo::test::waitUntil([&] { return plans.size() >= 2; }, 3000));
    bool stepStarted = false;
    device.startStep(1, 0.0, 60.0, 1.0, 59.0,
                     [&](const piezo::device::Reply& r) { stepStarted = r.ok; });
    ASSERT_TRUE(piezo::test::waitUntil([&] { return stepStarted; }, 3000));

    double deviceTime = 0;
    double worstRoundTripMs = 0;
    QElapsedTimer wall;
    wall.start();
    while (deviceTime < 60.0 && wall.elapsed() < 45000 && failures.isEmpty()) {
        QElapsedTimer rt;
        rt.start();
        const auto r = piezo::test::askDevice(*client, QStringLiteral("SYST:TIME?"));
        worstRoundTripMs = std::max(worstRoundTripMs, static_cast<double>(rt.elapsed()));
        if (r.ok)
            deviceTime = r.text.toDouble();
        piezo::test::waitUntil([] { return false; }, 500);
    }
    const auto progress =
        piezo::test::askDevice(*client, QStringLiteral("SEQ1:STAT?;:MEAS1:VOLT?"));
    const double wallS = wall.elapsed() / 1000.0;
    std::printf("[ figure ] live view plan: %s\n", qPrintable(live.plan().reason));
    std::printf("[ figure ] step stream plan: %s\n", qPrintable(step.plan().reason));
    std::printf(
        "[ figure ] %.1f device s in %.1f wall s over 115200 baud: live %llu records, step %llu "
        "records, "
        "lost %llu/%llu, worst SYST:TIME? round trip %.0f ms, sequence/output %s\n",
        deviceTime, wallS, static_cast<unsigned long long>(live.received(2)),
        static_cast<unsigned long long>(step.received(1)),
        static_cast<unsigned long long>(live.lost(2)),
        static_cast<unsigned long long>(step.lost(1)), worstRoundTripMs, qPrintable(progress.text));
    EXPECT_TRUE(failures.isEmpty()) << failures.join(QStringLiteral("; ")).toStdString();
    EXPECT_EQ(stateChanges, 0) << "the link was dropped (a timeout): "
                               << messages.join(QStringLiteral("; ")).toStdString();
    ASSERT_GE(deviceTime, 60.0);
    EXPECT_EQ(live.lost(2), 0u);
    EXPECT_EQ(step.lost(1), 0u);
    ASSERT_TRUE(live.plan().limited);
    EXPECT_EQ(live.plan().decimation, step.plan().decimation) << "one device decimation for both";
    // Every record of the run reached both streams, at the chosen rate (the last pull
    // may still be on the line).
    const double expected = deviceTime * live.plan().recordRateHz;
    EXPECT_GE(static_cast<double>(live.received(2)), 0.97 * expected);
    EXPECT_GE(static_cast<double>(step.received(1)), 0.97 * expected);
    EXPECT_LT(worstRoundTripMs, 1000.0);
    EXPECT_TRUE(progress.text.startsWith(QStringLiteral("DONE;")) ||
                progress.text.startsWith(QStringLiteral("RUNNING;")))
        << progress.text.toStdString();
}
