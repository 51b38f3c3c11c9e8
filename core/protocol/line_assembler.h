#pragma once
// Splits a byte stream into LF-terminated command lines (CR LF accepted), with a hard
// cap on line length so a peer that never sends LF cannot grow memory without bound.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace piezo::protocol {

class LineAssembler {
public:
    /// The controller's line: room for the longest settings line it answers (*LRN? of twelve
    /// channels, each with a 64-operator PI model and a 256-impulse reference path, 139 kB;
    /// test_saved_settings sends one back), so that what it says can be said to it.
    static constexpr std::size_t kDefaultMaxLine = 256 * 1024;

    struct Line {
        std::string text;
        bool overrun = false;  ///< the line exceeded the cap; text holds only its start
    };

    explicit LineAssembler(std::size_t maxLine = kDefaultMaxLine) : maxLine_(maxLine) {}

    /// Feeds bytes; appends every completed line to `out`.
    void feed(std::string_view bytes, std::vector<Line>& out);
    void clear();
    std::size_t pending() const { return current_.size(); }

private:
    std::size_t maxLine_;
    std::string current_;
    bool overrun_ = false;
};

}  // namespace piezo::protocol
