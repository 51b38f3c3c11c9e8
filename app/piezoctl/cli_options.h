#pragma once
// The one option layer of the piezoctl sub-commands (moved here from core/control: core
// holds no command-line helpers). The dispatcher runs every command through runCommandWith:
// --help (or -h) anywhere prints the command's usage (exit 0); an unknown option, a missing
// value, an option given twice or a stray argument is one line "piezoctl COMMAND: why"
// naming the option (exit 2); only then does the command run. Numbers are read by
// numberOption, which names the option, the text and the unit in its message.
#include "command.h"

#include <map>
#include <optional>
#include <string>

namespace piezoctl {

// The arguments read against spec; false and one sentence in *error on bad input.
bool parseOptions(const QStringList& args, const OptionSpec& spec, CommandOptions* out,
                  std::string* error);

// The command `info` run on `args` (the words after its name): its usage for --help (0),
// one line for a bad option (2), else what its function returns.
int runCommandWith(const CommandInfo& info, const QStringList& args, CommandIo& io);

// An option's text as a finite number ("+" allowed, nothing around it), or nullopt.
std::optional<double> finiteNumber(const QString& text);
// An option's text as a whole number (decimal, "+" or "-" allowed), or nullopt.
std::optional<qint64> wholeNumber(const QString& text);

// values[name] as a finite number, or fallback when absent; false and *error
// ("--name 'text' is not a number", with " in UNIT" when unit is given) when the text is
// not a number.
bool numberOption(const std::map<std::string, std::string>& values, const std::string& name,
                  double fallback, double* out, std::string* error, const char* unit = nullptr);

// "piezoctl COMMAND: why" on io.err; returns 2 (bad input).
int badInput(CommandIo& io, const std::string& why);

}  // namespace piezoctl
