#pragma once
// Link over a serial port (QSerialPort), 8N1. DTR and RTS are set once at open to the
// configured levels and never toggled (some controllers reset on DTR). On a resource
// error (unplugged adapter) the port is closed once and closed() reports it.
#include "link/io_device_link.h"

#include <QSerialPort>

namespace piezo::link {

class SerialLink : public IoDeviceLink {
    Q_OBJECT
public:
    SerialLink(const QString& portName, qint32 baud, bool dtr, bool rts, QObject* parent = nullptr);
    void open() override;
    QString description() const override;

private:
    void shut() override;

    QString portName_;
    qint32 baud_;
    bool dtr_, rts_;
    QSerialPort port_;
};

}  // namespace piezo::link
