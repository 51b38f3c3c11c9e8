// The hysteresis feedforward on the device: its SCPI commands (validated, read back),
// open-loop positioning through the exact PI inverse against eq. (2)'s line, bumpless
// switching under the servo, and a slow triangle tracked by PID + PI feedforward.
#include "control/reference_shaper.h"
#include "control/tuning.h"
#include "experiment/procedures.h"
#include "firmware/firmware.h"
#include "ident/estimator.h"
#include "ident/model_table.h"
#include "plant/piezo_plant.h"
#include "protocol/contract.h"
#include "support/in_process_device.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <tuple>

using namespace piezo;

namespace {

std::string num(double v) {
    return ident::formatNumber(v, 17);
}

using test::modelCommand;

// One paper channel in-process, and the mean reading over `seconds`, one sample per tick.
struct InProcess : test::InProcessDevice {
    using test::InProcessDevice::InProcessDevice;
    double average(double seconds) {
        const int n = static_cast<int>(std::lround(seconds * fw.servoRateHz()));
        double sum = 0;
        for (int k = 0; k < n; ++k) {
            fw.tick();
            sum += counts();
        }
        return sum / n;
    }
};

const control::PrandtlIshlinskii& paperModel() {
    return test::paperSteadyStateModel();
}

const char* kNoError = "0,\"No error\"\n";

}  // namespace

TEST(HysteresisDevice, ModelCommandsAreValidatedAndReadBackExactly) {
    InProcess d(100);
    EXPECT_EQ(d.ask("HYST1:MOD?"), "0\n");
    EXPECT_EQ(d.ask("HYST1:STAT?"), "0\n");
    auto refused = [&](const std::string& line, const char* needle) {
        d.ask(line);
        const std::string e = d.error();
        EXPECT_NE(e.find(needle), std::string::npos) << line << " -> " << e;
    };
    refused("HYST1:STAT ON", "no hysteresis model");
    refused("SOUR1:POS 5000", "HYST:STAT ON first");
    d.ask(modelCommand(paperModel()));
    ASSERT_EQ(d.error(), kNoError);
    // The read-back is the model, double for double.
    const std::string back = d.ask("HYST1:MOD?");
    EXPECT_EQ(back, modelCommand(paperModel()).substr(std::string("HYST1:MOD ").size()) + "\n");
    refused("HYST1:MOD 2,0,0,1,10", "take 6 values");
    refused("HYST1:MOD 2,0,0,1,10,0.1,7", "take 6 values");
    refused("HYST1:MOD 65,0", "0..64 operators");
    refused("HYST1:MOD 1.5,0,0,1", "0..64 operators");
    refused("HYST1:MOD 2,0,0,1,0,0.1", "ascend (operator 1)");
    refused("HYST1:MOD 2,0,0,0,10,0.1", "no inverse");
    refused("HYST1:MOD 2,0,0,1,10,-0.1", "(operator 1)");
    refused("HYST1:MOD 2,0,0,1,70000,0.1", "beyond the input range");
    refused("HYST1:MOD 2,x,0,1,10,0.1", "not a number");
    // Refusals leave the model alone.
    EXPECT_EQ(d.ask("HYST1:MOD?"), back);
    // The model it holds, sent again, changes nothing: positioned through it after a
    // motion, the channel keeps its output and its memory.
    d.ask("SOUR1:VOLT 120");
    d.run(10);
    d.ask("HYST1:STAT ON;:SOUR1:POS 9000");
    d.run(100);
    const int held = d.fw.channelStatus(0).dacCode;
    d.ask(modelCommand(paperModel()));
    EXPECT_EQ(d.error(), kNoError);
    d.run(10);
    EXPECT_EQ(d.fw.channelStatus(0).dacCode, held);
    EXPECT_EQ(d.ask("HYST1:STAT?"), "1\n");
    d.ask("HYST1:STAT OFF");
    d.ask("HYST1:STAT ON;:SOUR1:POS 5000");
    EXPECT_EQ(d.error(), kNoError);
    EXPECT_EQ(d.ask("SOUR1:POS?"), "5000.000\n");
    refused("SOUR1:POS 2e6", "beyond +-1 mm");
    d.ask("SERV1:STAT ON");
    refused("SOUR1:POS 6000", "closed loop");
    // *RST (as the E-stop and the watchdog) switches the feedforward off, the model stays.
    d.ask("SERV1:STAT OFF;:HYST1:STAT ON;*RST");
    EXPECT_EQ(d.ask("HYST1:STAT?"), "0\n");
    EXPECT_EQ(d.ask("HYST1:MOD?"), back);
    // Clearing the model switches the feedforward off.
    d.ask("SERV1:STAT OFF;:HYST1:MOD 0");
    EXPECT_EQ(d.error(), kNoError);
    EXPECT_EQ(d.ask("HYST1:STAT?"), "0\n");
    EXPECT_EQ(d.ask("HYST1:MOD?"), "0\n");
}

// Ten targets over the loop, approached alternately from below (from 0 V) and from above
// (from 150 V): eq. (2)'s line misses by up to half the loop's width, the exact inverse
// on the device by what creep has left after 400 s.
TEST(HysteresisDevice, OpenLoopPositioningThroughTheInverseBeatsTheLine) {
    InProcess d(100);
    d.ask(modelCommand(paperModel()) + ";:HYST1:STAT ON");
    ASSERT_EQ(d.error(), kNoError);
    const double nmPerCount = 0.25, offset = -2634.6;
    const double top = 1.3 * 65535 + offset;  // eq. (2) at 150 V
    double worstPi = 0, worstLine = 0;
    for (int i = 0; i < 10; ++i) {
        const double target = offset + (0.05 + 0.1 * i) * (top - offset);
        const bool fromBelow = i % 2 == 0;
        for (bool pi : {true, false}) {
            d.ask(fromBelow ? "SOUR1:VOLT 0" : "SOUR1:VOLT 150");
            d.run(100);
            if (pi)
                d.ask("SOUR1:POS " + num((target - offset) * nmPerCount));
            else
                d.ask("SOUR1:DAC " + std::to_string(std::lround((target - offset) / 1.3)));
            ASSERT_EQ(d.error(), kNoError);
            d.run(400);
            const double e = std::abs(d.average(5) - target) / (top - offset) * 100.0;
            (pi ? worstPi : worstLine) = std::max(pi ? worstPi : worstLine, e);
        }
    }
    std::cout << "worst open-loop error: PI inverse " << worstPi << " %, eq. (2) line " << worstLine
              << " % of the range\n";
    EXPECT_GT(worstLine, 3.0);  // the loop is 12 % wide
    EXPECT_LT(worstPi, 0.5);
    EXPECT_GT(worstLine, 4.0 * worstPi);
}

// Switching the feedforward on and off under a running servo moves the output by at most
// one DAC code, at rest and while the loop moves.
TEST(HysteresisDevice, SwitchingTheFeedforwardUnderTheServoIsBumpless) {
    InProcess d(1000);
    const control::TuningResult itae =
        control::tunePid(experiment::paperClosedLoopModel(), control::TuningMethod::Itae);
    ASSERT_TRUE(itae.ok) << itae.error;
    const control::PidGains& g = itae.gains;
    d.ask(modelCommand(paperModel()) + ";:SOUR1:VOLT 60");
    d.run(300);
    d.ask("SERV1:PID " + num(g.kp) + "," + num(g.ki) + "," + num(g.kd) + "," + num(g.n) +
          ";:SERV1:STAT ON");
    ASSERT_EQ(d.error(), kNoError);
    d.run(10);
    double worst = 0;
    auto toggle = [&](bool on) {
        const int before = d.fw.channelStatus(0).dacCode;
        d.ask(on ? "HYST1:STAT ON" : "HYST1:STAT OFF");
        ASSERT_EQ(d.error(), kNoError);
        d.fw.tick();
        worst = std::max(worst, std::abs(double(d.fw.channelStatus(0).dacCode - before)));
    };
    toggle(true);
    d.run(5);
    toggle(false);
    d.run(5);
    d.ask("SERV1:COUN " + num(d.counts() + 16000));
    d.run(20);
    const int moving = d.fw.channelStatus(0).dacCode;
    toggle(true);
    d.run(20);
    toggle(false);
    d.run(1);
    EXPECT_GT(std::abs(d.fw.channelStatus(0).dacCode - moving), 10);  // it was moving
    EXPECT_LE(worst, 1.0) << "a switch moved the output by more than one DAC code";
}

// A slow triangle (4 to 16 um, period 6440 s: 20 times eq. (1)'s settling time, as the
// host-side study runs it) in closed loop on the paper profile: the PI inverse as
// feedforward supplies the input the hysteresis asks for and the Pid corrects only what is
// left, so the tracking error is smaller than the Pid's alone.
TEST(HysteresisDevice, PidWithPiFeedforwardTracksATriangleBetterThanThePidAlone) {
    const control::TuningResult itae =
        control::tunePid(experiment::paperClosedLoopModel(), control::TuningMethod::Itae);
    ASSERT_TRUE(itae.ok) << itae.error;
    const control::PidGains& g = itae.gains;
    const double period = 6440;
    double rms[2] = {0, 0};
    for (int withFf = 0; withFf < 2; ++withFf) {
        InProcess d(100);
        d.ask(modelCommand(paperModel()) + ";:HYST1:STAT ON;:SOUR1:POS 4000");
        d.run(400);
        d.ask("SERV1:PID " + num(g.kp) + "," + num(g.ki) + "," + num(g.kd) + "," + num(g.n) +
              ";:SERV1:STAT ON" + (withFf ? "" : ";:HYST1:STAT OFF"));
        d.ask("SEQ1:TRI 10000,6000," + num(period) + ",2");
        ASSERT_EQ(d.error(), kNoError);
        d.run(period);  // the first period: the loop and creep settle into it
        double sum = 0;
        int n = 0;
        for (int k = 0; k < 100 * period; k += 10) {
            d.fw.tick(10);
            const double r = std::stod(d.ask("SERV1:POS?"));
            const double y = (d.counts() + 2634.6) * 0.25;
            sum += (r - y) * (r - y);
            ++n;
        }
        rms[withFf] = std::sqrt(sum / n) / 12000.0 * 100.0;
    }
    std::cout << "triangle tracking RMS error: PID " << rms[0] << " %, PID + PI feedforward "
              << rms[1] << " % of the 12 um stroke\n";
    EXPECT_LT(rms[1], rms[0]);
}

using test::designCommands;

namespace {

// A step through the device's exact PI inverse, SOUR:POS 5 -> 9 um after 600 s at rest at
// 5 um, recorded at 10 Hz for `seconds` (the step at 100 s): the input in counts of target,
// or in the codes of eq. (2)'s line (slope 1.3, intercept -2634.6) as StepExperiment
// records a step through the inverse.
ident::IdentData stepThroughTheInverse(const firmware::FirmwareConfig& c, int seconds,
                                       bool lineCodes) {
    firmware::Firmware fw(c);
    const int s = fw.openSession();
    fw.execute(s, modelCommand(paperModel()) + ";:HYST1:STAT ON;:SOUR1:POS 5000");
    fw.tick(60000);
    ident::IdentData step;
    step.ts = 0.1;
    step.u.resize(10 * seconds);
    step.y.resize(10 * seconds);
    auto input = [&](double nm) {
        const double counts = nm / 0.25 - 2634.6;
        return lineCodes ? (counts + 2634.6) / 1.3 : counts;
    };
    for (int k = 0; k < 100 * seconds; ++k) {
        if (k == 1000)
            fw.execute(s, "SOUR1:POS 9000");
        if (k % 10 == 0) {
            step.u(k / 10) = input(k < 1000 ? 5000 : 9000);
            step.y(k / 10) = fw.channelStatus(0).counts;
        }
        fw.tick();
    }
    return step;
}

}  // namespace

// Issue 14's paper-profile figure. Eq. (1) is the plant's linear part, but hysteresis and
// creep sit around it, and the 2dof design's feedforward (it overdrives the input up to
// 3x and back) runs up one branch and down another: designed on eq. (1), the device
// settles in ~385 s against 121 s predicted. With the PI inverse on, the plant the
// reference path sees is nearly linear; identified as an operator does (a step through
// the inverse, SOUR:POS, recorded at 10 Hz; 2 poles 1 zero; scaled by eq. (2)'s 1.3
// counts per code for the Pid, whose output bypasses the inverse), the 2dof design on
// that model settles on the device within 15 % of its prediction.
TEST(HysteresisDevice, TwoDofDesignOnTheCompensatedPlantSettlesAsPredicted) {
    firmware::FirmwareConfig c = InProcess::config(100);
    c.noiseRmsCounts = 12.0;  // piezosim's default
    const ident::IdentifiedModel compensated =
        ident::estimate(stepThroughTheInverse(c, 600, false), ident::Structure{2, 1, false});
    ASSERT_GT(compensated.figures.fitPercent, 95.0);
    ident::TransferFunction g = compensated.model;
    for (double& b : g.num)
        b *= 1.3;
    const control::TuningResult r = control::tunePid(g, control::TuningMethod::TwoDof);
    ASSERT_TRUE(r.ok) << r.error;

    firmware::Firmware device(c);
    const int d = device.openSession();
    device.execute(d, modelCommand(paperModel()) + ";:SOUR1:VOLT 20");
    device.tick(60000);
    device.execute(d, designCommands(r) + ";:SERV1:STAT ON;:HYST1:STAT ON");
    ASSERT_EQ(device.execute(d, "SYST:ERR?"), kNoError);
    device.tick(1000);
    const double y0 = device.channelStatus(0).counts;
    device.execute(d, "SERV1:COUN " + num(y0 + 16000));  // 4 um
    control::LoopResponse m;
    const int n = 60000;
    m.t.resize(n);
    m.r.resize(n);
    m.y.resize(n);
    m.u.resize(n);
    m.ts = 0.01;
    for (int k = 0; k < n; ++k) {
        device.tick();
        m.t(k) = k * 0.01;
        m.r(k) = 16000;
        m.y(k) = device.channelStatus(0).counts - y0;
        m.u(k) = device.channelStatus(0).dacCode;
    }
    m.ym = m.y;
    const control::StepMetrics measured = control::stepMetrics(m);
    std::cout << "2dof on the compensated plant (" << g.toString() << "): device settles in "
              << measured.settlingTime << " s, overshoot " << measured.overshootPercent
              << " %, undershoot " << measured.undershootPercent << " % | predicted "
              << r.step.settlingTime << " s, " << r.step.overshootPercent << " %, "
              << r.step.undershootPercent << " %\n";
    ASSERT_TRUE(std::isfinite(measured.settlingTime));
    EXPECT_NEAR(measured.settlingTime, r.step.settlingTime, 0.15 * r.step.settlingTime);
    EXPECT_LE(measured.settlingTime, 150.0);
    EXPECT_LE(measured.overshootPercent, 5.0);
    EXPECT_LE(m.u.maxCoeff(), 65535.0);
}

namespace {

// The plant the servo sees through the device's PI inverse: an open-loop step 5 -> 9 um by
// SOUR:POS, recorded at 10 Hz for 600 s, identified as 2 poles 1 zero (target counts ->
// counts).
ident::TransferFunction compensatedPlant(const firmware::FirmwareConfig& c) {
    return ident::estimate(stepThroughTheInverse(c, 600, false), ident::Structure{2, 1, false})
        .model;
}

struct MeasuredStep {
    control::StepMetrics metrics;
    double minCode = 0, maxCode = 0;
    std::string errors;
};

// A 4 um closed-loop step from rest at fromV, the inverse on in the given mode.
MeasuredStep closedLoopStep(const firmware::FirmwareConfig& c, const control::TuningResult& r,
                            const char* mode, double fromV, double stepCounts = 16000) {
    firmware::Firmware device(c);
    const int d = device.openSession();
    device.execute(d, modelCommand(paperModel()) + ";:SOUR1:VOLT " + num(fromV));
    device.tick(60000);
    device.execute(
        d, designCommands(r) + ";:SERV1:HYST:MODE " + mode + ";:SERV1:STAT ON;:HYST1:STAT ON");
    MeasuredStep out;
    out.errors = device.execute(d, "SYST:ERR?");
    device.tick(1000);
    const double y0 = device.channelStatus(0).counts;
    device.execute(d, "SERV1:COUN " + num(y0 + stepCounts));
    control::LoopResponse m;
    const int n = 80000;
    m.t.resize(n);
    m.r.resize(n);
    m.y.resize(n);
    m.u.resize(n);
    m.ts = 0.01;
    for (int k = 0; k < n; ++k) {
        device.tick();
        m.t(k) = k * 0.01;
        m.r(k) = stepCounts;
        m.y(k) = device.channelStatus(0).counts - y0;
        m.u(k) = device.channelStatus(0).dacCode;
    }
    m.ym = m.y;
    out.metrics = control::stepMetrics(m);
    out.minCode = m.u.minCoeff();
    out.maxCode = m.u.maxCoeff();
    return out;
}

}  // namespace

// Issue 22: the two ways the inverse joins the Pid (SERV:HYST:MODE), measured on the paper
// profile from rest at 0 V and at 20 V, the same 4 um step, each with the 2dof design on
// the plant identified through the inverse (feedforward: scaled by eq. (2)'s 1.3 counts
// per code, the Pid's output being codes; cascade: as identified, the Pid's output being
// target counts). The cascade lets the loop see the compensated plant at every operating
// point, so the 0 V start should lose most of its penalty. (The 10 um step, each
// form with its in-range design, is TenMicronStepThroughTheInverseSettlesAsPredicted.)
// Figures in docs/control.md, "Cascade or feedforward".
TEST(HysteresisDevice, CascadeAgainstFeedforwardFourMicronsWithTheDesignOfOld) {
    firmware::FirmwareConfig c = InProcess::config(100);
    c.noiseRmsCounts = 12.0;  // piezosim's default
    const ident::TransferFunction g = compensatedPlant(c);
    ident::TransferFunction gff = g;
    for (double& b : gff.num)
        b *= 1.3;
    const control::TuningResult ff = control::tunePid(gff, control::TuningMethod::TwoDof);
    const control::TuningResult cascade = control::tunePid(g, control::TuningMethod::TwoDof);
    ASSERT_TRUE(ff.ok) << ff.error;
    ASSERT_TRUE(cascade.ok) << cascade.error;
    struct Row {
        const char* mode;
        double fromV;
        const control::TuningResult* design;
        MeasuredStep m;
    };
    std::vector<Row> rows{{"FEEDFORWARD", 0, &ff, {}},
                          {"FEEDFORWARD", 20, &ff, {}},
                          {"CASCADE", 0, &cascade, {}},
                          {"CASCADE", 20, &cascade, {}}};
    std::cout << "compensated plant " << g.toString() << "\n";
    for (Row& row : rows) {
        row.m = closedLoopStep(c, *row.design, row.mode, row.fromV);
        EXPECT_EQ(row.m.errors, kNoError) << row.mode;
        std::cout << row.mode << " from " << row.fromV << " V: settles in "
                  << row.m.metrics.settlingTime << " s (predicted " << row.design->step.settlingTime
                  << " s), overshoot " << row.m.metrics.overshootPercent << " %, undershoot "
                  << row.m.metrics.undershootPercent << " %, DAC " << row.m.minCode << ".."
                  << row.m.maxCode << "\n";
        EXPECT_GE(row.m.minCode, 0);
        EXPECT_LE(row.m.maxCode, 65535);
    }
    const double ff0 = rows[0].m.metrics.settlingTime, ff20 = rows[1].m.metrics.settlingTime;
    const double c0 = rows[2].m.metrics.settlingTime, c20 = rows[3].m.metrics.settlingTime;
    std::cout << "0 V penalty: feedforward " << ff0 - ff20 << " s, cascade " << c0 - c20 << " s\n";
    ASSERT_TRUE(std::isfinite(ff20) && std::isfinite(c20));
    ASSERT_TRUE(std::isfinite(ff0) && std::isfinite(c0));
    // 4 um: the cascade shortens the 0 V start a little and is slower from 20 V.
    EXPECT_LT(c0, ff0);
    EXPECT_LT(ff20, c20);
    EXPECT_NEAR(ff20, ff.step.settlingTime, 0.15 * ff.step.settlingTime);
}

// SERV:HYST:MODE: its words (short and long, any case), the query, a bad word refused naming
// both, the power-on default (firmware::kDefaultHysteresisMode), and switching under a
// running loop with the inverse on moves the output by at most one DAC code.
TEST(HysteresisDevice, ModeCommandIsValidatedAndSwitchingItUnderTheServoIsBumpless) {
    InProcess dev(100);
    EXPECT_EQ(dev.ask("SERV1:HYST:MODE?"), "FEEDFORWARD\n");
    dev.ask("SERV1:HYST:MODE casc");
    EXPECT_EQ(dev.ask("SERV1:HYST:MODE?"), "CASCADE\n");
    EXPECT_EQ(dev.error(), kNoError);
    dev.ask("SERV1:HYST:MODE SIDEWAYS");
    const std::string e = dev.error();
    EXPECT_NE(e.find("FEEDFORWARD or CASCADE"), std::string::npos) << e;
    EXPECT_NE(e.find("SIDEWAYS"), std::string::npos) << e;
    EXPECT_EQ(dev.ask("SERV1:HYST:MODE?"), "CASCADE\n");
    dev.ask("SERV1:HYST:MODE FEEDFORWARD");
    // Under the servo, inverse on, at rest at 40 V with the paper's gains.
    dev.ask(modelCommand(paperModel()) + ";:SOUR1:VOLT 40");
    dev.run(600);
    dev.ask("SERV1:PID 0.25,0.005,1,100;:SERV1:STAT ON;:HYST1:STAT ON");
    dev.run(20);
    ASSERT_EQ(dev.error(), kNoError);
    for (const char* mode : {"CASCADE", "FEEDFORWARD", "CASCADE"}) {
        const double before = dev.fw.channelStatus(0).dacCode;
        dev.ask(std::string("SERV1:HYST:MODE ") + mode);
        double worst = 0;
        for (int k = 0; k < 200; ++k) {
            dev.fw.tick();
            worst = std::max(worst, std::abs(dev.fw.channelStatus(0).dacCode - before));
        }
        EXPECT_LE(worst, 1.0) << mode;
    }
    // A setpoint step in the cascade form is followed.
    const double y0 = dev.counts();
    dev.ask("SERV1:COUN " + num(y0 + 4000));
    dev.run(1500);
    EXPECT_NEAR(dev.counts(), y0 + 4000, 0.02 * 4000);
    EXPECT_NE(dev.error().find("On target"), std::string::npos) << "the move's arrival event";
}

// Issue 22's scenario on the in-process `paper` profile (100 Hz, 12 counts of noise): an
// open-loop step test 15322 -> 44927 codes (the paper's), identified as 2 poles 1 zero; its
// 2dof design for a 10 um step from rest at 0 V within 0..65535 codes; that step on the
// device without the inverse. Prints predicted and measured figures (through the inverse:
// TenMicronStepThroughTheInverseSettlesAsPredicted).
TEST(HysteresisDevice, TenMicronStepFromZeroVoltsWithTheInRangeDesign) {
    firmware::FirmwareConfig c = InProcess::config(100);
    c.noiseRmsCounts = 12.0;
    firmware::Firmware fw(c);
    const int s = fw.openSession();
    fw.execute(s, "SOUR1:DAC 15322");
    fw.tick(60000);
    ident::IdentData step;
    step.ts = 0.1;
    step.u.resize(8000);
    step.y.resize(8000);
    for (int k = 0; k < 80000; ++k) {
        if (k == 1000)
            fw.execute(s, "SOUR1:DAC 44927");
        if (k % 10 == 0) {
            step.u(k / 10) = k < 1000 ? 15322 : 44927;
            step.y(k / 10) = fw.channelStatus(0).counts;
        }
        fw.tick();
    }
    const ident::IdentifiedModel id = ident::estimate(step, ident::Structure{2, 1, false});
    const ident::TransferFunction g = id.model;
    control::TuningOptions o;
    o.restOutput = 0;
    o.step = 40000;
    const control::TuningResult r = control::tunePid(g, control::TuningMethod::TwoDof, o);
    ASSERT_TRUE(r.ok) << r.error;
    std::cout << "identified " << g.toString() << " (fit " << id.figures.fitPercent
              << " %); 2dof in range: " << r.note << "\n";
    EXPECT_FALSE(r.step.saturates()) << control::saturationText(r.step);

    firmware::Firmware device(c);
    const int d = device.openSession();
    device.execute(d, "SOUR1:VOLT 0");
    device.tick(60000);
    device.execute(d, designCommands(r) + ";:SERV1:STAT ON");
    ASSERT_EQ(device.execute(d, "SYST:ERR?"), kNoError);
    device.tick(100);
    const double y0 = device.channelStatus(0).counts;
    device.execute(d, "SERV1:COUN " + num(y0 + 40000));
    control::LoopResponse m;
    const int n = 100000;
    m.t.resize(n);
    m.r.resize(n);
    m.y.resize(n);
    m.u.resize(n);
    m.ts = 0.01;
    int atTop = 0, atBottom = 0;
    for (int k = 0; k < n; ++k) {
        device.tick();
        m.t(k) = k * 0.01;
        m.r(k) = 40000;
        m.y(k) = device.channelStatus(0).counts - y0;
        m.u(k) = device.channelStatus(0).dacCode;
        atTop += m.u(k) >= 65535 ? 1 : 0;
        atBottom += k > 0 && m.u(k) <= 0 ? 1 : 0;
    }
    m.ym = m.y;
    const control::StepMetrics measured = control::stepMetrics(m);
    std::cout << "10 um from 0 V, paper profile, no inverse: measured settling "
              << measured.settlingTime << " s, overshoot " << measured.overshootPercent
              << " %, undershoot " << measured.undershootPercent << " %, DAC " << m.u.minCoeff()
              << ".." << m.u.maxCoeff() << " (" << atTop * 0.01 << " s at 65535, "
              << atBottom * 0.01 << " s at 0) | predicted " << r.step.settlingTime << " s, "
              << r.step.overshootPercent << " %, " << r.step.undershootPercent << " %\n";
    EXPECT_EQ(atTop, 0) << "the measured input reached 65535";
}

namespace {

// A step test through the device's inverse as the operator runs it (StepExperiment with a PI
// model, the record's input in the sweep line's codes), identified over TABLE I's
// structures; the best fit.
ident::IdentifiedModel lineModelThroughTheInverse(const firmware::FirmwareConfig& c) {
    const ident::ModelTable table =
        ident::identifyTable(stepThroughTheInverse(c, 700, true), ident::paperStructures());
    EXPECT_FALSE(table.byFit.empty());
    return table.models.at(table.byFit.front());
}

}  // namespace

// Issue 22's Done-when on the in-process `paper` profile (100 Hz, 12 counts of noise): the
// plant identified through the inverse (best fit of TABLE I), a 2dof design for a 10 um
// step from rest at 0 V and at 20 V within the range the PI model leaves
// (designThroughInverse: the DAC's range as targets, and the targets the stack cannot come
// back to once it has risen), the design's commands with the form, the step on the device.
// Both forms settle within 10 % of their prediction and in <= 150 s.
TEST(HysteresisDevice, TenMicronStepThroughTheInverseSettlesAsPredicted) {
    firmware::FirmwareConfig c = InProcess::config(100);
    c.noiseRmsCounts = 12.0;
    const ident::IdentifiedModel id = lineModelThroughTheInverse(c);
    std::cout << "identified through the inverse: " << id.structure.label() << " "
              << id.model.toString() << " (fit " << id.figures.fitPercent << " %)\n";
    double settle[2][2] = {};  // [form][start]
    for (int start = 0; start < 2; ++start) {
        const double volts = start == 0 ? 0.0 : 20.0;
        const double restCode = protocol::voltsToCode(volts);
        const control::HysteresisTargetRange range =
            control::hysteresisTargetRange(paperModel(), restCode, 0, 65535);
        for (int form = 0; form < 2; ++form) {
            const auto mode =
                form == 0 ? control::HysteresisMode::Cascade : control::HysteresisMode::Feedforward;
            control::TuningOptions o;
            o.step = 40000;
            const control::InverseDesign d =
                control::designThroughInverse(id.model, 1.3, range, restCode, mode, o);
            const control::TuningResult r =
                control::tunePid(d.model, control::TuningMethod::TwoDof, d.options);
            ASSERT_TRUE(r.ok) << r.error;
            EXPECT_FALSE(r.step.saturates()) << control::saturationText(r.step);
            const char* word = form == 0 ? "CASCADE" : "FEEDFORWARD";
            const MeasuredStep m = closedLoopStep(c, r, word, volts, 40000);
            EXPECT_EQ(m.errors, kNoError) << word;
            std::cout << "10 um from " << volts << " V, " << word << ": measured "
                      << m.metrics.settlingTime << " s (predicted " << r.step.settlingTime
                      << " s), overshoot " << m.metrics.overshootPercent << " %, undershoot "
                      << m.metrics.undershootPercent << " %, DAC " << m.minCode << ".." << m.maxCode
                      << (r.rangeLimited.empty() ? "" : " | " + r.rangeLimited) << "\n";
            EXPECT_LT(m.maxCode, 65535) << word << " from " << volts << " V saturated";
            ASSERT_TRUE(std::isfinite(m.metrics.settlingTime)) << word;
            settle[form][start] = m.metrics.settlingTime;
            EXPECT_NEAR(m.metrics.settlingTime, r.step.settlingTime, 0.10 * r.step.settlingTime)
                << word << " from " << volts << " V";
            EXPECT_LE(m.metrics.settlingTime, 150.0) << word << " from " << volts << " V";
        }
    }
    std::cout << "0 V penalty: cascade " << settle[0][0] - settle[0][1] << " s, feedforward "
              << settle[1][0] - settle[1][1] << " s\n";
    // The two forms settle within a few per cent of each other from both starts: the 0 V
    // penalty of the designs of old was the targets the stack cannot come back to, not the
    // form. So the power-on default stays FEEDFORWARD (firmware::kDefaultHysteresisMode),
    // the form of every design the host makes.
    for (int start = 0; start < 2; ++start)
        EXPECT_NEAR(settle[0][start], settle[1][start], 0.05 * settle[1][start]);
}
