#include "server/scpi_pty_server.h"

#include "firmware/firmware.h"
#include "protocol/line_assembler.h"

#include <QFile>
#include <QSocketNotifier>

#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>
#include <algorithm>
#include <cerrno>
#include <cstring>
#include <vector>

namespace piezo::server {

namespace {
const std::string kOverrunMarker("\x01", 1);  // never part of an assembled line
constexpr int kPaceIntervalMs = 2;
constexpr double kMaxBurstS = 0.02;  // the bucket holds at most 20 ms of line time
}  // namespace

ScpiPtyServer::ScpiPtyServer(firmware::Firmware& firmware, QObject* parent)
    : QObject(parent),
      firmware_(firmware),
      assembler_(std::make_unique<protocol::LineAssembler>()) {
    turn_.setSingleShot(true);
    turn_.setInterval(0);
    connect(&turn_, &QTimer::timeout, this, &ScpiPtyServer::serveTurn);
    pace_.setTimerType(Qt::PreciseTimer);
    pace_.setInterval(kPaceIntervalMs);
    connect(&pace_, &QTimer::timeout, this, &ScpiPtyServer::flush);
    clock_.start();
}

ScpiPtyServer::~ScpiPtyServer() {
    close();
}

bool ScpiPtyServer::setBaud(int baud) {
    if (baud != 0 && (baud < 50 || baud > 4000000)) {
        error_ = QStringLiteral("baud rate %1 outside 50..4000000").arg(baud);
        return false;
    }
    baud_ = baud;
    credit_ = 0;
    lastCreditNs_ = clock_.nsecsElapsed();
    return true;
}

bool ScpiPtyServer::open(const QString& linkPath) {
    close();
    int slave = -1;
    char name[256] = {0};
    if (::openpty(&master_, &slave, name, nullptr, nullptr) != 0) {
        error_ =
            QStringLiteral("openpty failed: %1").arg(QString::fromLocal8Bit(std::strerror(errno)));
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
    reportedPause_ = false;
    outputPaused_ = false;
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
    turn_.stop();
    pace_.stop();
    if (session_)
        firmware_.closeSession(session_);
    session_ = 0;
    if (!linkPath_.isEmpty())
        ::unlink(QFile::encodeName(linkPath_).constData());
    linkPath_.clear();
    if (master_ >= 0)
        ::close(master_);
    if (slaveKeepAlive_ >= 0)
        ::close(slaveKeepAlive_);
    master_ = slaveKeepAlive_ = -1;
    pendingOut_.clear();
    lines_.clear();
    assembler_->clear();
}

void ScpiPtyServer::onReadable() {
    // One chunk per readiness: further input waits in the pty until these lines ran.
    std::vector<char> buf(static_cast<std::size_t>(limits_.readChunk));
    const ssize_t n = ::read(master_, buf.data(), buf.size());
    if (n > 0) {
        std::vector<protocol::LineAssembler::Line> lines;
        assembler_->feed(std::string_view(buf.data(), static_cast<std::size_t>(n)), lines);
        for (auto& l : lines)
            lines_.push_back(l.overrun ? kOverrunMarker : std::move(l.text));
    }
    updateNotifiers();
    if (!lines_.empty() && !turn_.isActive())
        turn_.start();
}

void ScpiPtyServer::serveTurn() {
    if (master_ < 0)
        return;
    const int budget =
        firmware_.lockHolder() == session_ ? limits_.holderLinesPerTurn : limits_.linesPerTurn;
    for (int i = 0; i < budget && !lines_.empty(); ++i) {
        if (static_cast<qint64>(pendingOut_.size()) >= limits_.maxUnreadOutput) {
            if (!reportedPause_) {
                reportedPause_ = true;
                Q_EMIT throttled(tr("%1 bytes of unread output (cap %2): input is not read "
                                    "until the output drains below %3 bytes")
                                     .arg(pendingOut_.size())
                                     .arg(limits_.maxUnreadOutput)
                                     .arg(limits_.resumeOutput));
            }
            break;
        }
        const std::string line = std::move(lines_.front());
        lines_.pop_front();
        if (line == kOverrunMarker) {
            firmware_.reportInputOverrun(session_);
            continue;
        }
        pendingOut_ += firmware_.execute(session_, line);
    }
    flush();
    if (!lines_.empty() && static_cast<qint64>(pendingOut_.size()) < limits_.maxUnreadOutput)
        turn_.start();
}

void ScpiPtyServer::flush() {
    if (master_ < 0)
        return;
    bool blocked = false;
    std::size_t allowed = pendingOut_.size();
    if (baud_ > 0) {
        const qint64 now = clock_.nsecsElapsed();
        const double bytesPerS = baud_ / 10.0;  // 8N1: start + 8 data + stop bits
        credit_ = std::min(credit_ + (now - lastCreditNs_) * 1e-9 * bytesPerS,
                           std::max(1.0, bytesPerS * kMaxBurstS));
        lastCreditNs_ = now;
        allowed = std::min(allowed, static_cast<std::size_t>(credit_));
    }
    std::size_t done = 0;
    while (done < allowed) {
        const ssize_t n = ::write(master_, pendingOut_.data() + done, allowed - done);
        if (n <= 0) {
            blocked = true;
            break;
        }
        done += static_cast<std::size_t>(n);
    }
    pendingOut_.erase(0, done);
    if (baud_ > 0)
        credit_ -= static_cast<double>(done);
    // Pacing by the timer while throttled; by the kernel when the pty itself is full.
    writeNotifier_->setEnabled(blocked && !pendingOut_.empty());
    if (baud_ > 0 && !blocked && !pendingOut_.empty()) {
        if (!pace_.isActive())
            pace_.start();
    } else {
        pace_.stop();
    }
    updateNotifiers();
    if (!lines_.empty() && !turn_.isActive() &&
        static_cast<qint64>(pendingOut_.size()) <= limits_.resumeOutput)
        turn_.start();
}

void ScpiPtyServer::updateNotifiers() {
    if (!readNotifier_)
        return;
    // Read more only when the queued lines ran and the output is not backed up (with
    // hysteresis between the cap and the resume level).
    const qint64 out = static_cast<qint64>(pendingOut_.size());
    if (out >= limits_.maxUnreadOutput)
        outputPaused_ = true;
    else if (out <= limits_.resumeOutput)
        outputPaused_ = false;
    readNotifier_->setEnabled(lines_.empty() && !outputPaused_);
}

}  // namespace piezo::server
