#pragma once
// Link over raw TCP (QTcpSocket), non-blocking, with a connect timeout.
#include "link/link.h"

#include <QTcpSocket>
#include <QTimer>

namespace piezo::link {

class TcpLink : public Link {
    Q_OBJECT
public:
    TcpLink(const QString& host, quint16 port, QObject* parent = nullptr);
    void open() override;
    void close() override;
    void write(const QByteArray& bytes) override;
    QString description() const override;
    void setConnectTimeoutMs(int ms) { connectTimer_.setInterval(ms); }

private:
    QString host_;
    quint16 port_;
    QTcpSocket socket_;
    QTimer connectTimer_;
};

}  // namespace piezo::link
