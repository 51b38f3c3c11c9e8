// The servo state: the per-tick update of every channel (sequence, PID, slew limit,
// plant, recorder), the watchdog, and the helpers that change a channel's output.

#include "firmware/dac.h"
#include "firmware/firmware.h"
#include "firmware/firmware_format.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace piezo::firmware {

using protocol::ScpiError;

std::int32_t Firmware::outputCode(const Channel& ch) const {
    return static_cast<std::int32_t>(std::lround(ch.dacCode));
}

void Firmware::rampAllToZero() {
    for (Channel& ch : channels_) {
        ch.closedLoop = false;
        ch.positionMode = false;
        ch.hysteresisOn = false;  // the model stays; the next loop runs what is asked for
        ch.targetCode = 0;
        if (ch.sequenceState == Channel::SeqState::Running)
            ch.sequenceState = Channel::SeqState::Aborted;
        // Moves end with the loops (the next loop holds where it closes).
        ch.motion.reset(ch.motion.position());
        ch.arrivalPending = false;
    }
    for (ManipulatorMove& move : manipulators_) {
        move.active = false;
        move.arrivalPending = false;
    }
    for (CoarseAxis& axis : coarse_)
        axis.stop();
}

void Firmware::finishSequenceIfOver(Channel& ch) {
    if (ch.sequenceState == Channel::SeqState::Running &&
        ticks_ - ch.sequenceStart >= ch.sequence->durationTicks())
        ch.sequenceState = Channel::SeqState::Done;
}

void Firmware::applySequence(Channel& ch) {
    const std::uint64_t t = ticks_ - ch.sequenceStart;
    if (t >= ch.sequence->durationTicks()) {
        ch.sequenceState = Channel::SeqState::Done;
        return;  // the output holds the last value
    }
    const double v = ch.sequence->valueAt(t);
    if (ch.sequenceInNm) {
        const double counts = countsFromNm(ch, v);
        if (ch.closedLoop)
            ch.setpointCounts = counts;
        else if (ch.positionMode)
            ch.positionCounts = counts;
    } else {
        ch.targetCode = voltsToCode(v);
    }
}

void Firmware::tick() {
    tick(1);
}

void Firmware::tick(int count) {
    std::lock_guard lock(mutex_);
    if (config_.watchdogS > 0.0 && !watchdogTripped_ &&
        std::chrono::steady_clock::now() - lastCommand_ >
            std::chrono::duration<double>(config_.watchdogS)) {
        watchdogTripped_ = true;
        bool anyOutput = false;
        for (const Channel& ch : channels_)
            anyOutput = anyOutput || ch.dacCode > 0.0 || ch.targetCode > 0;
        for (const CoarseAxis& axis : coarse_)
            anyOutput = anyOutput || axis.moving();
        if (anyOutput) {
            rampAllToZero();
            queueEventToAll(ScpiError::WatchdogExpired, "no command for " +
                                                            formatNumber(config_.watchdogS, 3) +
                                                            " s: every output ramped to 0 V");
        }
    }
    const double dt = 1.0 / config_.servoRateHz;
    for (int i = 0; i < count; ++i) {
        advanceMotion();
        for (std::size_t c = 0; c < channels_.size(); ++c) {
            Channel& ch = channels_[c];
            if (ch.sequenceState == Channel::SeqState::Running) {
                applySequence(ch);
            } else if (ch.closedLoop && ch.motion.moving() &&
                       !(c / 3 < manipulators_.size() && manipulators_[c / 3].active)) {
                // The move's trajectory runs before the reference path (servoUpdate).
                ch.setpointCounts = countsFromNm(ch, ch.motion.advance(dt, ch.motionLimits));
                if (!ch.motion.moving())
                    ch.trajectoryEndTick = ticks_ + 1;
            }
            double target = ch.targetCode;
            updateServoForm(ch);
            if (ch.cascadeActive)
                target = control::servoUpdateCascade(ch.pid, ch.shaper, ch.hysteresis,
                                                     ch.setpointCounts, ch.counts);
            else if (ch.closedLoop && ch.hysteresisOn)
                target = control::servoUpdate(ch.pid, ch.shaper, ch.hysteresis, ch.setpointCounts,
                                              ch.counts);
            else if (ch.closedLoop)
                target = control::servoUpdate(ch.pid, ch.shaper, ch.setpointCounts, ch.counts);
            else if (ch.positionMode)
                target = ch.hysteresis.inputFor(ch.positionCounts);
            // The output slews toward its target; it can never leave the DAC's range.
            const double step =
                std::clamp(target - ch.dacCode, -ch.slewCodesPerTick, ch.slewCodesPerTick);
            ch.dacCode = std::clamp(ch.dacCode + step, 0.0, static_cast<double>(kDacMax));
            const std::int32_t code = outputCode(ch);
            ch.hysteresis.observe(code);
            ch.counts = sensorFault_ ? 0 : ch.plant.step(code);
            updateOnTarget(ch, static_cast<int>(c));
            if (recording_ && ticks_ % recordDecimation_ == 0) {
                Record r;
                r.tick = ticks_;
                r.volts = static_cast<float>(codeToVolts(code));
                r.dacCode = static_cast<std::uint16_t>(code);
                r.counts = ch.counts;
                r.setpointCounts = ch.closedLoop     ? static_cast<float>(ch.setpointCounts)
                                   : ch.positionMode ? static_cast<float>(ch.positionCounts)
                                                     : 0.0f;
                r.mode = ch.closedLoop ? 1 : 0;
                r.flags = ch.onTarget ? protocol::kRecordOnTarget : 0;
                ch.recorder.append(r);
            }
        }
        manipulatorArrivals();
        for (CoarseAxis& axis : coarse_)
            axis.tick(config_.servoRateHz);
        ++ticks_;
    }
}

void Firmware::manipulatorArrivals() {
    for (std::size_t m = 0; m < manipulators_.size(); ++m) {
        ManipulatorMove& move = manipulators_[m];
        if (!move.arrivalPending)
            continue;
        bool all = true;
        std::string at;
        for (std::size_t i = 0; i < 3; ++i) {
            const Channel& axis = channels_[m * 3 + i];
            all = all && axis.onTarget;
            at += (i ? "," : "") + formatNumber(move.startNm[i] + move.deltaNm[i], 1);
        }
        if (!all)
            continue;
        move.arrivalPending = false;
        const double rate = config_.servoRateHz;
        queueEventToAll(ScpiError::MoveArrived,
                        "manipulator " + std::to_string(m + 1) + " on target at " + at +
                            " nm: trajectory " +
                            formatNumber((move.trajectoryEndTick - move.startTick) / rate, 3) +
                            " s, on target " + formatNumber((ticks_ - move.startTick) / rate, 3) +
                            " s after the move began");
    }
}

void Firmware::setTargetCode(int channel, std::int32_t code) {
    channels_[channel].targetCode = code;
    channels_[channel].positionMode = false;
}

double Firmware::positionNm(int channel) const {
    const Channel& ch = channels_[channel];
    return nmFromCounts(ch, ch.counts);
}

void Firmware::startSequence(Context& c, Sequence seq) {
    Channel& ch = channels_[c.channel];
    const bool nm = ch.closedLoop || ch.positionMode;
    if (!nm && (seq.minimum() < kVoltMin || seq.maximum() > kVoltMax)) {
        pushError(c.session, ScpiError::DataOutOfRange,
                  "sequence spans " + formatNumber(seq.minimum(), 4) + ".." +
                      formatNumber(seq.maximum(), 4) + " V, outside 0..150 V");
        return;
    }
    if (nm && (std::abs(seq.minimum()) > 1e6 || std::abs(seq.maximum()) > 1e6)) {
        pushError(c.session, ScpiError::DataOutOfRange, "setpoint sequence beyond +-1 mm");
        return;
    }
    if (seq.durationTicks() == 0) {
        pushError(c.session, ScpiError::DataOutOfRange, "sequence has no duration");
        return;
    }
    if (!nm) {
        std::vector<std::int32_t> codes;
        for (const double v : seq.turningPoints())
            codes.push_back(voltsToCode(v));
        if (!openLoopWithinLimits(c, codes, "the sequence's "))
            return;
    }
    if (nm && (seq.minimum() < ch.limitMinNm || seq.maximum() > ch.limitMaxNm)) {
        pushError(c.session, ScpiError::DataOutOfRange,
                  "setpoint sequence spans " + formatNumber(seq.minimum(), 1) + ".." +
                      formatNumber(seq.maximum(), 1) + " nm, beyond the limits " +
                      formatNumber(ch.limitMinNm, 1) + ".." + formatNumber(ch.limitMaxNm, 1) +
                      " nm (SERV" + std::to_string(c.channel + 1) + ":LIM)");
        return;
    }
    // A sequence owns the setpoint: a move on the channel ends.
    endMoves(c.channel);
    ch.motion.reset(ch.motion.position());
    ch.arrivalPending = false;
    ch.sequence = std::move(seq);
    ch.sequenceInNm = nm;
    ch.sequenceStart = ticks_;
    ch.sequenceState = Channel::SeqState::Running;
    applySequence(ch);
}

}  // namespace piezo::firmware
