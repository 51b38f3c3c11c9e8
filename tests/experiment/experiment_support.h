#pragma once
// Helpers of the experiment tests: a connected DeviceClient, an experiment run to its end,
// one query's answer. All bounded in time, on the test's event loop.
#include "experiment/experiment.h"
#include "support/wait.h"

#include <gtest/gtest.h>

#include <memory>

namespace piezo::test {

// A DeviceClient connected to `address`, or null.
inline std::unique_ptr<piezo::device::DeviceClient> connect(const QString& address) {
    QString error;
    const auto parsed = piezo::link::DeviceAddress::parse(address, &error);
    if (!parsed)
        return nullptr;
    auto client = std::make_unique<piezo::device::DeviceClient>();
    client->connectTo(*parsed);
    waitUntil([&] { return client->state() != piezo::device::DeviceClient::State::Connecting; },
              5000);
    if (client->state() != piezo::device::DeviceClient::State::Connected)
        return nullptr;
    return client;
}

// Runs an experiment to its end; true when it completed.
inline bool runToEnd(piezo::experiment::Experiment& e, int timeoutMs) {
    bool done = false;
    QObject::connect(&e, &piezo::experiment::Experiment::finished, [&] { done = true; });
    QObject::connect(&e, &piezo::experiment::Experiment::failed, [&] { done = true; });
    if (!e.start())
        return false;
    EXPECT_TRUE(waitUntil([&] { return done; }, timeoutMs)) << "timed out";
    return e.status() == piezo::experiment::Status::Completed;
}

inline QString reply(piezo::device::DeviceClient& c, const QString& q) {
    QString text;
    bool done = false;
    c.query(q, [&](const piezo::device::Reply& r) {
        text = r.text;
        done = true;
    });
    waitUntil([&] { return done; }, 3000);
    return text;
}

}  // namespace piezo::test
