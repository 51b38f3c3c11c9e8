#pragma once
// Thread-safe, bounded store of one channel's live samples. Producers (the device
// poller or recorder) append; consumers (plots, experiments, the store) copy what is
// new since their last look, by sequence number, so a slow consumer never stalls a
// producer and never misses a sample without knowing (dropped() counts what the ring
// overwrote before it was read).
#include <cstdint>
#include <mutex>
#include <vector>

namespace piezo::data {

struct Sample {
    double t = 0;           ///< device time, seconds
    double volts = 0;       ///< commanded output voltage
    double positionNm = 0;  ///< measured displacement
    /// Trace segment: a restart of the controller or a gap in the record starts a new
    /// one, and plots never draw a line across segments.
    std::uint32_t segment = 0;
    double counts = 0;  ///< the raw sensor reading the displacement was computed from
};

class SampleBuffer {
public:
    explicit SampleBuffer(std::size_t capacity = 1u << 20);

    void append(const Sample& s);
    void clear();

    /// Sequence number of the next sample to be appended (= total appended).
    std::uint64_t end() const;
    /// Copies samples with sequence >= from into out (appending); returns the new end.
    /// When `from` was already overwritten, copying starts at the oldest kept sample
    /// and *lost (if given) receives how many were skipped.
    std::uint64_t copySince(std::uint64_t from, std::vector<Sample>& out,
                            std::uint64_t* lost = nullptr) const;
    std::size_t size() const;
    std::size_t capacity() const { return capacity_; }

private:
    mutable std::mutex mutex_;
    std::vector<Sample> ring_;
    std::size_t capacity_;
    std::uint64_t end_ = 0;
};

}  // namespace piezo::data
