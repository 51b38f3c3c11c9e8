#pragma once
// Model tables as JSON (the schema of issue 4, shared by piezoctl, the GUI and
// `piezoctl run identify`), as a TABLE I-like text table, and as CSV; and a model read
// back from that JSON or from its text form.
#include "ident/model_table.h"
#include "ident/static_fit.h"
#include "ident/transfer_function.h"

#include <QByteArray>
#include <QJsonObject>

#include <optional>
#include <string>

namespace piezo::ident {

// {"samples": N, "ts": ..., "recommended": INDEX (-1 for none), "reason": "...",
// "criterion": "AICc", "by_fit": [INDEX, ...], "by_criterion": [...], "models": [{"poles",
// "zeros", "delay", "num", "den", "delay_s", "offset", "input_rest", "fit_percent", "r2_percent",
// "mse", "fpe", "aic", "bic", "stable", "dc_gain", "pole_values", "zero_values", "param_std", "ms",
// "parameters", "initial", ["initial_state",] "starts", "starts_converged",
// "starts_at_best", "residuals"}, ...]}. num and den highest power of s first, den monic,
// time in seconds. "initial" is zero, steady or estimate (the one used); "initial_state"
// only with estimate. A validated table adds "validation_fit_percent" and
// "validation_r2_percent" to each model. fit_percent is NRMSE (MATLAB's compare),
// r2_percent the coefficient of determination (the paper's fitting rate, as far as its
// TABLE I shows).
QJsonObject tableToJson(const ModelTable& table);
QByteArray tableToJsonText(const ModelTable& table);
// Reads what tableToJson wrote (figures not in the schema, such as AICc, are recomputed
// from mse, samples and the parameter count; a missing r2_percent or
// validation_r2_percent, in files written before they existed, from the fit by
// r2PercentFromFit, which is exact; missing rankings from the figures by orderTable).
// Returns std::nullopt and one sentence naming the
// model index and key for a bad document.
std::optional<ModelTable> tableFromJson(const QJsonObject& json, std::string* error);
// One model object of that table as written: its structure ("poles", "zeros", "delay"), its
// transfer function ("num", "den", "delay_s") and rest ("offset", "input_rest"; 0 in files
// written before they were kept). No figures and no checks: tableFromJson checks the keys.
IdentifiedModel identifiedModelFromJson(const QJsonObject& o);

// One model from a command-line or dialog argument: `NUM/DEN[:DELAY]`, or a path to the
// JSON above, either one model object ({"num", "den", "delay_s"}) or the whole table
// ({"recommended": INDEX, "models": [...]}). The model must be strictly proper (what a
// physical actuator and the ZOH simulation need). nullopt and one sentence in *error
// otherwise. (piezoctl simulate-pid, tune and compensate, the tuning page's model box.)
std::optional<TransferFunction> modelFromArgument(const std::string& argument, std::string* error);
// The argument modelFromArgument reads back to the same model: `NUM/DEN[:DELAY]`, each
// coefficient with the 12 digits the identified models need (the tuning page's model box,
// the closed-loop form's model, a closed-loop run from the tuning page).
std::string modelArgument(const TransferFunction& g);

// {"lags": [0..25], "autocorrelation", "cross_correlation", "auto_bound", "cross_bound",
// "auto_outside", "cross_outside", "white", "white_statistic", "white_limit",
// "independent", "independence_statistic", "independence_limit", "independence_dof"}.
QJsonObject residualsToJson(const ResidualAnalysis& r);

// {"coefficients" (highest power first), "r_squared", "rmse", "samples", "u_min", "u_max"}:
// a steady-state fit (eq. (2)) as the sweep's result and piezoctl fit-static write it.
QJsonObject polynomialFitToJson(const PolynomialFit& f);

// The paper's TABLE I layout with G(s) written out, the rankings and the recommendation.
std::string tableToText(const ModelTable& table);
// One header line and one line per model; coefficient lists are space-separated in a cell.
std::string tableToCsv(const ModelTable& table);
// The residual analysis of every model: verdicts, statistics and the lags outside bounds.
std::string residualsToText(const ModelTable& table);

// A fit % or R² % as the tables, the window and the report print it: percentDecimals'
// decimals ("99.999" for the R² of a 99.65 % fit).
std::string percentText(double percent);
QString percentQText(double percent);
// The R² % of a stored model object: as written, or (files from before R² was stored)
// from its fit on the same record (r2PercentFromFit, exact).
double r2PercentOf(const QJsonObject& o, const char* r2Key = "r2_percent",
                   const char* fitKey = "fit_percent");

}  // namespace piezo::ident
