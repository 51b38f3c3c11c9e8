// Hysteresis compensation on the virtual controller's own plant (core/plant's `stack`
// profile through PlantLoopAdapter), every model identified from the plant by stepping
// it: the figures docs/control.md reports for `piezoctl compensate --profile stack`.
#include "control/hysteresis_compensation.h"
#include "firmware/dac.h"
#include "plant/plant_loop_adapter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>

using namespace piezo;
using namespace piezo::control;

namespace {

std::size_t index(CompensationScheme s) {
    return static_cast<std::size_t>(s);
}

}  // namespace

TEST(PlantLoopAdapter, SendsDacCodesAndReadsCounts) {
    std::string error;
    const plant::Profile p = plant::makeProfile("stack", 1, 0.0, &error);
    ASSERT_FALSE(p.channels.empty()) << error;
    plant::PiezoPlant plant(p.channels.front(), 1e-4, 1);
    plant::PlantLoopAdapter adapter(plant);
    adapter.reset(0.0);
    // At rest at 0 V the sensor reads the profile's offset, rounded to counts.
    EXPECT_EQ(adapter.output(), std::round(p.channels.front().offsetCounts));
    adapter.step(1e9);  // beyond the DAC: clamped to full scale, as the DAC does
    EXPECT_EQ(adapter.lastCode(), firmware::kDacMax);
    adapter.step(-5.0);
    EXPECT_EQ(adapter.lastCode(), 0);
    adapter.step(1234.6);
    EXPECT_EQ(adapter.lastCode(), 1235);
    adapter.step(std::numeric_limits<double>::quiet_NaN());  // holds the last code
    EXPECT_EQ(adapter.lastCode(), 1235);
    EXPECT_EQ(adapter.output(), static_cast<double>(plant.counts()));
}

TEST(PlantCompensation, PiInverseBeatsTheLinearInverseFourTimesOnTheStackProfile) {
    CompensationStudyOptions o;
    ASSERT_TRUE(plant::compensationStudyPreset("stack", &o));
    const CompensationStudy st = plant::runProfileCompensationStudy("stack", 12.0, 1, o);
    ASSERT_TRUE(st.error.empty()) << st.error;
    std::cout << "stack: line " << st.slope << " u + " << st.intercept << ", PI fit "
              << st.fit.rmsErrorPercentOfRange << " % rms, step model " << st.model.model.toString()
              << "\nRMS tracking error, % of range:\n";
    for (int i = 0; i < 4; ++i) {
        const auto s = static_cast<CompensationScheme>(i);
        std::cout << "  " << compensationSchemeName(s) << ": " << st.errors[index(s)].rmsPercent
                  << " (drift " << st.driftPercent[index(s)] << ")\n";
    }
    const double linear = st.errors[index(CompensationScheme::LinearInverse)].rmsPercent;
    const double inverse = st.errors[index(CompensationScheme::HysteresisInverse)].rmsPercent;
    const double pid = st.errors[index(CompensationScheme::Pid)].rmsPercent;
    const double both = st.errors[index(CompensationScheme::PidWithHysteresisInverse)].rmsPercent;
    // The 12 % loop leaves the linear inverse a couple of per cent off.
    EXPECT_GT(linear, 1.0);
    EXPECT_LE(4.0 * inverse, linear);
    EXPECT_LT(pid, linear);  // the loop is stable on the plant and tracks
    EXPECT_LT(both, pid);    // the feedforward helps the PID too
    EXPECT_LT(both, inverse);
    // Cycled long enough for creep to repeat itself: the figures are steady-state ones.
    EXPECT_LT(st.driftPercent[index(CompensationScheme::HysteresisInverse)], 0.01);
}

TEST(PlantCompensation, OnThePaperProfileFeedforwardHelpsBothOpenAndClosedLoop) {
    // Eq. (1)'s dynamics at 20x its settling time, free-running at the paper's 10 ms.
    CompensationStudyOptions o;
    ASSERT_TRUE(plant::compensationStudyPreset("paper", &o));
    EXPECT_GE(o.period, 20 * 322.0);
    const CompensationStudy st = plant::runProfileCompensationStudy("paper", 12.0, 1, o);
    ASSERT_TRUE(st.error.empty()) << st.error;
    std::cout << "paper: step model " << st.model.model.toString() << " (fit "
              << st.model.figures.fitPercent << " %)\nRMS tracking error, % of range:\n";
    for (int i = 0; i < 4; ++i) {
        const auto s = static_cast<CompensationScheme>(i);
        std::cout << "  " << compensationSchemeName(s) << ": " << st.errors[index(s)].rmsPercent
                  << "\n";
    }
    // The step test finds eq. (1)'s shape: the right-half-plane zero and two stable poles.
    ASSERT_EQ(st.model.model.num.size(), 2u);
    EXPECT_LT(st.model.model.num[0], 0.0);
    EXPECT_TRUE(st.model.stable);
    const double linear = st.errors[index(CompensationScheme::LinearInverse)].rmsPercent;
    const double inverse = st.errors[index(CompensationScheme::HysteresisInverse)].rmsPercent;
    const double pid = st.errors[index(CompensationScheme::Pid)].rmsPercent;
    const double both = st.errors[index(CompensationScheme::PidWithHysteresisInverse)].rmsPercent;
    // Even at this rate the dynamics lag (the RHP zero and the poles) leaves a per cent or
    // so to the PI inverse, less than a quarter of the linear inverse's error.
    EXPECT_LT(3.0 * inverse, linear);
    EXPECT_LT(both, pid);
    EXPECT_LT(both, inverse);
}
