// The coarse stick-slip axes: COARse<n>:STEP/STOP/STATe?/COUNt?/ZERO/FREQuency/AMPLitude,
// numbered like the channels (the coarse positioner of channel n's manipulator axis), and
// the simulator-only SIMulation:COARse<n>:TRUE? that a real controller does not have.
// The steps are timed by the servo tick (CoarseAxis::tick); *RST, the E-stop, the
// watchdog and a lost controlling connection stop every axis (rampAllToZero).

#include "firmware/firmware.h"
#include "firmware/firmware_format.h"

#include <cmath>
#include <string>

namespace piezo::firmware {

using protocol::ScpiError;

void Firmware::addCoarseCommands() {
    // The axes are built with their commands (the constructor's one call into this file):
    // one positioner per channel, the same nominal parameters, each with its own random
    // steps, deterministic for the configuration's seed.
    coarse_.clear();
    coarse_.reserve(channels_.size());
    for (std::size_t c = 0; c < channels_.size(); ++c)
        coarse_.emplace_back(plant::StickSlipAxis(plant::StickSlipParams{},
                                                  config_.seed * 1000003ULL + 0x5C0A25EULL + c));

    auto h = [](auto f) -> Handler { return f; };
    // One parameter, named in every refusal: missing (-109), more than one (-108), not a
    // number (-104).
    auto number = [](Firmware& fw, Context& c, const std::string& name, const char* unit,
                     double& value) {
        if (c.cmd.params.empty()) {
            fw.pushError(c.session, ScpiError::MissingParameter, "expected the " + name + unit);
            return false;
        }
        if (c.cmd.params.size() > 1) {
            fw.pushError(c.session, ScpiError::ParameterNotAllowed,
                         "expected one parameter, the " + name + unit);
            return false;
        }
        const auto v = protocol::parseScpiNumber(c.cmd.params[0]);
        if (!v) {
            fw.pushError(c.session, ScpiError::DataTypeError,
                         name + " '" + c.cmd.params[0] + "' is not a number");
            return false;
        }
        value = *v;
        return true;
    };
    auto noParams = [](Firmware& fw, Context& c, const char* command) {
        if (c.cmd.params.empty())
            return true;
        fw.pushError(c.session, ScpiError::ParameterNotAllowed,
                     std::string(command) + " takes no parameter");
        return false;
    };
    const std::vector<Entry> entries = {
        {{"COARse#", "STEP"}, {}, h([number](Firmware& fw, Context& c) {
             double v = 0;
             if (!number(fw, c, "step count", " (signed: negative steps backward)", v))
                 return;
             const double limit = static_cast<double>(protocol::kCoarseMaxSteps);
             const std::string steps = std::to_string(protocol::kCoarseMaxSteps);
             // Range first (casting 1e300 is UB), then whole steps.
             if (!fw.accepted(c, v, {-limit, limit},
                              "step count {} outside -" + steps + ".." + steps) ||
                 !fw.accepted(c, v, {-limit, limit, false, true},
                              "step count {} is not a whole number"))
                 return;
             fw.coarse_[c.channel].start(static_cast<std::int64_t>(v));
         })},
        {{"COARse#", "STOP"}, {}, h([noParams](Firmware& fw, Context& c) {
             if (noParams(fw, c, "COAR:STOP"))
                 fw.coarse_[c.channel].stop();
         })},
        {{"COARse#", "ZERO"}, {}, h([noParams](Firmware& fw, Context& c) {
             if (noParams(fw, c, "COAR:ZERO"))
                 fw.coarse_[c.channel].count = 0;
         })},
        {{"COARse#", "STATe"},
         h([](Firmware& fw, Context& c) {
             const CoarseAxis& a = fw.coarse_[c.channel];
             c.response = a.moving() ? "MOVING," + std::to_string(a.direction * a.stepsLeft)
                                     : std::string("IDLE,0");
         }),
         {}},
        {{"COARse#", "COUNt"},
         h([](Firmware& fw, Context& c) {
             c.response = std::to_string(fw.coarse_[c.channel].count);
         }),
         {}},
        {{"COARse#", "FREQuency"},
         h([](Firmware& fw, Context& c) {
             c.response = formatNumber(fw.coarse_[c.channel].frequencyHz, 3);
         }),
         h([number](Firmware& fw, Context& c) {
             double v = 0;
             if (!number(fw, c, "frequency", " in Hz", v))
                 return;
             // The steps are timed by the servo tick: at most one every second tick.
             const double min = protocol::kCoarseMinFrequencyHz;
             const double max = protocol::coarseMaxFrequencyHz(fw.config_.servoRateHz);
             if (fw.accepted(c, v, {min, max},
                             "frequency {} Hz outside " + formatNumber(min, 0) + ".." +
                                 formatNumber(max, 0) + " Hz (1 Hz to half the servo rate)"))
                 fw.coarse_[c.channel].frequencyHz = v;
         })},
        {{"COARse#", "AMPLitude"},
         h([](Firmware& fw, Context& c) {
             c.response = formatNumber(fw.coarse_[c.channel].amplitudeVolts, 3);
         }),
         h([number](Firmware& fw, Context& c) {
             double v = 0;
             if (number(fw, c, "amplitude", " in V", v) &&
                 fw.accepted(
                     c, v, {protocol::kCoarseMinAmplitudeVolts, protocol::kCoarseMaxAmplitudeVolts},
                     "amplitude {} V outside 0..150 V"))
                 fw.coarse_[c.channel].amplitudeVolts = v;
         })},
        // Simulator only: where the slider really is, for tests that judge the open-loop
        // estimate. A real controller has no sensor on its coarse axes and answers -113.
        {{"SIMulation", "COARse#", "TRUE"},
         h([](Firmware& fw, Context& c) {
             c.response = formatNumber(fw.coarse_[c.channel].model.positionNm(), 3);
         }),
         {}},
    };
    table_.insert(table_.end(), entries.begin(), entries.end());
}

}  // namespace piezo::firmware
