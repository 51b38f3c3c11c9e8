#include "link/tcp_link.h"

namespace piezo::link {

TcpLink::TcpLink(const QString& host, quint16 port, QObject* parent)
    : IoDeviceLink(parent), host_(host), port_(port) {
    attach(socket_);
    connectTimer_.setSingleShot(true);
    connectTimer_.setInterval(3000);
    connect(&connectTimer_, &QTimer::timeout, this, [this] {
        socket_.abort();
        setState(State::Closed);
        Q_EMIT failed(
            tr("no answer from %1 within %2 ms").arg(description()).arg(connectTimer_.interval()));
    });
    connect(&socket_, &QTcpSocket::connected, this, [this] {
        connectTimer_.stop();
        socket_.setSocketOption(QAbstractSocket::LowDelayOption, 1);
        setState(State::Open);
        Q_EMIT opened();
    });
    connect(&socket_, &QTcpSocket::errorOccurred, this, [this](QAbstractSocket::SocketError) {
        const QString reason = socket_.errorString();
        if (state() == State::Opening) {
            connectTimer_.stop();
            setState(State::Closed);
            Q_EMIT failed(reason);
        } else if (state() == State::Open) {
            lost(reason);
        }
    });
    connect(&socket_, &QTcpSocket::disconnected, this, [this] {
        if (state() == State::Open)
            lost(tr("the controller closed the connection"));
    });
}

void TcpLink::open() {
    if (state() != State::Closed)
        return;
    setState(State::Opening);
    connectTimer_.start();
    socket_.connectToHost(host_, port_);
}

void TcpLink::shut() {
    connectTimer_.stop();
    socket_.abort();
}

QString TcpLink::description() const {
    return QStringLiteral("tcp://%1:%2").arg(host_).arg(port_);
}

}  // namespace piezo::link
