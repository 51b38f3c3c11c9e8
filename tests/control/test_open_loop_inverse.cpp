// Open-loop positioning through eq. (7) and its verification (eqs. 8-9).
#include "control/open_loop_inverse.h"
#include "support/paper_models.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace piezo;
using namespace piezo::control;

TEST(OpenLoopInverse, Eq7WithThePrintedAndTheTrueDcGain) {
    // The paper divides by 1.332267 (a misprint of 1.32267) and prints u = 44927 for
    // y = 57220: the inverse reproduces the printed number with the printed gain.
    EXPECT_NEAR(*OpenLoopInverse::fromLine(1.332267, -2634.6).inputFor(57220), 44927, 0.5);
    const ident::TransferFunction eq1 = piezo::test::eq1();
    const auto viaModel = OpenLoopInverse::fromDcGain(eq1, -2634.6);
    EXPECT_NEAR(*viaModel.inputFor(57220), (57220 + 2634.6) / 1.32267, 0.5);
    // Through eq. (2)'s steady-state line instead.
    EXPECT_NEAR(*OpenLoopInverse::fromLine(1.3, -2634.6).inputFor(57220), 46042.0, 0.5);
}

TEST(OpenLoopInverse, PolynomialIsInvertedOnItsMonotonicRange) {
    // y = 0.001 u^2 + 1.2 u - 2000 on [0, 65535].
    const auto inv = OpenLoopInverse::fromPolynomial({0.001, 1.2, -2000}, 0, 65535);
    ASSERT_TRUE(inv.valid()) << inv.error();
    for (double u : {0.0, 1234.5, 30000.0, 65535.0})
        EXPECT_NEAR(*inv.inputFor(inv.outputFor(u)), u, 1e-6);
    EXPECT_FALSE(inv.inputFor(inv.outputFor(70000)).has_value());
    EXPECT_DOUBLE_EQ(inv.clampedInputFor(inv.outputFor(70000)), 65535);
    EXPECT_DOUBLE_EQ(inv.clampedInputFor(-1e9), 0);
    EXPECT_FALSE(OpenLoopInverse::fromPolynomial({-0.001, 1.2, 0}, 0, 65535).valid());
    EXPECT_FALSE(OpenLoopInverse::fromLine(0, 5).valid());
}

TEST(OpenLoopInverse, VerificationReportsTargetAgainstMeasuredAverage) {
    // A "device" whose true line differs slightly from the fitted one.
    const auto fitted = OpenLoopInverse::fromLine(1.3, -2634.6, 0, 65535);
    auto device = [](double u) { return 1.31 * u - 2600.0; };
    const auto rows = verifyOpenLoop(fitted, {17779, 57220, 90000}, device, 85000);
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_TRUE(rows[0].reachable);
    EXPECT_NEAR(rows[1].input, (57220 + 2634.6) / 1.3, 1e-9);
    EXPECT_NEAR(rows[1].measured, device(rows[1].input), 1e-9);
    EXPECT_NEAR(rows[1].error, rows[1].measured - 57220, 1e-9);
    EXPECT_NEAR(rows[1].errorPercentOfRange, 100 * std::abs(rows[1].error) / 85000, 1e-12);
    EXPECT_FALSE(rows[2].reachable);  // beyond the 16-bit DAC
}
