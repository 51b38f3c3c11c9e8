#include "link/io_device_link.h"

#include <QIODevice>

namespace piezo::link {

void IoDeviceLink::attach(QIODevice& device) {
    device_ = &device;
    connect(device_, &QIODevice::readyRead, this,
            [this] { Q_EMIT dataReceived(device_->readAll()); });
}

void IoDeviceLink::close() {
    const bool wasOpen = state() == State::Open;
    setState(State::Closed);
    shut();
    if (wasOpen)
        Q_EMIT closed(tr("closed"));
}

void IoDeviceLink::lost(const QString& reason) {
    setState(State::Closed);
    shut();
    Q_EMIT closed(reason);
}

void IoDeviceLink::write(const QByteArray& bytes) {
    if (state() == State::Open)
        device_->write(bytes);
}

}  // namespace piezo::link
