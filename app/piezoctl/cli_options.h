#pragma once
// Option parsing of the piezoctl sub-commands (moved here from core/control: core holds
// no command-line helpers).
#include "command.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace piezoctl {

// `--name value` pairs. Every name must be in known; a name twice, a missing value or
// an unknown name is an error (one sentence in *error).
bool parseLongOptions(const std::vector<std::string>& args, const std::vector<std::string>& known,
                      std::map<std::string, std::string>* values, std::string* error);
// values[name] as a finite number, or fallback when absent; false and *error when the
// text is not a number.
bool numberOption(const std::map<std::string, std::string>& values, const std::string& name,
                  double fallback, double* out, std::string* error);

// The preamble of a command of `--name value` options (simulate-pid, tune, compensate):
// --help anywhere prints `usage` (0); otherwise the arguments are read into *values by
// parseLongOptions, and a bad one is said as "piezoctl COMMAND: why" (2). nullopt: go on.
std::optional<int> readCommandOptions(const char* command, const char* usage,
                                      const QStringList& args,
                                      const std::vector<std::string>& known, CommandIo& io,
                                      std::map<std::string, std::string>* values);
// "piezoctl COMMAND: why" on io.err; returns 2 (bad input).
int badInput(CommandIo& io, const char* command, const std::string& why);

}  // namespace piezoctl
