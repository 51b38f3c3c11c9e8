// The settings the controller keeps: IEEE 488.2 *SAV / *RCL (registers 0-9, in the state
// file, register 0 recalled at start), *LRN? and the register catalog. A register is the
// program of commands that restores each channel's settings, so recalling one runs it
// through the command engine: the same validation as a host's commands, nothing else.

#include "firmware/dac.h"
#include "firmware/firmware.h"
#include "firmware/firmware_format.h"
#include "firmware/state_file.h"
#include "ident/transfer_function.h"

#include <cmath>
#include <sstream>
#include <string>

namespace piezo::firmware {

using protocol::ScpiError;

namespace {

std::string full(double v) {  // the read-back is the double that was saved
    return ident::formatNumber(v, 17);
}

}  // namespace

std::string Firmware::channelSettings(int channel) const {
    const Channel& ch = channels_[static_cast<std::size_t>(channel)];
    const std::string n = std::to_string(channel + 1);
    const control::PidGains& g = ch.pid.gains();
    std::string s;
    auto line = [&s](const std::string& l) { s += l + "\n"; };
    line("SOUR" + n + ":SLEW " + full(ch.slewCodesPerTick * kVoltsPerCode * config_.servoRateHz));
    line("SERV" + n + ":PID " + full(g.kp) + "," + full(g.ki) + "," + full(g.kd) + "," + full(g.n));
    line("SERV" + n + ":PID:WEIG " + full(g.b) + "," + full(g.c));
    std::string filter = "SERV" + n + ":REF:FILT \"";
    if (!ch.referenceFilter.empty()) {
        filter += control::referenceFilterText(ch.referenceFilter.setpoint) + "\",\"" +
                  control::referenceFilterText(ch.referenceFilter.feedforward) + "\"";
        for (const control::ShaperImpulse& i : ch.referenceFilter.impulses)
            filter += "," + full(i.time) + "," + full(i.amplitude);
    } else {
        filter += "\",\"\"";
    }
    line(filter);
    line("SERV" + n + ":REF:STAT " + (ch.referenceOn ? "1" : "0"));
    const control::PrandtlIshlinskii& m = ch.hysteresis.model();
    std::string model = "HYST" + n + ":MOD " + std::to_string(m.operators());
    if (m.operators() > 0) {
        model += "," + full(m.offset());
        for (int i = 0; i < m.operators(); ++i)
            model += "," + full(m.thresholds()[static_cast<std::size_t>(i)]) + "," +
                     full(m.weights()[static_cast<std::size_t>(i)]);
    }
    line(model);
    line("HYST" + n + ":STAT " + (ch.hysteresisOn ? "1" : "0"));
    line("SERV" + n + ":HYST:MODE " +
         (ch.hysteresisMode == control::HysteresisMode::Cascade ? "CASCADE" : "FEEDFORWARD"));
    line("SERV" + n + ":VEL " + full(ch.motionLimits.velocity));
    line("SERV" + n + ":ACC " + full(ch.motionLimits.acceleration));
    line("SERV" + n + ":ONT:WIND " + full(ch.onTargetWindowNm));
    line("SERV" + n + ":ONT:TIME " + full(ch.onTargetTimeS));
    line("SERV" + n + ":LIM " + full(ch.limitMinNm) + "," + full(ch.limitMaxNm));
    if (static_cast<std::size_t>(channel) < coarse_.size()) {
        const CoarseAxis& axis = coarse_[static_cast<std::size_t>(channel)];
        line("COAR" + n + ":FREQ " + full(axis.frequencyHz));
        line("COAR" + n + ":AMPL " + full(axis.amplitudeVolts));
    }
    return s;
}

std::string Firmware::settingsProgram() const {
    std::string s;
    for (int c = 0; c < config_.channels; ++c)
        s += channelSettings(c);
    return s;
}

std::string Firmware::recallProgram(const std::string& program) {
    // Only what differs from the running settings is sent: recalling the register a channel
    // already runs changes nothing (a reference path or a PI model is not restarted).
    const std::string running = settingsProgram();
    std::istringstream lines(program);
    std::string line;
    int lineNo = 0;
    std::string failures;
    Session scratch;
    scratch.authenticated = true;
    scratch.recorderRead.assign(channels_.size(), 0);
    recalling_ = true;
    while (std::getline(lines, line)) {
        ++lineNo;
        if (line.empty() || running.find(line + "\n") != std::string::npos)
            continue;
        for (const protocol::ScpiUnit& unit : protocol::parseScpiLine(line)) {
            std::string response;
            runUnit(scratch, unit, response);
        }
        if (!scratch.errors.empty()) {
            if (failures.empty())
                failures = "line " + std::to_string(lineNo) + " (" + line.substr(0, 40) +
                           (line.size() > 40 ? "..." : "") +
                           ") refused: " + scratch.errors.front().render();
            scratch.errors.clear();
        }
    }
    recalling_ = false;
    return failures;
}

void Firmware::loadStateFile() {
    if (config_.stateFile.empty())
        return;
    const std::string& path = config_.stateFile;
    bool exists = false;
    const std::string why = readStateFile(path, &registers_, &exists);
    if (!why.empty()) {
        const std::string aside = setStateFileAside(path);
        startupNotices_.push_back(
            "state file " + why + ": ignored" +
            (aside.empty() ? " (it could not be set aside)" : ", set aside as " + aside) +
            "; started with default settings");
        registers_.fill(std::nullopt);
        return;
    }
    if (!exists || !registers_[0])
        return;  // a clean start, as on the first day: nothing to say
    const std::string failed = recallProgram(*registers_[0]);
    startupNotices_.push_back(failed.empty()
                                  ? "recalled register 0 of " + path + " (*RCL 0)"
                                  : "recalled register 0 of " + path + " in part: " + failed);
}

void Firmware::addStateCommands() {
    auto h = [](auto f) -> Handler { return f; };
    auto registerParam = [](Firmware& fw, Context& c, std::size_t* reg) {
        double v = 0;
        if (!fw.numberSetting(c, {0, kStateRegisters - 1, false, true},
                              "register {} outside 0.." + std::to_string(kStateRegisters - 1), v))
            return false;
        *reg = static_cast<std::size_t>(v);
        return true;
    };
    auto joined = [](const std::string& program) {  // one program line: "A;:B;:C"
        std::string s;
        std::istringstream lines(program);
        std::string line;
        while (std::getline(lines, line))
            if (!line.empty())
                s += (s.empty() ? "" : ";:") + line;
        return s;
    };
    const std::vector<Entry> entries = {
        {{"*SAV"}, {}, h([registerParam](Firmware& fw, Context& c) {
             std::size_t reg = 0;
             if (!registerParam(fw, c, &reg))
                 return;
             StateRegisters next = fw.registers_;
             next[reg] = fw.settingsProgram();
             if (!fw.config_.stateFile.empty()) {
                 // The disk is written without the firmware's lock: the servo never waits
                 // for it. Nothing here is touched meanwhile but registers_, of which only
                 // this register is taken over below.
                 std::string why;
                 if (auto* held = fw.lineLock_) {
                     held->unlock();
                     why = writeStateFile(fw.config_.stateFile, next);
                     held->lock();
                     fw.lineLock_ = held;
                 } else {
                     why = writeStateFile(fw.config_.stateFile, next);
                 }
                 if (!why.empty()) {
                     fw.pushError(c.session, ScpiError::ExecutionError,
                                  "register " + std::to_string(reg) + " not saved: " + why);
                     return;
                 }
             }
             fw.registers_[reg] = std::move(next[reg]);
         })},
        {{"*RCL"}, {}, h([registerParam](Firmware& fw, Context& c) {
             std::size_t reg = 0;
             if (!registerParam(fw, c, &reg))
                 return;
             if (!fw.registers_[reg]) {
                 fw.pushError(c.session, ScpiError::SettingsConflict,
                              "register " + std::to_string(reg) + " is empty (*SAV " +
                                  std::to_string(reg) + " first)");
                 return;
             }
             const std::string failed = fw.recallProgram(*fw.registers_[reg]);
             if (!failed.empty())
                 fw.pushError(c.session, ScpiError::ExecutionError,
                              "register " + std::to_string(reg) + " recalled in part: " + failed);
         })},
        {{"*LRN"},
         h([joined](Firmware& fw, Context& c) { c.response = joined(fw.settingsProgram()); }),
         {}},
        {{"SYSTem", "REGister", "CATalog"},
         h([](Firmware& fw, Context& c) {
             std::string s;
             for (std::size_t r = 0; r < fw.registers_.size(); ++r)
                 if (fw.registers_[r])
                     s += (s.empty() ? "" : ",") + std::to_string(r);
             c.response = s.empty() ? "NONE" : s;
         }),
         {}},
        {{"SYSTem", "REGister"},
         h([registerParam, joined](Firmware& fw, Context& c) {
             std::size_t reg = 0;
             if (!registerParam(fw, c, &reg))
                 return;
             if (!fw.registers_[reg]) {
                 fw.pushError(c.session, ScpiError::SettingsConflict,
                              "register " + std::to_string(reg) + " is empty");
                 return;
             }
             c.response = joined(*fw.registers_[reg]);
         }),
         {},
         true,
         true},
        {{"SYSTem", "STATe", "FILE"},
         h([](Firmware& fw, Context& c) { c.response = "\"" + fw.config_.stateFile + "\""; }),
         {}},
    };
    table_.insert(table_.end(), entries.begin(), entries.end());
}

}  // namespace piezo::firmware
