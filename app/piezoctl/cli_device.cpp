#include "cli_device.h"

#include <QEventLoop>
#include <QSocketNotifier>
#include <QTimer>

#include <unistd.h>

#include <csignal>

namespace piezoctl {

namespace {
int sigPipe[2] = {-1, -1};
void onSignal(int) {
    const char c = 1;
    [[maybe_unused]] const auto n = ::write(sigPipe[1], &c, 1);  // async-signal-safe
}
}  // namespace

InterruptWatch::InterruptWatch(std::function<void()> interrupted)
    : interrupted_(std::move(interrupted)) {
    if (::pipe(sigPipe) != 0)
        return;
    notifier_ = std::make_unique<QSocketNotifier>(sigPipe[0], QSocketNotifier::Read);
    QObject::connect(notifier_.get(), &QSocketNotifier::activated, [this] {
        char c;
        [[maybe_unused]] const auto n = ::read(sigPipe[0], &c, 1);
        interrupted_();
    });
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
}

InterruptWatch::~InterruptWatch() {
    stop();
}

void InterruptWatch::stop() {
    if (!notifier_)
        return;
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    notifier_.reset();
}

using piezo::device::DeviceClient;
using piezo::device::Reply;

std::unique_ptr<DeviceClient> connectDevice(const QString& address, CommandIo& io, int timeoutMs) {
    QString error;
    const auto parsed = piezo::link::DeviceAddress::parse(address, &error);
    if (!parsed) {
        io.err << "piezoctl: " << error << "\n";
        return nullptr;
    }
    auto client = std::make_unique<DeviceClient>();
    QString lastMessage;
    QObject::connect(client.get(), &DeviceClient::message,
                     [&](const QString& m) { lastMessage = m; });
    QEventLoop loop;
    QObject::connect(client.get(), &DeviceClient::stateChanged, &loop, [&](DeviceClient::State s) {
        if (s != DeviceClient::State::Connecting)
            loop.quit();
    });
    QTimer::singleShot(timeoutMs, &loop, &QEventLoop::quit);
    client->connectTo(*parsed);
    if (client->state() == DeviceClient::State::Connecting)
        loop.exec();
    if (client->state() != DeviceClient::State::Connected) {
        io.err << "piezoctl: "
               << (lastMessage.isEmpty() ? QStringLiteral("cannot connect to %1 within %2 ms")
                                               .arg(address)
                                               .arg(timeoutMs)
                                         : lastMessage)
               << "\n";
        return nullptr;
    }
    QObject::disconnect(client.get(), &DeviceClient::message, nullptr, nullptr);
    return client;
}

Reply runCommand(DeviceClient& client, const QString& command, int timeoutMs) {
    Reply result;
    bool done = false;
    QEventLoop loop;
    auto finish = [&](const Reply& r) {
        result = r;
        done = true;
        loop.quit();
    };
    if (command.trimmed().endsWith(QLatin1Char('?')))
        client.query(command, finish, timeoutMs);
    else
        client.write(command, finish, timeoutMs);
    if (!done)
        loop.exec();
    // A failed query answers with an empty field; the reason is in the error queue.
    if (result.ok && result.text.isEmpty() && command.trimmed().endsWith(QLatin1Char('?'))) {
        const Reply why = runCommand(client, QStringLiteral("SYST:ERR?"), timeoutMs);
        if (why.ok && !why.text.startsWith(QLatin1String("0,"))) {
            result.ok = false;
            result.deviceError = why.text.section(QLatin1Char(','), 0, 0).toInt();
            result.error = QStringLiteral("%1 failed: %2").arg(command, why.text);
        }
    }
    return result;
}

}  // namespace piezoctl
