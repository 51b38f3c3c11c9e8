#include "protocol/line_assembler.h"

namespace piezo::protocol {

void LineAssembler::feed(std::string_view bytes, std::vector<Line>& out) {
    for (char c : bytes) {
        if (c == '\n') {
            if (!current_.empty() && current_.back() == '\r')
                current_.pop_back();
            out.push_back({std::move(current_), overrun_});
            current_.clear();
            overrun_ = false;
        } else if (current_.size() < maxLine_) {
            current_.push_back(c);
        } else {
            overrun_ = true;  // drop the rest of this line, keep reading until LF
        }
    }
}

void LineAssembler::clear() {
    current_.clear();
    overrun_ = false;
}

}  // namespace piezo::protocol
