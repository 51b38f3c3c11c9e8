#pragma once
// Client side of the stream: splits device output into responses, each either an
// ASCII line or an IEEE 488.2 definite-length binary block (#<n><len><bytes>) followed
// by LF. Blocks may contain LF bytes, so a line splitter alone cannot read them.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace piezo::protocol {

/// Wraps bytes as a definite-length block: "#" + digits-of-length + length + bytes.
std::string makeDefiniteBlock(std::string_view payload);

class ResponseAssembler {
public:
    struct Response {
        std::string data;    ///< the line without LF, or the block's payload
        bool block = false;  ///< data is a binary block payload
        bool malformed = false;
    };

    explicit ResponseAssembler(std::size_t maxResponse = 64u << 20) : max_(maxResponse) {}
    void feed(std::string_view bytes, std::vector<Response>& out);
    void clear();

private:
    enum class State { Start, Line, BlockDigitCount, BlockLength, BlockPayload, BlockEnd };
    std::size_t max_;
    State state_ = State::Start;
    std::string buffer_;
    std::size_t lengthDigits_ = 0;
    std::size_t payloadLength_ = 0;
};

}  // namespace piezo::protocol
