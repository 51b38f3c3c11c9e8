#include "firmware/firmware.h"

#include "firmware/dac.h"

#include <cstdio>
#include <stdexcept>

namespace piezo::firmware {

using protocol::ScpiError;

namespace {

std::string formatNumber(double v, int decimals) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

bool patternNodeMatches(const protocol::ScpiNode& node, const std::string& pattern,
                        bool& carriesChannel) {
    carriesChannel = !pattern.empty() && pattern.back() == '#';
    const std::string_view name =
        carriesChannel ? std::string_view(pattern).substr(0, pattern.size() - 1) : pattern;
    if (!protocol::matchesMnemonic(node.mnemonic, name)) return false;
    return carriesChannel || node.suffix == 0 || node.suffix == 1;
}

}  // namespace

Firmware::Firmware(const FirmwareConfig& config) : config_(config) {
    if (config_.channels < 1 || config_.channels > 64)
        throw std::invalid_argument("channel count must be 1..64, got " +
                                    std::to_string(config_.channels));
    if (!(config_.servoRateHz >= 100.0 && config_.servoRateHz <= 10000.0))
        throw std::invalid_argument("servo rate must be 100..10000 Hz, got " +
                                    formatNumber(config_.servoRateHz, 1));
    std::string error;
    const plant::Profile profile =
        plant::makeProfile(config_.profile, config_.channels, config_.noiseRmsCounts, &error);
    if (profile.channels.empty()) throw std::invalid_argument(error);
    const double ts = 1.0 / config_.servoRateHz;
    channels_.reserve(profile.channels.size());
    for (std::size_t c = 0; c < profile.channels.size(); ++c) {
        Channel ch{plant::PiezoPlant(profile.channels[c], ts, config_.seed * 1000003ULL + c)};
        ch.counts = ch.plant.counts();
        channels_.push_back(std::move(ch));
    }
    buildCommandTable();
}

int Firmware::openSession() {
    std::lock_guard lock(mutex_);
    const int id = nextSession_++;
    sessions_[id];
    return id;
}

void Firmware::closeSession(int session) {
    std::lock_guard lock(mutex_);
    sessions_.erase(session);
}

std::string Firmware::identity() const {
    return "PiezoDesk,piezosim virtual PC/104 (" + config_.profile + ")," + config_.serialNumber +
           "," PIEZODESK_VERSION;
}

void Firmware::setSensorFault(bool failed) {
    std::lock_guard lock(mutex_);
    sensorFault_ = failed;
}

std::uint64_t Firmware::ticks() const {
    std::lock_guard lock(mutex_);
    return ticks_;
}

void Firmware::tick() { tick(1); }

void Firmware::tick(int count) {
    std::lock_guard lock(mutex_);
    for (int i = 0; i < count; ++i) {
        for (Channel& ch : channels_) ch.counts = sensorFault_ ? 0 : ch.plant.step(ch.dacCode);
        ++ticks_;
    }
}

void Firmware::reportInputOverrun(int session) {
    std::lock_guard lock(mutex_);
    auto it = sessions_.find(session);
    if (it != sessions_.end())
        pushError(it->second, ScpiError::InputBufferOverrun, "line longer than the 4096-byte limit");
}

std::string Firmware::execute(int session, std::string_view line) {
    std::lock_guard lock(mutex_);
    auto it = sessions_.find(session);
    if (it == sessions_.end()) return {};
    Session& s = it->second;
    std::string out;
    bool anyQuery = false;
    for (const protocol::ScpiUnit& unit : protocol::parseScpiLine(line)) {
        std::string response;
        if (unit.error) pushError(s, unit.error->code, unit.error->detail);
        else dispatch(s, unit.command, response);
        // A query always yields a response field, empty when it failed, so the host
        // can match answers to queries by position even after an error.
        if (unit.command.query) {
            if (anyQuery) out.push_back(';');
            out += response;
            anyQuery = true;
        }
    }
    if (anyQuery) out.push_back('\n');
    return out;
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
    for (const auto& n : cmd.path) header += (header.empty() ? "" : ":") + n.mnemonic;
    if (cmd.common) header = "*" + header;
    for (const Entry& e : table_) {
        if (e.pattern.size() != cmd.path.size()) continue;
        if (cmd.common != (e.pattern.front().front() == '*')) continue;
        int channel = 0;
        bool match = true;
        for (std::size_t i = 0; i < cmd.path.size() && match; ++i) {
            bool carriesChannel = false;
            std::string pattern = e.pattern[i];
            if (cmd.common) pattern.erase(0, 1);
            match = patternNodeMatches(cmd.path[i], pattern, carriesChannel);
            if (match && carriesChannel) channel = cmd.path[i].suffix ? cmd.path[i].suffix : 1;
        }
        if (!match) continue;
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
        if (cmd.query && !cmd.params.empty()) {
            pushError(s, ScpiError::ParameterNotAllowed, header + "?");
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

bool Firmware::numberParam(Context& c, std::size_t index, double& value) {
    auto v = protocol::parseScpiNumber(c.cmd.params.at(index));
    if (!v) {
        pushError(c.session, ScpiError::DataTypeError, "'" + c.cmd.params[index] + "' is not a number");
        return false;
    }
    value = *v;
    return true;
}

void Firmware::setDacCode(int channel, std::int32_t code) { channels_[channel].dacCode = code; }

double Firmware::positionNm(int channel) const {
    const Channel& ch = channels_[channel];
    return (ch.counts - ch.plant.params().offsetCounts) * ch.plant.params().nmPerCount;
}

void Firmware::buildCommandTable() {
    auto q = [](auto f) -> Handler { return f; };
    const Handler popError = [](Firmware&, Context& c) {
        if (c.session.errors.empty()) {
            c.response = protocol::ScpiErrorEntry{}.render();
            return;
        }
        c.response = c.session.errors.front().render();
        c.session.errors.pop_front();
    };
    table_ = {
        {{"*IDN"}, q([](Firmware& fw, Context& c) { c.response = fw.identity(); }), {}},
        {{"*RST"}, {}, q([](Firmware& fw, Context& c) {
             if (!fw.requireParams(c, 0)) return;
             for (int ch = 0; ch < fw.config_.channels; ++ch) fw.setDacCode(ch, 0);
         })},
        {{"*CLS"}, {}, q([](Firmware& fw, Context& c) {
             if (fw.requireParams(c, 0)) c.session.errors.clear();
         })},
        {{"*OPC"}, q([](Firmware&, Context& c) { c.response = "1"; }), {}},
        {{"SYSTem", "ERRor"}, popError, {}},
        {{"SYSTem", "ERRor", "NEXT"}, popError, {}},
        {{"SYSTem", "ERRor", "COUNt"}, q([](Firmware&, Context& c) {
             c.response = std::to_string(c.session.errors.size());
         }), {}},
        {{"SYSTem", "TIME"}, q([](Firmware& fw, Context& c) {
             c.response = formatNumber(fw.ticks_ / fw.config_.servoRateHz, 6);
         }), {}},
        {{"SYSTem", "TICK"}, q([](Firmware& fw, Context& c) {
             c.response = std::to_string(fw.ticks_);
         }), {}},
        {{"SYSTem", "RATE"}, q([](Firmware& fw, Context& c) {
             c.response = formatNumber(fw.config_.servoRateHz, 3);
         }), {}},
        {{"CHANnel", "COUNt"}, q([](Firmware& fw, Context& c) {
             c.response = std::to_string(fw.config_.channels);
         }), {}},
        {{"SOURce#", "VOLTage"},
         q([](Firmware& fw, Context& c) {
             c.response = formatNumber(codeToVolts(fw.channels_[c.channel].dacCode), 6);
         }),
         q([](Firmware& fw, Context& c) {
             double v = 0;
             if (!fw.requireParams(c, 1) || !fw.numberParam(c, 0, v)) return;
             if (v < kVoltMin || v > kVoltMax) {
                 fw.pushError(c.session, ScpiError::DataOutOfRange,
                              formatNumber(v, 4) + " V outside 0..150 V");
                 return;
             }
             fw.setDacCode(c.channel, voltsToCode(v));
         })},
        {{"SOURce#", "DAC"},
         q([](Firmware& fw, Context& c) {
             c.response = std::to_string(fw.channels_[c.channel].dacCode);
         }),
         q([](Firmware& fw, Context& c) {
             double v = 0;
             if (!fw.requireParams(c, 1) || !fw.numberParam(c, 0, v)) return;
             if (v != static_cast<double>(static_cast<std::int64_t>(v)) || v < 0 || v > kDacMax) {
                 fw.pushError(c.session, ScpiError::DataOutOfRange,
                              "DAC code " + c.cmd.params[0] + " outside 0..65535");
                 return;
             }
             fw.setDacCode(c.channel, static_cast<std::int32_t>(v));
         })},
        {{"MEASure#", "COUNts"}, q([](Firmware& fw, Context& c) {
             c.response = std::to_string(fw.channels_[c.channel].counts);
         }), {}},
        {{"MEASure#", "POSition"}, q([](Firmware& fw, Context& c) {
             c.response = formatNumber(fw.positionNm(c.channel), 3);
         }), {}},
    };
}

}  // namespace piezo::firmware
