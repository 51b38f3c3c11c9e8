// The two-degree-of-freedom design on the device: its SCPI commands (validated), bumpless
// switching between designs on a running servo, and the measured step on piezosim's
// `paper` profile against the design's prediction.
#include "control/reference_shaper.h"
#include "control/tuning.h"
#include "device/recorder_stream.h"
#include "experiment/procedures.h"
#include "firmware/firmware.h"
#include "support/device_helpers.h"
#include "support/in_process_device.h"
#include "support/piezosim_process.h"
#include "support/wait.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using namespace piezo;

namespace {

// The model piezoctl's closed-loop experiment predicts the paper profile with: eq. (1)
// with eq. (2)'s slope as its DC gain (counts per DAC code).
const ident::TransferFunction& model() {
    static const ident::TransferFunction g = experiment::paperClosedLoopModel();
    return g;
}

const control::TuningResult& design(control::TuningMethod m) {
    static const control::TuningResult twoDof =
        control::tunePid(model(), control::TuningMethod::TwoDof);
    static const control::TuningResult itae =
        control::tunePid(model(), control::TuningMethod::Itae);
    return m == control::TuningMethod::TwoDof ? twoDof : itae;
}

std::string num(double v) {
    return ident::formatNumber(v, 12);
}

using InProcess = test::InProcessDevice;
using test::designCommands;

}  // namespace

TEST(TwoDofDevice, ReferencePathCommandsAreValidatedAndReadBack) {
    InProcess d(100);
    const control::TuningResult& r = design(control::TuningMethod::TwoDof);
    ASSERT_TRUE(r.ok) << r.error;
    d.ask(designCommands(r));
    EXPECT_EQ(d.error(), "0,\"No error\"\n");
    EXPECT_EQ(d.ask("SERV1:REF:STAT?"), "1\n");
    EXPECT_EQ(d.ask("SERV1:PID:WEIG?"), "1.000000,1.000000\n");
    // The read-back is the filter that runs: parse it and compare.
    const std::string back = d.ask("SERV1:REF:FILT?");
    EXPECT_NE(back.find(control::referenceFilterText(r.reference.setpoint)), std::string::npos);
    EXPECT_NE(back.find(control::referenceFilterText(r.reference.feedforward)), std::string::npos);

    auto refused = [&](const std::string& line, const char* needle) {
        d.ask(line);
        const std::string e = d.error();
        EXPECT_NE(e.find(needle), std::string::npos) << line << " -> " << e;
    };
    refused("SERV1:PID:WEIG 1.5,0", "0..1");
    refused("SERV1:PID:WEIG 1", "-109");
    refused("SERV1:REF:FILT \"1/1,1\",\"0.5/1\",0,0.5,10,0.6", "sum to 1");
    refused("SERV1:REF:FILT \"1/1,-1\",\"0.5/1\"", "not stable");
    refused("SERV1:REF:FILT \"2/1,1\",\"0.5/1\"", "DC gain");
    refused("SERV1:REF:FILT \"1/1,1\",\"0.5/1\",0,1,20000,0", "impulse time");
    refused("SERV1:REF:FILT \"1/1,1\",\"0.5/1\",0", "-108");
    refused("SERV1:REF:FILT 1,2", "quoted");
    // Refusals leave the running path alone.
    EXPECT_EQ(d.ask("SERV1:REF:STAT?"), "1\n");
    EXPECT_EQ(d.ask("SERV1:REF:FILT?"), back);
    // Cleared, it is off, and cannot be switched on without a filter.
    d.ask("SERV1:REF:FILT \"\",\"\"");
    EXPECT_EQ(d.ask("SERV1:REF:STAT?"), "0\n");
    refused("SERV1:REF:STAT ON", "no reference filter");
}

// At 1 kHz (piezosim's default rate) the output of a moving loop changes by less than one
// DAC code per tick, so a switch that moved it by more would show.
TEST(TwoDofDevice, SwitchingBetweenDesignsIsBumplessAtRestAndWhileMoving) {
    InProcess d(1000);
    const control::TuningResult& twoDof = design(control::TuningMethod::TwoDof);
    const control::TuningResult& itae = design(control::TuningMethod::Itae);
    ASSERT_TRUE(twoDof.ok && itae.ok);
    d.ask("SOUR1:VOLT 20");
    d.fw.tick(400000);  // 400 s at rest at 20 V
    d.ask(designCommands(itae) + ";:SERV1:STAT ON");
    ASSERT_EQ(d.error(), "0,\"No error\"\n");
    d.fw.tick(10000);
    const double y0 = d.fw.channelStatus(0).counts;
    std::vector<int> codes;
    double worst = 0;
    auto run = [&](int ticks) {
        for (int k = 0; k < ticks; ++k) {
            d.fw.tick();
            codes.push_back(d.fw.channelStatus(0).dacCode);
        }
    };
    auto switchTo = [&](const std::string& line) {
        const int before = d.fw.channelStatus(0).dacCode;
        d.ask(line);
        ASSERT_EQ(d.error(), "0,\"No error\"\n") << line;
        d.fw.tick();
        const int after = d.fw.channelStatus(0).dacCode;
        worst = std::max(worst, std::abs(static_cast<double>(after - before)));
        codes.push_back(after);
    };
    // At rest: itae -> 2dof -> itae.
    switchTo(designCommands(twoDof));
    run(1000);
    switchTo(designCommands(itae));
    run(1000);
    // Moving: a 4 um step under itae, switched to 2dof 30 s into it, back 60 s later.
    d.ask("SERV1:COUN " + num(y0 + 16000));
    run(30000);
    switchTo(designCommands(twoDof));
    run(60000);
    switchTo(designCommands(itae));
    run(1000);
    EXPECT_LE(worst, 1.0) << "a switch moved the output by more than one DAC code";
    // ... while the loop was moving it: over the second before the mid-step switch.
    ASSERT_GT(codes.size(), 33000u);
    EXPECT_GT(std::abs(codes[32000] - codes[31000]), 10);
    EXPECT_GE(*std::min_element(codes.begin(), codes.end()), 0);
    EXPECT_LE(*std::max_element(codes.begin(), codes.end()), 65535);
}

namespace {

struct DeviceStep {
    control::StepMetrics metrics;
    double minVolts = 150, maxVolts = 0;
};

// A 4 um step (16000 counts) from a rising approach to 20 V, closed-loop with design r on
// piezosim (`profile`, 100 Hz servo, 400x real time, its default 12 counts of noise),
// recorded at 10 Hz over 600 s.
DeviceStep measureStep(const QString& profile, const control::TuningResult& r) {
    DeviceStep out;
    test::PiezosimProcess sim({"--profile", profile, "--speed", "400", "--rate", "100"});
    EXPECT_TRUE(sim.ok());
    if (!sim.ok())
        return out;
    auto client = test::connectClient(sim.address());
    auto ask = [&](const QString& cmd) { return test::askDevice(*client, cmd).text; };
    auto write = [&](const std::string& cmd) {
        const device::Reply w = test::askDevice(*client, QString::fromStdString(cmd), true);
        EXPECT_TRUE(w.ok) << cmd << ": " << w.text.toStdString();
    };
    write("SOUR1:VOLT 20");
    const double t0 = ask("SYST:TIME?").toDouble();
    EXPECT_TRUE(test::waitUntil([&] { return ask("SYST:TIME?").toDouble() - t0 >= 600.0; }, 20000));
    write(designCommands(r));
    write("SERV1:STAT ON");

    device::RecorderStream stream(*client, {1}, 10);  // 10 Hz records
    std::vector<device::Record> records;
    QObject::connect(&stream, &device::RecorderStream::records,
                     [&](int, const std::vector<device::Record>& b) {
                         records.insert(records.end(), b.begin(), b.end());
                     });
    stream.start();
    EXPECT_TRUE(test::waitUntil([&] { return records.size() > 20; }, 10000));
    const double y0 = ask("MEAS1:COUN?").toDouble();
    const double step = 16000;  // counts: 4 um; the feedforward peaks near 20 + 61 V
    const QString at = ask(QStringLiteral("SERV1:COUN %1;:SYST:TICK?").arg(y0 + step, 0, 'f', 3));
    const std::uint64_t tick0 = at.section(';', -1).toULongLong();
    const double duration = 600.0;
    EXPECT_TRUE(test::waitUntil(
        [&] { return !records.empty() && records.back().tick >= tick0 + 100 * duration; }, 30000));
    stream.stop();
    write("SERV1:STAT OFF;:SOUR1:VOLT 0");

    std::vector<const device::Record*> used;
    for (const auto& rec : records)
        if (rec.tick >= tick0 && rec.tick <= tick0 + 100 * duration)
            used.push_back(&rec);
    EXPECT_GT(used.size(), 5000u);
    control::LoopResponse m;
    const auto n = static_cast<Eigen::Index>(used.size());
    m.t.resize(n);
    m.r.resize(n);
    m.y.resize(n);
    m.u.resize(n);
    m.ts = 0.1;
    for (Eigen::Index k = 0; k < n; ++k) {
        const auto& rec = *used[static_cast<std::size_t>(k)];
        m.t(k) = static_cast<double>(rec.tick - tick0) / 100.0;
        m.r(k) = step;
        m.y(k) = rec.counts - y0;
        m.u(k) = rec.dacCode;
        out.minVolts = std::min(out.minVolts, rec.volts);
        out.maxVolts = std::max(out.maxVolts, rec.volts);
    }
    m.ym = m.y;
    out.metrics = control::stepMetrics(m);
    std::cout << profile.toStdString() << ": device settles in " << out.metrics.settlingTime
              << " s, overshoot " << out.metrics.overshootPercent << " %, undershoot "
              << out.metrics.undershootPercent << " %, " << out.minVolts << ".." << out.maxVolts
              << " V | predicted " << r.step.settlingTime << " s, " << r.step.overshootPercent
              << " %, " << r.step.undershootPercent << " %\n";
    return out;
}

}  // namespace

// The device runs the same reference path and Pid as the prediction: on a plant that is
// the model itself (piezosim's linear profile with the model's transfer function; sensor
// noise, integer DAC codes and counts, the recorder), the measured step settles within
// 15 % of the predicted one and within the design's limits.
TEST(TwoDofDevice, MeasuredStepOnTheModelsOwnPlantSettlesWithin15PercentOfThePrediction) {
    const control::TuningResult& r = design(control::TuningMethod::TwoDof);
    ASSERT_TRUE(r.ok) << r.error;
    std::string tf;
    for (std::size_t i = 0; i < model().num.size(); ++i)
        tf += (i ? "," : "") + ident::formatNumber(model().num[i], 17);
    tf += "/";
    for (std::size_t i = 0; i < model().den.size(); ++i)
        tf += (i ? "," : "") + ident::formatNumber(model().den[i], 17);
    const DeviceStep d = measureStep(QString::fromStdString("linear:" + tf), r);
    ASSERT_TRUE(std::isfinite(d.metrics.settlingTime));
    EXPECT_NEAR(d.metrics.settlingTime, r.step.settlingTime, 0.15 * r.step.settlingTime);
    EXPECT_LE(d.metrics.settlingTime, 150.0);
    EXPECT_LE(d.metrics.undershootPercent, 10.2 + 0.5);  // sensor noise: 12 of 16000 counts
    EXPECT_LE(d.metrics.overshootPercent, 5.0);
    EXPECT_GE(d.minVolts, 0.0);
    EXPECT_LT(d.maxVolts, 150.0);
}

// On the paper profile (hysteresis 12 % of the stroke, creep, amplifier) without the
// hysteresis inverse, eq. (1) is off: the feedforward's rise and fall run on different
// hysteresis branches, and the feedback (Ms <= 1.6) removes the difference only at its own
// pace, about 385 s and 20 % overshoot against 121 s (docs/control.md). With the PI inverse
// on the device and the design on the compensated plant, the step settles as predicted:
// test_hysteresis_device.cpp's TwoDofDesignOnTheCompensatedPlantSettlesAsPredicted.
TEST(TwoDofDevice, MeasuredStepOnThePaperProfileStaysSafeAndSettles) {
    const control::TuningResult& r = design(control::TuningMethod::TwoDof);
    ASSERT_TRUE(r.ok) << r.error;
    const DeviceStep d = measureStep(QStringLiteral("paper"), r);
    ASSERT_TRUE(std::isfinite(d.metrics.settlingTime));
    EXPECT_LT(d.metrics.settlingTime, 500.0);
    EXPECT_GE(d.minVolts, 0.0);
    EXPECT_LT(d.maxVolts, 150.0);
}
