#pragma once
// Serves a Firmware's SCPI engine on a pseudo-terminal, so QSerialPort, PyVISA or a
// terminal program opens it like the controller's serial port. Creates the pty with
// openpty(), raw mode, and a symlink at the requested path. Modem-control lines are not
// used (ptys lack them). One session: a serial line has one host.
//
// The same flow control as the TCP server (FlowLimits): lines are executed a bounded
// number per event-loop turn, and past maxUnreadOutput of unread output the pty's input
// is not read until the output drains. With setBaud(N) the output is throttled to what
// an 8N1 line at N baud carries (10 bits per byte), so hosts meet a real line's speed.
#include "server/flow_control.h"

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>

#include <deque>
#include <memory>
#include <string>

class QSocketNotifier;

namespace piezo::firmware {
class Firmware;
}

namespace piezo::protocol {
class LineAssembler;
}

namespace piezo::server {

class ScpiPtyServer : public QObject {
    Q_OBJECT
public:
    explicit ScpiPtyServer(firmware::Firmware& firmware, QObject* parent = nullptr);
    ~ScpiPtyServer() override;

    /// Creates the pty and the symlink `linkPath` to its slave; false with errorString().
    bool open(const QString& linkPath);
    void close();
    QString slaveName() const { return slaveName_; }
    QString linkPath() const { return linkPath_; }
    QString errorString() const { return error_; }

    /// Output throttled to baud / 10 bytes per second; 0 = as fast as the pty takes it.
    /// Refuses (false) a rate outside 50..4000000 baud.
    bool setBaud(int baud);
    int baud() const { return baud_; }
    void setFlowLimits(const FlowLimits& limits) { limits_ = limits; }
    qint64 pendingOutput() const { return static_cast<qint64>(pendingOut_.size()); }

Q_SIGNALS:
    /// The host stopped reading and the output reached the cap (emitted once per open()).
    void throttled(const QString& reason);

private:
    void onReadable();
    void serveTurn();
    void flush();
    void updateNotifiers();

    firmware::Firmware& firmware_;
    FlowLimits limits_;
    int master_ = -1;
    int slaveKeepAlive_ = -1;  // holds the slave open so the master never sees EIO
    int session_ = 0;
    int baud_ = 0;
    QString slaveName_, linkPath_, error_;
    std::unique_ptr<protocol::LineAssembler> assembler_;
    std::deque<std::string> lines_;  // complete lines not yet executed ("\x01" = overrun)
    QSocketNotifier* readNotifier_ = nullptr;
    QSocketNotifier* writeNotifier_ = nullptr;
    QTimer turn_;
    QTimer pace_;          // while throttled output is pending
    QElapsedTimer clock_;  // token bucket of the throttled line
    double credit_ = 0;    // bytes the line may carry now
    qint64 lastCreditNs_ = 0;
    std::string pendingOut_;
    bool reportedPause_ = false;
    bool outputPaused_ = false;
};

}  // namespace piezo::server
