#pragma once
// The host side of the PC/104 protocol: owns a Link, queues commands, matches each
// response to its command in order, times out commands that get no answer, and turns
// every configuration write into "write;:SYST:ERR:ALL?" so the device's verdict on it
// comes back as that write's reply (device events queued meanwhile become messages). Never blocks
// and never raises a dialog: outcomes arrive as callbacks and signals on the client's thread.
#include "link/device_address.h"
#include "link/link.h"
#include "protocol/response_assembler.h"

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <deque>
#include <functional>
#include <memory>

namespace piezo::device {

struct Reply {
    bool ok = false;
    QString text;      ///< ASCII response (for writes: the SYST:ERR? answer)
    QByteArray block;  ///< binary block payload, when the response was one
    QString error;     ///< why it failed: device error, timeout, lost link
    int deviceError = 0;
    /// Refused by the host before anything was sent (a value the device would refuse,
    /// as a voltage outside 0..150 V): bad input, like a device error.
    bool refused = false;
};

class DeviceClient : public QObject {
    Q_OBJECT
public:
    /// Reconnecting: the link was lost and the client is trying again with backoff.
    enum class State { Disconnected, Connecting, Connected, Reconnecting };
    Q_ENUM(State)
    using Callback = std::function<void(const Reply&)>;

    explicit DeviceClient(QObject* parent = nullptr);
    ~DeviceClient() override;

    /// Opens the link; identity() is read before stateChanged(Connected).
    void connectTo(const link::DeviceAddress& address);
    void disconnectFromDevice();

    /// Sends a query; `done` gets exactly one Reply (answer, timeout or lost link).
    void query(const QString& command, Callback done = {}, int timeoutMs = kDefaultTimeoutMs);
    /// Sends a configuration write followed by SYST:ERR?; the Reply is ok only when the
    /// device reported no error.
    void write(const QString& command, Callback done = {}, int timeoutMs = kDefaultTimeoutMs);
    /// A line that holds queries, and perhaps writes ("SOUR1:VOLT 20;:SOUR1:VOLT?"), followed
    /// by a line of its own that drains the error queue: the Reply carries the answer, and is
    /// ok only when no unit of the line was refused (a refused write leaves no field in the
    /// answer, so its error is nowhere else).
    void queryChecked(const QString& command, Callback done, int timeoutMs = kDefaultTimeoutMs);

    State state() const { return state_; }
    QString identity() const { return identity_; }
    QString addressText() const { return address_.text; }
    const link::DeviceAddress& address() const { return address_; }
    link::Link* link() const { return link_.get(); }
    int pendingCount() const { return static_cast<int>(pending_.size()); }
    /// Round-trip time of the last answered command, in milliseconds.
    double lastRoundTripMs() const { return lastRoundTripMs_; }

    /// After a lost link, reconnect with backoff (0.25 s doubling to 4 s). On by default.
    void setAutoReconnect(bool on) { autoReconnect_ = on; }
    bool autoReconnect() const { return autoReconnect_; }
    /// Link supervision: when nothing has been sent for `intervalMs`, a *OPC? heartbeat
    /// goes out (keeping the device watchdog fed); a heartbeat unanswered within
    /// `timeoutMs` declares the link dead. Defaults 150 / 550 ms (checked every 25 ms): a
    /// dead link is noticed within 1 s even when no FIN ever arrives (cable pulled,
    /// network dropped). intervalMs 0 turns the heartbeat off.
    void setHeartbeat(int intervalMs, int timeoutMs);
    int reconnectAttempts() const { return reconnectAttempts_; }

    static constexpr int kDefaultTimeoutMs = 1000;

Q_SIGNALS:
    void stateChanged(piezo::device::DeviceClient::State state);
    /// A problem worth showing the operator (non-modal): refused command, lost link...;
    /// `notice` for a controller event that reports what went as asked (a move on
    /// target, a stored state recalled at start).
    void message(const QString& text, bool notice = false);
    /// Every command as it goes out on the link (for tests and a traffic view).
    void sent(const QString& command, bool isWrite);

private:
    struct Pending {
        QString command;
        bool isWrite = false;
        Callback done;
        qint64 deadlineMs = 0;
        qint64 sentMs = 0;
    };
    void send(const QString& command, bool isWrite, Callback done, int timeoutMs);
    void onData(const QByteArray& bytes);
    void applyWriteVerdict(const QString& command, Reply& r);
    void onLinkClosed(const QString& reason);
    void checkTimeouts();
    void failAll(const QString& reason);
    void setState(State s);
    void openLink();
    void scheduleReconnect();
    void heartbeat();

    link::DeviceAddress address_;
    std::unique_ptr<link::Link> link_;
    protocol::ResponseAssembler assembler_;
    std::deque<Pending> pending_;
    QTimer timeoutTimer_;
    QElapsedTimer clock_;
    State state_ = State::Disconnected;
    QString identity_;
    double lastRoundTripMs_ = 0;
    bool autoReconnect_ = true;
    int reconnectAttempts_ = 0;
    QTimer reconnectTimer_;
    int heartbeatIntervalMs_ = 150;
    int heartbeatTimeoutMs_ = 550;
    qint64 lastSendMs_ = 0;
};

}  // namespace piezo::device
