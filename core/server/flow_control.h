#pragma once
// The limits every SCPI transport of the virtual controller applies to each connection,
// so that no client can exhaust the controller's memory or starve another client
// (docs/protocol.md, "Flow control and fairness").
#include <QtGlobal>

namespace piezo::server {

struct FlowLimits {
    /// Unread output past which the connection's input is no longer read (its commands
    /// wait in the peer's socket, TCP pushes back on it) until the output drains.
    qint64 maxUnreadOutput = 1 << 20;
    /// The input is read again once the unread output is below this.
    qint64 resumeOutput = 256 << 10;
    /// Lines one observer connection may execute per event-loop turn.
    int linesPerTurn = 16;
    /// Lines the lock holder may execute per turn (it is served first in every turn).
    int holderLinesPerTurn = 256;
    /// Bytes taken from one connection per read; unread bytes stay in the kernel.
    qint64 readChunk = 16 << 10;
    /// Bytes Qt buffers per socket before it stops reading from the kernel.
    qint64 socketReadBuffer = 64 << 10;
};

}  // namespace piezo::server
