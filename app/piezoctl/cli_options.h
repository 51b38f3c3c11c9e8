#pragma once
// Option parsing of the piezoctl sub-commands (moved here from core/control: core holds
// no command-line helpers).
#include <map>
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

}  // namespace piezoctl
