// The coarse stick-slip axes of the virtual PC/104 (issue 20): the positioner model
// (core/plant/stick_slip.h) on its own, and the COARse commands through the firmware's
// command engine as a host sends them, with the simulator-only SIM:COAR:TRUE? as the
// judge of the operator's open-loop estimate (COAR:COUN?).
#include "firmware/firmware.h"
#include "plant/stick_slip.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

using piezo::firmware::Firmware;
using piezo::firmware::FirmwareConfig;
using piezo::plant::StickSlipAxis;
using piezo::plant::StickSlipParams;

namespace {

FirmwareConfig config(std::uint64_t seed = 1) {
    FirmwareConfig c;
    c.noiseRmsCounts = 0.0;
    c.watchdogS = 0.0;  // these tests tick faster than wall time; the watchdog has its own
    c.seed = seed;
    return c;
}

struct Device {
    explicit Device(const FirmwareConfig& c = config()) : fw(c), session(fw.openSession()) {}
    std::string ask(const std::string& line) {
        std::string r = fw.execute(session, line);
        if (!r.empty() && r.back() == '\n')
            r.pop_back();
        return r;
    }
    double truePosition(int axis) {
        return std::stod(ask("SIM:COAR" + std::to_string(axis) + ":TRUE?"));
    }
    long long count(int axis) { return std::stoll(ask("COAR" + std::to_string(axis) + ":COUN?")); }
    std::string state(int axis) { return ask("COAR" + std::to_string(axis) + ":STAT?"); }
    std::string error() { return ask("SYST:ERR?"); }
    /// Ticks until the axis is idle (at most `limit` ticks); the ticks it took.
    long runUntilIdle(int axis, long limit) {
        for (long t = 1; t <= limit; ++t) {
            fw.tick();
            if (state(axis).rfind("IDLE", 0) == 0)
                return t;
        }
        return -1;
    }
    Firmware fw;
    int session;
};

// The model's statement for a run of n forward then n backward steps at the reference
// amplitude, away from the end stops: the mean of the net displacement and its standard
// deviation (independent steps, each with the relative spread).
struct Prediction {
    double forwardMean, forwardSd, netMean, netSd;
};
Prediction predict(const StickSlipParams& p, int n) {
    const double f = p.stepNm, b = p.stepNm * p.backwardRatio;
    const double sf = p.relativeSpread * f, sb = p.relativeSpread * b;
    return {n * f, std::sqrt(n) * sf, n * (f - b), std::sqrt(n * (sf * sf + sb * sb))};
}

}  // namespace

// --- the positioner model -------------------------------------------------------------

TEST(StickSlipModel, StepLengthIsZeroUpToTheStickThresholdAndRisesAboveIt) {
    StickSlipParams p;
    StickSlipAxis axis(p, 1);
    EXPECT_EQ(axis.meanStepNm(+1, 0), 0.0);
    EXPECT_EQ(axis.meanStepNm(+1, p.thresholdVolts), 0.0);
    EXPECT_DOUBLE_EQ(axis.meanStepNm(+1, p.referenceVolts), p.stepNm);
    EXPECT_DOUBLE_EQ(axis.meanStepNm(-1, p.referenceVolts), p.stepNm * p.backwardRatio);
    const double mid = (p.thresholdVolts + p.referenceVolts) / 2;
    EXPECT_DOUBLE_EQ(axis.meanStepNm(+1, mid), p.stepNm / 2);
    EXPECT_GT(axis.meanStepNm(+1, 150), axis.meanStepNm(+1, p.referenceVolts));
    // Below the threshold nothing moves, whatever the number of periods.
    for (int i = 0; i < 1000; ++i)
        EXPECT_EQ(axis.step(+1, p.thresholdVolts * 0.9), 0.0);
    EXPECT_EQ(axis.positionNm(), p.startNm);
}

TEST(StickSlipModel, DocumentedDefaultsAreTypicalOfSemStickSlipPositioners) {
    // docs/architecture.md, "The coarse stick-slip axes": steps of tens to a few hundred
    // nm, a few mm of travel, a few to ~10 % between the directions, a few % from step to
    // step.
    const StickSlipParams p;
    EXPECT_TRUE(piezo::plant::validateStickSlipParams(p).empty());
    EXPECT_GE(p.stepNm, 10.0);
    EXPECT_LE(p.stepNm, 500.0);
    EXPECT_GE(p.travelNm, 1e6);
    EXPECT_LE(p.travelNm, 1e7);
    EXPECT_GE(1 - p.backwardRatio, 0.02);
    EXPECT_LE(1 - p.backwardRatio, 0.10);
    EXPECT_GE(p.relativeSpread, 0.01);
    EXPECT_LE(p.relativeSpread, 0.05);
}

TEST(StickSlipModel, StepsVaryByTheStatedSpreadAndAreDeterministicForASeed) {
    StickSlipParams p;
    StickSlipAxis a(p, 7), b(p, 7), c(p, 8);
    const int n = 4000;
    double sum = 0, sum2 = 0;
    bool differs = false;
    for (int i = 0; i < n; ++i) {
        const double s = a.step(+1, p.referenceVolts);
        EXPECT_EQ(s, b.step(+1, p.referenceVolts)) << "same seed, same steps";
        differs = differs || s != c.step(+1, p.referenceVolts);
        sum += s;
        sum2 += s * s;
    }
    EXPECT_TRUE(differs) << "another seed, other steps";
    const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
    EXPECT_NEAR(mean, p.stepNm, 4 * p.relativeSpread * p.stepNm / std::sqrt(n));
    EXPECT_NEAR(sd / mean, p.relativeSpread, 0.1 * p.relativeSpread);
}

TEST(StickSlipModel, TheEndStopsLoadShortensTheStepToNothingAtTheStop) {
    StickSlipParams p;
    p.relativeSpread = 0;
    p.startNm = p.travelNm / 2 - p.endStopZoneNm / 2;  // half-way into the load zone
    StickSlipAxis axis(p, 1);
    EXPECT_DOUBLE_EQ(axis.step(+1, p.referenceVolts), p.stepNm / 2);
    // Away from the stop there is no load: a full backward step.
    EXPECT_DOUBLE_EQ(axis.step(-1, p.referenceVolts), -p.stepNm * p.backwardRatio);
    for (int i = 0; i < 100000; ++i)
        axis.step(+1, p.referenceVolts);
    EXPECT_LE(axis.positionNm(), axis.upperStopNm());
    EXPECT_GT(axis.positionNm(), axis.upperStopNm() - 1e-6);
    EXPECT_LT(axis.step(+1, p.referenceVolts), 1e-9);
}

TEST(StickSlipModel, ParametersThatDescribeNoPositionerAreRefused) {
    auto refused = [](auto change) {
        StickSlipParams p;
        change(p);
        return !piezo::plant::validateStickSlipParams(p).empty();
    };
    EXPECT_TRUE(refused([](StickSlipParams& p) { p.stepNm = 0; }));
    EXPECT_TRUE(refused([](StickSlipParams& p) { p.referenceVolts = p.thresholdVolts; }));
    EXPECT_TRUE(refused([](StickSlipParams& p) { p.backwardRatio = 0; }));
    EXPECT_TRUE(refused([](StickSlipParams& p) { p.relativeSpread = -0.01; }));
    EXPECT_TRUE(refused([](StickSlipParams& p) { p.travelNm = std::nan(""); }));
    EXPECT_TRUE(refused([](StickSlipParams& p) { p.endStopZoneNm = p.travelNm; }));
    EXPECT_TRUE(refused([](StickSlipParams& p) { p.startNm = p.travelNm; }));
    EXPECT_THROW(StickSlipAxis(
                     [] {
                         StickSlipParams p;
                         p.stepNm = -1;
                         return p;
                     }(),
                     1),
                 std::invalid_argument);
}

// --- the COARse commands -------------------------------------------------------------

TEST(Coarse, ThousandForwardThenThousandBackEndWhereTheModelsAsymmetryPutsIt) {
    const StickSlipParams p;  // what every coarse axis of the virtual controller runs
    const int n = 1000;
    const Prediction expect = predict(p, n);
    Device d;
    const int axis = 4;  // M2 X
    ASSERT_EQ(d.ask("COAR4:FREQ 500;AMPL 100;FREQ?;AMPL?"), "500.000;100.000");
    const double start = d.truePosition(axis);
    EXPECT_EQ(start, 0.0) << "the slider starts in the middle of its travel";
    d.ask("COAR4:STEP 1000");
    EXPECT_EQ(d.state(axis), "MOVING,1000");
    EXPECT_EQ(d.runUntilIdle(axis, 10 * n), 2 * n) << "1000 steps at 500 Hz: 2 s at 1 kHz";
    const double forward = d.truePosition(axis) - start;
    EXPECT_EQ(d.count(axis), 1000);
    d.ask("COAR4:STEP -1000");
    EXPECT_EQ(d.state(axis), "MOVING,-1000");
    EXPECT_EQ(d.runUntilIdle(axis, 10 * n), 2 * n);
    const double net = d.truePosition(axis) - start;
    EXPECT_EQ(d.count(axis), 0) << "the open-loop estimate says: back where it started";
    EXPECT_EQ(d.error(), "0,\"No error\"");
    std::printf(
        "[coarse] 1000 forward: %.1f nm (model %.1f +- %.1f); then 1000 back: net %.1f nm "
        "(model %.1f +- %.1f nm, i.e. %.2f %% of the forward run)\n",
        forward, expect.forwardMean, expect.forwardSd, net, expect.netMean, expect.netSd,
        100 * net / forward);
    EXPECT_NEAR(forward, expect.forwardMean, 4 * expect.forwardSd);
    EXPECT_NEAR(net, expect.netMean, 4 * expect.netSd);
    EXPECT_GT(net, 0) << "backward steps are the shorter ones";
    EXPECT_LT(std::abs(net), forward / 4);
}

TEST(Coarse, OverManySeedsTheNetPositionHasTheModelsMeanAndSpread) {
    // The same run on 24 controllers with their own random steps: the nets scatter about
    // the model's mean with the model's standard deviation.
    const StickSlipParams p;
    const int n = 1000, runs = 24;
    const Prediction expect = predict(p, n);
    std::vector<double> nets;
    for (int seed = 1; seed <= runs; ++seed) {
        Device d(config(static_cast<std::uint64_t>(seed)));
        d.ask("COAR7:FREQ 500");
        d.ask("COAR7:STEP 1000");
        d.fw.tick(2 * n);
        d.ask("COAR7:STEP -1000");
        d.fw.tick(2 * n);
        ASSERT_EQ(d.state(7), "IDLE,0");
        nets.push_back(d.truePosition(7));
    }
    double mean = 0, var = 0;
    for (double x : nets)
        mean += x / runs;
    for (double x : nets)
        var += (x - mean) * (x - mean) / (runs - 1);
    const double sd = std::sqrt(var);
    std::printf(
        "[coarse] %d seeds: net %.1f nm mean, %.1f nm standard deviation (model %.1f, "
        "%.1f)\n",
        runs, mean, sd, expect.netMean, expect.netSd);
    EXPECT_NEAR(mean, expect.netMean, 4 * expect.netSd / std::sqrt(runs));
    EXPECT_GT(sd, 0.6 * expect.netSd);
    EXPECT_LT(sd, 1.5 * expect.netSd);
}

TEST(Coarse, AtTheEndStopTheStepsStopAdvancingWhileTheCountGoesOn) {
    Device d;
    const StickSlipParams p;
    d.ask("COAR2:FREQ 500;AMPL 100");
    // 2.5 mm from the middle to the stop at 100 nm per step is 25000 steps: 40000 drive it
    // well into the stop.
    d.ask("COAR2:STEP 40000");
    ASSERT_EQ(d.runUntilIdle(2, 100000), 80000);
    const double atStop = d.truePosition(2);
    const double stop = p.travelNm / 2;
    EXPECT_LE(atStop, stop);
    EXPECT_GT(atStop, stop - 1.0) << "within a nanometre of the stop";
    d.ask("COAR2:STEP 1000");
    d.fw.tick(2000);
    const double advance = d.truePosition(2) - atStop;
    std::printf(
        "[coarse] end stop: after 40000 steps %.3f nm (stop at %.0f nm); the next 1000 "
        "steps advance %.6f nm; count %lld\n",
        atStop, stop, advance, d.count(2));
    EXPECT_GE(advance, 0.0);
    EXPECT_LT(advance, 0.01) << "1000 steps at the stop: nothing (a free run makes 100 um)";
    EXPECT_EQ(d.count(2), 41000) << "the open-loop estimate counts every step the drive made";
    EXPECT_GT(static_cast<double>(d.count(2)) * p.stepNm - d.truePosition(2), 1.5e6)
        << "so the estimate is off by more than 1.5 mm: what the operator must know";
    // Away from the stop the slider moves freely at once.
    d.ask("COAR2:STEP -100");
    d.fw.tick(200);
    EXPECT_NEAR(atStop - d.truePosition(2), 100 * p.stepNm * p.backwardRatio,
                4 * std::sqrt(100.0) * p.relativeSpread * p.stepNm);
}

TEST(Coarse, EmergencyStopEndsACoarseRunWithinOneTick) {
    // At 500 Hz a step falls on every second tick; the E-stop arrives before each phase
    // of the period in turn, and no step may follow it.
    for (int offset = 0; offset < 4; ++offset) {
        Device d;
        d.ask("COAR5:FREQ 500;:COAR6:FREQ 250;:COAR5:STEP 100000;:COAR6:STEP -100000");
        d.fw.tick(1000 + offset);
        d.ask("SYST:EST");
        const long long count5 = d.count(5), count6 = d.count(6);
        const double true5 = d.truePosition(5), true6 = d.truePosition(6);
        EXPECT_EQ(d.state(5), "IDLE,0");
        EXPECT_EQ(d.state(6), "IDLE,0");
        int latency = 0;
        for (int t = 1; t <= 1000; ++t) {
            d.fw.tick();
            if (d.count(5) != count5 || d.count(6) != count6 || d.truePosition(5) != true5)
                latency = t;
        }
        if (offset == 0)
            std::printf(
                "[coarse] E-stop after 1000 ticks (count %lld and %lld): %d step(s) "
                "after it in the next 1000 ticks\n",
                count5, count6, latency);
        EXPECT_EQ(latency, 0) << "offset " << offset;
        EXPECT_EQ(d.truePosition(6), true6);
        EXPECT_EQ(d.error().substr(0, 4), "202,");
        EXPECT_GT(count5, 400);
        EXPECT_LT(count6, -200);
    }
}

TEST(Coarse, ResetAndLosingTheControllingConnectionStopEveryAxis) {
    Device d;
    d.ask("COAR1:STEP 500;:COAR12:STEP -500");
    d.fw.tick(100);
    EXPECT_EQ(d.ask("COAR1:STAT?;:COAR12:STAT?"), "MOVING,490;MOVING,-490");
    d.ask("*RST");
    EXPECT_EQ(d.ask("COAR1:STAT?;:COAR12:STAT?"), "IDLE,0;IDLE,0");
    d.fw.tick(100);
    EXPECT_EQ(d.count(1), 10) << "*RST stops; the count since zero stays";
    EXPECT_EQ(d.count(12), -10);
    EXPECT_EQ(d.ask("COAR1:FREQ?;AMPL?"), "100.000;100.000");

    const int host = d.fw.openSession();
    d.fw.execute(host, "SYST:LOCK ON;:COAR3:STEP 1000");
    d.fw.tick(50);
    d.fw.closeSession(host);  // the host died holding control
    EXPECT_EQ(d.state(3), "IDLE,0");
    d.fw.tick(100);
    EXPECT_EQ(d.count(3), 5);
}

TEST(Coarse, TheWatchdogStopsACoarseRunEvenWithEveryOutputAtZero) {
    FirmwareConfig c = config();
    c.watchdogS = 0.2;
    Device d(c);
    d.ask("COAR8:STEP 1000000");  // every fine channel stays at 0 V
    d.fw.tick(100);
    EXPECT_EQ(d.count(8), 10);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    d.fw.tick();  // the watchdog trips in this tick, before any step
    EXPECT_TRUE(d.fw.watchdogTripped());
    d.fw.tick(1000);
    EXPECT_EQ(d.count(8), 10);
    EXPECT_EQ(d.state(8), "IDLE,0");
    EXPECT_EQ(d.error().substr(0, 4), "201,");
}

TEST(Coarse, BadInputGetsTheErrorNamingWhatIsWrongAndNothingMoves) {
    Device d;
    d.ask("COAR1:FREQ 200;AMPL 80");
    const struct {
        const char* line;
        const char* code;
        const char* detail;
    } cases[] = {
        {"COAR1:STEP", "-109", "step count"},
        {"COAR1:STEP ten", "-104", "step count 'ten' is not a number"},
        {"COAR1:STEP INF", "-104", "step count 'INF' is not a number"},
        {"COAR1:STEP 1000001", "-222", "step count 1000001 outside -1000000..1000000"},
        {"COAR1:STEP -1e300", "-222", "step count -1e300 outside -1000000..1000000"},
        {"COAR1:STEP 2.5", "-222", "step count 2.5 is not a whole number"},
        {"COAR1:STEP 1,2", "-108", "step count"},
        {"COAR1:FREQ", "-109", "frequency"},
        {"COAR1:FREQ fast", "-104", "frequency 'fast' is not a number"},
        {"COAR1:FREQ 0.5", "-222", "frequency 0.5 Hz outside 1..500 Hz"},
        {"COAR1:FREQ 501", "-222", "frequency 501 Hz outside 1..500 Hz"},
        {"COAR1:AMPL", "-109", "amplitude"},
        {"COAR1:AMPL high", "-104", "amplitude 'high' is not a number"},
        {"COAR1:AMPL 150.5", "-222", "amplitude 150.5 V outside 0..150 V"},
        {"COAR1:AMPL -1", "-222", "amplitude -1 V outside 0..150 V"},
        {"COAR13:STEP 10", "-114", "channel 13 (1..12)"},
        {"COAR13:FREQ 100", "-114", "channel 13 (1..12)"},
        {"SIM:COAR13:TRUE?", "-114", "channel 13 (1..12)"},
        {"COAR1:STOP 3", "-108", "COAR:STOP takes no parameter"},
        {"COAR1:ZERO 0", "-108", "COAR:ZERO takes no parameter"},
        {"COAR1:STEP?", "-113", "no query form"},
        {"COAR1:COUN 5", "-113", "query only"},
        {"SIM:COAR1:TRUE 5", "-113", "query only"},
    };
    for (const auto& c : cases) {
        d.ask(c.line);
        const std::string e = d.error();
        EXPECT_EQ(e.substr(0, e.find(',')), c.code) << c.line << " -> " << e;
        EXPECT_NE(e.find(c.detail), std::string::npos) << c.line << " -> " << e;
        EXPECT_EQ(d.error(), "0,\"No error\"") << "one error per refusal: " << c.line;
    }
    d.fw.tick(5000);
    for (int axis = 1; axis <= 12; ++axis) {
        EXPECT_EQ(d.state(axis), "IDLE,0") << axis;
        EXPECT_EQ(d.count(axis), 0) << axis;
        EXPECT_EQ(d.truePosition(axis), 0.0) << axis;
    }
    EXPECT_EQ(d.ask("COAR1:FREQ?;AMPL?"), "200.000;80.000") << "refused values change nothing";
}

TEST(Coarse, KStepsAtFHzTakeKOverFSecondsOfDeviceTime) {
    const struct {
        double rate;
        long steps;
        double hz;
    } cases[] = {{1000, 250, 125}, {1000, 3, 1},       {1000, 100, 500}, {1000, 40, 333.3},
                 {1000, -60, 60},  {10000, 500, 5000}, {10000, 7, 3.5}};
    for (const auto& c : cases) {
        FirmwareConfig cfg = config();
        cfg.servoRateHz = c.rate;
        Device d(cfg);
        d.ask("COAR9:FREQ " + std::to_string(c.hz));
        const std::uint64_t t0 = d.fw.ticks();
        d.ask("COAR9:STEP " + std::to_string(c.steps));
        const long expected =
            static_cast<long>(std::ceil(std::abs(c.steps) * c.rate / c.hz - 1e-6));
        const long took = d.runUntilIdle(9, 2 * expected + 10);
        EXPECT_EQ(took, expected) << c.steps << " steps at " << c.hz << " Hz, rate " << c.rate;
        EXPECT_EQ(d.count(9), c.steps);
        const double deviceS = static_cast<double>(d.fw.ticks() - t0) / c.rate;
        EXPECT_NEAR(deviceS, std::abs(c.steps) / c.hz, 1.0 / c.rate);
    }
    // Half-way through, half the steps are done.
    Device d;
    d.ask("COAR9:FREQ 200;STEP 400");
    d.fw.tick(1000);
    EXPECT_EQ(d.count(9), 200);
    EXPECT_EQ(d.state(9), "MOVING,200");
}

TEST(Coarse, ARunCanBeStoppedReplacedAndItsCountZeroed) {
    Device d;
    d.ask("COAR10:FREQ 100;STEP 1000");
    d.fw.tick(500);
    EXPECT_EQ(d.count(10), 50);
    d.ask("COAR10:STOP");
    EXPECT_EQ(d.state(10), "IDLE,0");
    const double stopped = d.truePosition(10);
    d.fw.tick(500);
    EXPECT_EQ(d.truePosition(10), stopped);
    d.ask("COAR10:ZERO");
    EXPECT_EQ(d.count(10), 0);
    EXPECT_EQ(d.truePosition(10), stopped) << "zeroing moves nothing";
    d.ask("COAR10:STEP 30");
    d.fw.tick(100);           // 10 steps
    d.ask("COAR10:STEP -5");  // replaces the 20 left, timing continues
    EXPECT_EQ(d.state(10), "MOVING,-5");
    d.fw.tick(1000);
    EXPECT_EQ(d.count(10), 5);
    EXPECT_EQ(d.state(10), "IDLE,0");
    d.ask("COAR10:STEP 0");
    EXPECT_EQ(d.state(10), "IDLE,0");
    EXPECT_EQ(d.error(), "0,\"No error\"");
}

TEST(Coarse, BelowTheStickThresholdTheDriveCountsStepsButTheSliderStays) {
    const StickSlipParams p;
    Device d;
    d.ask("COAR11:FREQ 500;AMPL " + std::to_string(p.thresholdVolts) + ";STEP 200");
    d.fw.tick(400);
    EXPECT_EQ(d.count(11), 200);
    EXPECT_EQ(d.truePosition(11), 0.0);
    d.ask("COAR11:AMPL 60;STEP 200");  // half-way from the threshold to the reference
    d.fw.tick(400);
    EXPECT_NEAR(d.truePosition(11), 200 * p.stepNm / 2,
                4 * std::sqrt(200.0) * p.relativeSpread * p.stepNm / 2);
}

TEST(Coarse, TheAxesAreIndependentOfEachOtherAndOfTheFineStacks) {
    // Two controllers alike, the fine stack of channel 1 driven the same on both; only
    // one of them steps its coarse axis 1. The tip of the axis is coarse + fine: neither
    // part moves the other.
    Device stepped, still;
    for (Device* d : {&stepped, &still}) {
        d->ask("SOUR1:VOLT 50");
        d->fw.tick(200);
    }
    stepped.ask("COAR1:FREQ 500;STEP 500");
    for (int t = 0; t < 1000; ++t) {
        stepped.fw.tick();
        still.fw.tick();
        ASSERT_EQ(stepped.fw.channelStatus(0).counts, still.fw.channelStatus(0).counts) << t;
        ASSERT_EQ(stepped.fw.channelStatus(0).dacCode, still.fw.channelStatus(0).dacCode) << t;
    }
    EXPECT_EQ(stepped.count(1), 500);
    EXPECT_GT(stepped.truePosition(1), 40000.0);
    for (int axis = 2; axis <= 12; ++axis)
        EXPECT_EQ(stepped.truePosition(axis), 0.0) << axis;
    const double coarse = stepped.truePosition(1);
    stepped.ask("SOUR1:VOLT 0");
    stepped.fw.tick(500);
    EXPECT_EQ(stepped.truePosition(1), coarse) << "the stack does not move the coarse axis";
}

TEST(Coarse, TheSetFormsAreProtectedByTheControlLockAndTheQueriesAreNot) {
    Device d;
    const int other = d.fw.openSession();
    d.ask("SYST:LOCK ON");
    for (const char* line :
         {"COAR1:STEP 10", "COAR1:STOP", "COAR1:ZERO", "COAR1:FREQ 10", "COAR1:AMPL 10"}) {
        d.fw.execute(other, line);
        const std::string e = d.fw.execute(other, "SYST:ERR?");
        EXPECT_EQ(e.substr(0, 5), "-203,") << line;
    }
    EXPECT_EQ(d.fw.execute(other, "COAR1:STAT?;COUN?;FREQ?;AMPL?;:SIM:COAR1:TRUE?"),
              "IDLE,0;0;100.000;100.000;0.000\n");
    d.fw.tick(100);
    EXPECT_EQ(d.count(1), 0);
    // The E-stop is nobody's privilege: the observer stops the holder's coarse run.
    d.ask("COAR1:STEP 1000");
    d.fw.tick(50);
    d.fw.execute(other, "SYST:EST");
    EXPECT_EQ(d.state(1), "IDLE,0");
}
