#include "data/sample_buffer.h"

#include <algorithm>

namespace piezo::data {

SampleBuffer::SampleBuffer(std::size_t capacity) : capacity_(std::max<std::size_t>(capacity, 1)) {
    ring_.reserve(std::min<std::size_t>(capacity_, 4096));
}

void SampleBuffer::append(const Sample& s) {
    std::lock_guard lock(mutex_);
    if (ring_.size() < capacity_)
        ring_.push_back(s);
    else
        ring_[end_ % capacity_] = s;
    ++end_;
}

void SampleBuffer::clear() {
    std::lock_guard lock(mutex_);
    ring_.clear();
    end_ = 0;
}

std::uint64_t SampleBuffer::end() const {
    std::lock_guard lock(mutex_);
    return end_;
}

std::size_t SampleBuffer::size() const {
    std::lock_guard lock(mutex_);
    return ring_.size();
}

std::uint64_t SampleBuffer::copySince(std::uint64_t from, std::vector<Sample>& out,
                                      std::uint64_t* lost) const {
    std::lock_guard lock(mutex_);
    const std::uint64_t oldest = end_ - ring_.size();
    if (lost)
        *lost = from < oldest ? oldest - from : 0;
    from = std::clamp(from, oldest, end_);
    out.reserve(out.size() + static_cast<std::size_t>(end_ - from));
    for (std::uint64_t i = from; i < end_; ++i)
        out.push_back(ring_[i % capacity_]);
    return end_;
}

}  // namespace piezo::data
