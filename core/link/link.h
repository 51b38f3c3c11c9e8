#pragma once
// A byte link to a PC/104 controller: TCP, serial, or the embedded virtual controller.
// One interface, so the device client never knows which is behind it. Everything is
// asynchronous: open() returns at once and the outcome arrives as a signal.
#include <QByteArray>
#include <QObject>
#include <QString>

namespace piezo::link {

class Link : public QObject {
    Q_OBJECT
public:
    enum class State { Closed, Opening, Open };
    using QObject::QObject;

    virtual void open() = 0;
    virtual void close() = 0;
    virtual void write(const QByteArray& bytes) = 0;
    /// Human-readable endpoint, e.g. "tcp://127.0.0.1:5025".
    virtual QString description() const = 0;
    /// Whether open() after close() reaches the same device, still running as it was (the
    /// embedded controller): a client that lost the link then reopens this link, as a
    /// real PC/104 keeps running while its cable is out, instead of making a new one.
    virtual bool keepsDevice() const { return false; }
    State state() const { return state_; }

Q_SIGNALS:
    void opened();
    /// The link was open and is no more (peer closed, cable pulled, close()).
    void closed(const QString& reason);
    /// open() did not succeed.
    void failed(const QString& reason);
    void dataReceived(const QByteArray& bytes);

protected:
    void setState(State s) { state_ = s; }

private:
    State state_ = State::Closed;
};

}  // namespace piezo::link
