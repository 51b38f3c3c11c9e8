#pragma once
// What the files of the experiment catalog share and nothing outside core/experiment
// includes: the tr() of their translation context, each kind's parameter table
// (parameter_specs.cpp), and the Reader that turns values into typed fields with a message
// naming the key, with the readers of the parts several kinds share (parameter_reader.cpp).
// The public faces are catalog.h (specs, createExperiment), kinds.h (the registry) and
// stored_runs.h (what a stored run gives another).
#include "experiment/catalog.h"
#include "experiment/procedures.h"

#include <QCoreApplication>

#include <cmath>
#include <optional>
#include <vector>

namespace piezo::experiment {

// The context lupdate gives the tr() and QT_TR_NOOP() of this namespace (the Reader's
// messages have their own, below).
inline QString tr(const char* text) {
    return QCoreApplication::translate("piezo::experiment", text);
}

// Each kind's parameters, title and help, its kind left empty (the registry names it).
ExperimentSpec initSpec();
ExperimentSpec sweepSpec();
ExperimentSpec stepSpec();
ExperimentSpec verifySpec();
ExperimentSpec closedLoopSpec();
ExperimentSpec identifySpec();

// Reads values into typed fields, naming the first one that is not usable (its
// messages have their own translation context; parameter_reader.cpp).
class Reader {
public:
    static QString tr(const char* text) {
        return QCoreApplication::translate("piezo::experiment::Reader", text);
    }
    Reader(const ExperimentSpec& spec, const ParameterValues& values, QString* error)
        : spec_(spec), values_(values), error_(error) {}

    /// False (and the sentence) for a key the kind does not have.
    bool checkKeys();
    /// Given and not blank.
    bool has(const QString& key) const;
    /// The value as text, trimmed, or the spec's default.
    QString text(const QString& key) const;
    // Each leaves *out as it is when the key is not given; false (and the sentence naming
    // the key) when the text is not of its type.
    bool number(const QString& key, double* out);
    bool optionalNumber(const QString& key, std::optional<double>* out);
    bool integer(const QString& key, int* out);
    bool list(const QString& key, std::vector<double>* out);
    /// Sets the error; false, so that a reader can `return r.fail(...)`.
    bool fail(const QString& why);

private:
    const ExperimentSpec& spec_;
    const ParameterValues& values_;
    QString* error_;
};

// Each reads the values of the rows of its kind's table that fill a field of the struct
// (parameter_specs.cpp), in the table's order; false, with the sentence naming the key, at
// the first that is not of its type. A key not given leaves its field as it is.
bool readFields(Reader& r, InitParams* p);
bool readFields(Reader& r, StepParams* p);
bool readFields(Reader& r, SweepParams* p);
bool readFields(Reader& r, VerifyParams* p);
bool readFields(Reader& r, ClosedLoopParams* p);
// The parts the kinds' factories read themselves:
// The reference path of a 2dof design: both filters or neither, the impulses only with
// them; each parsed by the reader piezoctl simulate-pid uses. Whether the path can run is
// the experiment's validate() (control::validateReferenceFilter).
bool readReferencePath(Reader& r, control::ReferenceFilter* f);
// NUM/DEN[:DELAY] or a file from `piezoctl identify --format json` (its recommended
// model), read by the one reader piezoctl tune and simulate-pid use.
bool readModel(const QString& argument, ClosedLoopParams* p, QString* error);

}  // namespace piezo::experiment
