// Identification of the paper's nine TABLE I structures from core's own exact simulation:
// recovery of the coefficients, noise behaviour, and the fractional delay.
#include "ident/estimator.h"
#include "ident_test_data.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace piezo::ident;
using piezo::ident::testing::addNoise;
using piezo::ident::testing::paperRows;
using piezo::ident::testing::paperStep;

namespace {

double relErr(double est, double truth) { return std::fabs(est - truth) / std::fabs(truth); }

// Every coefficient (num, den[1..], delay) of est against truth, relative.
double worstCoefficientError(const TransferFunction& est, const TransferFunction& truth) {
    double worst = 0.0;
    for (std::size_t i = 0; i < truth.num.size(); ++i)
        worst = std::max(worst, relErr(est.num.at(i), truth.num[i]));
    for (std::size_t i = 1; i < truth.den.size(); ++i)
        worst = std::max(worst, relErr(est.den.at(i), truth.den[i]));
    if (truth.delay > 0.0)
        worst = std::max(worst, relErr(est.delay, truth.delay));
    return worst;
}

}  // namespace

TEST(IdentEstimator, NoiseFreePaperStructuresAreRecovered) {
    for (const auto& row : paperRows()) {
        const IdentData data = paperStep(row.model);
        const IdentifiedModel m = estimate(data, row.structure);
        SCOPED_TRACE(row.structure.label() + " -> " + m.model.toString());
        EXPECT_GE(m.figures.fitPercent, 99.9);
        ASSERT_EQ(m.model.num.size(), row.model.num.size());
        ASSERT_EQ(m.model.den.size(), row.model.den.size());
        EXPECT_LT(worstCoefficientError(m.model, row.model), 1e-3);
        std::printf("%-7s fit %.6f%%  worst rel err %.2e  LM %d SRIVC %d  %.1f ms\n",
                    row.structure.label().c_str(), m.figures.fitPercent,
                    worstCoefficientError(m.model, row.model), m.iterations, m.srivcIterations,
                    m.wallMs);
    }
}
