#include "server/scpi_tcp_server.h"

#include "firmware/firmware.h"
#include "protocol/line_assembler.h"

#include <QTcpSocket>

#include <algorithm>
#include <deque>

namespace piezo::server {

struct ScpiTcpServer::Connection {
    QTcpSocket* socket = nullptr;
    int session = 0;
    QString peer;
    protocol::LineAssembler assembler;
    std::deque<protocol::LineAssembler::Line> lines;
    bool paused = false;  ///< unread output over the cap: input not read
    bool reportedPause = false;
    quint64 pauses = 0;
};

ScpiTcpServer::ScpiTcpServer(firmware::Firmware& firmware, QObject* parent)
    : QObject(parent), firmware_(firmware) {
    connect(&server_, &QTcpServer::newConnection, this, &ScpiTcpServer::onNewConnection);
    turn_.setSingleShot(true);
    turn_.setInterval(0);
    connect(&turn_, &QTimer::timeout, this, &ScpiTcpServer::serveTurn);
}

ScpiTcpServer::~ScpiTcpServer() {
    for (auto& c : connections_) {
        c->socket->disconnect(this);
        firmware_.closeSession(c->session);
    }
}

bool ScpiTcpServer::listen(const QHostAddress& address, quint16 port) {
    return server_.listen(address, port);
}

quint16 ScpiTcpServer::port() const {
    return server_.serverPort();
}
QString ScpiTcpServer::errorString() const {
    return server_.errorString();
}
int ScpiTcpServer::connectionCount() const {
    return static_cast<int>(connections_.size());
}

void ScpiTcpServer::onNewConnection() {
    while (QTcpSocket* socket = server_.nextPendingConnection()) {
        socket->setSocketOption(QAbstractSocket::LowDelayOption, 1);
        // Qt stops reading from the kernel past this; the peer's TCP window then closes.
        socket->setReadBufferSize(limits_.socketReadBuffer);
        auto c = std::make_unique<Connection>();
        c->socket = socket;
        c->session = firmware_.openSession();
        c->peer = socket->peerAddress().toString() + QLatin1Char(':') +
                  QString::number(socket->peerPort());
        const QString peer = c->peer;
        connections_.push_back(std::move(c));
        Q_EMIT clientConnected(peer);
        connect(socket, &QTcpSocket::readyRead, this, &ScpiTcpServer::schedule);
        connect(socket, &QTcpSocket::bytesWritten, this, [this, socket] {
            for (auto& c : connections_)
                if (c->socket == socket && c->paused &&
                    socket->bytesToWrite() <= limits_.resumeOutput) {
                    c->paused = false;
                    schedule();
                }
        });
        connect(socket, &QTcpSocket::disconnected, this, [this, socket] { remove(socket); });
        if (socket->bytesAvailable() > 0)
            schedule();
    }
}

void ScpiTcpServer::remove(QTcpSocket* socket) {
    const auto it = std::find_if(connections_.begin(), connections_.end(),
                                 [socket](const auto& c) { return c->socket == socket; });
    if (it == connections_.end())
        return;
    Connection& c = **it;
    // A client that sends its last lines and closes at once (`echo ... | socat`) still
    // has them executed, as when lines ran straight from readyRead; a paused connection's
    // unread input was never accepted and is dropped.
    if (!c.paused) {
        std::vector<protocol::LineAssembler::Line> lines(std::make_move_iterator(c.lines.begin()),
                                                         std::make_move_iterator(c.lines.end()));
        const QByteArray rest = socket->read(limits_.socketReadBuffer);
        c.assembler.feed(std::string_view(rest.constData(), static_cast<std::size_t>(rest.size())),
                         lines);
        for (const auto& line : lines)
            if (!line.overrun)
                firmware_.execute(c.session, line.text);
    }
    const QString peer = c.peer;
    firmware_.closeSession(c.session);
    connections_.erase(it);
    socket->deleteLater();
    Q_EMIT clientDisconnected(peer);
}

void ScpiTcpServer::schedule() {
    if (!turn_.isActive())
        turn_.start();
}

void ScpiTcpServer::serveTurn() {
    if (connections_.empty())
        return;
    // The lock holder first, with a larger budget: an observer's flood never delays the
    // controlling host's commands (nor, through them, the watchdog they feed).
    const int holder = firmware_.lockHolder();
    bool more = false;
    for (auto& c : connections_)
        if (holder != 0 && c->session == holder)
            more = serve(*c, limits_.holderLinesPerTurn) || more;
    const std::size_t n = connections_.size();
    rotation_ = (rotation_ + 1) % n;
    // serve() never adds or removes connections (disconnected arrives as a later event).
    for (std::size_t k = 0; k < n; ++k) {
        Connection& c = *connections_[(rotation_ + k) % n];
        if (holder != 0 && c.session == holder)
            continue;
        more = serve(c, limits_.linesPerTurn) || more;
    }
    if (more)
        schedule();
}

bool ScpiTcpServer::serve(Connection& c, int budget) {
    QTcpSocket* s = c.socket;
    if (s->state() != QAbstractSocket::ConnectedState)
        return false;
    bool wrote = false;
    while (budget > 0) {
        if (s->bytesToWrite() >= limits_.maxUnreadOutput) {
            c.paused = true;
            ++c.pauses;
            if (!c.reportedPause) {
                c.reportedPause = true;
                Q_EMIT clientThrottled(
                    c.peer, tr("%1 bytes of unread output (cap %2): its input is not read until "
                               "its output drains below %3 bytes")
                                .arg(s->bytesToWrite())
                                .arg(limits_.maxUnreadOutput)
                                .arg(limits_.resumeOutput));
            }
            break;
        }
        if (c.lines.empty()) {
            if (s->bytesAvailable() <= 0)
                break;
            const QByteArray bytes = s->read(limits_.readChunk);
            std::vector<protocol::LineAssembler::Line> lines;
            c.assembler.feed(
                std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())), lines);
            for (auto& l : lines)
                c.lines.push_back(std::move(l));
            continue;
        }
        protocol::LineAssembler::Line line = std::move(c.lines.front());
        c.lines.pop_front();
        --budget;
        if (line.overrun) {
            firmware_.reportInputOverrun(c.session);
            continue;
        }
        const std::string response = firmware_.execute(c.session, line.text);
        if (!response.empty()) {
            s->write(response.data(), static_cast<qint64>(response.size()));
            wrote = true;
        }
    }
    if (wrote)
        s->flush();  // to the kernel now, not at the next turn
    return !c.paused && (!c.lines.empty() || s->bytesAvailable() > 0);
}

}  // namespace piezo::server
