// Firmware construction, sessions, status snapshots and events to every session.

#include "firmware/firmware.h"
#include "firmware/dac.h"
#include "firmware/firmware_format.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace piezo::firmware {

using protocol::ScpiError;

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
    if (profile.channels.empty())
        throw std::invalid_argument(error);
    if (!(config_.watchdogS >= 0.0))
        throw std::invalid_argument("watchdog must be >= 0 s");
    if (!(config_.slewVoltsPerS > 0.0))
        throw std::invalid_argument("slew limit must be > 0 V/s");
    const double ts = 1.0 / config_.servoRateHz;
    // The servo PID works in DAC codes per sensor count, the units of the paper's gains.
    const control::PidLimits pidLimits{0.0, static_cast<double>(kDacMax),
                                       config_.slewVoltsPerS / kVoltsPerCode};
    channels_.reserve(profile.channels.size());
    for (std::size_t c = 0; c < profile.channels.size(); ++c) {
        channels_.emplace_back(
            plant::PiezoPlant(profile.channels[c], ts, config_.seed * 1000003ULL + c),
            control::Pid(control::PidGains{}, pidLimits, ts), Recorder(config_.recorderCapacity));
        Channel& ch = channels_.back();
        ch.counts = ch.plant.counts();
        ch.slewCodesPerTick = config_.slewVoltsPerS / kVoltsPerCode * ts;
    }
    manipulators_.resize(channels_.size() / 3);
    onTargetAlpha_ = 1.0 - std::exp(-ts / kOnTargetFilterS);
    railAlpha_ = 1.0 - std::exp(-ts / kRailFilterS);
    lastCommand_ = std::chrono::steady_clock::now();
    buildCommandTable();
    loadStateFile();
}

int Firmware::openSession() {
    std::lock_guard lock(mutex_);
    const int id = nextSession_++;
    Session& s = sessions_[id];
    s.authenticated = config_.token.empty();
    for (const Channel& ch : channels_)
        s.recorderRead.push_back(ch.recorder.end());
    for (const std::string& notice : startupNotices_)
        pushError(s, ScpiError::StateRecalled, notice);
    return id;
}

void Firmware::closeSession(int session) {
    std::lock_guard lock(mutex_);
    sessions_.erase(session);
    if (lockHolder_ == session) {
        // The connection in control went away without handing control back (a crash, a
        // pulled cable): nobody is watching the stack any more, so it goes to 0 V now
        // rather than after the watchdog time.
        lockHolder_ = 0;
        rampAllToZero();
        queueEventToAll(ScpiError::WatchdogExpired,
                        "controlling connection lost: every output ramped to 0 V");
    }
}

Firmware::ChannelStatus Firmware::channelStatus(int channel) const {
    std::lock_guard lock(mutex_);
    const Channel& ch = channels_.at(static_cast<std::size_t>(channel));
    return {ch.targetCode, outputCode(ch), ch.counts,
            ch.closedLoop, ch.onTarget,    ch.motion.moving()};
}

void Firmware::setLoopStatsSource(std::function<JitterStats()> source) {
    std::lock_guard lock(mutex_);
    loopStats_ = std::move(source);
}

std::vector<std::string> Firmware::startupNotices() const {
    return locked(startupNotices_);
}

int Firmware::lockHolder() const {
    return locked(lockHolder_);
}

bool Firmware::watchdogTripped() const {
    return locked(watchdogTripped_);
}

void Firmware::queueEventToAll(ScpiError code, const std::string& text) {
    for (auto& [id, session] : sessions_)
        pushError(session, code, text);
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
    return locked(ticks_);
}

}  // namespace piezo::firmware
