#pragma once
// Test helper: runs the real piezosim binary on a free loopback port and tells where.
#include <QProcess>
#include <QRegularExpression>
#include <QStringList>

namespace piezo::test {

class PiezosimProcess {
public:
    /// port 0: any free port (read back from piezosim's first line).
    explicit PiezosimProcess(const QStringList& extraArgs = {}, quint16 port = 0) {
        process_.setProgram(QStringLiteral(PIEZO_TEST_BINARY_DIR "/app/piezosim/piezosim"));
        process_.setArguments(QStringList{QStringLiteral("--port"), QString::number(port),
                                          QStringLiteral("--quiet")} +
                              extraArgs);
        process_.setProcessChannelMode(QProcess::SeparateChannels);
        process_.start();
        if (!process_.waitForStarted(5000))
            return;
        // The first stdout line is "piezosim listening on tcp://127.0.0.1:PORT ...".
        while (process_.waitForReadyRead(5000)) {
            banner_ += QString::fromLatin1(process_.readAllStandardOutput());
            const auto m =
                QRegularExpression(QStringLiteral("tcp://127\\.0\\.0\\.1:(\\d+)")).match(banner_);
            if (m.hasMatch()) {
                port_ = static_cast<quint16>(m.captured(1).toUInt());
                break;
            }
        }
    }
    ~PiezosimProcess() { kill(); }

    bool ok() const { return port_ != 0; }
    quint16 port() const { return port_; }
    QString address() const { return QStringLiteral("tcp://127.0.0.1:%1").arg(port_); }
    QString errorOutput() { return QString::fromLocal8Bit(process_.readAllStandardError()); }
    qint64 pid() const { return process_.processId(); }
    /// SIGKILL, as a crash or a pulled plug would end it.
    void kill() {
        if (process_.state() != QProcess::NotRunning) {
            process_.kill();
            process_.waitForFinished(5000);
        }
    }

private:
    QProcess process_;
    QString banner_;
    quint16 port_ = 0;
};

}  // namespace piezo::test
