#include "device/recorder_stream.h"

#include <cstring>

namespace piezo::device {

namespace {
// The running streams of one client share its link's budget and the device's one
// recorder decimation (the last plan chosen, which fits every stream's channels).
struct LinkShare {
    int channels = 0;
    int decimation = 0;
};
std::map<const DeviceClient*, LinkShare>& linkShares() {
    static std::map<const DeviceClient*, LinkShare> m;
    return m;
}

constexpr int kHeaderBytes = 16;
constexpr int kRecordBytes = 24;

template <typename T>
T read(const char* p) {
    T v;
    std::memcpy(&v, p, sizeof(T));  // little-endian on the wire and on the hosts we build for
    return v;
}
}  // namespace

bool decodeRecorderBlock(const QByteArray& block, double servoRateHz, double offsetCounts, double nmPerCount,
                         std::vector<Record>& out, std::uint64_t* firstSequence, std::uint32_t* lost) {
    if (block.size() < kHeaderBytes) return false;
    const char* p = block.constData();
    const auto first = read<std::uint64_t>(p);
    const auto count = read<std::uint32_t>(p + 8);
    const auto lostNow = read<std::uint32_t>(p + 12);
    if (block.size() != kHeaderBytes + static_cast<qsizetype>(count) * kRecordBytes) return false;
    if (firstSequence) *firstSequence = first;
    if (lost) *lost = lostNow;
    out.reserve(out.size() + count);
    for (std::uint32_t i = 0; i < count; ++i) {
        const char* r = p + kHeaderBytes + static_cast<qsizetype>(i) * kRecordBytes;
        Record rec;
        rec.tick = read<std::uint64_t>(r);
        rec.t = static_cast<double>(rec.tick) / servoRateHz;
        rec.volts = read<float>(r + 8);
        rec.dacCode = read<std::uint16_t>(r + 12);
        rec.counts = read<std::int32_t>(r + 14);
        rec.setpointCounts = read<float>(r + 18);
        rec.mode = read<std::uint8_t>(r + 22);
        rec.positionNm = (rec.counts - offsetCounts) * nmPerCount;
        out.push_back(rec);
    }
    return true;
}

RecorderStream::RecorderStream(DeviceClient& client, QList<int> channels, int decimation, QObject* parent)
    : QObject(parent), device_(client), channels_(std::move(channels)), decimation_(decimation),
      client_(client), requestedDecimation_(decimation) {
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
    linkShares()[&client_].channels += static_cast<int>(channels_.size());
    registered_ = true;
    // The servo rate first: the link budget needs it to choose the decimation.
    device_.servoRate([this, gen](std::optional<double> rate, const QString& error) {
        if (gen != generation_ || !running_) return;
        if (!rate) return fail(tr("cannot read the servo rate: %1").arg(error));
        rateHz_ = *rate;
        choosePlan();
        device_.startRecorder(decimation_, [this, gen](const Reply& r) {
            if (gen != generation_) return;
            if (!r.ok) fail(tr("cannot start the recorder: %1").arg(r.error));
        });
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

void RecorderStream::choosePlan() {
    link::RecorderRequest rq;
    rq.channelReads = plannedReads_ = std::max(1, linkShares()[&client_].channels);
    rq.decimation = requestedDecimation_;
    rq.servoRateHz = rateHz_;
    rq.deviceSpeed = deviceSpeed_;
    rq.timeoutMs = DeviceClient::kDefaultTimeoutMs;
    plan_ = link::planRecorder(link::linkCapacity(client_.address()), rq);
    decimation_ = plan_.decimation;
    if (plan_.limited) {
        timer_.setInterval(plan_.pullIntervalMs);
        // Channels beyond what the line carries are not pulled (the plan says so).
        const int others = rq.channelReads - static_cast<int>(channels_.size());
        const int mine = std::max(1, plan_.channelReads - std::max(0, others));
        if (mine < channels_.size()) {
            linkShares()[&client_].channels -= static_cast<int>(channels_.size()) - mine;
            channels_ = channels_.mid(0, mine);
        }
    }
    linkShares()[&client_].decimation = decimation_;
    Q_EMIT planChosen(plan_.reason);
}

void RecorderStream::stop() {
    if (registered_) {
        registered_ = false;
        if ((linkShares()[&client_].channels -= static_cast<int>(channels_.size())) <= 0)
            linkShares().erase(&client_);
    }
    running_ = false;
    timer_.stop();
    ++generation_;
}

void RecorderStream::pull() {
    const int gen = generation_;
    // Another stream on the same link started or stopped, or set the device's decimation:
    // this stream's plan (pull cap, record rate) follows the share.
    const LinkShare share = linkShares()[&client_];
    if (plan_.limited && share.decimation > 0 &&
        (share.channels != plannedReads_ || share.decimation != decimation_)) {
        link::RecorderRequest rq;
        rq.channelReads = plannedReads_ = std::max(1, share.channels);
        rq.decimation = share.decimation;
        rq.servoRateHz = rateHz_;
        rq.deviceSpeed = deviceSpeed_;
        rq.timeoutMs = DeviceClient::kDefaultTimeoutMs;
        plan_ = link::planRecorder(link::linkCapacity(client_.address()), rq);
        decimation_ = plan_.decimation;
        Q_EMIT planChosen(plan_.reason);
    }
    for (int ch : channels_) {
        ChannelState& st = state_[ch];
        if (st.inFlight) continue;
        st.inFlight = true;
        device_.recorderData(ch, plan_.maxRecordsPerPull, [this, gen, ch](const Reply& r) {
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
