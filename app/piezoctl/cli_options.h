#pragma once
// The one option layer of the piezoctl sub-commands (moved here from core/control: core
// holds no command-line helpers). Every command reads its arguments through
// readCommandOptions: --help (or -h) anywhere prints the command's usage (exit 0); an
// unknown option, a missing value, an option given twice or a stray argument is one line
// "piezoctl COMMAND: why" naming the option (exit 2). Numbers are read by numberOption,
// which names the option, the text and the unit in its message.
#include "command.h"

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace piezoctl {

// What a command accepts: `--name VALUE` (also `--name=VALUE`), `--name` flags without a
// value, and, when positional is set, words that are not options (kept in order). As
// QCommandLineParser did for the commands that used it, `-name` is read as `--name`, and
// `--` ends the options.
struct OptionSpec {
    std::vector<std::string> valued;
    std::vector<std::string> flags = {};
    bool positional = false;
};

// What was given.
struct CommandOptions {
    std::map<std::string, std::string> values;  // the valued options given, by name
    std::set<std::string> flags;                // the flags given
    QStringList positional;                     // the other words, in order

    bool has(const std::string& name) const { return values.count(name) || flags.count(name); }
    // The option's text, or fallback when absent.
    QString text(const std::string& name, const QString& fallback = {}) const;
};

// The arguments read against spec; false and one sentence in *error on bad input.
bool parseOptions(const QStringList& args, const OptionSpec& spec, CommandOptions* out,
                  std::string* error);

// The preamble of every command: --help anywhere prints `usage` (0); otherwise the
// arguments are read into *out by parseOptions, and a bad one is said as
// "piezoctl COMMAND: why" (2). nullopt: go on.
std::optional<int> readCommandOptions(const char* command, const QString& usage,
                                      const QStringList& args, const OptionSpec& spec,
                                      CommandIo& io, CommandOptions* out);
// The same for a command of `--name value` options only (simulate-pid, tune, compensate).
std::optional<int> readCommandOptions(const char* command, const QString& usage,
                                      const QStringList& args,
                                      const std::vector<std::string>& known, CommandIo& io,
                                      std::map<std::string, std::string>* values);

// values[name] as a finite number, or fallback when absent; false and *error
// ("--name 'text' is not a number", with " in UNIT" when unit is given) when the text is
// not a number.
bool numberOption(const std::map<std::string, std::string>& values, const std::string& name,
                  double fallback, double* out, std::string* error, const char* unit = nullptr);

// "piezoctl COMMAND: why" on io.err; returns 2 (bad input).
int badInput(CommandIo& io, const std::string& why);

}  // namespace piezoctl
