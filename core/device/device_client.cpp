#include "device/device_client.h"

#include "protocol/scpi_error.h"

#include <QRegularExpression>

#include <algorithm>
#include <memory>

namespace piezo::device {

DeviceClient::DeviceClient(QObject* parent) : QObject(parent) {
    clock_.start();
    timeoutTimer_.setInterval(25);
    connect(&timeoutTimer_, &QTimer::timeout, this, &DeviceClient::checkTimeouts);
    reconnectTimer_.setSingleShot(true);
    connect(&reconnectTimer_, &QTimer::timeout, this, &DeviceClient::openLink);
}

void DeviceClient::setHeartbeat(int intervalMs, int timeoutMs) {
    heartbeatIntervalMs_ = intervalMs;
    heartbeatTimeoutMs_ = timeoutMs;
}

void DeviceClient::heartbeat() {
    if (state_ != State::Connected || heartbeatIntervalMs_ <= 0)
        return;
    if (clock_.elapsed() - lastSendMs_ < heartbeatIntervalMs_)
        return;
    query(QStringLiteral("*OPC?"), {}, heartbeatTimeoutMs_);
}

DeviceClient::~DeviceClient() {
    if (link_)
        link_->disconnect(this);
}

void DeviceClient::setState(State s) {
    if (s == state_)
        return;
    state_ = s;
    Q_EMIT stateChanged(s);
}

void DeviceClient::connectTo(const link::DeviceAddress& address) {
    disconnectFromDevice();
    address_ = address;
    reconnectAttempts_ = 0;
    setState(State::Connecting);
    openLink();
}

void DeviceClient::openLink() {
    // A reconnect to the embedded controller reopens its link: the controller ran on
    // while the link was down (its watchdog, its clock), as a real one does.
    const bool reopen = link_ && state_ == State::Reconnecting && link_->keepsDevice();
    if (link_) {
        link_->disconnect(this);
        link_->close();
        if (!reopen)
            link_.release()->deleteLater();
    }
    if (!reopen)
        link_ = link::createLink(address_);
    connect(link_.get(), &link::Link::dataReceived, this, &DeviceClient::onData);
    connect(link_.get(), &link::Link::closed, this, &DeviceClient::onLinkClosed);
    connect(link_.get(), &link::Link::failed, this, [this](const QString& reason) {
        if (state_ == State::Reconnecting) {
            scheduleReconnect();
            return;
        }
        Q_EMIT message(tr("cannot connect to %1: %2").arg(address_.text, reason));
        setState(State::Disconnected);
    });
    connect(link_.get(), &link::Link::opened, this, [this] {
        query(QStringLiteral("*IDN?"), [this](const Reply& r) {
            if (!r.ok) {
                if (state_ == State::Reconnecting)
                    return;  // onLinkClosed reschedules
                Q_EMIT message(tr("%1 did not identify itself: %2").arg(address_.text, r.error));
                disconnectFromDevice();
                return;
            }
            identity_ = r.text;
            if (reconnectAttempts_ > 0)
                Q_EMIT message(tr("reconnected to %1").arg(address_.text));
            reconnectAttempts_ = 0;
            setState(State::Connected);
        });
    });
    assembler_.clear();
    timeoutTimer_.start();
    link_->open();
}

void DeviceClient::scheduleReconnect() {
    const int delayMs = std::min(4000, 250 << std::min(reconnectAttempts_, 4));
    ++reconnectAttempts_;
    reconnectTimer_.start(delayMs);
}

void DeviceClient::disconnectFromDevice() {
    if (link_) {
        link_->disconnect(this);
        link_->close();
        // deleteLater: this may run inside one of the link's own signals.
        link_.release()->deleteLater();
    }
    timeoutTimer_.stop();
    reconnectTimer_.stop();
    failAll(tr("disconnected"));
    identity_.clear();
    setState(State::Disconnected);
}

void DeviceClient::query(const QString& command, Callback done, int timeoutMs) {
    send(command, false, std::move(done), timeoutMs);
}

void DeviceClient::write(const QString& command, Callback done, int timeoutMs) {
    send(command, true, std::move(done), timeoutMs);
}

void DeviceClient::queryChecked(const QString& command, Callback done, int timeoutMs) {
    auto answer = std::make_shared<Reply>();
    query(
        command, [answer](const Reply& r) { *answer = r; }, timeoutMs);
    // Answered in order, so the queue holds what this line left there and nothing later.
    query(
        QStringLiteral("SYST:ERR:ALL?"),
        [this, command, answer, done = std::move(done)](const Reply& errors) {
            Reply r = *answer;
            if (r.ok && errors.ok) {
                Reply verdict = errors;
                applyWriteVerdict(command, verdict);
                if (!verdict.ok) {
                    r.ok = false;
                    r.deviceError = verdict.deviceError;
                    r.error = verdict.error;
                }
            } else if (r.ok) {
                r = errors;  // the link failed between the two answers
            }
            if (done)
                done(r);
        },
        timeoutMs);
}

void DeviceClient::send(const QString& command, bool isWrite, Callback done, int timeoutMs) {
    if (!link_ || link_->state() != link::Link::State::Open) {
        if (done) {
            Reply r;
            r.error = tr("not connected");
            // Deliver later, as every other outcome is, so callers need no re-entrancy care.
            QMetaObject::invokeMethod(
                this, [done, r] { done(r); }, Qt::QueuedConnection);
        }
        return;
    }
    // SYST:ERR:ALL? drains the queue: the write's own errors are the negative entries;
    // positive ones are device events (watchdog, emergency stop) that happened meanwhile.
    const QString line = isWrite ? command + QStringLiteral(";:SYST:ERR:ALL?") : command;
    Q_EMIT sent(command, isWrite);
    const qint64 now = clock_.elapsed();
    lastSendMs_ = now;
    pending_.push_back({command, isWrite, std::move(done), now + timeoutMs, now});
    link_->write(line.toLatin1() + '\n');
}

void DeviceClient::onData(const QByteArray& bytes) {
    std::vector<protocol::ResponseAssembler::Response> responses;
    assembler_.feed(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())),
                    responses);
    for (auto& resp : responses) {
        if (pending_.empty()) {
            Q_EMIT message(tr("unexpected data from the controller ignored"));
            continue;
        }
        Pending p = std::move(pending_.front());
        pending_.pop_front();
        lastRoundTripMs_ = static_cast<double>(clock_.elapsed() - p.sentMs);
        Reply r;
        if (resp.block) {
            r.block = QByteArray(resp.data.data(), static_cast<qsizetype>(resp.data.size()));
            r.ok = !resp.malformed;
            if (resp.malformed)
                r.error = tr("malformed binary block");
        } else {
            r.text =
                QString::fromLatin1(resp.data.data(), static_cast<qsizetype>(resp.data.size()));
            r.ok = true;
            if (p.isWrite)
                applyWriteVerdict(p.command, r);
        }
        if (p.done)
            p.done(r);
    }
}

void DeviceClient::applyWriteVerdict(const QString& command, Reply& r) {
    static const QRegularExpression entry(QStringLiteral("(-?\\d+),\"([^\"]*)\""));
    if (r.text.isEmpty()) {
        // An empty field: the controller refused even to report (no access yet).
        r.ok = false;
        r.error = tr("%1: the controller gave no verdict (not authenticated?)").arg(command);
        Q_EMIT message(r.error);
        return;
    }
    bool parsed = false;
    for (auto it = entry.globalMatch(r.text); it.hasNext();) {
        const auto m = it.next();
        parsed = true;
        const int code = m.captured(1).toInt();
        const QString text = QStringLiteral("%1,\"%2\"").arg(code).arg(m.captured(2));
        if (code > 0) {
            using protocol::ScpiError;
            const bool notice = code == static_cast<int>(ScpiError::MoveArrived) ||
                                code == static_cast<int>(ScpiError::StateRecalled);
            Q_EMIT message(tr("controller: %1 (event %2)").arg(m.captured(2)).arg(code), notice);
        } else if (code < 0 && r.deviceError == 0) {
            r.deviceError = code;
            r.ok = false;
            r.error = tr("%1 refused: %2").arg(command, text);
            Q_EMIT message(r.error);
        }
    }
    if (!parsed) {
        r.ok = false;
        r.error = tr("%1: unexpected verdict '%2'").arg(command, r.text);
        Q_EMIT message(r.error);
    }
}

void DeviceClient::checkTimeouts() {
    heartbeat();
    if (pending_.empty() || clock_.elapsed() < pending_.front().deadlineMs)
        return;
    // Responses are matched by order: after a lost answer the stream cannot be trusted,
    // so the link is dropped and every pending command fails.
    const QString reason = tr("no answer to '%1' within %2 ms")
                               .arg(pending_.front().command)
                               .arg(pending_.front().deadlineMs - pending_.front().sentMs);
    Q_EMIT message(reason);
    onLinkClosed(reason);
}

void DeviceClient::onLinkClosed(const QString& reason) {
    if (link_) {
        link_->disconnect(this);
        link_->close();
    }
    failAll(reason);
    identity_.clear();
    const bool wasUp = state_ == State::Connected || state_ == State::Connecting;
    if (wasUp)
        Q_EMIT message(tr("link to %1 lost: %2").arg(address_.text, reason));
    if (autoReconnect_ && (state_ == State::Connected || state_ == State::Reconnecting)) {
        setState(State::Reconnecting);
        scheduleReconnect();
        return;
    }
    setState(State::Disconnected);
}

void DeviceClient::failAll(const QString& reason) {
    std::deque<Pending> failed;
    failed.swap(pending_);
    assembler_.clear();
    for (Pending& p : failed) {
        if (!p.done)
            continue;
        Reply r;
        r.error = reason;
        p.done(r);
    }
}

}  // namespace piezo::device
