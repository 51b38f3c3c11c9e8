// The command engine: parses a program line, matches each command against the table,
// enforces authentication, control lock and channel range, and queues errors.

#include "firmware/dac.h"
#include "firmware/firmware.h"
#include "firmware/firmware_format.h"
#include "protocol/line_assembler.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace piezo::firmware {

using protocol::ScpiError;

namespace {

bool patternNodeMatches(const protocol::ScpiNode& node, const std::string& pattern,
                        bool& carriesChannel) {
    carriesChannel = !pattern.empty() && pattern.back() == '#';
    const std::string_view name =
        carriesChannel ? std::string_view(pattern).substr(0, pattern.size() - 1) : pattern;
    if (!protocol::matchesMnemonic(node.mnemonic, name))
        return false;
    return carriesChannel || node.suffix == 0 || node.suffix == 1;
}

}  // namespace

void Firmware::reportInputOverrun(int session) {
    std::lock_guard lock(mutex_);
    auto it = sessions_.find(session);
    if (it != sessions_.end())
        pushError(it->second, ScpiError::InputBufferOverrun,
                  "line longer than the " +
                      std::to_string(protocol::LineAssembler::kDefaultMaxLine) + "-byte limit");
}

std::string Firmware::execute(int session, std::string_view line) {
    std::unique_lock lock(mutex_);
    lineLock_ = &lock;
    struct Forget {
        std::unique_lock<std::mutex>*& held;
        ~Forget() { held = nullptr; }
    } forget{lineLock_};
    auto it = sessions_.find(session);
    if (it == sessions_.end())
        return {};
    Session& s = it->second;
    // Only a connection that may move the outputs feeds (and re-arms) the watchdog:
    // an observer's polling must not keep a dead controller's outputs alive.
    if (mayControl(session) && s.authenticated) {
        lastCommand_ = std::chrono::steady_clock::now();
        watchdogTripped_ = false;
    }
    std::string out;
    bool anyQuery = false;
    for (const protocol::ScpiUnit& unit : protocol::parseScpiLine(line)) {
        std::string response;
        runUnit(s, unit, response);
        // A query always yields a response field, empty when it failed, so the host
        // can match answers to queries by position even after an error.
        if (unit.command.query) {
            if (anyQuery)
                out.push_back(';');
            out += response;
            anyQuery = true;
        }
    }
    if (anyQuery)
        out.push_back('\n');
    return out;
}

void Firmware::runUnit(Session& s, const protocol::ScpiUnit& unit, std::string& response) {
    if (unit.error)
        pushError(s, unit.error->code, unit.error->detail);
    else
        dispatch(s, unit.command, response);
}

void Firmware::pushError(Session& s, ScpiError code, std::string detail) {
    if (s.errors.size() >= kErrorQueueSize) {
        s.errors.back() = {ScpiError::QueueOverflow, {}};
        return;
    }
    s.errors.push_back({code, std::move(detail)});
}

void Firmware::dispatch(Session& s, const protocol::ScpiCommand& cmd, std::string& response) {
    std::string header;
    for (const auto& n : cmd.path)
        header += (header.empty() ? "" : ":") + n.mnemonic;
    if (cmd.common)
        header = "*" + header;
    for (const Entry& e : table_) {
        if (e.pattern.size() != cmd.path.size())
            continue;
        if (cmd.common != (e.pattern.front().front() == '*'))
            continue;
        int channel = 0;
        bool match = true;
        for (std::size_t i = 0; i < cmd.path.size() && match; ++i) {
            bool carriesChannel = false;
            std::string pattern = e.pattern[i];
            if (cmd.common)
                pattern.erase(0, 1);
            match = patternNodeMatches(cmd.path[i], pattern, carriesChannel);
            if (match && carriesChannel)
                channel = cmd.path[i].suffix ? cmd.path[i].suffix : 1;
        }
        if (!match)
            continue;
        if (!s.authenticated && header != "*IDN" && header != "SYST:AUTH" &&
            header != "SYSTEM:AUTH") {
            pushError(s, ScpiError::CommandProtected, "authenticate first with SYST:AUTH <token>");
            return;
        }
        const Handler& h = cmd.query ? e.query : e.set;
        if (!h) {
            pushError(s, ScpiError::UndefinedHeader,
                      header + (cmd.query ? " has no query form" : " is query only"));
            return;
        }
        if (channel > config_.channels) {
            pushError(s, ScpiError::HeaderSuffixOutOfRange,
                      "channel " + std::to_string(channel) + " (1.." +
                          std::to_string(config_.channels) + ")");
            return;
        }
        if (cmd.query && !cmd.params.empty() && !e.queryTakesParams) {
            pushError(s, ScpiError::ParameterNotAllowed, header + "?");
            return;
        }
        if (!cmd.query && e.protectedSet && !recalling_ && !mayControl(sessionId(s))) {
            pushError(s, ScpiError::CommandProtected,
                      "another connection holds control (SYST:LOCK)");
            return;
        }
        Context c{s, cmd, channel > 0 ? channel - 1 : 0, response};
        h(*this, c);
        return;
    }
    pushError(s, ScpiError::UndefinedHeader, header + (cmd.query ? "?" : ""));
}

bool Firmware::requireParams(Context& c, std::size_t n) {
    if (c.cmd.params.size() < n) {
        pushError(c.session, ScpiError::MissingParameter);
        return false;
    }
    if (c.cmd.params.size() > n) {
        pushError(c.session, ScpiError::ParameterNotAllowed,
                  "expected " + std::to_string(n) + " parameter(s)");
        return false;
    }
    return true;
}

bool Firmware::paramsBetween(Context& c, std::size_t min, std::size_t max,
                             const std::string& expected) {
    const std::size_t n = c.cmd.params.size();
    if (n >= min && n <= max)
        return true;
    pushError(c.session, n < min ? ScpiError::MissingParameter : ScpiError::ParameterNotAllowed,
              expected);
    return false;
}

template <typename T>
bool Firmware::parsedParam(Context& c, std::size_t index, const std::optional<T>& parsed,
                           ScpiError refusal, const char* why, T& value) {
    if (!parsed) {
        pushError(c.session, refusal, "'" + c.cmd.params[index] + why);
        return false;
    }
    value = *parsed;
    return true;
}

bool Firmware::boolParam(Context& c, std::size_t index, bool& value) {
    return parsedParam(c, index, protocol::parseScpiBool(c.cmd.params.at(index)),
                       ScpiError::IllegalParameterValue, "': expected ON or OFF", value);
}

bool Firmware::numberParam(Context& c, std::size_t index, double& value) {
    return parsedParam(c, index, protocol::parseScpiNumber(c.cmd.params.at(index)),
                       ScpiError::DataTypeError, "' is not a number", value);
}

bool Firmware::accepted(Context& c, double v, const Accepts& accepts, const std::string& refusal) {
    const bool aboveLo = accepts.loOpen ? v > accepts.lo : v >= accepts.lo;
    const bool inRange = aboveLo && v <= accepts.hi;
    if (inRange && (!accepts.whole || v == std::floor(v)))
        return true;
    std::string text = refusal;
    const auto at = text.find("{}");
    if (at != std::string::npos && inRange) {
        // Only its wholeness is wrong: "DAC code 1.5 is not a whole number (0..65535)", not
        // "outside" a range it lies in.
        const auto outside = text.find(" outside ", at);
        const std::string range =
            outside == std::string::npos ? "" : " (" + text.substr(outside + 9) + ")";
        text = text.substr(0, at) + c.cmd.params.at(0) + " is not a whole number" + range;
    } else if (at != std::string::npos) {
        text.replace(at, 2, c.cmd.params.at(0));
    }
    pushError(c.session, ScpiError::DataOutOfRange, text);
    return false;
}

bool Firmware::numberSetting(Context& c, const Accepts& accepts, const std::string& refusal,
                             double& value) {
    return requireParams(c, 1) && numberParam(c, 0, value) && accepted(c, value, accepts, refusal);
}

bool Firmware::boolSetting(Context& c, bool& value) {
    return requireParams(c, 1) && boolParam(c, 0, value);
}

Firmware::Entry Firmware::channelNumberEntry(std::vector<std::string> pattern, ChannelNumber number,
                                             int decimals, Accepts accepts, std::string refusal) {
    return {std::move(pattern),
            [number, decimals](Firmware& fw, Context& c) {
                c.response = formatNumber(number(fw.channels_[c.channel]), decimals);
            },
            [number, accepts, refusal](Firmware& fw, Context& c) {
                double v = 0;
                if (fw.numberSetting(c, accepts, refusal, v))
                    number(fw.channels_[c.channel]) = v;
            }};
}

Firmware::Entry Firmware::channelSwitchEntry(std::vector<std::string> pattern, bool Channel::*state,
                                             ChannelSwitch change) {
    return {std::move(pattern),
            [state](Firmware& fw, Context& c) {
                c.response = fw.channels_[c.channel].*state ? "1" : "0";
            },
            [state, change](Firmware& fw, Context& c) {
                bool on = false;
                if (!fw.boolSetting(c, on))
                    return;
                Channel& ch = fw.channels_[c.channel];
                if (on != ch.*state)
                    change(fw, c, ch, on);
            }};
}

Firmware::Handler Firmware::nmQuery(double Channel::*counts) {
    return [counts](Firmware& fw, Context& c) {
        const Channel& ch = fw.channels_[c.channel];
        c.response = formatNumber(fw.nmFromCounts(ch, ch.*counts), 3);
    };
}

int Firmware::sessionId(const Session& s) const {
    for (const auto& [id, session] : sessions_)
        if (&session == &s)
            return id;
    return 0;
}

bool Firmware::requireOpenLoop(Context& c) {
    finishSequenceIfOver(channels_[c.channel]);
    if (channels_[c.channel].sequenceState == Channel::SeqState::Running) {
        pushError(
            c.session, ScpiError::SettingsConflict,
            "channel " + std::to_string(c.channel + 1) + " is running a sequence (SEQ:ABOR first)");
        return false;
    }
    if (!channels_[c.channel].closedLoop)
        return true;
    pushError(
        c.session, ScpiError::SettingsConflict,
        "channel " + std::to_string(c.channel + 1) + " is in closed loop (SERV:STAT OFF first)");
    return false;
}

}  // namespace piezo::firmware
