#include "link/serial_link.h"

#include <QTimer>

namespace piezo::link {

SerialLink::SerialLink(const QString& portName, qint32 baud, bool dtr, bool rts, QObject* parent)
    : IoDeviceLink(parent), portName_(portName), baud_(baud), dtr_(dtr), rts_(rts) {
    attach(port_);
    connect(&port_, &QSerialPort::errorOccurred, this, [this](QSerialPort::SerialPortError e) {
        if (e == QSerialPort::NoError || e == QSerialPort::TimeoutError)
            return;
        if (state() == State::Open &&
            (e == QSerialPort::ResourceError || e == QSerialPort::PermissionError ||
             e == QSerialPort::ReadError || e == QSerialPort::WriteError))
            lost(port_.errorString());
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

void SerialLink::shut() {
    if (port_.isOpen())
        port_.close();
}

QString SerialLink::description() const {
    return QStringLiteral("serial:%1?baud=%2").arg(portName_).arg(baud_);
}

}  // namespace piezo::link
