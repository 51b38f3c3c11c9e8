#include "protocol/response_assembler.h"

namespace piezo::protocol {

std::string makeDefiniteBlock(std::string_view payload) {
    const std::string len = std::to_string(payload.size());
    std::string s;
    s.reserve(2 + len.size() + payload.size());
    s.push_back('#');
    s.push_back(static_cast<char>('0' + len.size()));
    s += len;
    s.append(payload.data(), payload.size());
    return s;
}

void ResponseAssembler::clear() {
    state_ = State::Start;
    buffer_.clear();
}

void ResponseAssembler::feed(std::string_view bytes, std::vector<Response>& out) {
    std::size_t i = 0;
    while (i < bytes.size()) {
        const char c = bytes[i];
        switch (state_) {
            case State::Start:
                buffer_.clear();
                state_ = (c == '#') ? State::BlockDigitCount : State::Line;
                if (state_ == State::Line)
                    continue;  // reprocess c as line content
                ++i;
                break;
            case State::Line:
                ++i;
                if (c == '\n') {
                    if (!buffer_.empty() && buffer_.back() == '\r')
                        buffer_.pop_back();
                    out.push_back({std::move(buffer_), false, false});
                    buffer_.clear();
                    state_ = State::Start;
                } else if (buffer_.size() < max_) {
                    buffer_.push_back(c);
                }
                break;
            case State::BlockDigitCount:
                ++i;
                if (c >= '1' && c <= '9') {
                    lengthDigits_ = static_cast<std::size_t>(c - '0');
                    payloadLength_ = 0;
                    state_ = State::BlockLength;
                } else {
                    // Not a definite block ("#0" indefinite blocks are not used): a line.
                    buffer_ = "#";
                    buffer_.push_back(c);
                    state_ = (c == '\n') ? State::Start : State::Line;
                    if (c == '\n')
                        out.push_back({"#", false, true});
                }
                break;
            case State::BlockLength:
                ++i;
                if (c < '0' || c > '9') {
                    out.push_back({{}, true, true});
                    state_ = (c == '\n') ? State::Start : State::Line;
                    buffer_.clear();
                    break;
                }
                payloadLength_ = payloadLength_ * 10 + static_cast<std::size_t>(c - '0');
                if (--lengthDigits_ == 0) {
                    if (payloadLength_ > max_) {
                        out.push_back({{}, true, true});
                        state_ = State::Line;  // skip to the end of the line
                        buffer_.clear();
                    } else {
                        buffer_.reserve(payloadLength_);
                        state_ = payloadLength_ ? State::BlockPayload : State::BlockEnd;
                    }
                }
                break;
            case State::BlockPayload: {
                const std::size_t take =
                    std::min(payloadLength_ - buffer_.size(), bytes.size() - i);
                buffer_.append(bytes.data() + i, take);
                i += take;
                if (buffer_.size() == payloadLength_)
                    state_ = State::BlockEnd;
                break;
            }
            case State::BlockEnd:
                ++i;
                if (c == '\r')
                    break;
                out.push_back({std::move(buffer_), true, c != '\n'});
                buffer_.clear();
                state_ = (c == '\n') ? State::Start : State::Line;
                break;
        }
    }
}

}  // namespace piezo::protocol
