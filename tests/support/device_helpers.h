#pragma once
// Test helpers: connect a DeviceClient and wait, send one command and wait for its reply.
#include "device/device_client.h"
#include "link/sim_link.h"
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

/// The embedded controller behind `c` answers every query that contains `query` with one
/// empty field, so the query fails (the fault an Apply's read-back must survive); each such
/// query counts in *refused. An empty `query` ends the fault. False when `c` does not talk
/// to the embedded controller.
inline bool failQueries(device::DeviceClient& c, const std::string& query, int* refused) {
    auto* link = qobject_cast<link::SimLink*>(c.link());
    if (!link)
        return false;
    if (query.empty()) {
        link->setReplyOverride({});
        return true;
    }
    link->setReplyOverride([query, refused](const std::string& line) -> std::optional<std::string> {
        if (line.find(query) == std::string::npos)
            return std::nullopt;
        ++*refused;
        return std::string("\n");  // one empty field: the query failed
    });
    return true;
}

}  // namespace piezo::test
