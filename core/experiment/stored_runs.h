#pragma once
// What one stored run gives another: the inverse a sweep's fit and loop provide (Verify's
// and `inverse pi`'s source), and the record of a step test the estimator takes. These
// read stored results by their run type; the experiments that wrote them are in
// procedures.h, the kinds in kinds.h.
#include "control/prandtl_ishlinskii.h"
#include "control/tuning.h"
#include "ident/estimator.h"
#include "store/records.h"

#include <QString>

#include <optional>
#include <vector>

namespace piezo::store {
class SessionStore;
}

namespace piezo::experiment {

/// Where Verify's inverse comes from when the values do not give slope/intercept: the fit
/// of the session's last completed sweep of the channel.
struct InverseSource {
    std::vector<double> coefficients;  ///< highest power first
    QString source;                    ///< "sweep run 3"
    qint64 runId = -1;
    /// An up-down sweep stored with its points: its Prandtl-Ishlinskii model (DAC code ->
    /// counts, kSweepHysteresisOperators operators, fitPrandtlIshlinskii); otherwise no
    /// operators and hysteresisError says why.
    control::PrandtlIshlinskii hysteresis;
    double hysteresisRmsCounts = 0;
    QString hysteresisError;
};
inline constexpr int kSweepHysteresisOperators = 10;
std::optional<InverseSource> lastSweepInverse(store::SessionStore& store, int channel);
/// The fit of one stored sweep run; nullopt (and *error) when it is not a completed sweep.
std::optional<InverseSource> sweepInverse(store::SessionStore& store, qint64 runId, QString* error);
/// The PI model `inverse pi` runs: of sweep run `sweepRun`, or (0) the session's last sweep of
/// the channel; its source names the run, the operators and the fit. nullopt and *error
/// ("inverse: pi ...") without a store, without a sweep, or when the sweep gives no model.
std::optional<InverseSource> sessionHysteresis(store::SessionStore* store, int channel,
                                               qint64 sweepRun, QString* error);

/// A design through the session's PI inverse (the Tune PID page's "Run through the PI
/// inverse"): the PI model and the line of the channel's last up-down sweep
/// (sessionHysteresis), the stack at rest at restCode approached from below, a rise of at
/// most 3 x the step, the servo's feedforward form (control::designThroughInverse: the
/// range and the targets the stack cannot come back to after that rise). lineModel: identified
/// through that inverse (step inverse pi). nullopt and one sentence in *error without such a sweep,
/// or when its fit is not a line.
struct SessionInverseDesign {
    control::InverseDesign design;
    QString source;  ///< the sweep, its PI model and fit
};
std::optional<SessionInverseDesign> sessionInverseDesign(store::SessionStore* store, int channel,
                                                         const ident::TransferFunction& lineModel,
                                                         double restCode,
                                                         const control::TuningOptions& options,
                                                         QString* error);

/// The record of a stored step test, or of the step test inside an identification run,
/// as the estimator takes it (the paper's units: u in DAC codes, y in sensor counts).
struct StepRecord {
    ident::IdentData data;
    Eigen::VectorXd t;  ///< s, device time of each sample
    qint64 runId = -1;
    int channel = 1;
    QString label;  ///< "step run 3, M1 X"
};
/// Runs of the session that stepRecord() can read (completed step and identify runs),
/// oldest first.
std::vector<store::RunInfo> stepRuns(store::SessionStore& store);
/// nullopt and one sentence in *error naming the run when it is not a completed step or
/// identify run, has no samples, lacks DAC codes or sensor counts, or is unevenly sampled.
std::optional<StepRecord> stepRecord(store::SessionStore& store, qint64 runId, QString* error);

/// Where Verify's inverse comes from, decided once from the values (the factory builds
/// the experiment from it; the form's note says it): the PI model of a sweep, the line
/// given as slope/intercept, a named sweep run's fit, the session's last sweep of the
/// channel, or eq. (2) (the parameters' defaults).
struct VerifyInverse {
    enum class From { PiModel, Line, SweepRun, LastSweep, Equation2 };
    From from = From::Equation2;
    std::optional<InverseSource> inverse;  ///< PiModel, SweepRun, LastSweep: what it inverts
    QString error;                         ///< empty unless the choice cannot be had
    int sweepRun = 0;
};
/// `pi`: the values ask for inverse pi; `lineGiven`: slope or intercept given. Without a
/// store only the line or eq. (2) (a PI model then fails with the sentence that says so).
VerifyInverse verifyInverse(bool pi, bool lineGiven, int sweepRun, store::SessionStore* store,
                            int channel);

}  // namespace piezo::experiment
