#pragma once
// The link's budget for recorder data (docs/protocol.md, "The serial line's budget").
// A serial line at 115200 baud 8N1 carries 11,520 bytes/s: 480 recorder records of 24
// bytes per second across all channels, while one REC<n>:DATA? reply may hold 20,000
// records (40 s of line time). For a serial link the host therefore chooses the record
// rate and the number of streamed channels so that recorder traffic fits in ~70% of the
// line, and caps every pull so that all replies of one pull round arrive well inside the
// command timeout. TCP and the embedded controller are not limited: nothing changes.
#include <QString>

namespace piezo::link {

struct DeviceAddress;

/// What a link carries from the device to the host; bytesPerS 0 = not limited.
struct LinkCapacity {
    double bytesPerS = 0;
    QString description;  ///< e.g. "serial 115200 baud 8N1 (11520 bytes/s)"
};

/// Serial: baud / 10 (start, 8 data and stop bits); TCP and sim: unlimited.
LinkCapacity linkCapacity(const DeviceAddress& address);

struct RecorderRequest {
    int channelReads = 1;  ///< channels pulled, summed over every stream on the link
    int decimation = 1;    ///< wanted: one record every N servo ticks
    double servoRateHz = 1000.0;
    double deviceSpeed = 1.0;  ///< device seconds per wall second (1 for a real controller)
    int timeoutMs = 1000;      ///< the host's command timeout
};

struct RecorderPlan {
    bool limited = false;  ///< false: the request stands unchanged
    int decimation = 1;    ///< at least the requested one
    int channelReads = 1;  ///< how many of the requested channel reads fit
    int pullIntervalMs = 20;
    int maxRecordsPerPull = 20000;
    double recordRateHz = 0;      ///< per channel, device time
    double lineBytesPerS = 0;     ///< 0 = unlimited
    double plannedBytesPerS = 0;  ///< recorder traffic on the wire, wall time
    QString reason;               ///< one sentence for the operator: what was chosen and why

    double lineShare() const { return lineBytesPerS > 0 ? plannedBytesPerS / lineBytesPerS : 0; }
};

/// Share of the line the recorder may use, and of the timeout one pull round may take.
constexpr double kRecorderLineShare = 0.70;
constexpr double kPullRoundTimeoutShare = 0.25;
/// Bytes of one REC<n>:DATA? reply besides its records: "#6nnnnnn", 16-byte header, LF.
constexpr int kPullReplyOverheadBytes = 8 + 16 + 1;
constexpr int kRecordWireBytes = 24;
constexpr int kSerialPullIntervalMs = 100;
/// Below this record rate per channel, channels are dropped rather than thinned further.
constexpr double kMinRecordRateHz = 10.0;

RecorderPlan planRecorder(const LinkCapacity& link, const RecorderRequest& request);

}  // namespace piezo::link
