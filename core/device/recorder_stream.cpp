#include "device/recorder_stream.h"

#include "protocol/contract.h"

namespace piezo::device {

bool decodeRecorderBlock(const QByteArray& block, double servoRateHz, double offsetCounts, double nmPerCount,
                         std::vector<Record>& out, std::uint64_t* firstSequence, std::uint32_t* lost) {
    protocol::BlockHeader h;
    if (!protocol::decodeBlockHeader(block.constData(), static_cast<std::size_t>(block.size()), &h))
        return false;
    if (firstSequence)
        *firstSequence = h.firstSequence;
    if (lost)
        *lost = h.lost;
    out.reserve(out.size() + h.count);
    const char* p = block.constData() + protocol::kBlockHeaderBytes;
    for (std::uint32_t i = 0; i < h.count; ++i, p += protocol::kRecordBytes) {
        const protocol::WireRecord w = protocol::decodeRecord(p);
        Record rec;
        rec.tick = w.tick;
        rec.t = static_cast<double>(w.tick) / servoRateHz;
        rec.volts = w.volts;
        rec.dacCode = w.dacCode;
        rec.counts = w.counts;
        rec.setpointCounts = w.setpointCounts;
        rec.mode = w.mode;
        rec.positionNm = (rec.counts - offsetCounts) * nmPerCount;
        out.push_back(rec);
    }
    return true;
}

RecorderStream::RecorderStream(DeviceClient& client, QList<int> channels, int decimation, QObject* parent)
    : QObject(parent), device_(client), channels_(std::move(channels)), decimation_(decimation) {
    timer_.setInterval(20);
    connect(&timer_, &QTimer::timeout, this, &RecorderStream::pull);
}

RecorderStream::~RecorderStream() { stop(); }

quint64 RecorderStream::lost(int channel) const {
    const auto it = state_.find(channel);
    return it == state_.end() ? 0 : it->second.lost;
}

quint64 RecorderStream::received(int channel) const {
    const auto it = state_.find(channel);
    return it == state_.end() ? 0 : it->second.received;
}

void RecorderStream::fail(const QString& reason) {
    stop();
    Q_EMIT failed(reason);
}

void RecorderStream::start() {
    stop();
    state_.clear();
    for (int ch : channels_) state_[ch];
    const int gen = ++generation_;
    running_ = true;
    // Decimation 0: the recorder already runs at a rate someone else chose (an
    // experiment on another channel); only read.
    if (decimation_ > 0)
        device_.startRecorder(decimation_, [this, gen](const Reply& r) {
            if (gen != generation_) return;
            if (!r.ok) fail(tr("cannot start the recorder: %1").arg(r.error));
        });
    device_.servoRate([this, gen](std::optional<double> rate, const QString& error) {
        if (gen != generation_ || !running_) return;
        if (!rate) return fail(tr("cannot read the servo rate: %1").arg(error));
        rateHz_ = *rate;
    });
    // Calibrations, then the first pull: replies arrive in order, so the last callback
    // runs after every earlier one.
    for (int i = 0; i < channels_.size(); ++i) {
        const int ch = channels_[i];
        const bool last = i + 1 == channels_.size();
        device_.calibration(ch, [this, gen, ch, last](std::optional<Calibration> cal, const QString& error) {
            if (gen != generation_ || !running_) return;
            if (!cal) return fail(tr("cannot read channel %1's calibration: %2").arg(ch).arg(error));
            state_[ch].offsetCounts = cal->offsetCounts;
            state_[ch].nmPerCount = cal->nmPerCount;
            if (last) {
                timer_.start();
                Q_EMIT started();
            }
        });
    }
}

void RecorderStream::stop() {
    running_ = false;
    timer_.stop();
    ++generation_;
}

void RecorderStream::pull() {
    const int gen = generation_;
    for (int ch : channels_) {
        ChannelState& st = state_[ch];
        if (st.inFlight) continue;
        st.inFlight = true;
        device_.recorderData(ch, [this, gen, ch](const Reply& r) {
            if (gen != generation_) return;
            ChannelState& st = state_[ch];
            st.inFlight = false;
            if (!r.ok) return fail(tr("recorder read of channel %1 failed: %2").arg(ch).arg(r.error));
            std::vector<Record> batch;
            std::uint32_t lostNow = 0;
            if (!decodeRecorderBlock(r.block, rateHz_, st.offsetCounts, st.nmPerCount, batch, nullptr, &lostNow))
                return fail(tr("malformed recorder block from channel %1").arg(ch));
            if (lostNow) {
                st.lost += lostNow;
                Q_EMIT gap(ch, lostNow);
            }
            st.received += batch.size();
            if (!batch.empty()) Q_EMIT records(ch, batch);
        });
    }
}

}  // namespace piezo::device
