#include "link/serial_link.h"

#include <QTimer>

namespace piezo::link {

SerialLink::SerialLink(const QString& portName, qint32 baud, bool dtr, bool rts, QObject* parent)
    : Link(parent), portName_(portName), baud_(baud), dtr_(dtr), rts_(rts) {
    connect(&port_, &QSerialPort::readyRead, this,
            [this] { Q_EMIT dataReceived(port_.readAll()); });
    connect(&port_, &QSerialPort::errorOccurred, this, [this](QSerialPort::SerialPortError e) {
        if (e == QSerialPort::NoError || e == QSerialPort::TimeoutError)
            return;
        if (state() == State::Open &&
            (e == QSerialPort::ResourceError || e == QSerialPort::PermissionError ||
             e == QSerialPort::ReadError || e == QSerialPort::WriteError)) {
            const QString reason = port_.errorString();
            setState(State::Closed);
            port_.close();
            Q_EMIT closed(reason);
        }
    });
}

void SerialLink::open() {
    if (state() != State::Closed)
        return;
    setState(State::Opening);
    port_.setPortName(portName_);
    port_.setBaudRate(baud_);
    port_.setDataBits(QSerialPort::Data8);
    port_.setParity(QSerialPort::NoParity);
    port_.setStopBits(QSerialPort::OneStop);
    port_.setFlowControl(QSerialPort::NoFlowControl);
    // Report asynchronously, like the other links, so callers see one behaviour.
    QTimer::singleShot(0, this, [this] {
        if (state() != State::Opening)
            return;
        if (!port_.open(QIODevice::ReadWrite)) {
            setState(State::Closed);
            Q_EMIT failed(tr("cannot open %1: %2").arg(portName_, port_.errorString()));
            return;
        }
        // ptys and some adapters have no modem lines: failures here are not fatal.
        port_.setDataTerminalReady(dtr_);
        port_.setRequestToSend(rts_);
        port_.clearError();
        setState(State::Open);
        Q_EMIT opened();
    });
}

void SerialLink::close() {
    const bool wasOpen = state() == State::Open;
    setState(State::Closed);
    if (port_.isOpen())
        port_.close();
    if (wasOpen)
        Q_EMIT closed(tr("closed"));
}

void SerialLink::write(const QByteArray& bytes) {
    if (state() == State::Open)
        port_.write(bytes);
}

QString SerialLink::description() const {
    return QStringLiteral("serial:%1?baud=%2").arg(portName_).arg(baud_);
}

}  // namespace piezo::link
