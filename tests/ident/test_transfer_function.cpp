// Transfer function model, parser and the exact ZOH simulator, checked against closed-form
// step responses and the figures quoted in ../shared/reference/paper-notes.md.
#include "ident/transfer_function.h"
#include "support/paper_models.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <stdexcept>

using piezo::ident::parseTransferFunction;
using piezo::ident::simulate;
using piezo::ident::TransferFunction;
using piezo::ident::ZohSimulator;

namespace {

TransferFunction paperModel() {
    return piezo::test::eq1();
}

std::complex<double> evalPoly(const std::vector<double>& p, std::complex<double> s) {
    std::complex<double> acc = 0.0;
    for (double c : p)
        acc = acc * s + c;
    return acc;
}

// Unit step response by partial fractions (distinct, non-zero poles): independent of the
// matrix exponential the simulator uses.
double analyticStep(const TransferFunction& g, double t) {
    t -= g.delay;
    if (t <= 0.0)
        return 0.0;
    std::vector<double> dden;
    const int n = g.poles();
    for (int i = 0; i < n; ++i)
        dden.push_back(g.den[static_cast<std::size_t>(i)] * (n - i));
    std::complex<double> y = g.dcGain();
    for (const auto& p : g.poleValues())
        y += evalPoly(g.num, p) / (p * evalPoly(dden, p)) * std::exp(p * t);
    return y.real();
}

}  // namespace

TEST(IdentTransferFunction, PaperEquationOneFigures) {
    const TransferFunction g = paperModel();
    EXPECT_EQ(g.poles(), 2);
    EXPECT_EQ(g.zeros(), 1);
    EXPECT_NEAR(g.dcGain(), 1.32267, 1e-5);
    const auto p = g.poleValues();
    ASSERT_EQ(p.size(), 2u);
    EXPECT_NEAR(p[0].real(), -0.01385, 1e-5);
    EXPECT_NEAR(std::fabs(p[0].imag()), 0.01549, 1e-5);
    const auto z = g.zeroValues();
    ASSERT_EQ(z.size(), 1u);
    EXPECT_NEAR(z[0].real(), 0.0238, 1e-4);
    EXPECT_TRUE(g.isStable());
    EXPECT_FALSE(g.isMinimumPhase());
    EXPECT_EQ(g.toString(), "(-0.024 s + 0.00057117) / (s^2 + 0.0277 s + 0.00043183)");
}

TEST(IdentTransferFunction, MisprintedThirdOrderRowIsUnstable) {
    const TransferFunction printed{{7.4284e-4}, {1, 0.01119, 0.0138, 5.546e-4}, 0};
    const TransferFunction corrected{{7.4284e-4}, {1, 0.1119, 0.0138, 5.546e-4}, 0};
    EXPECT_FALSE(printed.isStable());
    EXPECT_TRUE(corrected.isStable());
}

TEST(IdentTransferFunction, FrequencyResponseIncludesDelay) {
    const TransferFunction g{{2.0}, {1.0, 1.0}, 0.3};
    const double w = 1.5;
    const std::complex<double> h = g.frequencyResponse(w);
    EXPECT_NEAR(std::abs(h), 2.0 / std::sqrt(1.0 + w * w), 1e-12);
    EXPECT_NEAR(std::arg(h), -std::atan(w) - 0.3 * w, 1e-12);
}

TEST(IdentTransferFunction, SampleUnitsScaleCoefficients) {
    const TransferFunction g = paperModel();
    const TransferFunction k = g.inSampleUnits(0.01);
    EXPECT_NEAR(k.den[1], 0.0277 * 0.01, 1e-15);
    EXPECT_NEAR(k.den[2], 4.3183e-4 * 1e-4, 1e-18);
    EXPECT_NEAR(k.dcGain(), g.dcGain(), 1e-12);
}

TEST(IdentParseTransferFunction, AcceptsExamplesAndNormalizes) {
    std::string err;
    auto g = parseTransferFunction("-0.024,5.7117e-4/1,0.0277,4.3183e-4", &err);
    ASSERT_TRUE(g) << err;
    EXPECT_EQ(g->num, (std::vector<double>{-0.024, 5.7117e-4}));
    EXPECT_DOUBLE_EQ(g->delay, 0.0);
    g = parseTransferFunction("1/1,1:0.05", &err);
    ASSERT_TRUE(g) << err;
    EXPECT_DOUBLE_EQ(g->delay, 0.05);
    g = parseTransferFunction("4/2,6", &err);
    ASSERT_TRUE(g) << err;
    EXPECT_EQ(g->den, (std::vector<double>{1.0, 3.0}));
    EXPECT_EQ(g->num, (std::vector<double>{2.0}));
}

TEST(IdentParseTransferFunction, RejectsBadTextWithOneSentence) {
    const char* bad[] = {"",           "1,x/1,2",   "1/",      "1,2,3/1,2", "1/0,1,2",
                         "1/1,2:-0.1", "1/1,2:abc", "1/1,nan", "12"};
    for (const char* text : bad) {
        std::string err;
        EXPECT_FALSE(parseTransferFunction(text, &err)) << text;
        EXPECT_FALSE(err.empty()) << text;
        EXPECT_EQ(err.back(), '.') << text << ": " << err;
    }
    std::string err;
    parseTransferFunction("1,x/1,2", &err);
    EXPECT_NE(err.find("'x'"), std::string::npos) << err;
    parseTransferFunction("1,2,3/1,2", &err);
    EXPECT_NE(err.find("improper"), std::string::npos) << err;
    parseTransferFunction("1/1,2:-0.1", &err);
    EXPECT_NE(err.find("negative"), std::string::npos) << err;
}

TEST(IdentZohSimulator, RejectsBadArguments) {
    EXPECT_THROW(ZohSimulator(paperModel(), 0.0), std::invalid_argument);
    EXPECT_THROW(ZohSimulator(paperModel(), -1.0), std::invalid_argument);
    EXPECT_THROW(ZohSimulator(TransferFunction{{1.0, 1.0}, {1.0, 2.0}, 0.0}, 0.01),
                 std::invalid_argument);
}

TEST(IdentZohSimulator, StepResponseMatchesClosedFormWithFractionalDelay) {
    for (double delaySamples : {0.0, 1.0, 1.37, 2.5, 0.999}) {
        const double ts = 0.01;
        const TransferFunction g = piezo::test::eq1(delaySamples * ts);
        Eigen::VectorXd u = Eigen::VectorXd::Ones(40000);
        const Eigen::VectorXd y = simulate(g, u, ts, 0.0);
        double worst = 0.0;
        for (Eigen::Index k = 0; k < u.size(); k += 7)
            worst = std::max(worst, std::fabs(y(k) - analyticStep(g, k * ts)));
        EXPECT_LT(worst, 1e-9) << "delay " << delaySamples << " samples";
    }
}

TEST(IdentZohSimulator, PaperModelDipsThenSettlesAtDcGain) {
    const double ts = 0.01;
    Eigen::VectorXd u = Eigen::VectorXd::Ones(100000);
    const Eigen::VectorXd y = simulate(paperModel(), u, ts);
    // The RHP zero's undershoot: -0.273 for a unit step (-0.207 of the final value).
    EXPECT_NEAR(y.minCoeff(), -0.273, 0.001);
    EXPECT_NEAR(y(y.size() - 1), 1.32267, 1e-4);
}

TEST(IdentZohSimulator, ThirdOrderStepMatchesClosedForm) {
    const double ts = 0.01;
    TransferFunction g{{-0.0175, 0.0021}, {1, 0.1602, 0.0286, 0.0016}, 0.01};
    Eigen::VectorXd u = Eigen::VectorXd::Ones(30000);
    const Eigen::VectorXd y = simulate(g, u, ts);
    for (Eigen::Index k = 0; k < u.size(); k += 101)
        ASSERT_NEAR(y(k), analyticStep(g, k * ts), 1e-9) << k;
}

TEST(IdentZohSimulator, ResetHoldsSteadyStateAndDelaysInput) {
    const double ts = 0.01;
    TransferFunction g = paperModel();
    g.delay = 3 * ts;
    ZohSimulator sim(g, ts);
    sim.reset(15322.0);
    const double y0 = sim.output();
    EXPECT_NEAR(y0, 15322.0 * g.dcGain(), 1e-6);
    for (int k = 0; k < 100; ++k)
        EXPECT_NEAR(sim.step(15322.0), y0, 1e-6);
    // A jump in u shows only after the 3-sample delay plus one hold interval.
    EXPECT_NEAR(sim.step(44927.0), y0, 1e-6);
    EXPECT_NEAR(sim.step(44927.0), y0, 1e-6);
    EXPECT_NEAR(sim.step(44927.0), y0, 1e-6);
    EXPECT_GT(std::fabs(sim.step(44927.0) - y0), 1e-3);
    EXPECT_DOUBLE_EQ(sim.ts(), ts);
}

TEST(IdentZohSimulator, IntegratorStartsFromZeroState) {
    const TransferFunction g{{1.0}, {1.0, 0.0}, 0.0};
    ZohSimulator sim(g, 0.5);
    sim.reset(3.0);
    EXPECT_DOUBLE_EQ(sim.output(), 0.0);
    EXPECT_NEAR(sim.step(2.0), 1.0, 1e-14);
    EXPECT_NEAR(sim.step(2.0), 2.0, 1e-14);
}
