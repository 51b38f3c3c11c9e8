#pragma once
// Link over raw TCP (QTcpSocket), non-blocking, with a connect timeout.
#include "link/io_device_link.h"

#include <QTcpSocket>
#include <QTimer>

namespace piezo::link {

class TcpLink : public IoDeviceLink {
    Q_OBJECT
public:
    TcpLink(const QString& host, quint16 port, QObject* parent = nullptr);
    void open() override;
    QString description() const override;
    void setConnectTimeoutMs(int ms) { connectTimer_.setInterval(ms); }

private:
    void shut() override;

    QString host_;
    quint16 port_;
    QTcpSocket socket_;
    QTimer connectTimer_;
};

}  // namespace piezo::link
