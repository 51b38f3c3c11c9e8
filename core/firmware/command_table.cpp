// The SCPI command table: every command's pattern, query and set handlers.

#include "firmware/dac.h"
#include "firmware/firmware.h"
#include "firmware/firmware_format.h"
#include "protocol/response_assembler.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

namespace piezo::firmware {

using protocol::ScpiError;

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
             if (!fw.requireParams(c, 0))
                 return;
             fw.rampAllToZero();
         })},
        {{"*CLS"},
         {},
         q([](Firmware& fw, Context& c) {
             if (fw.requireParams(c, 0))
                 c.session.errors.clear();
         }),
         false},
        {{"*OPC"}, q([](Firmware&, Context& c) { c.response = "1"; }), {}},
        {{"SYSTem", "ERRor"}, popError, {}},
        {{"SYSTem", "ERRor", "NEXT"}, popError, {}},
        {{"SYSTem", "ERRor", "ALL"},
         q([](Firmware&, Context& c) {
             // Every queued entry, oldest first, comma-separated; 0,"No error" when empty.
             if (c.session.errors.empty()) {
                 c.response = protocol::ScpiErrorEntry{}.render();
                 return;
             }
             std::string all;
             for (const auto& e : c.session.errors)
                 all += (all.empty() ? "" : ",") + e.render();
             c.session.errors.clear();
             c.response = all;
         }),
         {}},
        {{"SYSTem", "ERRor", "COUNt"},
         q([](Firmware&, Context& c) { c.response = std::to_string(c.session.errors.size()); }),
         {}},
        {{"SYSTem", "TIME"},
         q([](Firmware& fw, Context& c) {
             c.response = formatNumber(fw.ticks_ / fw.config_.servoRateHz, 6);
         }),
         {}},
        {{"SYSTem", "TICK"},
         q([](Firmware& fw, Context& c) { c.response = std::to_string(fw.ticks_); }),
         {}},
        {{"SYSTem", "JITTer"},
         q([](Firmware& fw, Context& c) {
             const JitterStats j = fw.loopStats_ ? fw.loopStats_() : JitterStats{};
             c.response = formatNumber(j.meanUs, 2) + "," + formatNumber(j.p99Us, 2) + "," +
                          formatNumber(j.maxUs, 2) + "," + std::to_string(j.wakeups);
         }),
         {}},
        {{"SYSTem", "RATE"},
         q([](Firmware& fw, Context& c) { c.response = formatNumber(fw.config_.servoRateHz, 3); }),
         {}},
        {{"CHANnel", "COUNt"},
         q([](Firmware& fw, Context& c) { c.response = std::to_string(fw.config_.channels); }),
         {}},
        {{"SOURce#", "VOLTage"},
         q([](Firmware& fw, Context& c) {
             // The request in open loop (the output may still be slewing toward it);
             // in closed loop the servo's present output. MEAS:VOLT? is always the output.
             const Channel& ch = fw.channels_[c.channel];
             c.response = formatNumber(
                 codeToVolts(ch.closedLoop || ch.positionMode ? fw.outputCode(ch) : ch.targetCode),
                 6);
         }),
         q([](Firmware& fw, Context& c) {
             double v = 0;
             if (!fw.requireParams(c, 1) || !fw.numberParam(c, 0, v))
                 return;
             if (v < kVoltMin || v > kVoltMax) {
                 fw.pushError(c.session, ScpiError::DataOutOfRange,
                              c.cmd.params[0] + " V outside 0..150 V");  // as written
                 return;
             }
             if (!fw.requireOpenLoop(c) || !fw.openLoopWithinLimits(c, {voltsToCode(v)}))
                 return;
             fw.setTargetCode(c.channel, voltsToCode(v));
         })},
        {{"SOURce#", "DAC"},
         q([](Firmware& fw, Context& c) {
             const Channel& ch = fw.channels_[c.channel];
             c.response = std::to_string(ch.closedLoop || ch.positionMode ? fw.outputCode(ch)
                                                                          : ch.targetCode);
         }),
         q([](Firmware& fw, Context& c) {
             double v = 0;
             // Range first: casting 1e300 is UB.
             if (!fw.numberSetting(c, {0, kDacMax, false, true}, "DAC code {} outside 0..65535", v))
                 return;
             if (!fw.requireOpenLoop(c) ||
                 !fw.openLoopWithinLimits(c, {static_cast<std::int32_t>(v)}))
                 return;
             fw.setTargetCode(c.channel, static_cast<std::int32_t>(v));
         })},
        {{"MEASure#", "COUNts"},
         q([](Firmware& fw, Context& c) {
             c.response = std::to_string(fw.channels_[c.channel].counts);
         }),
         {}},
        {{"MEASure#", "VOLTage"},
         q([](Firmware& fw, Context& c) {
             c.response = formatNumber(codeToVolts(fw.outputCode(fw.channels_[c.channel])), 6);
         }),
         {}},
        {{"MEASure#", "DAC"},
         q([](Firmware& fw, Context& c) {
             c.response = std::to_string(fw.outputCode(fw.channels_[c.channel]));
         }),
         {}},
        {{"CALibration#", "OFFSet"},
         q([](Firmware& fw, Context& c) {
             c.response = formatNumber(fw.channels_[c.channel].plant.params().offsetCounts, 6);
         }),
         {}},
        {{"CALibration#", "SCALe"},
         q([](Firmware& fw, Context& c) {
             c.response = formatNumber(fw.channels_[c.channel].plant.params().nmPerCount, 9);
         }),
         {}},
        {{"MEASure#", "POSition"},
         q([](Firmware& fw, Context& c) {
             c.response = formatNumber(fw.positionNm(c.channel), 3);
         }),
         {}},
    };
    addSafetyCommands();
    addServoCommands();
    addRecorderCommands();
    addSequenceCommands();
    addHysteresisCommands();
    addMotionCommands();
    addStateCommands();
    addCoarseCommands();
}

void Firmware::addSequenceCommands() {
    auto h = [](auto f) -> Handler { return f; };
    // Reads n numbers; durations (in seconds) are converted to whole servo ticks.
    auto numbers = [](Firmware& fw, Context& c, std::size_t n, double* out) {
        if (c.cmd.params.size() < n) {
            fw.pushError(c.session, ScpiError::MissingParameter,
                         "expected " + std::to_string(n) + " parameters");
            return false;
        }
        for (std::size_t i = 0; i < n; ++i)
            if (!fw.numberParam(c, i, out[i]))
                return false;
        return true;
    };
    // The four numbers of SEQ:STEP, SINE and TRI: more are refused with `expected`.
    auto fourNumbers = [numbers](Firmware& fw, Context& c, const char* expected, double* out) {
        if (c.cmd.params.size() > 4) {
            fw.pushError(c.session, ScpiError::ParameterNotAllowed, expected);
            return false;
        }
        return numbers(fw, c, 4, out);
    };
    // Durations are validated to 0..kMaxDurationS by the handlers; the clamp keeps the
    // conversion defined whatever reaches it.
    auto ticksOf = [](Firmware& fw, double seconds) {
        return static_cast<std::uint64_t>(
            std::llround(std::clamp(seconds, 0.0, kMaxDurationS) * fw.config_.servoRateHz));
    };
    auto durationsOk = [](Firmware& fw, Context& c, std::initializer_list<double> seconds) {
        for (double s : seconds)
            if (s > kMaxDurationS) {
                fw.pushError(c.session, ScpiError::DataOutOfRange,
                             "durations are limited to 1e6 s");
                return false;
            }
        return true;
    };
    auto wave = [fourNumbers, ticksOf, durationsOk](Sequence::Kind kind) {
        return [fourNumbers, ticksOf, durationsOk, kind](Firmware& fw, Context& c) {
            double v[4];
            if (!fourNumbers(fw, c, "expected OFFSET,AMPLITUDE,PERIOD,CYCLES", v))
                return;
            if (v[2] <= 0 || v[3] < 1 || v[3] > 1e6 || v[3] != std::floor(v[3])) {
                fw.pushError(c.session, ScpiError::DataOutOfRange,
                             "period must be > 0 s and cycles a whole number >= 1");
                return;
            }
            if (!durationsOk(fw, c, {v[2], v[2] * v[3]}))
                return;
            fw.startSequence(c, Sequence::wave(kind, v[0], v[1], ticksOf(fw, v[2]),
                                               static_cast<std::uint64_t>(v[3])));
        };
    };
    const std::vector<Entry> entries = {
        {{"SEQuence#", "STEP"},
         {},
         h([fourNumbers, ticksOf, durationsOk](Firmware& fw, Context& c) {
             double v[4];
             if (!fourNumbers(fw, c, "expected U0,U1,DELAY,HOLD", v))
                 return;
             if (v[2] < 0 || v[3] <= 0) {
                 fw.pushError(c.session, ScpiError::DataOutOfRange,
                              "delay must be >= 0 s and hold > 0 s");
                 return;
             }
             if (!durationsOk(fw, c, {v[2], v[3]}))
                 return;
             fw.startSequence(c, Sequence::step(v[0], v[1], ticksOf(fw, v[2]), ticksOf(fw, v[3])));
         })},
        {{"SEQuence#", "STAIRcase"},
         {},
         h([numbers, ticksOf, durationsOk](Firmware& fw, Context& c) {
             double v[4];
             if (!fw.paramsBetween(c, 5, 5, "expected START,STOP,INCREMENT,DWELL,UP|DOWN|UPDOWN"))
                 return;
             if (!numbers(fw, c, 4, v))
                 return;
             std::string dir;
             for (char ch : c.cmd.params[4])
                 dir.push_back(static_cast<char>(std::toupper(static_cast<unsigned char>(ch))));
             Sequence::Direction d = Sequence::Direction::Up;
             if (dir == "DOWN")
                 d = Sequence::Direction::Down;
             else if (dir == "UPDOWN" || dir == "UPDN")
                 d = Sequence::Direction::UpDown;
             else if (dir != "UP") {
                 fw.pushError(c.session, ScpiError::IllegalParameterValue,
                              "direction must be UP, DOWN or UPDOWN");
                 return;
             }
             if (v[3] < 0) {
                 fw.pushError(c.session, ScpiError::DataOutOfRange, "dwell must be >= 0 s");
                 return;
             }
             if (!durationsOk(fw, c, {v[3]}))
                 return;
             std::string why;
             auto seq = Sequence::staircase(v[0], v[1], v[2],
                                            std::max<std::uint64_t>(1, ticksOf(fw, v[3])), d, &why);
             if (!seq) {
                 fw.pushError(c.session, ScpiError::DataOutOfRange, why);
                 return;
             }
             fw.startSequence(c, *seq);
         })},
        {{"SEQuence#", "SINE"}, {}, h(wave(Sequence::Kind::Sine))},
        {{"SEQuence#", "TRIangle"}, {}, h(wave(Sequence::Kind::Triangle))},
        {{"SEQuence#", "ABORt"}, {}, h([](Firmware& fw, Context& c) {
             if (!fw.requireParams(c, 0))
                 return;
             Channel& ch = fw.channels_[c.channel];
             if (ch.sequenceState == Channel::SeqState::Running)
                 ch.sequenceState = Channel::SeqState::Aborted;
         })},
        {{"SEQuence#", "STATe"},
         h([](Firmware& fw, Context& c) {
             static const char* names[] = {"IDLE", "RUNNING", "DONE", "ABORTED"};
             fw.finishSequenceIfOver(fw.channels_[c.channel]);
             c.response = names[static_cast<int>(fw.channels_[c.channel].sequenceState)];
         }),
         {}},
        {{"SEQuence#", "PROGress"},
         h([](Firmware& fw, Context& c) {
             Channel& ch = fw.channels_[c.channel];
             fw.finishSequenceIfOver(ch);
             double p = 0;
             if (ch.sequence) {
                 if (ch.sequenceState == Channel::SeqState::Done)
                     p = 1;
                 else
                     p = std::min(1.0, static_cast<double>(fw.ticks_ - ch.sequenceStart) /
                                           static_cast<double>(ch.sequence->durationTicks()));
             }
             c.response = formatNumber(p, 6);
         }),
         {}},
    };
    table_.insert(table_.end(), entries.begin(), entries.end());
}

void Firmware::addSafetyCommands() {
    auto h = [](auto f) -> Handler { return f; };
    const std::vector<Entry> entries = {
        {{"SYSTem", "LOCK"},
         h([](Firmware& fw, Context& c) {
             c.response = fw.lockHolder_ == fw.sessionId(c.session) ? "1" : "0";
         }),
         h([](Firmware& fw, Context& c) {
             bool on = false;
             if (!fw.boolSetting(c, on))
                 return;
             const int me = fw.sessionId(c.session);
             if (on) {
                 if (!fw.mayControl(me)) {
                     fw.pushError(c.session, ScpiError::CommandProtected,
                                  "another connection holds control");
                     return;
                 }
                 fw.lockHolder_ = me;
                 fw.lastCommand_ = std::chrono::steady_clock::now();
             } else if (fw.lockHolder_ == me) {
                 fw.lockHolder_ = 0;
             } else if (fw.lockHolder_ != 0) {
                 // Only the holder releases it: a silent "No error" had read as released.
                 fw.pushError(c.session, ScpiError::CommandProtected,
                              "another connection holds control: only it releases it");
             }
         }),
         false},
        {{"SYSTem", "LOCK", "OWNer"},
         h([](Firmware& fw, Context& c) {
             const int me = fw.sessionId(c.session);
             c.response = fw.lockHolder_ == 0 ? "NONE" : fw.lockHolder_ == me ? "SELF" : "OTHER";
         }),
         {}},
        {{"SYSTem", "WDOG"},
         h([](Firmware& fw, Context& c) { c.response = formatNumber(fw.config_.watchdogS, 3); }),
         h([](Firmware& fw, Context& c) {
             double v = 0;
             if (fw.numberSetting(c, {0, 3600}, "watchdog must be 0 (off) to 3600 s", v))
                 fw.config_.watchdogS = v;
         })},
        {{"SYSTem", "WDOG", "STATe"},
         h([](Firmware& fw, Context& c) {
             c.response = fw.config_.watchdogS <= 0 ? "OFF"
                          : fw.watchdogTripped_     ? "TRIPPED"
                                                    : "ARMED";
         }),
         {}},
        {{"SYSTem", "ESTop"},
         {},
         h([](Firmware& fw, Context& c) {
             if (!fw.requireParams(c, 0))
                 return;
             fw.rampAllToZero();
             fw.queueEventToAll(ScpiError::EmergencyStop,
                                "emergency stop: every output ramped to 0 V");
         }),
         false},
        {{"SYSTem", "AUTH"},
         {},
         h([](Firmware& fw, Context& c) {
             if (!fw.requireParams(c, 1))
                 return;
             const auto token = protocol::parseScpiString(c.cmd.params[0]);
             const std::string given = token ? *token : c.cmd.params[0];
             if (fw.config_.token.empty() || given == fw.config_.token) {
                 c.session.authenticated = true;
             } else {
                 c.session.authenticated = false;
                 fw.pushError(c.session, ScpiError::CommandProtected, "wrong token");
             }
         }),
         false},
        {{"SOURce#", "SLEW"},
         h([](Firmware& fw, Context& c) {
             const double codesPerTick = fw.channels_[c.channel].slewCodesPerTick;
             c.response = formatNumber(codesPerTick * kVoltsPerCode * fw.config_.servoRateHz, 3);
         }),
         h([](Firmware& fw, Context& c) {
             double v = 0;
             if (!fw.numberSetting(c, {0, 1e6, true}, "slew must be > 0 and <= 1e6 V/s", v))
                 return;
             Channel& ch = fw.channels_[c.channel];
             ch.slewCodesPerTick = v / kVoltsPerCode / fw.config_.servoRateHz;
             // (In the cascade form the Pid's output is a target: the DAC's slew alone.)
             if (!ch.cascadeActive) {
                 control::PidLimits limits = ch.pid.limits();
                 limits.slewPerSecond = v / kVoltsPerCode;
                 ch.pid.setLimits(limits);
             }
         })},
    };
    table_.insert(table_.end(), entries.begin(), entries.end());
}

void Firmware::addServoCommands() {
    auto h = [](auto f) -> Handler { return f; };
    const std::vector<Entry> entries = {
        channelSwitchEntry({"SERVo#", "STATe"}, &Channel::closedLoop,
                           [](Firmware& fw, Context& c, Channel& ch, bool on) {
                               if (on) {
                                   // Bumpless: the loop starts from the present output and holds
                                   // the present position until the host moves the setpoint.
                                   ch.setpointCounts = ch.counts;
                                   ch.positionMode = false;
                                   ch.pid.reset(ch.dacCode, ch.counts);
                                   ch.shaper.reset(ch.setpointCounts);
                                   if (ch.hysteresisOn)
                                       ch.hysteresis.engage();
                               } else {
                                   // Open loop holds the last output.
                                   ch.targetCode = fw.outputCode(ch);
                                   fw.endMoves(c.channel);
                               }
                               ch.closedLoop = on;
                               ch.arrivalPending = false;
                               if (on)
                                   ch.motion.reset(fw.setpointNm(ch));
                           }),
        {{"SERVo#", "COUNts"},
         h([](Firmware& fw, Context& c) {
             c.response = formatNumber(fw.channels_[c.channel].setpointCounts, 3);
         }),
         h([](Firmware& fw, Context& c) {
             double v = 0;
             if (!fw.numberSetting(c, {-1e7, 1e7}, "setpoint beyond +-1e7 counts", v))
                 return;
             const Channel& ch = fw.channels_[c.channel];
             // A step of the setpoint (the paper's closed-loop step), within the limits.
             fw.moveCommand(c, fw.nmFromCounts(ch, v), true);
         })},
        {{"SERVo#", "POSition"},
         h([](Firmware& fw, Context& c) {
             const Channel& ch = fw.channels_[c.channel];
             c.response = formatNumber(ch.closedLoop ? fw.setpointNm(ch) : fw.heldNm(c.channel), 3);
         }),
         h([](Firmware& fw, Context& c) {
             double v = 0;
             if (fw.numberSetting(c, {-kPositionBoundNm, kPositionBoundNm},
                                  "setpoint beyond +-1 mm", v))
                 fw.moveCommand(c, v);
         })},
        {{"SERVo#", "PID"},
         h([](Firmware& fw, Context& c) {
             const control::PidGains& g = fw.channels_[c.channel].pid.gains();
             c.response = formatNumber(g.kp, 6) + "," + formatNumber(g.ki, 6) + "," +
                          formatNumber(g.kd, 6) + "," + formatNumber(g.n, 6);
         }),
         h([](Firmware& fw, Context& c) {
             if (!fw.paramsBetween(c, 3, 4, "expected KP,KI,KD[,N]"))
                 return;
             double v[4] = {0, 0, 0, fw.channels_[c.channel].pid.gains().n};
             for (std::size_t i = 0; i < c.cmd.params.size(); ++i)
                 if (!fw.numberParam(c, i, v[i]))
                     return;
             control::PidGains g = fw.channels_[c.channel].pid.gains();
             g.kp = v[0];
             g.ki = v[1];
             g.kd = v[2];
             g.n = v[3];
             const std::string why = control::validatePidGains(g);
             if (!why.empty()) {
                 fw.pushError(c.session, ScpiError::DataOutOfRange, why);
                 return;
             }
             fw.channels_[c.channel].pid.setGains(g);  // bumpless
         })},
        {{"SERVo#", "PID", "WEIGhts"},
         h([](Firmware& fw, Context& c) {
             const control::PidGains& g = fw.channels_[c.channel].pid.gains();
             c.response = formatNumber(g.b, 6) + "," + formatNumber(g.c, 6);
         }),
         h([](Firmware& fw, Context& c) {
             double b = 0, cw = 0;
             if (!fw.requireParams(c, 2) || !fw.numberParam(c, 0, b) || !fw.numberParam(c, 1, cw))
                 return;
             if (!(b >= 0 && b <= 1 && cw >= 0 && cw <= 1)) {
                 fw.pushError(c.session, ScpiError::DataOutOfRange,
                              "setpoint weights B,C must lie in 0..1");
                 return;
             }
             control::PidGains g = fw.channels_[c.channel].pid.gains();
             g.b = b;
             g.c = cw;
             fw.channels_[c.channel].pid.setGains(g);  // bumpless
         })},
        {{"SERVo#", "REFerence", "FILTer"},
         h([](Firmware& fw, Context& c) {
             const control::ReferenceFilter& f = fw.channels_[c.channel].referenceFilter;
             if (f.empty()) {
                 c.response = "\"\",\"\"";
                 return;
             }
             c.response = "\"" + control::referenceFilterText(f.setpoint) + "\",\"" +
                          control::referenceFilterText(f.feedforward) + "\"";
             for (const control::ShaperImpulse& i : f.impulses)
                 c.response += "," + ident::formatNumber(i.time, 12) + "," +
                               ident::formatNumber(i.amplitude, 15);
         }),
         h([](Firmware& fw, Context& c) {
             const auto& p = c.cmd.params;
             if (p.size() < 2 || p.size() % 2 != 0 ||
                 p.size() > 2 + 2 * control::kMaxShaperImpulses) {
                 fw.pushError(
                     c.session,
                     p.size() < 2 ? ScpiError::MissingParameter : ScpiError::ParameterNotAllowed,
                     "expected \"FR\",\"FU\"[,T1,A1,...] (up to " +
                         std::to_string(control::kMaxShaperImpulses) + " impulses)");
                 return;
             }
             control::ReferenceFilter f;
             const auto fr = protocol::parseScpiString(p[0]);
             const auto fu = protocol::parseScpiString(p[1]);
             if (!fr || !fu) {
                 fw.pushError(c.session, ScpiError::DataTypeError,
                              "the filters are quoted strings \"NUM/DEN[:DELAY]\"");
                 return;
             }
             if (!fr->empty() || !fu->empty()) {
                 std::string why;
                 const auto sp = control::parseReferenceFilterPart(*fr, &why);
                 const auto ff = sp ? control::parseReferenceFilterPart(*fu, &why) : std::nullopt;
                 if (!sp || !ff) {
                     fw.pushError(c.session, ScpiError::IllegalParameterValue, why);
                     return;
                 }
                 f.setpoint = *sp;
                 f.feedforward = *ff;
                 for (std::size_t i = 2; i + 1 < p.size(); i += 2) {
                     control::ShaperImpulse imp;
                     if (!fw.numberParam(c, i, imp.time) ||
                         !fw.numberParam(c, i + 1, imp.amplitude))
                         return;
                     f.impulses.push_back(imp);
                 }
             } else if (p.size() > 2) {
                 fw.pushError(c.session, ScpiError::ParameterNotAllowed, "impulses need filters");
                 return;
             }
             Channel& ch = fw.channels_[c.channel];
             control::ReferenceShaper next;
             try {
                 next = control::ReferenceShaper(f, 1.0 / fw.config_.servoRateHz);
             } catch (const std::invalid_argument& e) {
                 fw.pushError(c.session, ScpiError::DataOutOfRange, e.what());
                 return;
             }
             ch.referenceFilter = f;
             if (!ch.referenceOn)
                 return;
             if (f.empty()) {
                 // Clearing the filter of a running path switches it off.
                 ch.referenceOn = false;
                 next = control::ReferenceShaper();
             }
             if (ch.closedLoop)
                 control::switchReferencePath(ch.pid, ch.shaper, std::move(next), ch.setpointCounts,
                                              ch.counts);
             else
                 ch.shaper = std::move(next);
         })},
        channelSwitchEntry({"SERVo#", "REFerence", "STATe"}, &Channel::referenceOn,
                           [](Firmware& fw, Context& c, Channel& ch, bool on) {
                               if (on && ch.referenceFilter.empty()) {
                                   fw.pushError(c.session, ScpiError::SettingsConflict,
                                                "no reference filter set (SERV:REF:FILT first)");
                                   return;
                               }
                               control::ReferenceShaper next;
                               if (on)
                                   next = control::ReferenceShaper(ch.referenceFilter,
                                                                   1.0 / fw.config_.servoRateHz);
                               ch.referenceOn = on;
                               // Bumpless on a running loop: the path starts at rest at the present
                               // setpoint and the Pid continues from its present output.
                               if (ch.closedLoop)
                                   control::switchReferencePath(ch.pid, ch.shaper, std::move(next),
                                                                ch.setpointCounts, ch.counts);
                               else
                                   ch.shaper = std::move(next);
                           }),
    };
    table_.insert(table_.end(), entries.begin(), entries.end());
}

void Firmware::addRecorderCommands() {
    auto h = [](auto f) -> Handler { return f; };
    const std::vector<Entry> entries = {
        {{"RECord", "STATe"},
         h([](Firmware& fw, Context& c) { c.response = fw.recording_ ? "1" : "0"; }),
         h([](Firmware& fw, Context& c) {
             bool on = false;
             if (!fw.boolSetting(c, on))
                 return;
             fw.recording_ = on;
         }),
         false},
        {{"RECord", "DECimation"},
         h([](Firmware& fw, Context& c) { c.response = std::to_string(fw.recordDecimation_); }),
         h([](Firmware& fw, Context& c) {
             double v = 0;
             if (fw.numberSetting(c, {1, 100000, false, true},
                                  "decimation must be an integer 1..100000", v))
                 fw.recordDecimation_ = static_cast<std::uint64_t>(v);
         })},
        {{"RECord#", "COUNt"},
         h([](Firmware& fw, Context& c) {
             const Channel& ch = fw.channels_[c.channel];
             const std::uint64_t from = c.session.recorderRead[static_cast<std::size_t>(c.channel)];
             c.response = std::to_string(ch.recorder.end() - std::min(from, ch.recorder.end()));
         }),
         {}},
        {{"RECord#", "DATA"},
         h([](Firmware& fw, Context& c) {
             // REC<n>:DATA? [MAX]: a host on a slow line caps each reply so that it
             // arrives well inside its timeout.
             std::size_t limit = kMaxRecordsPerRead;
             if (c.cmd.params.size() > 1) {
                 fw.pushError(c.session, ScpiError::ParameterNotAllowed,
                              "expected at most one parameter, the record limit");
                 return;
             }
             if (c.cmd.params.size() == 1) {
                 double v = 0;
                 if (!fw.numberParam(c, 0, v))
                     return;
                 if (v < 1 || v > kMaxRecordsPerRead || v != std::floor(v)) {
                     fw.pushError(c.session, ScpiError::DataOutOfRange,
                                  "record limit " + c.cmd.params[0] + " outside 1.." +
                                      std::to_string(kMaxRecordsPerRead));
                     return;
                 }
                 limit = static_cast<std::size_t>(v);
             }
             std::uint64_t& from = c.session.recorderRead[static_cast<std::size_t>(c.channel)];
             c.response =
                 protocol::makeDefiniteBlock(fw.channels_[c.channel].recorder.read(from, limit));
         }),
         {},
         true,
         true},
    };
    table_.insert(table_.end(), entries.begin(), entries.end());
}

}  // namespace piezo::firmware
