#pragma once
// Helpers for sub-commands that talk to a device: connect (waiting in a local event
// loop, which is fine for a command-line tool) and run a command to its reply.
#include "command.h"
#include "device/controller.h"
#include "device/device_client.h"

#include <QEventLoop>

class QSocketNotifier;

#include <functional>
#include <memory>
#include <optional>

namespace piezoctl {

/// Connects to `address` (the --device option); on failure prints one line on io.err and
/// returns null, and the command exits with connectFailure(address).
std::unique_ptr<piezo::device::DeviceClient> connectDevice(const QString& address, CommandIo& io,
                                                           int timeoutMs = 5000);
/// The exit code of a failed connectDevice: 2 when the address does not parse (bad input,
/// as every option's), 1 when nothing answered there.
int connectFailure(const QString& address);

/// Ctrl-C and SIGTERM while it watches: the handlers only write a byte to a pipe (what is
/// async-signal-safe) and `interrupted` runs on the event loop; stop() (or the end of its
/// life) gives the signals their default handlers back.
class InterruptWatch {
public:
    explicit InterruptWatch(std::function<void()> interrupted);
    ~InterruptWatch();
    InterruptWatch(const InterruptWatch&) = delete;
    InterruptWatch& operator=(const InterruptWatch&) = delete;
    void stop();

private:
    std::function<void()> interrupted_;
    std::unique_ptr<QSocketNotifier> notifier_;
};

/// Sends a query (text ends in '?') or a write and waits for its reply.
piezo::device::Reply runCommand(piezo::device::DeviceClient& client, const QString& command,
                                int timeoutMs = piezo::device::DeviceClient::kDefaultTimeoutMs);

}  // namespace piezoctl

namespace piezoctl {

/// Runs one asynchronous device::Controller call to its outcome in a local event loop:
/// `call(done)` starts it and `done` is what the call's callback invokes.
template <typename Call>
void await(Call call) {
    bool finished = false;
    QEventLoop loop;
    call([&] {
        finished = true;
        loop.quit();
    });
    if (!finished)
        loop.exec();
}

/// A device::Controller write (`call(done)`), run to its reply.
inline piezo::device::Reply awaitReply(
    const std::function<void(piezo::device::Controller::Done)>& call) {
    piezo::device::Reply result;
    await([&](auto finished) {
        call([&, finished](const piezo::device::Reply& r) {
            result = r;
            finished();
        });
    });
    return result;
}

/// A device::Controller query (`call(done)`), run to its value; nullopt and *why when it
/// failed.
template <typename T>
std::optional<T> awaitValue(const std::function<void(piezo::device::Controller::Value<T>)>& call,
                            QString* why) {
    std::optional<T> result;
    await([&](auto finished) {
        call([&, finished](std::optional<T> v, const QString& error) {
            result = std::move(v);
            *why = error;
            finished();
        });
    });
    return result;
}

/// Takes the controller's control lock for a command's run and hands it back when the
/// command ends: a controlling connection that just goes away makes the controller ramp
/// every output to 0 V, which is not what a move or a save asks for.
class ControlLease {
public:
    explicit ControlLease(piezo::device::Controller& c) : c_(c) {
        reply_ = awaitReply([this](auto d) { c_.setLock(true, d); });
    }
    ~ControlLease() {
        if (reply_.ok)
            awaitReply([this](auto d) { c_.setLock(false, d); });
    }
    ControlLease(const ControlLease&) = delete;
    ControlLease& operator=(const ControlLease&) = delete;
    const piezo::device::Reply& reply() const { return reply_; }

private:
    piezo::device::Controller& c_;
    piezo::device::Reply reply_;
};

}  // namespace piezoctl
