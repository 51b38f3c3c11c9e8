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

// The 2dof reference path: sent in full precision, read back as sent, switched on and off;
// what the device would refuse, or a line it could not take, is refused on the host.
TEST(Controller, ReferencePathIsSentReadBackAndSwitched) {
    piezo::test::PiezosimProcess sim;
    ASSERT_TRUE(sim.ok());
    auto client = piezo::test::connectClient(sim.address());
    Controller dev(*client);
    piezo::control::ReferenceFilter f;
    f.setpoint = {{0.1 / 3.0}, {1.0, 0.1 / 3.0}, 0.0};  // DC gain 1, a third of a digit off
    f.feedforward = {{1.0 / 1.3}, {1.0}, 0.0};
    f.impulses = {{0.0, 0.6}, {7.0 / 3.0, 0.4}};
    const Reply sent = wait([&](auto done) { dev.setReferenceFilter(1, f, done); });
    ASSERT_TRUE(sent.ok) << sent.error.toStdString();
    const auto back =
        value<piezo::control::ReferenceFilter>([&](auto done) { dev.referenceFilter(1, done); });
    ASSERT_TRUE(back);
    EXPECT_EQ(back->setpoint.num, f.setpoint.num);
    EXPECT_EQ(back->setpoint.den, f.setpoint.den);
    EXPECT_EQ(back->feedforward.num, f.feedforward.num);
    ASSERT_EQ(back->impulses.size(), 2u);
    EXPECT_NEAR(back->impulses[1].time, 7.0 / 3.0, 1e-11);
    EXPECT_EQ(value<bool>([&](auto done) { dev.referenceState(1, done); }), false);
    EXPECT_TRUE(wait([&](auto done) { dev.setReferenceState(1, true, done); }).ok);
    EXPECT_EQ(value<bool>([&](auto done) { dev.referenceState(1, done); }), true);

    // Refused on the host: amplitudes that do not sum to 1; the most impulses a path may
    // have (256, one line of ~13 kB) go through and read back (over 4096 bytes they had been
    // refused as too long a line).
    piezo::control::ReferenceFilter bad = f;
    bad.impulses[1].amplitude = 0.5;
    Reply r = wait([&](auto done) { dev.setReferenceFilter(1, bad, done); });
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(r.error.contains(QStringLiteral("sum to 1"))) << r.error.toStdString();
    EXPECT_EQ(piezo::test::askDevice(*client, QStringLiteral("SYST:ERR?")).text,
              QStringLiteral("0,\"No error\""));
    piezo::control::ReferenceFilter most = f;
    most.impulses.clear();
    const int n = static_cast<int>(piezo::control::kMaxShaperImpulses);
    for (int i = 0; i < n; ++i)
        most.impulses.push_back({i / 3.0, 1.0 / n});
    most.impulses.back().amplitude = 1.0 - (n - 1.0) / n;
    r = wait([&](auto done) { dev.setReferenceFilter(1, most, done); });
    EXPECT_TRUE(r.ok) << r.error.toStdString();
    const auto mostBack =
        value<piezo::control::ReferenceFilter>([&](auto done) { dev.referenceFilter(1, done); });
    ASSERT_TRUE(mostBack);
    EXPECT_EQ(mostBack->impulses.size(), most.impulses.size());
    EXPECT_EQ(value<bool>([&](auto done) { dev.referenceState(1, done); }), true);

    // Cleared: nothing held, and off.
    EXPECT_TRUE(wait([&](auto done) {
                    dev.setReferenceFilter(1, piezo::control::ReferenceFilter{}, done);
                }).ok);
    EXPECT_TRUE(value<piezo::control::ReferenceFilter>([&](auto done) {
                    dev.referenceFilter(1, done);
                })->empty());
    EXPECT_EQ(value<bool>([&](auto done) { dev.referenceState(1, done); }), false);
}
