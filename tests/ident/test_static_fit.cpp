// The steady-state characteristic (eq. 2), its branches, hysteresis width and inverse.
#include "ident/static_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

using namespace piezo::ident;

TEST(IdentStaticFit, EquationTwoFromANoisySweep) {
    const int n = 2000;
    Eigen::VectorXd u(n), y(n);
    std::mt19937 rng(5);
    std::normal_distribution<double> noise(0.0, 20.0);
    for (int k = 0; k < n; ++k) {
        u(k) = 65535.0 * k / (n - 1);
        y(k) = 1.3 * u(k) - 2634.6 + noise(rng);
    }
    const PolynomialFit f = fitPolynomial(u, y, 1);
    ASSERT_EQ(f.coefficients.size(), 2u);
    EXPECT_NEAR(f.coefficients[0], 1.3, 1e-3);
    EXPECT_NEAR(f.coefficients[1], -2634.6, 5.0);
    EXPECT_GT(f.rSquared, 0.9999);
    EXPECT_NEAR(f.rmse, 20.0, 2.0);
    EXPECT_EQ(f.residuals.size(), n);
    // Open-loop positioning: the input for a wanted output (eq. 7's use).
    const auto u1 = f.inverse(57220.0);
    ASSERT_TRUE(u1);
    EXPECT_NEAR(*u1, (57220.0 + 2634.6) / 1.3, 5.0);
    EXPECT_FALSE(f.inverse(1e7));
}

TEST(IdentStaticFit, CubicIsExactWithDacSizedInputs) {
    const int n = 300;
    Eigen::VectorXd u = Eigen::VectorXd::LinSpaced(n, 0.0, 65535.0), y(n);
    const double c3 = 2e-10, c2 = -1e-5, c1 = 1.4, c0 = -2000.0;
    for (int k = 0; k < n; ++k)
        y(k) = ((c3 * u(k) + c2) * u(k) + c1) * u(k) + c0;
    const PolynomialFit f = fitPolynomial(u, y, 3);
    EXPECT_NEAR(f.coefficients[0] / c3, 1.0, 1e-6);
    EXPECT_NEAR(f.coefficients[1] / c2, 1.0, 1e-6);
    EXPECT_NEAR(f.coefficients[2] / c1, 1.0, 1e-8);
    EXPECT_NEAR(f.coefficients[3], c0, 1e-4);
    const auto inv = f.inverse(f.evaluate(31234.5));
    ASSERT_TRUE(inv);
    EXPECT_NEAR(*inv, 31234.5, 1e-6);
}

TEST(IdentStaticFit, UpDownSweepGivesBranchesAndHysteresisWidth) {
    // Branches 4% of the range apart at mid-travel, closing at the ends.
    const int half = 500;
    const double range = 1.3 * 65535.0;
    Eigen::VectorXd u(2 * half), y(2 * half);
    for (int k = 0; k < half; ++k) {
        const double x = 65535.0 * k / (half - 1);
        const double bow = 0.02 * range * std::sin(M_PI * x / 65535.0);
        u(k) = x;
        y(k) = 1.3 * x - 2634.6 - bow;
        u(2 * half - 1 - k) = x;
        y(2 * half - 1 - k) = 1.3 * x - 2634.6 + bow;
    }
    const StaticFit s = fitSteadyState(u, y, 5);
    ASSERT_TRUE(s.hasBranches);
    EXPECT_NEAR(s.hysteresisPercent, 4.0, 0.05);
    EXPECT_NEAR(s.hysteresisAtU, 65535.0 / 2, 1500.0);
    EXPECT_LT(s.ascending.evaluate(30000.0), s.descending.evaluate(30000.0));
    EXPECT_EQ(s.ascending.samples + s.descending.samples, 2 * half);
    // A one-way sweep has no branches to compare.
    const StaticFit oneWay = fitSteadyState(u.head(half), y.head(half), 1);
    EXPECT_FALSE(oneWay.hasBranches);
}

TEST(IdentStaticFit, RejectsBadArguments) {
    Eigen::VectorXd u = Eigen::VectorXd::LinSpaced(10, 0, 9), y = u;
    EXPECT_THROW(fitPolynomial(u, y, 0), std::invalid_argument);
    EXPECT_THROW(fitPolynomial(u, y, 6), std::invalid_argument);
    EXPECT_THROW(fitPolynomial(u.head(3), y.head(3), 3), std::invalid_argument);
    EXPECT_THROW(fitPolynomial(u, y.head(9), 1), std::invalid_argument);
    y(4) = std::nan("");
    EXPECT_THROW(fitPolynomial(u, y, 1), std::invalid_argument);
}
