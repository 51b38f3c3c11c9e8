#pragma once
// What the command line (piezoctl simulate-pid, tune) and the GUI share: reading a model
// given as text or as a file written by `piezoctl identify --format json`, and the named
// figures of a loop in the order and with the keys that piezoctl prints. (Option parsing
// is piezoctl's own: app/piezoctl/cli_options.h.)
#include "control/closed_loop.h"
#include "control/loop_analysis.h"
#include "ident/transfer_function.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace piezo::control {

// `NUM/DEN[:DELAY]`, or a path to identify's JSON: one model object ({"num", "den",
// "delay_s"}) or the whole output ({"recommended": INDEX, "models": [...]}). The model
// must be strictly proper (what a physical actuator and the ZOH simulation need).
// nullopt and one sentence in *error otherwise.
std::optional<ident::TransferFunction> modelFromArgument(const std::string& argument,
                                                         std::string* error);

// rise_time_s, overshoot_percent, undershoot_percent, settling_time_s,
// steady_state_error, iae, ise, itae, peak_u, gain_margin_db, phase_margin_deg,
// crossover_rad_s, ms; NaN or infinity where a figure does not exist (piezoctl writes
// null). "stable" is margins.stable.
std::vector<std::pair<std::string, double>> loopFigures(const StepMetrics& step,
                                                        const LoopMargins& margins);

}  // namespace piezo::control
