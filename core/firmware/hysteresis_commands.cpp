// The hysteresis commands: a channel's Prandtl-Ishlinskii model (HYST:MOD), its exact
// inverse as feedforward (HYST:STAT) and open-loop positioning through it (SOUR:POS).

#include "firmware/dac.h"
#include "firmware/firmware.h"
#include "firmware/firmware_format.h"
#include "ident/transfer_function.h"

#include <cctype>
#include <cmath>
#include <string>
#include <vector>

namespace piezo::firmware {

using protocol::ScpiError;

void Firmware::setHysteresisOn(Channel& ch, bool on) {
    if (on == ch.hysteresisOn)
        return;
    ch.hysteresisOn = on;
    if (ch.closedLoop) {
        // Bumpless: the inverse continues the loop's memory and the Pid hands over from its
        // present output, whatever share of it the feedforward now takes or gives back.
        if (on)
            ch.hysteresis.engage();
        ch.pid.reset(ch.pid.output(), ch.counts);
    } else if (!on && ch.positionMode) {
        ch.targetCode = outputCode(ch);  // open loop holds the last output
        ch.positionMode = false;
    }
}

void Firmware::updateServoForm(Channel& ch) {
    const bool cascade = ch.closedLoop && ch.hysteresisOn && ch.hysteresis.hasModel() &&
                         ch.hysteresisMode == control::HysteresisMode::Cascade;
    if (cascade == ch.cascadeActive)
        return;
    ch.cascadeActive = cascade;
    control::PidLimits limits = ch.pid.limits();
    if (cascade) {
        // The Pid's output is a displacement: its limits are the targets the DAC reaches, and
        // it hands over from the one the present output gives (the DAC slews afterwards).
        limits = {ch.hysteresis.reachableMin(), ch.hysteresis.reachableMax(), 0.0};
        ch.pid.setLimits(limits);
        ch.hysteresis.engage();
        ch.pid.reset(ch.hysteresis.presentOutput(), ch.counts);
    } else {
        limits = {0.0, static_cast<double>(kDacMax), ch.slewCodesPerTick * config_.servoRateHz};
        ch.pid.setLimits(limits);
        ch.pid.reset(ch.dacCode, ch.counts);
    }
}

void Firmware::addHysteresisCommands() {
    auto h = [](auto f) -> Handler { return f; };
    const std::vector<Entry> entries = {
        {{"HYSTeresis#", "MODel"},
         h([](Firmware& fw, Context& c) {
             const control::PrandtlIshlinskii& m = fw.channels_[c.channel].hysteresis.model();
             // 17 significant digits: the read-back is the double that was sent.
             c.response = std::to_string(m.operators());
             if (m.operators() == 0)
                 return;
             c.response += "," + ident::formatNumber(m.offset(), 17);
             for (int i = 0; i < m.operators(); ++i)
                 c.response += "," + ident::formatNumber(m.thresholds()[i], 17) + "," +
                               ident::formatNumber(m.weights()[i], 17);
         }),
         h([](Firmware& fw, Context& c) {
             const auto& p = c.cmd.params;
             double count = 0;
             if (p.empty()) {
                 fw.pushError(c.session, ScpiError::MissingParameter,
                              "expected N,OFFSET,R0,W0,...,R(N-1),W(N-1) or 0");
                 return;
             }
             if (!fw.numberParam(c, 0, count))
                 return;
             if (count < 0 || count > control::kMaxHysteresisOperators ||
                 count != std::floor(count)) {
                 fw.pushError(c.session, ScpiError::DataOutOfRange,
                              "N must be 0.." + std::to_string(control::kMaxHysteresisOperators) +
                                  " operators, not " + p[0]);
                 return;
             }
             const auto n = static_cast<std::size_t>(count);
             const std::size_t expected = n == 0 ? 1 : 2 + 2 * n;
             if (!fw.paramsBetween(
                     c, expected, expected,
                     std::to_string(n) + " operators take " + std::to_string(expected) +
                         " values (N,OFFSET,R0,W0,...), not " + std::to_string(p.size())))
                 return;
             Channel& ch = fw.channels_[c.channel];
             if (n == 0) {
                 fw.setHysteresisOn(ch, false);
                 ch.hysteresis = control::HysteresisFeedforward();
                 return;
             }
             double offset = 0;
             if (!fw.numberParam(c, 1, offset))
                 return;
             std::vector<double> r(n), w(n);
             for (std::size_t i = 0; i < n; ++i)
                 if (!fw.numberParam(c, 2 + 2 * i, r[i]) || !fw.numberParam(c, 3 + 2 * i, w[i]))
                     return;
             const std::string why = control::validateHysteresisModel(r, w, offset, kDacMax);
             if (!why.empty()) {
                 fw.pushError(c.session, ScpiError::DataOutOfRange, why);
                 return;
             }
             // The model the channel holds already: nothing changes, its memory of the
             // outputs so far included (a host may send it before every run).
             const control::PrandtlIshlinskii& held = ch.hysteresis.model();
             if (held.thresholds() == r && held.weights() == w && held.offset() == offset)
                 return;
             // A new model starts with no memory, at rest at the present output; a running
             // feedforward switches to it without a bump.
             const bool on = ch.hysteresisOn;
             fw.setHysteresisOn(ch, false);
             ch.hysteresis = control::HysteresisFeedforward(
                 control::PrandtlIshlinskii(std::move(r), std::move(w), offset), ch.dacCode, 0.0,
                 static_cast<double>(kDacMax));
             if (on) {
                 const bool positioning = ch.positionMode;
                 fw.setHysteresisOn(ch, true);
                 ch.positionMode = positioning;
             }
         })},
        // On, it has a model (HYST:MOD 0 switches it off first).
        channelSwitchEntry({"HYSTeresis#", "STATe"}, &Channel::hysteresisOn,
                           [](Firmware& fw, Context& c, Channel& ch, bool on) {
                               if (on && !ch.hysteresis.hasModel()) {
                                   fw.pushError(c.session, ScpiError::SettingsConflict,
                                                "no hysteresis model set (HYST:MOD first)");
                                   return;
                               }
                               fw.setHysteresisOn(ch, on);
                           }),
        {{"SERVo#", "HYSTeresis", "MODE"},
         h([](Firmware& fw, Context& c) {
             c.response = fw.channels_[c.channel].hysteresisMode == control::HysteresisMode::Cascade
                              ? "CASCADE"
                              : "FEEDFORWARD";
         }),
         h([](Firmware& fw, Context& c) {
             if (!fw.requireParams(c, 1))
                 return;
             std::string word;
             for (char ch : c.cmd.params[0])
                 word.push_back(static_cast<char>(std::toupper(static_cast<unsigned char>(ch))));
             control::HysteresisMode mode;
             if (word == "FEEDFORWARD" || word == "FEED")
                 mode = control::HysteresisMode::Feedforward;
             else if (word == "CASCADE" || word == "CASC")
                 mode = control::HysteresisMode::Cascade;
             else {
                 fw.pushError(
                     c.session, ScpiError::IllegalParameterValue,
                     "hysteresis mode must be FEEDFORWARD or CASCADE, not " + c.cmd.params[0]);
                 return;
             }
             // Takes effect at the next tick, without a bump (updateServoForm).
             fw.channels_[c.channel].hysteresisMode = mode;
         })},
        {{"SOURce#", "POSition"},
         nmQuery(&Channel::positionCounts),
         h([](Firmware& fw, Context& c) {
             double nm = 0;
             if (!fw.numberSetting(c, {-kPositionBoundNm, kPositionBoundNm},
                                   "position beyond +-1 mm", nm))
                 return;
             Channel& ch = fw.channels_[c.channel];
             if (!ch.hysteresisOn) {
                 fw.pushError(c.session, ScpiError::SettingsConflict,
                              "open-loop positioning runs through the hysteresis inverse "
                              "(HYST:MOD and HYST:STAT ON first)");
                 return;
             }
             if (!fw.requireOpenLoop(c) || !fw.withinLimits(c, c.channel, nm))
                 return;
             if (!ch.positionMode) {
                 // From a voltage to positioning: the inverse continues the memory the
                 // outputs so far left.
                 ch.hysteresis.engage();
                 ch.positionMode = true;
             }
             ch.positionCounts = fw.countsFromNm(ch, nm);
         })},
    };
    table_.insert(table_.end(), entries.begin(), entries.end());
}

}  // namespace piezo::firmware
