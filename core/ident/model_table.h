#pragma once
// The model table of the paper's section III-B / TABLE I: several structures fitted to one
// record in parallel, ranked, and a recommendation of the simplest adequate model.
#include "ident/estimator.h"

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace piezo::ident {

// The nine rows of TABLE I: 1p0z, 2p0z, 2p1z, 3p0z, 3p0z+d, 3p1z, 3p1z+d, 3p2z, 3p2z+d.
std::vector<Structure> paperStructures();
// Every np <= maxPoles, nz < np, without and with delay.
std::vector<Structure> allStructures(int maxPoles = 4);
// "paper", "all" or a LIST like "2:1,3:2:d" (poles:zeros, ":d" for a delay). Returns
// std::nullopt and one sentence in *error for bad text.
std::optional<std::vector<Structure>> parseStructures(const std::string& text, std::string* error);

const char* criterionName(Criterion c);  // "AIC", "AICc", "BIC", "FPE"
std::optional<Criterion> parseCriterion(const std::string& name);
double criterionValue(const FitFigures& f, Criterion c);

// Settings of a model table run.
struct TableOptions {
    EstimationOptions estimation;  // its cancel flag stops the whole table
    int threads = 0;               // 0: one per hardware thread
    // The recommendation: the simplest stable model (any estimated initial state inside the
    // record: IdentifiedModel::startBeyondRecord) whose fit is within this many
    // percentage points of the best (the paper took 2p1z at 90.35% over 3p2z at 93.4%).
    double marginPercent = 4.0;
    Criterion criterion = Criterion::Aicc;
    // Called after each structure, from the worker that finished it; calls are serialized.
    std::function<void(int done, int total, const Structure& finished)> progress;
};

// The result of fitting a list of structures to one record.
struct ModelTable {
    int samples = 0;
    double ts = 0.0;
    std::vector<IdentifiedModel> models;  // in the order of the structures
    std::vector<int> byFit;               // model indices, best fit first
    std::vector<int> byCriterion;         // model indices, lowest criterion first
    Criterion criterion = Criterion::Aicc;
    int recommended = -1;    // index into models, -1 when no model is stable
    std::string reason;      // why that one, in one or two sentences
    bool cancelled = false;  // models then holds the structures finished before
    double wallMs = 0.0;
    // Filled by validateTable: figures of each model on a second record.
    std::vector<FitFigures> validation;
};

// Fits every structure (in parallel across structures), ranks and recommends. Throws
// std::invalid_argument for unusable data, before any work starts.
ModelTable identifyTable(const IdentData& data, const std::vector<Structure>& structures,
                         const TableOptions& options = {});

// Scores every model on a second record and re-ranks and re-recommends by the validation
// fit, which is the fairer judge of over-fitted high orders.
void validateTable(ModelTable* table, const IdentData& validationData, double marginPercent = 4.0,
                   ValidationOffset mode = ValidationOffset::Refit);

// Recomputes byFit, byCriterion, recommended and reason of a table from its figures
// (validation figures when present).
void rankTable(ModelTable* table, double marginPercent);
// Only byFit and byCriterion, from the same figures (the recommendation is left alone).
void orderTable(ModelTable* table);

}  // namespace piezo::ident
