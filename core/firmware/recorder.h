#pragma once
// The firmware's data recorder: a ring of records per channel, written every
// `decimation` servo ticks, read by each connection from where it last stopped.
// Records that the ring overwrote before a connection read them are counted and
// reported in the block header, never silently dropped.
#include "protocol/contract.h"

#include <cstdint>
#include <string>
#include <vector>

namespace piezo::firmware {

/// One record as the wire carries it (protocol/contract.h, docs/protocol.md).
using Record = protocol::WireRecord;
using protocol::kBlockHeaderBytes;
using protocol::kRecordBytes;

class Recorder {
public:
    /// The ring is allocated on the first append, so idle channels cost nothing.
    explicit Recorder(std::size_t capacity = 1u << 17);
    void append(const Record& r);
    void clear();
    std::uint64_t end() const { return end_; }
    std::size_t capacity() const { return capacity_; }

    /// Serializes records from sequence `from` (at most maxRecords) into a block payload:
    /// header {u64 first sequence, u32 count, u32 lost} + records. Advances `from`.
    std::string read(std::uint64_t& from, std::size_t maxRecords) const;

private:
    std::size_t capacity_;
    std::vector<Record> ring_;
    std::uint64_t end_ = 0;
};

}  // namespace piezo::firmware
