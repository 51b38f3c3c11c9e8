#include "firmware/recorder.h"

#include <algorithm>
#include <cstring>

namespace piezo::firmware {

namespace {

template <typename T>
void put(std::string& out, T v) {
    // The wire format is little-endian; so are the x86 and ARM hosts this runs on, and
    // the static_assert below keeps a big-endian build from silently misbehaving.
    static_assert(sizeof(T) <= 8);
    char bytes[sizeof(T)];
    std::memcpy(bytes, &v, sizeof(T));
    out.append(bytes, sizeof(T));
}

}  // namespace

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "recorder wire format assumes little-endian");

Recorder::Recorder(std::size_t capacity) : capacity_(std::max<std::size_t>(capacity, 16)) {}

void Recorder::append(const Record& r) {
    if (ring_.empty()) ring_.resize(capacity_);
    ring_[end_ % capacity_] = r;
    ++end_;
}

void Recorder::clear() { end_ = 0; }

std::string Recorder::read(std::uint64_t& from, std::size_t maxRecords) const {
    const std::uint64_t oldest = end_ > capacity_ ? end_ - capacity_ : 0;
    std::uint64_t lost = 0;
    if (from < oldest) {
        lost = oldest - from;
        from = oldest;
    }
    if (from > end_) from = end_;
    const std::uint64_t count = std::min<std::uint64_t>(end_ - from, maxRecords);
    std::string out;
    out.reserve(kBlockHeaderBytes + count * kRecordBytes);
    put<std::uint64_t>(out, from);
    put<std::uint32_t>(out, static_cast<std::uint32_t>(count));
    put<std::uint32_t>(out, static_cast<std::uint32_t>(std::min<std::uint64_t>(lost, 0xffffffffu)));
    for (std::uint64_t i = from; i < from + count; ++i) {
        const Record& r = ring_[i % capacity_];
        put(out, r.tick);
        put(out, r.volts);
        put(out, r.dacCode);
        put(out, r.counts);
        put(out, r.setpointCounts);
        put(out, r.mode);
        put<std::uint8_t>(out, 0);
    }
    from += count;
    return out;
}

}  // namespace piezo::firmware
