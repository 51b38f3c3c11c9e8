// A lost answer drops the link to the embedded controller like any other (responses are
// matched by order), but the reconnect finds the same controller still running: its clock
// went on, as a real PC/104's does while its cable is out, and the session does not read a
// restart into it.
#include "device/device_client.h"
#include "link/sim_link.h"
#include "support/wait.h"

#include <gtest/gtest.h>

using piezo::device::DeviceClient;
using piezo::test::waitUntil;

TEST(SimReconnect, ALostAnswerReconnectsToTheSameControllerStillRunning) {
    DeviceClient c;
    // A heartbeat a second after the last command, answered within 300 ms: the lost one
    // times out before the next goes out.
    c.setHeartbeat(1000, 300);
    QString error;
    const auto address =
        piezo::link::DeviceAddress::parse(QStringLiteral("sim?speed=50&state=none"), &error);
    ASSERT_TRUE(address) << error.toStdString();
    c.connectTo(*address);
    ASSERT_TRUE(waitUntil([&] { return c.state() == DeviceClient::State::Connected; }, 5000));
    auto* link = qobject_cast<piezo::link::SimLink*>(c.link());
    ASSERT_NE(link, nullptr);
    const piezo::firmware::Firmware* firmware = link->firmware();
    ASSERT_TRUE(waitUntil([&] { return link->deviceSeconds() > 5; }, 5000));
    const double before = link->deviceSeconds();
    // The next heartbeat gets no answer.
    bool swallowed = false;
    link->setReplyOverride([&](const std::string& line) -> std::optional<std::string> {
        if (!swallowed && line.find("*OPC?") != std::string::npos) {
            swallowed = true;
            return std::string();
        }
        return std::nullopt;
    });
    ASSERT_TRUE(waitUntil([&] { return c.state() == DeviceClient::State::Reconnecting; }, 3000))
        << "swallowed " << swallowed << ", state " << static_cast<int>(c.state());
    ASSERT_TRUE(waitUntil([&] { return c.state() == DeviceClient::State::Connected; }, 5000));
    EXPECT_TRUE(swallowed);
    EXPECT_EQ(c.link(), link) << "a new link is a new controller";
    EXPECT_EQ(link->firmware(), firmware);
    EXPECT_GT(link->deviceSeconds(), before) << "the controller's clock went back";
}
