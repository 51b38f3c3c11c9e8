#pragma once
// What a channel's servo runs (ServoDesign), and the one codec between a design and the
// PID trial the session keeps of it: AppSession stores an applied design as a trial and
// reads the last one back to re-apply it; the tuning page lists a channel's trials and
// puts one back in its fields; a closed-loop run stores its trial with the same keys
// (core/experiment/closed_loop.cpp: n, b, c and the path in the trial's reference).
#include "control/pid.h"
#include "control/reference_shaper.h"
#include "control/tuning.h"
#include "store/records.h"

#include <QJsonObject>

#include <QStringList>

#include <optional>
#include <vector>

namespace piezo::session {

/// What a channel's servo runs: the feedback gains and, when it is switched on, the
/// reference path of a two-degree-of-freedom design (empty: the Pid alone).
struct ServoDesign {
    control::PidGains gains;
    control::ReferenceFilter reference;
    /// The channel's PI inverse under the servo (HYST:STAT): on for a design made on a model
    /// identified through it. None: not part of the design (Apply leaves it as it is).
    std::optional<bool> inverseOn;
    /// The channel joins the inverse to the servo in the cascade form (SERV:HYST:MODE
    /// CASCADE), which no design the host makes is for: set by a read-back, and sent again
    /// only when a failed Apply puts such a design back as it was.
    bool inverseCascade = false;
};

/// {"kp", "ki", "kd", "n", "b", "c"[, "path"][, "inverse": "pi"|"none"]}: the design as
/// the event log and an applied trial's reference keep it.
QJsonObject servoDesignJson(const ServoDesign& design);
/// The trial of a design applied to `channel`, not yet run: its reference is
/// servoDesignJson with "shape": "applied", its prediction what the model predicted.
store::PidTrialRecord appliedTrial(int channel, const ServoDesign& design,
                                   const QJsonObject& predicted);
/// What an applied trial keeps of the design's prediction: control::loopFigures by their
/// names (null where a figure does not exist), "stable", the sample time "ts" and the step
/// "amplitude_counts" it was predicted for.
QJsonObject predictedFigures(const control::LoopPrediction& prediction,
                             const control::PredictionOptions& options);
/// Whether a trial is an applied design (not a closed-loop run).
bool isAppliedTrial(const store::PidTrialRecord& trial);
/// The design of any trial: kp, ki, kd from the trial, n, b, c (default when absent, as in
/// sessions stored before they were kept), the path and the inverse's state from its
/// reference. *pathRead is false when a path is there that this build cannot read (the
/// design then has none).
ServoDesign trialDesign(const store::PidTrialRecord& trial, bool* pathRead = nullptr);

/// The trials of one channel (and those stored without one), newest first: the list the
/// Tune PID page shows and the session report prints, in these columns.
std::vector<store::PidTrialRecord> channelTrials(const std::vector<store::PidTrialRecord>& all,
                                                 int channel);
QStringList trialColumns();
QStringList trialRow(const store::PidTrialRecord& trial);

}  // namespace piezo::session
