#pragma once
// Serves a Firmware's SCPI command engine over raw TCP (the LXI port 5025 by default):
// one session per connection, many connections at once, LF-terminated lines capped at
// 4 KiB. Runs in the thread that owns it, through Qt's event loop.
//
// Flow control and fairness (FlowLimits): a connection's lines are queued, not run from
// its readyRead; every event-loop turn serves the lock holder first, then every other
// connection in rotation, at most linesPerTurn lines each, so one flood delays another
// connection's reply by a fraction of a millisecond per turn. A connection whose unread
// output passes maxUnreadOutput is not read any more until its output drains below
// resumeOutput: a client that sends without reading blocks itself, never the controller.
#include "server/flow_control.h"

#include <QHostAddress>
#include <QObject>
#include <QTcpServer>
#include <QTimer>

#include <memory>
#include <vector>

class QTcpSocket;

namespace piezo::firmware {
class Firmware;
}

namespace piezo::server {

class ScpiTcpServer : public QObject {
    Q_OBJECT
public:
    explicit ScpiTcpServer(firmware::Firmware& firmware, QObject* parent = nullptr);
    ~ScpiTcpServer() override;

    /// Listens on address:port (port 0 picks a free one). Returns false with
    /// errorString() set when the address cannot be bound.
    bool listen(const QHostAddress& address, quint16 port);
    quint16 port() const;
    QString errorString() const;
    int connectionCount() const;
    void setFlowLimits(const FlowLimits& limits) { limits_ = limits; }
    const FlowLimits& flowLimits() const { return limits_; }

Q_SIGNALS:
    void clientConnected(const QString& peer);
    void clientDisconnected(const QString& peer);
    /// A connection's input was paused because its unread output reached the cap
    /// (emitted the first time for each connection; the reason names the figures).
    void clientThrottled(const QString& peer, const QString& reason);

private:
    struct Connection;
    void onNewConnection();
    void schedule();
    void serveTurn();
    /// Runs up to `budget` lines of one connection; true when it has more to do now.
    bool serve(Connection& c, int budget);
    void remove(QTcpSocket* socket);

    firmware::Firmware& firmware_;
    QTcpServer server_;
    FlowLimits limits_;
    std::vector<std::unique_ptr<Connection>> connections_;
    std::size_t rotation_ = 0;
    QTimer turn_;
};

}  // namespace piezo::server
