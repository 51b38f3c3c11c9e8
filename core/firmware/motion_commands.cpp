// Positioning in closed loop: moves along a velocity- and acceleration-limited trajectory
// (SERV:POS, SERV:VEL, SERV:ACC), on-target (SERV:ONT), soft limits (SERV:LIM), and the
// straight-line moves of a manipulator's three fine axes (MAN:MOVE). docs/protocol.md,
// "Positioning"; docs/control.md for the defaults.

#include "firmware/dac.h"
#include "firmware/firmware.h"
#include "firmware/firmware_format.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace piezo::firmware {

using protocol::ScpiError;

namespace {

const char* const kAxisNames[3] = {"X", "Y", "Z"};

std::string channelLabel(int channel) {  // 0-based -> "channel 2 (M1 Y)"
    return "channel " + std::to_string(channel + 1) + " (M" + std::to_string(channel / 3 + 1) +
           " " + kAxisNames[channel % 3] + ")";
}

}  // namespace

double Firmware::countsFromNm(const Channel& ch, double nm) const {
    return nm / ch.plant.params().nmPerCount + ch.plant.params().offsetCounts;
}

double Firmware::nmFromCounts(const Channel& ch, double counts) const {
    return (counts - ch.plant.params().offsetCounts) * ch.plant.params().nmPerCount;
}

double Firmware::heldNm(int channel) const {
    const Channel& ch = channels_[channel];
    return ch.closedLoop ? ch.motion.target() : positionNm(channel);
}

double Firmware::setpointNm(const Channel& ch) const {
    return nmFromCounts(ch, ch.closedLoop ? ch.setpointCounts : ch.positionCounts);
}

bool Firmware::withinLimits(Context& c, int channel, double nm) {
    const Channel& ch = channels_[channel];
    if (nm < ch.limitMinNm || nm > ch.limitMaxNm) {
        const bool low = nm < ch.limitMinNm;
        pushError(c.session, ScpiError::DataOutOfRange,
                  "target " + formatNumber(nm, 1) + " nm of " + channelLabel(channel) +
                      " beyond its " + (low ? "lower" : "upper") + " limit " +
                      formatNumber(low ? ch.limitMinNm : ch.limitMaxNm, 1) + " nm (SERV" +
                      std::to_string(channel + 1) + ":LIM)");
        return false;
    }
    return true;
}

bool Firmware::openLoopWithinLimits(Context& c, const std::vector<std::int32_t>& codes,
                                    const char* what) {
    const Channel& ch = channels_[c.channel];
    const bool limited = ch.limitMinNm > -kPositionBoundNm || ch.limitMaxNm < kPositionBoundNm;
    if (!limited || !ch.hysteresis.hasModel())
        return true;  // without a model the controller cannot tell where a voltage puts it
    // From the memory the outputs so far left, through each code in turn.
    control::PrandtlIshlinskii model = ch.hysteresis.model();
    for (const std::int32_t code : codes) {
        const double nm = nmFromCounts(ch, model.update(code));
        if (nm >= ch.limitMinNm && nm <= ch.limitMaxNm)
            continue;
        const bool low = nm < ch.limitMinNm;
        pushError(c.session, ScpiError::DataOutOfRange,
                  std::string(what) + formatNumber(codeToVolts(code), 3) + " V puts " +
                      channelLabel(c.channel) + " at " + formatNumber(nm, 1) +
                      " nm by its PI model, beyond its " + (low ? "lower" : "upper") + " limit " +
                      formatNumber(low ? ch.limitMinNm : ch.limitMaxNm, 1) + " nm (SERV" +
                      std::to_string(c.channel + 1) + ":LIM)");
        return false;
    }
    return true;
}

void Firmware::startMove(int channel, double targetNm) {
    Channel& ch = channels_[channel];
    endMoves(channel);  // a single-axis move ends the manipulator move it was part of
    ch.motion.moveTo(targetNm);
    ch.arrivalPending = true;
    ch.railTicks = 0;
    ch.railReported = false;
    ch.onTarget = false;
    ch.inWindowTicks = 0;
    ch.moveStartTick = ticks_;
    ch.trajectoryEndTick = ticks_;
}

void Firmware::moveCommand(Context& c, double targetNm, bool step) {
    Channel& ch = channels_[c.channel];
    finishSequenceIfOver(ch);
    if (ch.sequenceState == Channel::SeqState::Running) {
        pushError(c.session, ScpiError::SettingsConflict,
                  channelLabel(c.channel) + " is running a sequence (SEQ" +
                      std::to_string(c.channel + 1) + ":ABOR first)");
        return;
    }
    if (!withinLimits(c, c.channel, targetNm))
        return;
    if (!ch.closedLoop) {
        pushError(c.session, ScpiError::SettingsConflict,
                  "a move needs the loop: " + channelLabel(c.channel) + " is in open loop (SERV" +
                      std::to_string(c.channel + 1) + ":STAT ON first)");
        return;
    }
    startMove(c.channel, targetNm);
    if (step) {
        ch.motion.reset(targetNm);
        ch.setpointCounts = countsFromNm(ch, targetNm);
    }
}

void Firmware::endMoves(int channel) {
    const std::size_t m = static_cast<std::size_t>(channel / 3);
    if (m >= manipulators_.size() || !manipulators_[m].active)
        return;
    ManipulatorMove& move = manipulators_[m];
    move.active = false;
    move.arrivalPending = false;
    // The other axes carry on to the manipulator move's targets on their own profiles:
    // nothing stops abruptly.
    for (int i = 0; i < 3; ++i) {
        Channel& axis = channels_[m * 3 + static_cast<std::size_t>(i)];
        axis.arrivalPending = axis.arrivalPending || axis.motion.moving();
    }
}

void Firmware::advanceMotion() {
    const double dt = 1.0 / config_.servoRateHz;
    for (std::size_t m = 0; m < manipulators_.size(); ++m) {
        ManipulatorMove& move = manipulators_[m];
        if (!move.active || !move.path.moving())
            continue;
        const double s = move.path.advance(dt, move.limits);
        const double ds = move.path.velocity();
        for (std::size_t i = 0; i < 3; ++i) {
            Channel& axis = channels_[m * 3 + i];
            const double share = move.deltaNm[i] / move.lengthNm;
            const double target = move.startNm[i] + move.deltaNm[i];
            const double nm = move.path.moving() ? move.startNm[i] + share * s : target;
            axis.motion.continueFrom(nm, share * ds, target);
            if (!move.path.moving())
                axis.motion.reset(target);
            axis.setpointCounts = countsFromNm(axis, axis.motion.position());
        }
        if (!move.path.moving())
            move.trajectoryEndTick = ticks_ + 1;
    }
}

void Firmware::updateOnTarget(Channel& ch, int channel) {
    const std::int32_t code = outputCode(ch);
    ch.outputFilteredCode += railAlpha_ * (code - ch.outputFilteredCode);
    const bool positioning = ch.closedLoop || ch.positionMode;
    if (!positioning) {
        ch.onTarget = false;
        ch.inWindowTicks = 0;
        ch.errorFilteredNm = 0;
        return;
    }
    const double errorNm = setpointNm(ch) - positionNm(channel);
    ch.errorFilteredNm += onTargetAlpha_ * (errorNm - ch.errorFilteredNm);
    const bool settledSetpoint =
        !ch.motion.moving() && ch.sequenceState != Channel::SeqState::Running;
    if (settledSetpoint && std::abs(ch.errorFilteredNm) <= ch.onTargetWindowNm)
        ++ch.inWindowTicks;
    else
        ch.inWindowTicks = 0;
    const auto needed =
        static_cast<std::uint64_t>(std::llround(ch.onTargetTimeS * config_.servoRateHz));
    ch.onTarget = ch.inWindowTicks > 0 && ch.inWindowTicks >= std::max<std::uint64_t>(1, needed);
    const bool low = ch.outputFilteredCode <= kRailBandCodes && ch.errorFilteredNm < 0;
    const bool high = ch.outputFilteredCode >= kDacMax - kRailBandCodes && ch.errorFilteredNm > 0;
    const bool onRail = ch.closedLoop && (low || high);
    // Judged when the trajectory has ended: on its way, the trajectory's point may lie
    // below what 0 V reaches (a move up from a retract to 0 nm) although its target does not.
    ch.railTicks = onRail && !ch.onTarget && settledSetpoint ? ch.railTicks + 1 : 0;
    if (ch.arrivalPending && !ch.railReported &&
        ch.railTicks >= static_cast<std::uint64_t>(kRailEventS * config_.servoRateHz)) {
        ch.railReported = true;
        queueEventToAll(ScpiError::TargetOutOfReach,
                        channelLabel(channel) + " not on target: the output has been at " +
                            (low ? "0 V" : "150 V") + " for " + formatNumber(kRailEventS, 1) +
                            " s, " + formatNumber(std::abs(errorNm), 1) + " nm from " +
                            formatNumber(ch.motion.target(), 1) +
                            " nm: beyond what 0-150 V reaches from here");
    }
    if (!ch.onTarget || !ch.arrivalPending)
        return;
    ch.arrivalPending = false;
    const std::size_t m = static_cast<std::size_t>(channel / 3);
    if (m < manipulators_.size() && manipulators_[m].arrivalPending)
        return;  // the manipulator's event says it for all three
    const double rate = config_.servoRateHz;
    queueEventToAll(ScpiError::MoveArrived,
                    channelLabel(channel) + " on target at " + formatNumber(setpointNm(ch), 1) +
                        " nm: trajectory " +
                        formatNumber((ch.trajectoryEndTick - ch.moveStartTick) / rate, 3) +
                        " s, on target " + formatNumber((ticks_ - ch.moveStartTick) / rate, 3) +
                        " s after the move began");
}

void Firmware::addMotionCommands() {
    auto h = [](auto f) -> Handler { return f; };
    // Every manipulator command checks its index against the channels it needs.
    auto manipulatorOk = [](Firmware& fw, Context& c) {
        const int m = c.channel;  // the suffix, 0-based
        const int count = fw.config_.channels / 3;
        if (m >= count) {
            fw.pushError(
                c.session, ScpiError::HeaderSuffixOutOfRange,
                "manipulator " + std::to_string(m + 1) + " (1.." + std::to_string(count) + ")");
            return false;
        }
        return true;
    };
    const std::vector<Entry> entries = {
        channelNumberEntry(
            {"SERVo#", "VELocity"}, [](Channel& ch) -> double& { return ch.motionLimits.velocity; },
            6, {0, 1e7}, "velocity {} nm/s outside 0 (step) .. 1e7 nm/s"),
        channelNumberEntry(
            {"SERVo#", "ACCeleration"},
            [](Channel& ch) -> double& { return ch.motionLimits.acceleration; }, 6, {0, 1e9},
            "acceleration {} nm/s^2 outside 0 (unlimited) .. 1e9 nm/s^2"),
        {{"SERVo#", "TARGet"},
         h([](Firmware& fw, Context& c) { c.response = formatNumber(fw.heldNm(c.channel), 3); }),
         {}},
        {{"SERVo#", "MOVing"},
         h([](Firmware& fw, Context& c) {
             c.response = fw.channels_[c.channel].motion.moving() ? "1" : "0";
         }),
         {}},
        {{"SERVo#", "STOP"}, {}, h([](Firmware& fw, Context& c) {
             if (!fw.requireParams(c, 0))
                 return;
             Channel& ch = fw.channels_[c.channel];
             const std::size_t m = static_cast<std::size_t>(c.channel / 3);
             if (m < fw.manipulators_.size() && fw.manipulators_[m].active) {
                 ManipulatorMove& move = fw.manipulators_[m];
                 move.path.stop(1.0 / fw.config_.servoRateHz, move.limits);
                 return;
             }
             ch.motion.stop(1.0 / fw.config_.servoRateHz, ch.motionLimits);
         })},
        {{"SERVo#", "ONTarget"},
         h([](Firmware& fw, Context& c) {
             c.response = fw.channels_[c.channel].onTarget ? "1" : "0";
         }),
         {}},
        channelNumberEntry(
            {"SERVo#", "ONTarget", "WINDow"},
            [](Channel& ch) -> double& { return ch.onTargetWindowNm; }, 6, {0, 1e5, true},
            "on-target window {} nm outside (0, 1e5] nm"),
        channelNumberEntry(
            {"SERVo#", "ONTarget", "TIME"}, [](Channel& ch) -> double& { return ch.onTargetTimeS; },
            6, {0, 3600}, "on-target time {} s outside 0..3600 s"),
        {{"SERVo#", "LIMit"},
         h([](Firmware& fw, Context& c) {
             const Channel& ch = fw.channels_[c.channel];
             c.response = formatNumber(ch.limitMinNm, 3) + "," + formatNumber(ch.limitMaxNm, 3);
         }),
         h([](Firmware& fw, Context& c) {
             double lo = 0, hi = 0;
             if (!fw.requireParams(c, 2) || !fw.numberParam(c, 0, lo) || !fw.numberParam(c, 1, hi))
                 return;
             if (!(lo >= -kPositionBoundNm && hi <= kPositionBoundNm && lo < hi)) {
                 fw.pushError(c.session, ScpiError::DataOutOfRange,
                              "limits " + c.cmd.params[0] + "," + c.cmd.params[1] +
                                  " nm: need MIN < MAX within +-1e6 nm");
                 return;
             }
             // Not under a move or a sequence: it would run on to a target the new limits
             // shut out. At rest nothing moves; the next target must lie inside them.
             Channel& ch = fw.channels_[c.channel];
             fw.finishSequenceIfOver(ch);
             const std::size_t m = static_cast<std::size_t>(c.channel / 3);
             const bool manipulatorMove = m < fw.manipulators_.size() &&
                                          fw.manipulators_[m].active &&
                                          fw.manipulators_[m].path.moving();
             const std::string n = std::to_string(c.channel + 1);
             if (ch.motion.moving() || manipulatorMove ||
                 ch.sequenceState == Channel::SeqState::Running) {
                 fw.pushError(c.session, ScpiError::SettingsConflict,
                              "limits " + c.cmd.params[0] + "," + c.cmd.params[1] +
                                  " nm: " + channelLabel(c.channel) + " is " +
                                  (ch.sequenceState == Channel::SeqState::Running
                                       ? "running a sequence (SEQ" + n + ":ABOR first)"
                                       : "moving (SERV" + n + ":STOP first)"));
                 return;
             }
             ch.limitMinNm = lo;
             ch.limitMaxNm = hi;
         })},
        {{"MANipulator#", "MOVE"},
         h([manipulatorOk](Firmware& fw, Context& c) {
             if (!manipulatorOk(fw, c))
                 return;
             const auto& move = fw.manipulators_[static_cast<std::size_t>(c.channel)];
             c.response.clear();
             for (std::size_t i = 0; i < 3; ++i) {
                 c.response +=
                     (i ? "," : "") +
                     formatNumber(move.active ? move.startNm[i] + move.deltaNm[i]
                                              : fw.heldNm(c.channel * 3 + static_cast<int>(i)),
                                  3);
             }
         }),
         h([manipulatorOk](Firmware& fw, Context& c) {
             if (!manipulatorOk(fw, c))
                 return;
             if (!fw.paramsBetween(c, 3, 3, "expected X,Y,Z in nm"))
                 return;
             std::array<double, 3> target{};
             for (std::size_t i = 0; i < 3; ++i)
                 if (!fw.numberParam(c, i, target[i]))
                     return;
             const int first = c.channel * 3;
             for (int i = 0; i < 3; ++i) {
                 Channel& axis = fw.channels_[static_cast<std::size_t>(first + i)];
                 fw.finishSequenceIfOver(axis);
                 if (!axis.closedLoop) {
                     fw.pushError(c.session, ScpiError::SettingsConflict,
                                  "manipulator " + std::to_string(c.channel + 1) +
                                      ": the loop of " + channelLabel(first + i) + " is off (SERV" +
                                      std::to_string(first + i + 1) + ":STAT ON first)");
                     return;
                 }
                 if (axis.sequenceState == Channel::SeqState::Running) {
                     fw.pushError(c.session, ScpiError::SettingsConflict,
                                  channelLabel(first + i) + " is running a sequence (SEQ" +
                                      std::to_string(first + i + 1) + ":ABOR first)");
                     return;
                 }
                 if (std::abs(target[static_cast<std::size_t>(i)]) > kPositionBoundNm) {
                     fw.pushError(c.session, ScpiError::DataOutOfRange,
                                  "target of " + channelLabel(first + i) + " beyond +-1e6 nm");
                     return;
                 }
                 if (!fw.withinLimits(c, first + i, target[static_cast<std::size_t>(i)]))
                     return;
             }
             ManipulatorMove& move = fw.manipulators_[static_cast<std::size_t>(c.channel)];
             std::array<control::MotionLimits, 3> axisLimits;
             std::array<double, 3> velocity{};
             for (std::size_t i = 0; i < 3; ++i) {
                 Channel& axis = fw.channels_[static_cast<std::size_t>(first) + i];
                 move.startNm[i] = axis.motion.position();
                 velocity[i] = axis.motion.velocity();
                 move.deltaNm[i] = target[i] - move.startNm[i];
                 axisLimits[i] = axis.motionLimits;
             }
             const double length =
                 std::sqrt(move.deltaNm[0] * move.deltaNm[0] + move.deltaNm[1] * move.deltaNm[1] +
                           move.deltaNm[2] * move.deltaNm[2]);
             for (int i = 0; i < 3; ++i)
                 fw.startMove(first + i, target[static_cast<std::size_t>(i)]);
             if (length == 0.0)
                 return;  // each axis is at its target already (startMove holds it there)
             move.active = true;
             move.arrivalPending = true;
             move.lengthNm = length;
             move.limits = control::straightLineLimits(move.deltaNm, axisLimits);
             move.startTick = fw.ticks_;
             move.trajectoryEndTick = fw.ticks_;
             // The path starts with the share of the present velocity along it.
             double along = 0;
             for (std::size_t i = 0; i < 3; ++i)
                 along += velocity[i] * move.deltaNm[i] / length;
             move.path.continueFrom(0.0, std::max(0.0, along), length);
         })},
        {{"MANipulator#", "POSition"},
         h([manipulatorOk](Firmware& fw, Context& c) {
             if (!manipulatorOk(fw, c))
                 return;
             c.response.clear();
             for (int i = 0; i < 3; ++i)
                 c.response += (i ? "," : "") + formatNumber(fw.positionNm(c.channel * 3 + i), 3);
         }),
         {}},
        {{"MANipulator#", "ONTarget"},
         h([manipulatorOk](Firmware& fw, Context& c) {
             if (!manipulatorOk(fw, c))
                 return;
             bool all = true;
             for (int i = 0; i < 3; ++i)
                 all = all && fw.channels_[static_cast<std::size_t>(c.channel * 3 + i)].onTarget;
             c.response = all ? "1" : "0";
         }),
         {}},
        {{"MANipulator#", "STOP"}, {}, h([manipulatorOk](Firmware& fw, Context& c) {
             if (!manipulatorOk(fw, c) || !fw.requireParams(c, 0))
                 return;
             const double dt = 1.0 / fw.config_.servoRateHz;
             ManipulatorMove& move = fw.manipulators_[static_cast<std::size_t>(c.channel)];
             if (move.active) {
                 move.path.stop(dt, move.limits);
                 return;
             }
             for (int i = 0; i < 3; ++i) {
                 Channel& axis = fw.channels_[static_cast<std::size_t>(c.channel * 3 + i)];
                 axis.motion.stop(dt, axis.motionLimits);
             }
         })},
    };
    table_.insert(table_.end(), entries.begin(), entries.end());
}

}  // namespace piezo::firmware
