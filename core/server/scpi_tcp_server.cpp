#include "server/scpi_tcp_server.h"

#include "firmware/firmware.h"
#include "protocol/line_assembler.h"

#include <QTcpSocket>

namespace piezo::server {

ScpiTcpServer::ScpiTcpServer(firmware::Firmware& firmware, QObject* parent)
    : QObject(parent), firmware_(firmware) {
    connect(&server_, &QTcpServer::newConnection, this, &ScpiTcpServer::onNewConnection);
}

ScpiTcpServer::~ScpiTcpServer() = default;

bool ScpiTcpServer::listen(const QHostAddress& address, quint16 port) {
    return server_.listen(address, port);
}

quint16 ScpiTcpServer::port() const { return server_.serverPort(); }
QString ScpiTcpServer::errorString() const { return server_.errorString(); }
int ScpiTcpServer::connectionCount() const { return connections_; }

void ScpiTcpServer::onNewConnection() {
    while (QTcpSocket* socket = server_.nextPendingConnection()) {
        socket->setSocketOption(QAbstractSocket::LowDelayOption, 1);
        const int session = firmware_.openSession();
        auto assembler = std::make_shared<protocol::LineAssembler>();
        const QString peer =
            socket->peerAddress().toString() + QLatin1Char(':') + QString::number(socket->peerPort());
        ++connections_;
        Q_EMIT clientConnected(peer);
        connect(socket, &QTcpSocket::readyRead, this, [this, socket, session, assembler] {
            std::vector<protocol::LineAssembler::Line> lines;
            const QByteArray bytes = socket->readAll();
            assembler->feed(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())),
                            lines);
            for (const auto& line : lines) {
                if (line.overrun) {
                    firmware_.reportInputOverrun(session);
                    continue;
                }
                const std::string response = firmware_.execute(session, line.text);
                if (!response.empty())
                    socket->write(response.data(), static_cast<qint64>(response.size()));
            }
        });
        connect(socket, &QTcpSocket::disconnected, this, [this, socket, session, peer] {
            firmware_.closeSession(session);
            --connections_;
            Q_EMIT clientDisconnected(peer);
            socket->deleteLater();
        });
    }
}

}  // namespace piezo::server
