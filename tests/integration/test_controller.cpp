// The typed device API against the real piezosim over TCP.
#include "device/controller.h"
#include "support/device_helpers.h"
#include "support/piezosim_process.h"
#include "support/wait.h"

#include <gtest/gtest.h>

using piezo::device::Controller;
using piezo::device::Reply;
using piezo::test::waitUntil;

namespace {

Reply wait(const std::function<void(Controller::Done)>& call) {
    Reply out;
    bool done = false;
    call([&](const Reply& r) {
        out = r;
        done = true;
    });
    EXPECT_TRUE(waitUntil([&] { return done; }, 3000));
    return out;
}

template <typename T>
std::optional<T> value(const std::function<void(Controller::Value<T>)>& call) {
    std::optional<T> out;
    bool done = false;
    call([&](std::optional<T> v, const QString&) {
        out = v;
        done = true;
    });
    EXPECT_TRUE(waitUntil([&] { return done; }, 3000));
    return out;
}

}  // namespace

TEST(Controller, TypedCallsReachTheDeviceAndComeBackTyped) {
    piezo::test::PiezosimProcess sim({QStringLiteral("--speed"), QStringLiteral("10")});
    ASSERT_TRUE(sim.ok());
    auto client = piezo::test::connectClient(sim.address());
    Controller dev(*client);
    EXPECT_TRUE(wait([&](auto done) { dev.setLock(true, done); }).ok);
    EXPECT_TRUE(wait([&](auto done) { dev.setVoltage(2, 42.5, done); }).ok);
    EXPECT_NEAR(*value<double>([&](auto done) { dev.requestedVoltage(2, done); }), 42.5, 0.0012);
    const auto cal =
        value<piezo::device::Calibration>([&](auto done) { dev.calibration(2, done); });
    ASSERT_TRUE(cal);
    EXPECT_NEAR(cal->offsetCounts, -2634.6, 1e-6);
    EXPECT_NEAR(cal->nmPerCount, 0.25, 1e-9);
    EXPECT_DOUBLE_EQ(*value<double>([&](auto done) { dev.servoRate(done); }), 1000.0);
    EXPECT_TRUE(wait([&](auto done) {
                    dev.startStaircase(3, 0, 10, 1, 0.01, Controller::Direction::UpDown, done);
                }).ok);
    EXPECT_TRUE(waitUntil(
        [&] {
            return value<double>([&](auto done) { dev.sequenceProgress(3, done); }).value_or(0) >=
                   1.0;
        },
        3000));
    piezo::control::PidGains g;
    g.kp = 0.25;
    g.ki = 0.005;
    g.kd = 1;
    EXPECT_TRUE(wait([&](auto done) { dev.setPidGains(1, g, done); }).ok);
    EXPECT_TRUE(wait([&](auto done) { dev.setServo(1, true, done); }).ok);
    EXPECT_TRUE(wait([&](auto done) { dev.emergencyStop(done); }).ok);
    EXPECT_TRUE(waitUntil(
        [&] { return value<double>([&](auto done) { dev.outputVoltage(2, done); }) == 0.0; },
        2000));
}

TEST(Controller, OutOfRangeValuesAreRefusedOnTheHostAndNothingIsSent) {
    piezo::test::PiezosimProcess sim;
    ASSERT_TRUE(sim.ok());
    auto client = piezo::test::connectClient(sim.address());
    Controller dev(*client);
    ASSERT_TRUE(wait([&](auto done) { dev.setVoltage(1, 20, done); }).ok);
    for (double v : {150.01, -0.1, std::nan("")}) {
        const Reply r = wait([&](auto done) { dev.setVoltage(1, v, done); });
        EXPECT_FALSE(r.ok) << v;
        EXPECT_TRUE(r.error.contains(QStringLiteral("0..150 V"))) << r.error.toStdString();
    }
    EXPECT_FALSE(wait([&](auto done) { dev.setDacCode(1, 65536, done); }).ok);
    piezo::control::PidGains bad;
    bad.kp = -1;
    EXPECT_FALSE(wait([&](auto done) { dev.setPidGains(1, bad, done); }).ok);
    // The device saw none of it: its error queue is empty and the output unchanged.
    EXPECT_EQ(piezo::test::askDevice(*client, QStringLiteral("SYST:ERR?")).text,
              QStringLiteral("0,\"No error\""));
    EXPECT_NEAR(*value<double>([&](auto done) { dev.requestedVoltage(1, done); }), 20.0, 0.0012);
}
