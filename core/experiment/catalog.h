#pragma once
// The experiment catalog: for every kind of run (init, sweep, step, verify, closed-loop,
// identify) its parameters with the paper's defaults, units, ranges and help text, and the
// one factory that turns a set of values into an Experiment (each kind's part of both is
// registered in kinds.cpp). `piezoctl run` generates its options from it and the GUI its
// forms, so both build the same experiment from the same values; the experiment's own
// validate() stays the authority on what is refused.
#include "control/pid.h"
#include "control/reference_shaper.h"
#include "experiment/procedures.h"
#include "store/records.h"

#include <QString>
#include <QStringList>
#include <QVariantMap>

#include <limits>
#include <memory>
#include <optional>
#include <vector>

namespace piezo::store {
class SessionStore;
}

namespace piezo::experiment {

struct ParameterSpec {
    enum class Type { Number, Integer, Choice, NumberList, File, Text };
    QString key;    ///< option name (--key) and form field id
    QString label;  ///< for forms: "Increment"
    QString unit;   ///< "V", "s", "nm", "counts", "" (plain number)
    Type type = Type::Number;
    QVariant defaultValue;            ///< invalid: optional, no value unless given
    double minimum = 0, maximum = 0;  ///< the field's range (validate() decides)
    int decimals = 3;                 ///< shown in a form
    QStringList choices;              ///< Choice
    QString help;                     ///< one or two sentences, naming the paper's section
    bool optional() const { return !defaultValue.isValid(); }
};

struct ExperimentSpec {
    QString kind;   ///< "sweep"
    QString title;  ///< "Steady-state sweep"
    QString help;   ///< what it does, after the paper
    std::vector<ParameterSpec> parameters;
    const ParameterSpec* find(const QString& key) const;
    /// The parameter a refusal is about: the key its sentence starts with, as every
    /// experiment's validate() and the reader write them ("increment must be ...",
    /// "impulses: ...", "'x' is not ..."; the Chinese translations put a full-width colon
    /// or a space after it); null when it names none.
    const ParameterSpec* named(const QString& message) const;
};

/// Every experiment, in the order of the operator's day.
const std::vector<ExperimentSpec>& catalog();
/// The spec of one kind; null for an unknown kind.
const ExperimentSpec* findExperiment(const QString& kind);
/// What the operator reads for a kind, in the window's language ("Step test" for "step");
/// the kind itself when the catalog has no such kind.
QString kindTitle(const QString& kind);
/// Every option key used by any kind (for a command line that accepts them all).
QStringList allParameterKeys();

/// The values of a form or a command line: key -> number or text. Missing keys take the
/// spec's default; numbers may be given as text ("0.5"), lists as "1,2,3".
using ParameterValues = QVariantMap;

/// The defaults of one kind, as values.
ParameterValues defaultValues(const QString& kind);

/// Builds an experiment of `kind` on `client` for `channel` from `values`. Returns null and
/// sets *error to one sentence (naming the key) when a value cannot be read as its type
/// or a key is unknown. The experiment still has to pass validate(). With a store, Verify
/// inverts the channel's last completed sweep unless slope or intercept are given.
std::unique_ptr<Experiment> createExperiment(const QString& kind, device::DeviceClient& client,
                                             int channel, const ParameterValues& values,
                                             store::SessionStore* store, QString* error);

/// A closed-loop step of a design, as the tuning page runs it to measure what it predicted.
struct ClosedLoopStep {
    control::PidGains gains;
    double stepNm = 0;  ///< above the present position
    double fromV = 0;   ///< the loop closes at rest at this output (the prediction's rest)
    bool throughInverse = false;
    double predictedSettlingS = std::numeric_limits<double>::quiet_NaN();
    double predictionS = 0;  ///< the prediction's length: the duration without a settling
    QString model;           ///< NUM/DEN[:DELAY], every digit
    control::ReferenceFilter reference;  ///< the prediction's path (empty: none)
};
/// Long enough to see the loop settle and a little of the rest after it: 1.6 times the
/// predicted settling time within 20..5000 s, or the prediction's length when it does not
/// settle. The run records the next whole second.
double closedLoopStepDuration(double predictedSettlingS, double predictionS);
/// The closed-loop kind's values for that step (reference step, duration above, the path
/// as three texts when there is one, inverse pi when asked).
ParameterValues closedLoopStepValues(const ClosedLoopStep& step);

/// createExperiment + validate() on an unconnected client: empty when the values would
/// start, else the sentence that refuses them. Sends nothing anywhere.
QString checkParameters(const QString& kind, int channel, const ParameterValues& values,
                        store::SessionStore* store = nullptr);

}  // namespace piezo::experiment
