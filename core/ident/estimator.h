#pragma once
// Output-error identification of continuous-time transfer functions with delay from
// sampled data: SVF least squares -> SRIVC -> Levenberg-Marquardt on the exact ZOH
// simulation error. See docs/identification.md for the method and its figures.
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
};

// Figures of merit of a model on one data set, all on the simulated output.
struct FitFigures {
    int samples = 0;
    int parameters = 0;       // d: coefficients, delay and an estimated offset
    double fitPercent = 0.0;  // 100 (1 - |y - yhat| / |y - mean(y)|)
    double mse = 0.0;         // |y - yhat|^2 / N, in y's units squared
    double fpe = 0.0;         // mse (1 + d/N) / (1 - d/N)
    double aic = 0.0;         // N ln(mse) + 2 d + N (ln(2 pi) + 1)
    double aicc = 0.0;        // aic + 2 d (d + 1) / (N - d - 1)
    double bic = 0.0;         // N ln(mse) + d ln(N) + N (ln(2 pi) + 1)
};

// An identified model: y = offset + G(s) (u - inputRest), at rest at the start.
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

    // Steady state y = dcGain u + intercept (eq. 2's form); NaN without a finite DC gain.
    double staticIntercept() const;
    // Simulated output for u, at rest at u[0] with the output offset it had at inputRest.
    Eigen::VectorXd simulate(const Eigen::VectorXd& u, double ts) const;
};

// Figures of yhat against y for a model with `parameters` estimated parameters.
FitFigures computeFigures(const Eigen::VectorXd& y, const Eigen::VectorXd& yhat, int parameters);

// Fits one structure. Throws std::invalid_argument for unusable data (sizes differ, too few
// samples, constant input, non-finite values) and Cancelled when options.cancel is set.
IdentifiedModel estimate(const IdentData& data, const Structure& structure,
                         const EstimationOptions& options = {});

// Where the output level of a validation record comes from.
enum class ValidationOffset {
    Refit,  // one least-squares offset on the validation data (drift between tests)
    Model,  // the model's own static map y = dcGain u + intercept
};
// Scores a model on another record (at rest at that record's u[0]); the record may have
// another sample time. yhat, when given, receives the simulated output.
FitFigures validate(const IdentifiedModel& model, const IdentData& data,
                    ValidationOffset mode = ValidationOffset::Refit,
                    Eigen::VectorXd* yhat = nullptr);

// Number of leading samples before the input first moves (at least 1).
int preStepSamples(const Eigen::VectorXd& u);

}  // namespace piezo::ident
