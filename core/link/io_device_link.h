#pragma once
// What the serial and the TCP link share: a QIODevice underneath whose bytes are the
// link's (read as they arrive, written only while the link is open), and one way to end:
// close() by the owner, or lost() when the device goes away under an open link. Each
// reports closed() once. The subclass says how its device is shut at once (a serial
// port closes, a socket aborts) and how it opens.
#include "link/link.h"

class QIODevice;

namespace piezo::link {

class IoDeviceLink : public Link {
    Q_OBJECT
public:
    void close() override;
    void write(const QByteArray& bytes) override;

protected:
    using Link::Link;
    /// The device behind the link; called once from the subclass's constructor (the
    /// device is its member, built after this base).
    void attach(QIODevice& device);
    /// The device is gone under an open link: shut it, then closed(reason).
    void lost(const QString& reason);
    /// Shuts the device at once, dropping what was not sent.
    virtual void shut() = 0;

private:
    QIODevice* device_ = nullptr;
};

}  // namespace piezo::link
