#pragma once
// Output-error identification of continuous-time transfer functions with delay from
// sampled data: SVF least squares -> SRIVC -> Levenberg-Marquardt on the exact ZOH
// simulation error. See docs/identification.md for the method and its figures.
#include "ident/residuals.h"
#include "ident/transfer_function.h"

#include <Eigen/Core>

#include <atomic>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace piezo::ident {

// One model structure of the table: np poles, nz zeros, with or without an input delay.
struct Structure {
    int poles = 1;
    int zeros = 0;
    bool delay = false;

    std::string label() const;  // "2p1z", "3p0z+d"
    std::string spec() const;   // "2:1", "3:0:d" (piezoctl's LIST syntax)
    // Coefficients of B and A plus the delay; the output offset is counted separately.
    int parameterCount() const { return zeros + 1 + poles + (delay ? 1 : 0); }
    bool operator==(const Structure& o) const {
        return poles == o.poles && zeros == o.zeros && delay == o.delay;
    }
};

// A sampled record of one experiment: u held on [k ts, (k+1) ts), y sampled at k ts.
struct IdentData {
    Eigen::VectorXd u;
    Eigen::VectorXd y;
    double ts = 0.0;
};

// How the output offset of the model y = offset + G(s) (u - u[0]) is obtained.
enum class OffsetMode {
    Estimate,       // a parameter of the output-error fit (counted in d)
    PreStepWindow,  // the mean of y before the input first moves, held fixed
};

// What the model assumes about the system before the first sample.
enum class InitialCondition {
    Zero,      // at rest with u = 0: the input is switched on at sample 0
    Steady,    // at rest in steady state for u[0] (the input held at u[0] before)
    Estimate,  // the input held at u[0] before, the initial state free (extra parameters)
    Auto,      // whichever of the three gives the better information criterion
};
const char* initialConditionName(InitialCondition c);  // "zero", "steady", "estimate", "auto"
std::optional<InitialCondition> parseInitialCondition(const std::string& text);

// The information criterion a table is ranked by besides the fit (and by which `Auto`
// chooses the initial condition).
enum class Criterion { Aic, Aicc, Bic, Fpe };

// Thrown by the estimators when EstimationOptions::cancel becomes true.
class Cancelled : public std::runtime_error {
public:
    Cancelled() : std::runtime_error("identification cancelled") {}
};

// Settings of one estimation. Defaults suit step tests of piezo stacks sampled at 10 ms.
struct EstimationOptions {
    OffsetMode offset = OffsetMode::Estimate;
    bool enforceStability = false;  // reject LM steps that leave the stable region
    int maxIterations = 100;        // Levenberg-Marquardt
    int srivcIterations = 15;
    double maxDelaySeconds = -1.0;  // < 0: a tenth of the record
    const std::atomic<bool>* cancel = nullptr;
    InitialCondition initial = InitialCondition::Auto;
    // Starting points of the output-error search (>= 1): the SVF -> SRIVC start plus SRIVC
    // at other filter bandwidths, reduced-order and spectral pole placements.
    int starts = 8;
    int threads = 1;  // threads refining the starts of one structure
    Criterion criterion = Criterion::Aicc;
    // Keep an unstable fit when it is the best one. Otherwise an unstable optimum is
    // replaced by the best stable fit (the search then rejects unstable steps).
    bool allowUnstable = false;
};

// Figures of merit of a model on one data set, all on the simulated output.
struct FitFigures {
    int samples = 0;
    int parameters = 0;       // d: coefficients, delay and an estimated offset
    double fitPercent = 0.0;  // 100 (1 - |y - yhat| / |y - mean(y)|), NRMSE (MATLAB compare)
    // 100 (1 - |y - yhat|^2 / |y - mean(y)|^2), the coefficient of determination R^2 (the
    // paper's "fitting rate", as far as its TABLE I shows). On one record
    // 1 - R^2 = (1 - fit)^2 (r2PercentFromFit); it is never used for ranking.
    double r2Percent = 0.0;
    double mse = 0.0;   // |y - yhat|^2 / N, in y's units squared
    double fpe = 0.0;   // mse (1 + d/N) / (1 - d/N)
    double aic = 0.0;   // N ln(mse) + 2 d + N (ln(2 pi) + 1)
    double aicc = 0.0;  // aic + 2 d (d + 1) / (N - d - 1)
    double bic = 0.0;   // N ln(mse) + d ln(N) + N (ln(2 pi) + 1)
};

// The R^2 % of a fit % on the same record (same residual, same mean): 100 (1 - (1 - f)^2)
// with f = fitPercent / 100. Exact, not an approximation: what readers of files written
// before R^2 was stored use.
double r2PercentFromFit(double fitPercent);

// The decimals to print a fit % or R² % with: TABLE I's 2, and more where 2 would round a
// figure short of 100 up to "100.00" (the R² of a 99.65 % fit, 99.998775 %, reads 99.999).
// A figure that 6 decimals still round to 100 reads "100.00".
int percentDecimals(double percent);

// AIC, AICc, BIC and FPE of f from its samples, parameters and mse (the one place of
// these formulas).
void setInformationCriteria(FitFigures* f);

// An identified model: y = offset + G(s) (u - inputRest) (+ the free response of
// initialState when it was estimated).
struct IdentifiedModel {
    Structure structure;
    TransferFunction model;  // physical units of u and y, time in seconds
    double offset = 0.0;     // y at rest
    double inputRest = 0.0;  // u at rest (u[0] of the estimation data)
    FitFigures figures;
    // Standard deviations from the Jacobian: num (highest power first), den[1..np], then
    // delay_s when the structure has one.
    std::vector<double> paramStd;
    double offsetStd = 0.0;  // 0 when the offset was not estimated
    int iterations = 0;      // Levenberg-Marquardt iterations
    int srivcIterations = 0;
    double wallMs = 0.0;
    bool stable = false;
    bool minimumPhase = false;
    InitialCondition initial = InitialCondition::Steady;  // the one used (never Auto)
    // With initial == Estimate: (w, w', ..., w^(n-1)) of w = (u - inputRest)/A(s) at
    // t = delay, time in seconds (see initialResponse in lti.h).
    std::vector<double> initialState;
    // With initial == Estimate: the free response of initialState leaves twice the span of
    // the estimation record's output. Such a state trades the level against a huge decaying
    // start (creep read as a slow mode); `auto` does not keep it, and the table never
    // recommends a model that has it.
    bool startBeyondRecord = false;
    int starts = 1;              // starting points tried
    int startsConverged = 0;     // of which the refinement converged
    int startsAtBest = 0;        // of which ended within 0.1% of the best cost
    ResidualAnalysis residuals;  // on the estimation record

    // Steady state y = dcGain u + intercept (eq. 2's form); NaN without a finite DC gain.
    double staticIntercept() const;
    // Simulated output for u under the model's initial condition: Zero from rest at u = 0,
    // Steady at rest at u[0], Estimate as Steady plus the free response of initialState
    // (which belongs to the estimation record).
    Eigen::VectorXd simulate(const Eigen::VectorXd& u, double ts) const;
};

// Figures of yhat against y for a model with `parameters` estimated parameters: the one
// place where fit % and R^2 % are computed.
FitFigures computeFigures(const Eigen::VectorXd& y, const Eigen::VectorXd& yhat, int parameters);

// Fits one structure. Throws std::invalid_argument for unusable data (sizes differ, too few
// samples, constant input, non-finite values) and Cancelled when options.cancel is set.
IdentifiedModel estimate(const IdentData& data, const Structure& structure,
                         const EstimationOptions& options = {});

// The output-error refinement alone from a given model (its den and delay; the numerator,
// offset and initial state are re-projected), under options.initial (Auto as in
// estimate). One start: what estimate's multi-start search is measured against.
IdentifiedModel refine(const IdentData& data, const Structure& structure,
                       const TransferFunction& start, const EstimationOptions& options = {});

// Where the output level of a validation record comes from.
enum class ValidationOffset {
    Refit,  // one least-squares offset on the validation data (drift between tests)
    Model,  // the model's own static map y = dcGain u + intercept
};
// Scores a model on another record under the model's initial condition (at rest at that
// record's u[0] for Steady, at rest at 0 for Zero, a least-squares initial state for
// Estimate); the record may have another sample time. yhat, when given, receives the simulated
// output.
FitFigures validate(const IdentifiedModel& model, const IdentData& data,
                    ValidationOffset mode = ValidationOffset::Refit,
                    Eigen::VectorXd* yhat = nullptr);

// Number of leading samples before the input first moves (at least 1).
int preStepSamples(const Eigen::VectorXd& u);

}  // namespace piezo::ident
