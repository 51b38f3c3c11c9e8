#pragma once
// Test helpers: connect a DeviceClient and wait, send one command and wait for its reply.
#include "device/device_client.h"
#include "support/wait.h"

#include <gtest/gtest.h>

#include <memory>

namespace piezo::test {

inline std::unique_ptr<device::DeviceClient> connectClient(const QString& address,
                                                           int timeoutMs = 5000) {
    QString error;
    auto a = link::DeviceAddress::parse(address, &error);
    EXPECT_TRUE(a) << error.toStdString();
    auto c = std::make_unique<device::DeviceClient>();
    if (!a)
        return c;
    c->connectTo(*a);
    EXPECT_TRUE(
        waitUntil([&] { return c->state() == device::DeviceClient::State::Connected; }, timeoutMs))
        << "could not connect to " << address.toStdString();
    return c;
}

/// A query, or with write = true a checked write; waits up to 3 s for the reply.
inline device::Reply askDevice(device::DeviceClient& c, const QString& cmd, bool write = false) {
    device::Reply out;
    bool done = false;
    auto cb = [&](const device::Reply& r) {
        out = r;
        done = true;
    };
    if (write)
        c.write(cmd, cb);
    else
        c.query(cmd, cb);
    EXPECT_TRUE(waitUntil([&] { return done; }, 3000)) << cmd.toStdString();
    return out;
}

}  // namespace piezo::test
