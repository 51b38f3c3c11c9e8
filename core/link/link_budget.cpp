#include "link/link_budget.h"

#include "link/device_address.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace piezo::link {

namespace {
QString tr(const char* text) {  // in the context lupdate gives this namespace's tr()
    return QCoreApplication::translate("piezo::link", text);
}
constexpr int kMaxDecimation = 100000;  // RECord:DECimation's range
constexpr int kFirmwareMaxRecordsPerRead = 20000;
}  // namespace

LinkCapacity linkCapacity(const DeviceAddress& address) {
    LinkCapacity c;
    if (address.kind != DeviceAddress::Kind::Serial || address.baud <= 0)
        return c;
    c.bytesPerS = address.baud / 10.0;
    c.description =
        tr("serial %1 baud 8N1 (%2 bytes/s)").arg(address.baud).arg(c.bytesPerS, 0, 'f', 0);
    return c;
}

RecorderPlan planRecorder(const LinkCapacity& link, const RecorderRequest& rq) {
    RecorderPlan p;
    const int wantedDecimation = std::clamp(rq.decimation, 1, kMaxDecimation);
    const int reads = std::max(1, rq.channelReads);
    const double speed = rq.deviceSpeed > 0 ? rq.deviceSpeed : 1.0;
    p.decimation = wantedDecimation;
    p.channelReads = reads;
    p.recordRateHz = rq.servoRateHz / wantedDecimation;
    if (link.bytesPerS <= 0) {
        p.reason = tr("%1 records/s per channel: the link is not rate-limited")
                       .arg(p.recordRateHz, 0, 'g', 4);
        return p;
    }
    p.limited = true;
    p.lineBytesPerS = link.bytesPerS;
    p.pullIntervalMs = kSerialPullIntervalMs;
    const double pullsPerS = 1000.0 / p.pullIntervalMs;
    const double budget = kRecorderLineShare * link.bytesPerS;
    const double overheadPerRead = kPullReplyOverheadBytes * pullsPerS;
    // Records per wall second one channel read may carry, for `n` channel reads.
    auto recordsPerS = [&](int n) { return (budget / n - overheadPerRead) / kRecordWireBytes; };
    auto decimationFor = [&](int n) {
        const double perS = recordsPerS(n);
        if (perS <= 0)
            return kMaxDecimation + 1;
        return std::max(wantedDecimation,
                        static_cast<int>(std::ceil(rq.servoRateHz * speed / perS - 1e-9)));
    };
    int n = reads;
    while (n > 1 && rq.servoRateHz / decimationFor(n) < kMinRecordRateHz)
        --n;
    p.channelReads = n;
    p.decimation = std::min(decimationFor(n), kMaxDecimation);
    p.recordRateHz = rq.servoRateHz / p.decimation;
    const double wireRecordsPerS = p.recordRateHz * speed;  // per channel read, wall time
    p.plannedBytesPerS = n * (wireRecordsPerS * kRecordWireBytes + overheadPerRead);
    // Every channel's reply of one pull round queues on the one line: together they must
    // arrive within kPullRoundTimeoutShare of the timeout.
    const double roundBytes = kPullRoundTimeoutShare * rq.timeoutMs / 1000.0 * link.bytesPerS;
    p.maxRecordsPerPull =
        std::clamp(static_cast<int>((roundBytes / n - kPullReplyOverheadBytes) / kRecordWireBytes),
                   1, kFirmwareMaxRecordsPerRead);

    const double wantedBytesPerS =
        reads * (rq.servoRateHz / wantedDecimation * speed * kRecordWireBytes + overheadPerRead);
    QString why;
    if (p.decimation == wantedDecimation && n == reads)
        why = tr("the requested %1 records/s per channel fit")
                  .arg(rq.servoRateHz / wantedDecimation, 0, 'g', 4);
    else
        why = tr("%1 channel(s) at %2 records/s would need %3 bytes/s, %4% of the line")
                  .arg(reads)
                  .arg(rq.servoRateHz / wantedDecimation, 0, 'g', 4)
                  .arg(wantedBytesPerS, 0, 'f', 0)
                  .arg(100.0 * wantedBytesPerS / link.bytesPerS, 0, 'f', 0);
    p.reason = tr("%1: %2 records/s per channel (one every %3 ticks) on %4 of %5 channel(s), "
                  "%6 bytes/s = %7% of the line (budget %8%), pulls of at most %9 records "
                  "every %10 ms; %11")
                   .arg(link.description.isEmpty() ? tr("rate-limited link") : link.description)
                   .arg(p.recordRateHz, 0, 'g', 4)
                   .arg(p.decimation)
                   .arg(n)
                   .arg(reads)
                   .arg(p.plannedBytesPerS, 0, 'f', 0)
                   .arg(100.0 * p.lineShare(), 0, 'f', 0)
                   .arg(100.0 * kRecorderLineShare, 0, 'f', 0)
                   .arg(p.maxRecordsPerPull)
                   .arg(p.pullIntervalMs)
                   .arg(why);
    return p;
}

}  // namespace piezo::link
