#pragma once
// Serves a Firmware's SCPI command engine over raw TCP (the LXI port 5025 by default):
// one session per connection, many connections at once, LF-terminated lines capped at
// 4 KiB. Runs in the thread that owns it, through Qt's event loop.
#include <QHostAddress>
#include <QObject>
#include <QTcpServer>

#include <memory>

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

Q_SIGNALS:
    void clientConnected(const QString& peer);
    void clientDisconnected(const QString& peer);

private:
    void onNewConnection();
    firmware::Firmware& firmware_;
    QTcpServer server_;
    int connections_ = 0;
};

}  // namespace piezo::server
