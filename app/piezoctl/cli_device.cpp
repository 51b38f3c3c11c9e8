#include "cli_device.h"

#include "protocol/scpi_parser.h"

#include <QEventLoop>
#include <QSocketNotifier>
#include <QTimer>

#include <unistd.h>

#include <csignal>

namespace piezoctl {

namespace {
int sigPipe[2] = {-1, -1};

// SYST:ERR? / SYST:ERR:ALL? / SYST:ERR:COUN?: the line reads the queue itself, and a drain
// behind it would empty what the operator asked to read one entry at a time.
bool readsErrorQueue(const QString& line) {
    for (const piezo::protocol::ScpiUnit& u : piezo::protocol::parseScpiLine(line.toStdString())) {
        const auto& path = u.command.path;
        if (path.size() >= 2 && piezo::protocol::matchesMnemonic(path[0].mnemonic, "SYSTem") &&
            piezo::protocol::matchesMnemonic(path[1].mnemonic, "ERRor"))
            return true;
    }
    return false;
}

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

int connectFailure(const QString& address) {
    return piezo::link::DeviceAddress::parse(address, nullptr) ? 1 : 2;
}

std::unique_ptr<DeviceClient> connectDevice(const QString& address, CommandIo& io, int timeoutMs) {
    QString error;
    const auto parsed = piezo::link::DeviceAddress::parse(address, &error);
    if (!parsed) {
        io.fail(QStringLiteral("--device: %1").arg(error), 2);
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
    // A line the controller answers (any unit a query, parameters or not) is followed by
    // the drain of the error queue, so that a refused unit beside a query is not lost.
    if (!piezo::protocol::hasQuery(command.toStdString()))
        client.write(command, finish, timeoutMs);
    else if (readsErrorQueue(command))
        client.query(command, finish, timeoutMs);
    else
        client.queryChecked(command, finish, timeoutMs);
    if (!done)
        loop.exec();
    return result;
}

}  // namespace piezoctl
