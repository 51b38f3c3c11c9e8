#pragma once
// Serves a Firmware's SCPI engine on a pseudo-terminal, so QSerialPort, PyVISA or a
// terminal program opens it like the controller's serial port. Creates the pty with
// openpty(), raw mode, and a symlink at the requested path. Modem-control lines are not
// used (ptys lack them). One session: a serial line has one host.
#include <QObject>
#include <QString>

#include <memory>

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

private:
    void onReadable();
    void flush();

    firmware::Firmware& firmware_;
    int master_ = -1;
    int slaveKeepAlive_ = -1;  // holds the slave open so the master never sees EIO
    int session_ = 0;
    QString slaveName_, linkPath_, error_;
    std::unique_ptr<protocol::LineAssembler> assembler_;
    QSocketNotifier* readNotifier_ = nullptr;
    QSocketNotifier* writeNotifier_ = nullptr;
    QByteArray pendingOut_;
};

}  // namespace piezo::server
