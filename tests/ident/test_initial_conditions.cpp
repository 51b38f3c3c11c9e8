// Initial conditions (issue 13): records from rest with a non-zero first input, records
// that start in steady state, and records that start mid-transient are all identified
// exactly under `auto`, which reports the choice it made.
#include "ident/estimator.h"
#include "ident/lti.h"
#include "ident/model_table.h"
#include "ident/record_csv.h"
#include "ident/table_io.h"
#include "ident_test_data.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace piezo::ident;

namespace {

constexpr double kTs = 0.01;

// The plant: two poles, wn = 20 rad/s (zeta 0.5), with an input delay.
TransferFunction plant(double delaySamples) {
    return {{400.0}, {1.0, 20.0, 400.0}, delaySamples * kTs};
}

// A PRBS between 3 and -1 (clock 8 samples) that starts at 3: u[0] is not zero.
Eigen::VectorXd prbs(int n, unsigned seed) {
    std::mt19937 rng(seed);
    Eigen::VectorXd u(n);
    double level = 3.0;
    for (int k = 0; k < n; ++k) {
        if (k > 0 && k % 8 == 0)
            level = (rng() & 1) ? 3.0 : -1.0;
        u(k) = level;
    }
    return u;
}

double worstCoefficientError(const TransferFunction& est, const TransferFunction& truth) {
    double worst = 0.0;
    auto rel = [](double a, double b) { return std::fabs(a - b) / std::fabs(b); };
    if (est.num.size() != truth.num.size() || est.den.size() != truth.den.size())
        return 1e9;
    for (std::size_t i = 0; i < truth.num.size(); ++i)
        worst = std::max(worst, rel(est.num[i], truth.num[i]));
    for (std::size_t i = 1; i < truth.den.size(); ++i)
        worst = std::max(worst, rel(est.den[i], truth.den[i]));
    if (truth.delay > 0.0)
        worst = std::max(worst, rel(est.delay, truth.delay));
    return worst;
}

// The record of g driven by u from rest at u = 0 (the input switched on at sample 0):
// simulate() at rest for u0 = 0 is exactly that, delay line included.
IdentData fromRest(const TransferFunction& g, const Eigen::VectorXd& u, double yRest = 0.0) {
    IdentData d;
    d.ts = kTs;
    d.u = u;
    d.y = simulate(g, u, kTs, 0.0).array() + yRest;
    return d;
}

class IdentInitialFromRest : public ::testing::TestWithParam<double> {};

}  // namespace

// The first record: PRBS from rest with u[0] != 0, 2000 samples, no noise, for
// delays of 0, 0.5 and 1.37 samples. `steady` (the old behaviour) is visibly wrong; `auto`
// is exact and says it used `zero`.
TEST_P(IdentInitialFromRest, PrbsFromRestIsExactUnderAuto) {
    const double delay = GetParam();
    const TransferFunction g = plant(delay);
    const Structure s{2, 0, delay > 0.0};
    const IdentData d = fromRest(g, prbs(2000, 7), 120.0);
    const IdentifiedModel m = estimate(d, s);
    EstimationOptions steadyOnly;
    steadyOnly.initial = InitialCondition::Steady;
    const IdentifiedModel old = estimate(d, s, steadyOnly);
    std::printf(
        "delay %.2f samples: auto (%s) fit %.6f%%, coef err %.2e; steady fit %.3f%%, "
        "coef err %.2e\n",
        delay, initialConditionName(m.initial), m.figures.fitPercent,
        worstCoefficientError(m.model, g), old.figures.fitPercent,
        worstCoefficientError(old.model, g));
    EXPECT_GE(m.figures.fitPercent, 99.99) << m.model.toString();
    EXPECT_LT(worstCoefficientError(m.model, g), 1e-3) << m.model.toString();
    EXPECT_EQ(m.initial, InitialCondition::Zero);
    EXPECT_NEAR(m.staticIntercept(), 120.0, 1e-3);
    // The record defeats the steady-state assumption: what auto fixes.
    EXPECT_LT(old.figures.fitPercent, 99.0);
    // The overlay (simulate) uses the same initial condition as the figures.
    EXPECT_NEAR(computeFigures(d.y, m.simulate(d.u, d.ts), 0).fitPercent, m.figures.fitPercent,
                1e-9);
}

// A step applied at sample 0 from rest: the input never changes inside the record, so only
// `zero` can read it, and auto does.
TEST_P(IdentInitialFromRest, StepAtSampleZeroIsExactUnderAuto) {
    const double delay = GetParam();
    const TransferFunction g = plant(delay);
    const Structure s{2, 0, delay > 0.0};
    const IdentData d = fromRest(g, Eigen::VectorXd::Constant(2000, 2.0), -35.0);
    const IdentifiedModel m = estimate(d, s);
    std::printf("step at 0, delay %.2f samples: auto (%s) fit %.6f%%, coef err %.2e\n", delay,
                initialConditionName(m.initial), m.figures.fitPercent,
                worstCoefficientError(m.model, g));
    EXPECT_EQ(m.initial, InitialCondition::Zero);
    EXPECT_GE(m.figures.fitPercent, 99.99) << m.model.toString();
    EXPECT_LT(worstCoefficientError(m.model, g), 1e-3) << m.model.toString();
    // Under `steady` a constant input carries no information: a clear refusal.
    EstimationOptions steadyOnly;
    steadyOnly.initial = InitialCondition::Steady;
    try {
        estimate(d, s, steadyOnly);
        ADD_FAILURE() << "a constant input under 'steady' must be refused";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("'steady'"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("'zero'"), std::string::npos) << e.what();
    }
}

// Records that start in steady state for u[0] still identify exactly, under auto and steady.
TEST_P(IdentInitialFromRest, SteadyStartStaysExact) {
    const double delay = GetParam();
    const TransferFunction g = plant(delay);
    const Structure s{2, 0, delay > 0.0};
    IdentData d;
    d.ts = kTs;
    d.u = prbs(2000, 8);
    d.y = simulate(g, d.u, kTs, d.u(0)).array() + 50.0;
    for (auto ic : {InitialCondition::Auto, InitialCondition::Steady}) {
        EstimationOptions o;
        o.initial = ic;
        const IdentifiedModel m = estimate(d, s, o);
        SCOPED_TRACE(initialConditionName(ic));
        EXPECT_GE(m.figures.fitPercent, 99.99) << m.model.toString();
        EXPECT_LT(worstCoefficientError(m.model, g), 1e-3) << m.model.toString();
        EXPECT_NE(m.initial, InitialCondition::Zero);
    }
}

INSTANTIATE_TEST_SUITE_P(Delays, IdentInitialFromRest, ::testing::Values(0.0, 0.5, 1.37),
                         [](const ::testing::TestParamInfo<double>& info) {
                             return "delay_" + std::to_string(int(std::lround(info.param * 100))) +
                                    "_hundredths";
                         });

// A record that starts mid-transient (the input switched from 0 to u[0] 0.3 s before the
// first sample): only the estimated initial state explains it, and auto chooses it.
TEST(IdentInitial, MidTransientRecordNeedsTheEstimatedState) {
    const TransferFunction g{{-8.0, 400.0}, {1.0, 12.0, 400.0}, 0.5 * kTs};
    const int before = 30;
    Eigen::VectorXd full(2000 + before);
    full.head(before).setConstant(3.0);
    full.tail(2000) = prbs(2000, 9);
    const Eigen::VectorXd yFull = simulate(g, full, kTs, 0.0);
    IdentData d;
    d.ts = kTs;
    d.u = full.tail(2000);
    d.y = yFull.tail(2000).array() + 7.0;
    const Structure s{2, 1, true};
    const IdentifiedModel m = estimate(d, s);
    std::printf("mid-transient: auto (%s) fit %.6f%%, coef err %.2e\n",
                initialConditionName(m.initial), m.figures.fitPercent,
                worstCoefficientError(m.model, g));
    EXPECT_EQ(m.initial, InitialCondition::Estimate);
    EXPECT_GE(m.figures.fitPercent, 99.99) << m.model.toString();
    EXPECT_LT(worstCoefficientError(m.model, g), 1e-3) << m.model.toString();
    ASSERT_EQ(m.initialState.size(), 2u);
    // The free response reproduces the transient: the overlay is the fitted response.
    EXPECT_NEAR(computeFigures(d.y, m.simulate(d.u, d.ts), 0).fitPercent, m.figures.fitPercent,
                1e-9);
    for (auto ic : {InitialCondition::Zero, InitialCondition::Steady}) {
        EstimationOptions o;
        o.initial = ic;
        EXPECT_LT(estimate(d, s, o).figures.fitPercent, 99.0) << initialConditionName(ic);
    }
    // The parameter count includes the two initial states.
    EXPECT_EQ(m.figures.parameters, s.parameterCount() + 1 + 2);
}

// A step 0 -> 60 V of the virtual PC/104 that opens in creep after a sweep (the self-test's
// step run, every 10th sample, 0.8 s before the step): y spans 3.4e3..3.3e4 counts, the
// static gain is +1.11 counts/code. A free initial state on the slow mode fits the creep
// better by trading the level against a huge decaying start (2p1z: offset 9.8e6 counts,
// DC gain -445). `auto` used to take it for 8 of the 9 structures, and the recommended
// 2p1z then had no PID design ("needs a finite, positive DC gain"); it now keeps every
// model's static gain where the record shows it.
TEST(IdentInitial, AStepThatOpensInCreepKeepsItsStaticGainUnderAuto) {
    const std::string path = PIEZO_SOURCE_DIR "/tests/ident/data/step-opening-in-creep.csv";
    std::string error;
    const auto d = loadRecordCsv(path, {}, &error);
    ASSERT_TRUE(d) << error;
    Eigen::Index pre = 0;
    while (pre < d->u.size() && d->u(pre) == d->u(0))
        ++pre;
    ASSERT_GT(pre, 2);
    ASSERT_LT(pre, 10);  // too short for `auto` to read the record as opening at rest
    const double du = d->u(d->u.size() - 1) - d->u(0);
    const double measured = (d->y.tail(100).mean() - d->y.head(pre).mean()) / du;
    ASSERT_NEAR(measured, 1.11, 0.01);

    const ModelTable t = identifyTable(*d, paperStructures(), TableOptions{});
    ASSERT_EQ(t.models.size(), 9u);
    for (const auto& m : t.models) {
        if (!m.stable)
            continue;
        // The all-pole structures fit 71..94 % and miss the gain by up to 60 %; those that
        // fit the record miss it by what the creep after the step adds.
        const double within = m.figures.fitPercent >= 99.0 ? 0.05 : 1.0;
        EXPECT_NEAR(m.model.dcGain(), measured, within * measured)
            << m.structure.label() << " (" << initialConditionName(m.initial) << ", fit "
            << m.figures.fitPercent << " %): " << m.model.toString();
        if (m.initial == InitialCondition::Estimate) {
            const Eigen::VectorXd free =
                initialResponse(m.model, m.initialState, d->ts, static_cast<int>(d->y.size()));
            EXPECT_LE(free.cwiseAbs().maxCoeff(), 2.0 * (d->y.maxCoeff() - d->y.minCoeff()))
                << m.structure.label();
        }
    }
    ASSERT_GE(t.recommended, 0);
    const auto& rec = t.models[static_cast<std::size_t>(t.recommended)];
    std::printf("creep step: recommended %s (%s) fit %.2f%%, DC gain %.4f (measured %.4f)\n",
                rec.structure.label().c_str(), initialConditionName(rec.initial),
                rec.figures.fitPercent, rec.model.dcGain(), measured);
    EXPECT_GE(rec.figures.fitPercent, 99.0);

    // Asked for by name, the estimated state is what the operator gets, and on this record
    // it shows why `auto` refuses it.
    EstimationOptions o;
    o.initial = InitialCondition::Estimate;
    const IdentifiedModel e = estimate(*d, Structure{2, 1, false}, o);
    EXPECT_EQ(e.initial, InitialCondition::Estimate);
    EXPECT_LT(e.model.dcGain(), 0.0) << e.model.toString();
    EXPECT_TRUE(e.startBeyondRecord);
    // ... and the table flags every such model and recommends none of them, in its text and
    // through its JSON.
    TableOptions byName;
    byName.estimation.initial = InitialCondition::Estimate;
    const ModelTable named = identifyTable(*d, paperStructures(), byName);
    int flagged = 0;
    for (const auto& m : named.models)
        flagged += m.startBeyondRecord ? 1 : 0;
    EXPECT_GE(flagged, 8);
    if (named.recommended >= 0) {
        EXPECT_FALSE(named.models[static_cast<std::size_t>(named.recommended)].startBeyondRecord);
    }
    EXPECT_NE(named.reason.find("leaves the record"), std::string::npos) << named.reason;
    EXPECT_NE(tableToText(named).find("start-beyond-record"), std::string::npos);
    std::string jsonError;
    const auto back = tableFromJson(tableToJson(named), &jsonError);
    ASSERT_TRUE(back) << jsonError;
    for (std::size_t i = 0; i < named.models.size(); ++i)
        EXPECT_EQ(back->models[i].startBeyondRecord, named.models[i].startBeyondRecord) << i;
    EXPECT_EQ(back->recommended, named.recommended);
}

// The initial-state response of lti.h: a first-order lag from w(0) = 1 decays as e^{-t/T}.
TEST(IdentInitial, InitialResponseOfAFirstOrderLag) {
    const TransferFunction g{{2.0}, {1.0, 0.5}, 0.0};
    const Eigen::VectorXd y = initialResponse(g, {1.0}, 0.1, 50);
    for (int k = 0; k < 50; ++k)
        EXPECT_NEAR(y(k), 2.0 * std::exp(-0.5 * 0.1 * k), 1e-12);
    EXPECT_THROW(initialResponse(g, {1.0, 2.0}, 0.1, 5), std::invalid_argument);
}

// Validation uses the model's choice: a `zero` model scores another from-rest record
// exactly; names round-trip; the table reports the choice per model.
TEST(IdentInitial, ValidationAndTableUseTheChoice) {
    const TransferFunction g = plant(0.0);
    const IdentData fitData = fromRest(g, prbs(2000, 10), 5.0);
    const IdentData other = fromRest(g, prbs(1500, 11), 5.0);
    TableOptions o;
    const ModelTable t = identifyTable(fitData, *parseStructures("1:0,2:0", nullptr), o);
    ASSERT_EQ(t.models.size(), 2u);
    EXPECT_EQ(t.models[1].initial, InitialCondition::Zero);
    const FitFigures v = validate(t.models[1], other, ValidationOffset::Model);
    EXPECT_GE(v.fitPercent, 99.99);
    const std::string text = tableToText(t);
    EXPECT_NE(text.find("Init"), std::string::npos) << text;
    EXPECT_NE(text.find("zero"), std::string::npos) << text;
    for (auto c : {InitialCondition::Zero, InitialCondition::Steady, InitialCondition::Estimate,
                   InitialCondition::Auto})
        EXPECT_EQ(parseInitialCondition(initialConditionName(c)), c);
    EXPECT_FALSE(parseInitialCondition("rest"));
}
