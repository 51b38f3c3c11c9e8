#pragma once
// The one registry of experiment kinds. Each kind (init, sweep, step, verify, closed-loop,
// identify) registers in one entry of kinds.cpp what the rest of the program asks of it:
// its parameters (the catalog), the factory that builds it from values, the one-line
// summary of a stored run (the runs table, the report, the self-test), the text piezoctl
// run prints, which of the GUI's result layouts draws it, and how it comes by its inverse.
// Code outside core/experiment names a kind through Kind and asks findKind() instead of
// comparing run types as strings.
#include "experiment/catalog.h"

#include <QJsonObject>
#include <QString>

#include <memory>
#include <vector>

namespace piezo::store {
class SessionStore;
struct RunInfo;
}  // namespace piezo::store

namespace piezo::experiment {

class Reader;  // catalog_detail.h

/// Which of the GUI's result layouts draws a kind's result (ResultView has one per value).
enum class ResultLayout { Init, Sweep, Step, Verify, ClosedLoop, Identify };

/// What a factory needs besides the values.
struct FactoryContext {
    device::DeviceClient& client;
    int channel;
    store::SessionStore* store;  ///< may be null: nothing stored to read an inverse from
};

struct ExperimentKind {
    Kind id;
    QString name;  ///< the run type: "sweep"
    ExperimentSpec spec;
    /// Builds the experiment from values the Reader checks; null after r.fail().
    std::unique_ptr<Experiment> (*create)(Reader& r, const FactoryContext& context);
    /// The key result of a completed run's result object, one line in the window's language.
    QString (*summary)(const QJsonObject& result);
    /// What piezoctl run prints for a completed run (plain text, not translated).
    QString (*text)(const Experiment& done);
    ResultLayout layout;
    /// Positions through an inverse whatever the values say (Verify), so its source is
    /// worth saying and the session's sweeps are read; the others only with `inverse pi`.
    bool inverts = false;
    /// For a kind that inverts: where the values' inverse comes from, one sentence for
    /// the form ("" without a store to look in); null for the others.
    QString (*inverseNote)(const ParameterValues& values, store::SessionStore* store,
                           int channel) = nullptr;
};

/// Every kind, in the order of Kind.
const std::vector<ExperimentKind>& experimentKinds();
/// The entry of a run type; null for an unknown one.
const ExperimentKind* findKind(const QString& name);
const ExperimentKind& kindEntry(Kind id);
/// Whether a stored run's type is `id` (false for an unknown type).
bool isKind(const QString& name, Kind id);

/// The key result of a stored run: its kind's summary, "partial: N samples" for a run
/// that did not complete, "" for one without a result or of an unknown kind.
QString runSummary(const store::RunInfo& run);

}  // namespace piezo::experiment
