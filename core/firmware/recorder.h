#pragma once
// The firmware's data recorder: a ring of records per channel, written every
// `decimation` servo ticks, read by each connection from where it last stopped.
// Records that the ring overwrote before a connection read them are counted and
// reported in the block header, never silently dropped.
#include <cstdint>
#include <string>
#include <vector>

namespace piezo::firmware {

/// One record, 24 bytes little-endian on the wire (see docs/protocol.md).
struct Record {
    std::uint64_t tick = 0;       ///< device servo tick
    float volts = 0;              ///< DAC output voltage
    std::uint16_t dacCode = 0;
    std::int32_t counts = 0;      ///< sensor reading
    float setpointCounts = 0;     ///< closed-loop setpoint (0 in open loop)
    std::uint8_t mode = 0;        ///< 0 open loop, 1 closed loop
};
inline constexpr std::size_t kRecordBytes = 24;
inline constexpr std::size_t kBlockHeaderBytes = 16;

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
