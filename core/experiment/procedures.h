#pragma once
// The experiments of the paper (section II) and its verification and control tests
// (section IV), each an Experiment (experiment.h). Every default is the paper's value or,
// where the paper gives none, says so in docs/experiments.md.
#include "control/closed_loop.h"
#include "control/open_loop_inverse.h"
#include "control/prandtl_ishlinskii.h"
#include "experiment/experiment.h"
#include "ident/estimator.h"
#include "ident/model_table.h"
#include "ident/static_fit.h"

#include <QTimer>

#include <atomic>
#include <memory>
#include <optional>

namespace piezo::experiment {

// What every procedure below shares: its kind, and its parameters P as given (p_), which
// validateParameters() checks before anything moves.
template <Kind K, typename P>
class Procedure : public Experiment {
public:
    Procedure(device::DeviceClient& client, int channel, P p = {}, QObject* parent = nullptr)
        : Experiment(client, channel, parent), p_(std::move(p)) {}
    QString kind() const final { return kindName(K); }

protected:
    P p_;
};

// Initialization: 0 V, read every 50 ms, 100 times; the mean is the zero position.
struct InitParams {
    int samples = 100;
    double periodS = 0.05;
    double driftWarnNm = 5.0;  // |drift x duration| above this warns (the paper gives none)
    // When the readings drift: keep reading, a window of `samples` sliding on, up to this
    // long, to measure when the stack came to rest (the wait an operator needed); 0: stop.
    // On the paper profile the creep after 2 s at 30 V takes ~80 s to fall under 1 nm/s.
    double restWatchS = 300.0;
};

// Initialization of one channel (paper: "0 V, sample every 50 ms, 100 times, average").
class InitExperiment final : public Procedure<Kind::Init, InitParams> {
    Q_OBJECT
public:
    using Procedure::Procedure;
    QJsonObject parameters() const override;

protected:
    QString validateParameters() const override;
    void begin() override;

private:
    // Mean, std and least-squares drift of records [first, last).
    struct Window {
        double meanNm = 0, meanCounts = 0, stdNm = 0, driftNmPerS = 0, durationS = 0;
    };
    static Window window(std::vector<device::Record>::const_iterator first,
                         std::vector<device::Record>::const_iterator last);
    void onRecord(const device::Record& r);
    void finish();
    std::vector<device::Record> data_;
    QJsonObject zero_;                   // the result of the first window, while watching
    std::vector<device::Record> watch_;  // the sliding window after it
    bool watching_ = false;
};

// Step test: u0 -> u1 by SEQ:STEP, one record every 10 ms, until steady or maxDuration.
struct StepParams {
    double u0 = 0.0;        // V
    double u1 = 75.0;       // V (the paper gives no level: half the range)
    double sampleS = 0.01;  // the paper's 10 ms
    double preStepS = 1.0;  // u0 before the step, for the offset
    double maxDurationS = 1000.0;
    // Settling detector: the moving average over `windowS` stays within `band` of the
    // step (fraction) for `holdS`.
    double windowS = 10.0;
    double holdS = 100.0;
    double band = 0.02;
    // When it has operators: the step runs through the device's exact PI inverse (the PI
    // model of an up-down sweep, HYST:MOD and SOUR:POS), from the displacement the sweep's
    // line y = slope code + intercept gives at u0 to the one it gives at u1. The record's u
    // is then those codes, the input of the plant the inverse makes: what a design for the
    // compensated loop (HYST:STAT ON under the servo) is identified on.
    control::PrandtlIshlinskii hysteresis;
    double slope = 1.3, intercept = -2634.6;  // counts per code, counts
    QString inverseSource;
    // Through the inverse only: the stack first moves from rest at 0 V to the line's
    // displacement at u0 (the line passes through the middle of the loop, not through its
    // corner at 0 V); the record starts this long after, at rest there.
    double settleS = 400.0;
};

// Step response of one channel; its result carries the IdentData of the record.
class StepExperiment final : public Procedure<Kind::Step, StepParams> {
    Q_OBJECT
public:
    using Procedure::Procedure;
    QJsonObject parameters() const override;
    // u in DAC codes, y in sensor counts, ts = sampleS: the paper's units.
    const ident::IdentData& data() const { return data_; }
    bool settled() const { return settled_; }

protected:
    QString validateParameters() const override;
    void begin() override;
    QJsonObject partialResult() const override;

    void onStopped() override;

private:
    bool throughInverse() const { return p_.hysteresis.operators() > 0; }
    double lineCode(double volts) const;    // the DAC code of a level
    double positionNm(double volts) const;  // the sweep's line there, as the device's nm
    void startSequence();
    void onRecords(const std::vector<device::Record>& batch);
    bool steady() const;
    void finish();
    ident::IdentData data_;
    std::vector<double> u_, y_;
    double stepTime_ = 0, t0_ = -1;
    bool settled_ = false;
    bool finishing_ = false;
    bool hysteresisOn_ = false;
    device::Calibration calibration_;
};

// Steady-state sweep: a staircase run by the device (SEQ:STAIR), read back per level.
struct SweepParams {
    double fromV = 0.0, toV = 150.0;
    double incrementV = kVoltsPerCode;  // the paper's 2.3 mV (one DAC code)
    double dwellS = 0.01;               // per level (the paper gives none: one 10 ms sample)
    double averageFraction = 0.5;       // the last half of each dwell is averaged
    QString direction = QStringLiteral("updown");
    int degree = 1;  // eq. (2) is a line
};

// One averaged level of a sweep.
struct SweepPoint {
    int code = 0;
    double volts = 0, counts = 0, positionNm = 0;
    bool ascending = true;
};

// The static characteristic: both branches, the eq. (2) fit and the hysteresis width.
class SweepExperiment final : public Procedure<Kind::Sweep, SweepParams> {
    Q_OBJECT
public:
    using Procedure::Procedure;
    QJsonObject parameters() const override;
    const std::vector<SweepPoint>& points() const { return points_; }
    const std::optional<ident::StaticFit>& fit() const { return fit_; }
    int levelCount() const;

protected:
    QString validateParameters() const override;
    void begin() override;
    void onStopped() override { poll_.stop(); }

private:
    void onRecords(const std::vector<device::Record>& batch);
    void closeRun();
    void pollSequence();
    void finish();
    QTimer poll_;
    std::vector<SweepPoint> points_;
    std::vector<device::Record> run_;  // records of the level being held
    std::optional<ident::StaticFit> fit_;
    quint64 endTick_ = 0;
    bool sequenceDone_ = false;
    quint64 lastTick_ = 0;
};

// Open-loop verification (eqs. 7-9): targets -> inputs by the inverse -> measured.
struct VerifyParams {
    std::vector<double> targetsCounts{17779.0, 57220.0};  // the paper's outputs
    double slope = 1.3, intercept = -2634.6;              // eq. (2), counts vs DAC code
    // When not empty: a monotonic polynomial (highest power first) instead of the line,
    // e.g. a sweep's ascending branch, which hysteresis bends away from eq. (2)'s line.
    std::vector<double> coefficients;
    double settleS = 400.0;  // eq. (1) settles (2 %) in 322 s
    double averageS = 5.0;   // averaged after settling (100 x 50 ms, as initialization)
    double rangeCounts = 1.3 * double(kDacMax);  // errors in % of this
    // Where the inverse came from ("eq. (2)", "options", "sweep run 3"), for the record.
    QString inverseSource = QStringLiteral("eq. (2)");
    // When it has operators: the Prandtl-Ishlinskii model of an up-down sweep (DAC code ->
    // counts) replaces the polynomial. It is sent to the device (HYST:MOD, read back),
    // switched on, and each target is a displacement the device reaches through the
    // model's exact inverse (SOUR:POS), the memory of every earlier motion included.
    control::PrandtlIshlinskii hysteresis;
    // Approach: false, every target from the one before (ascending, so every approach runs
    // on the ascending branch, as the paper's); true, alternately from below (from 0 V)
    // and from above (from 150 V), held approachS before the target.
    bool alternate = false;
    double approachS = 10.0;
};

// Applies each target in ascending order and compares the averaged outputs.
class VerifyExperiment final : public Procedure<Kind::Verify, VerifyParams> {
    Q_OBJECT
public:
    using Procedure::Procedure;
    /// Where the inverse came from: "eq. (2)", "slope/intercept", "sweep run 3".
    const QString& inverseSource() const { return p_.inverseSource; }
    QJsonObject parameters() const override;

protected:
    QString validateParameters() const override;
    void begin() override;

private:
    bool usesHysteresis() const { return p_.hysteresis.operators() > 0; }
    void startRecording();
    void applyNext();
    void applyTarget();
    void onRecords(const std::vector<device::Record>& batch);
    void finish();
    control::OpenLoopInverse inverse() const;
    std::vector<double> targets_, inputs_, measured_;
    std::size_t index_ = 0;
    double levelStart_ = -1;
    double sum_ = 0;
    int n_ = 0;
    bool waiting_ = false;
    bool approaching_ = false;  // holding 0 V or 150 V before the target
    device::Calibration calibration_;
};

// Closed-loop test (paper section IV-C, Fig. 6): gains and a reference run by the
// device's servo loop, compared with core/control's simulation on an identified model.
struct ClosedLoopParams {
    // The paper's gains, in the device's units: DAC codes per sensor count, seconds.
    double kp = 0.25, ki = 0.005, kd = 1.0;
    double n = 100.0;  // derivative filter, rad/s (the paper: "any small filter")
    // Setpoint weights of the P and D terms (pid.h); the device's default 1, 0 takes the
    // derivative on the measurement. The tuning methods design for 1, 1 (error feedback).
    double b = 1.0, c = 0.0;
    // "step", "triangle" or "sine"; positions in nm as the device's SEQ takes them.
    QString shape = QStringLiteral("step");
    std::optional<double> setpointNm;  // step target; none: present position + stepNm
    double stepNm = 10000.0;           // the default step (10 um, half the stroke)
    double amplitudeNm = 5000.0;       // triangle: peak to peak; sine: peak
    std::optional<double> offsetNm;    // triangle: its minimum; sine: its centre
    double periodS = 200.0;            // triangle and sine
    int cycles = 2;
    double preStepS = 1.0;      // the loop holds the present position before the step
    double durationS = 1000.0;  // after the step; the paper's loop settles in ~517 s
    // Where the loop closes: at rest at fromV (open loop, held settleS by the device's
    // sequence generator, so in device time) or, 0 V, at rest at 0 V. A right-half-plane
    // zero's undershoot and a 2dof design's dip below the start need room under it.
    double fromV = 0.0;
    double settleS = 400.0;
    double sampleS = 0.01;  // one record every 10 ms, as the step test
    // The plant the prediction simulates, DAC code -> counts about the rest point. None:
    // eq. (1) scaled to eq. (2)'s steady-state gain of 1.3.
    std::optional<ident::TransferFunction> model;
    QString modelSource = QStringLiteral("eq. (1) at eq. (2)'s gain");
    // Nominal calibration for validating positions before the device is asked (the
    // PC/104's 0.25 nm/count); the device's own calibration is checked again at begin().
    double nominalNmPerCount = 0.25;
    // The reference path of a two-degree-of-freedom design (piezoctl tune --method 2dof):
    // sent to the device and switched on before the step, simulated in the prediction,
    // switched off (bumpless) when the run ends. Empty: the Pid alone, and any path the
    // device holds is switched off for the run. Step references only.
    control::ReferenceFilter reference;
    // When it has operators: the PI model sent to the device and its inverse switched on
    // as feedforward for the run (HYST:STAT ON; u = PID + PI^-1 of the reference path's
    // aim), off when it ends. The prediction then takes `model` to be the plant the inverse
    // makes (a step test through it). None: the device's inverse is off for the run.
    control::PrandtlIshlinskii hysteresis;
    QString hysteresisSource;

    control::PidGains gains() const;  // kp, ki, kd, n, b, c
};

// Eq. (1) with its DC gain 1.32267 rescaled to eq. (2)'s 1.3 counts per code.
ident::TransferFunction paperClosedLoopModel();

// A step's figures in JSON, the one table of their keys: rise_time_s, overshoot_percent,
// undershoot_percent, settling_time_s, steady_state_error_nm (positions in nm at
// nmPerCount), iae, ise, itae (counts x s), peak_u (max |u|, DAC codes: the name
// control::loopFigures and piezoctl use), time_in_saturation_s, time_at_upper_limit_s,
// time_at_lower_limit_s, saturation_start_s, saturation_end_s; null where a figure does not
// exist. A closed-loop run stores its measured and predicted step with it.
QJsonObject stepMetricsJson(const control::StepMetrics& m, double nmPerCount);
// The inverse: a figure the object does not give is NaN (the saturation durations 0).
control::StepMetrics stepMetricsFromJson(const QJsonObject& o, double nmPerCount);

// A PI model in JSON (offset_counts, thresholds_codes, weights_counts_per_code), as the
// runs that send one to the device store it.
QJsonObject hysteresisJson(const control::PrandtlIshlinskii& m);
// Empty when the model can run on the device, else why not (validateHysteresisModel).
QString hysteresisRefusal(const control::PrandtlIshlinskii& m);

// A reference path in JSON, with the keys piezoctl tune --format json writes:
// setpoint_filter and feedforward_filter (NUM/DEN[:DELAY], every digit), impulses
// ([[t, a], ...]). Empty object for none.
QJsonObject referencePathJson(const control::ReferenceFilter& f);
// The inverse; nullopt (and *error) when the keys are there but cannot be read. An object
// without setpoint_filter is no path (an empty filter).
std::optional<control::ReferenceFilter> referencePathFromJson(const QJsonObject& o,
                                                              QString* error = nullptr);

class ClosedLoopExperiment final : public Procedure<Kind::ClosedLoop, ClosedLoopParams> {
    Q_OBJECT
public:
    ClosedLoopExperiment(device::DeviceClient& client, int channel, ClosedLoopParams p = {},
                         QObject* parent = nullptr);
    QJsonObject parameters() const override;
    // Both in counts about the rest point, t from the start of the reference sequence.
    const control::LoopResponse& measured() const { return measured_; }
    const control::LoopResponse& predicted() const { return predicted_; }
    qint64 trialId() const { return trialId_; }

protected:
    QString validateParameters() const override;
    void begin() override;
    QJsonObject partialResult() const override;

private:
    struct Range {
        double lo = 0, hi = 0;
    };
    // The positions the reference visits, given the present position.
    Range referenceRange(double presentNm) const;
    QString checkStroke(double presentNm, double nmPerCount) const;
    void engage();
    void waitForRest();
    void readStart();
    QTimer poll_;
    void onRecords(const std::vector<device::Record>& batch);
    void finish();
    void onStopped() override;
    double totalS() const;
    QString checkReferencePath() const;
    ident::TransferFunction model_;
    // Read from the device at begin().
    double y0Counts_ = 0, offsetCounts_ = 0, nmPerCount_ = 0.25, slewCodesPerS_ = 0;
    double u0Code_ = 0, presentNm_ = 0;
    double seqStart_ = 0;     // device time of the sequence's first tick, s
    quint64 endTick_ = 0;     // the last record's tick
    quint64 seqEndTick_ = 0;  // the first tick after the reference
    std::vector<device::Record> data_;
    control::LoopResponse measured_, predicted_;
    qint64 trialId_ = -1;
    bool finishing_ = false;
    bool referenceOn_ = false;   // this run switched the device's reference path on
    bool hysteresisOn_ = false;  // ... and its hysteresis inverse
    bool modelSent_ = false;     // begin() has sent the hysteresis model
};

// Identification run: initialization -> step test -> TABLE I -> recommended model.
struct IdentifyParams {
    InitParams init;
    StepParams step;
    ident::TableOptions table;  // the paper's nine structures, margin 4 points
};

// Runs InitExperiment and StepExperiment in turn, then ident::identifyTable.
class IdentifyExperiment final : public Procedure<Kind::Identify, IdentifyParams> {
    Q_OBJECT
public:
    IdentifyExperiment(device::DeviceClient& client, int channel, IdentifyParams p = {},
                       QObject* parent = nullptr);
    ~IdentifyExperiment() override;
    QJsonObject parameters() const override;
    const std::optional<ident::ModelTable>& table() const { return table_; }

protected:
    QString validateParameters() const override;
    void begin() override;
    void onStopped() override;

private:
    void runStep();
    void runTable();
    void runChild(Experiment* child, double from, double to, QJsonObject* result,
                  void (IdentifyExperiment::*next)());
    std::unique_ptr<InitExperiment> init_;
    std::unique_ptr<StepExperiment> step_;
    std::optional<ident::ModelTable> table_;
    QJsonObject initResult_, stepResult_;
    std::shared_ptr<std::atomic<bool>> cancelTable_ = std::make_shared<std::atomic<bool>>(false);
};

}  // namespace piezo::experiment
