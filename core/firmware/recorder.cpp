#include "firmware/recorder.h"

#include <algorithm>

namespace piezo::firmware {

Recorder::Recorder(std::size_t capacity) : capacity_(std::max<std::size_t>(capacity, 16)) {}

void Recorder::append(const Record& r) {
    if (ring_.empty())
        ring_.resize(capacity_);
    ring_[end_ % capacity_] = r;
    ++end_;
}

void Recorder::clear() {
    end_ = 0;
}

std::string Recorder::read(std::uint64_t& from, std::size_t maxRecords) const {
    const std::uint64_t oldest = end_ > capacity_ ? end_ - capacity_ : 0;
    std::uint64_t lost = 0;
    if (from < oldest) {
        lost = oldest - from;
        from = oldest;
    }
    if (from > end_)
        from = end_;
    const std::uint64_t count = std::min<std::uint64_t>(end_ - from, maxRecords);
    std::string out;
    out.reserve(kBlockHeaderBytes + count * kRecordBytes);
    protocol::appendBlockHeader(
        out, {from, static_cast<std::uint32_t>(count),
              static_cast<std::uint32_t>(std::min<std::uint64_t>(lost, 0xffffffffu))});
    for (std::uint64_t i = from; i < from + count; ++i)
        protocol::appendRecord(out, ring_[i % capacity_]);
    from += count;
    return out;
}

}  // namespace piezo::firmware
