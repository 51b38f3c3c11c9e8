#include "server/scpi_pty_server.h"

#include "firmware/firmware.h"
#include "protocol/line_assembler.h"

#include <QFile>
#include <QSocketNotifier>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

namespace piezo::server {

namespace {
// A host that stops reading must not make the controller buffer without bound.
constexpr qsizetype kMaxPendingOutput = 1 << 20;
}

ScpiPtyServer::ScpiPtyServer(firmware::Firmware& firmware, QObject* parent)
    : QObject(parent), firmware_(firmware), assembler_(std::make_unique<protocol::LineAssembler>()) {}

ScpiPtyServer::~ScpiPtyServer() { close(); }

bool ScpiPtyServer::open(const QString& linkPath) {
    close();
    int slave = -1;
    char name[256] = {0};
    if (::openpty(&master_, &slave, name, nullptr, nullptr) != 0) {
        error_ = QStringLiteral("openpty failed: %1").arg(QString::fromLocal8Bit(std::strerror(errno)));
        return false;
    }
    termios tio{};
    if (::tcgetattr(slave, &tio) == 0) {
        ::cfmakeraw(&tio);
        ::cfsetispeed(&tio, B115200);
        ::cfsetospeed(&tio, B115200);
        ::tcsetattr(slave, TCSANOW, &tio);
    }
    slaveKeepAlive_ = slave;
    ::fcntl(master_, F_SETFL, ::fcntl(master_, F_GETFL) | O_NONBLOCK);
    slaveName_ = QString::fromLocal8Bit(name);
    const QByteArray link = QFile::encodeName(linkPath);
    ::unlink(link.constData());  // a stale link from an earlier run
    if (::symlink(name, link.constData()) != 0) {
        error_ = QStringLiteral("cannot create the link %1 -> %2: %3")
                     .arg(linkPath, slaveName_, QString::fromLocal8Bit(std::strerror(errno)));
        close();
        return false;
    }
    linkPath_ = linkPath;
    session_ = firmware_.openSession();
    readNotifier_ = new QSocketNotifier(master_, QSocketNotifier::Read, this);
    connect(readNotifier_, &QSocketNotifier::activated, this, &ScpiPtyServer::onReadable);
    writeNotifier_ = new QSocketNotifier(master_, QSocketNotifier::Write, this);
    writeNotifier_->setEnabled(false);
    connect(writeNotifier_, &QSocketNotifier::activated, this, &ScpiPtyServer::flush);
    return true;
}

void ScpiPtyServer::close() {
    delete readNotifier_;
    readNotifier_ = nullptr;
    delete writeNotifier_;
    writeNotifier_ = nullptr;
    if (session_) firmware_.closeSession(session_);
    session_ = 0;
    if (!linkPath_.isEmpty()) ::unlink(QFile::encodeName(linkPath_).constData());
    linkPath_.clear();
    if (master_ >= 0) ::close(master_);
    if (slaveKeepAlive_ >= 0) ::close(slaveKeepAlive_);
    master_ = slaveKeepAlive_ = -1;
    pendingOut_.clear();
    assembler_->clear();
}

void ScpiPtyServer::onReadable() {
    char buf[4096];
    std::vector<protocol::LineAssembler::Line> lines;
    for (;;) {
        const ssize_t n = ::read(master_, buf, sizeof buf);
        if (n <= 0) break;
        assembler_->feed(std::string_view(buf, static_cast<std::size_t>(n)), lines);
    }
    for (const auto& line : lines) {
        if (line.overrun) {
            firmware_.reportInputOverrun(session_);
            continue;
        }
        const std::string r = firmware_.execute(session_, line.text);
        pendingOut_.append(r.data(), static_cast<qsizetype>(r.size()));
    }
    if (pendingOut_.size() > kMaxPendingOutput) pendingOut_.remove(0, pendingOut_.size() - kMaxPendingOutput);
    flush();
}

void ScpiPtyServer::flush() {
    while (!pendingOut_.isEmpty()) {
        const ssize_t n = ::write(master_, pendingOut_.constData(), static_cast<size_t>(pendingOut_.size()));
        if (n <= 0) break;
        pendingOut_.remove(0, n);
    }
    writeNotifier_->setEnabled(!pendingOut_.isEmpty());
}

}  // namespace piezo::server
