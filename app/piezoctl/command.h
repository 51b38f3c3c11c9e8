#pragma once
// piezoctl sub-commands register themselves here; main.cpp dispatches by name.
//
// A command file defines its usage text, the options it accepts, a function and one static
// registrar:
//   const char* const kUsage = "usage: piezoctl identify --input FILE ...";
//   const piezoctl::OptionSpec kOptions{{"input", "format"}, {"stable"}};
//   int runIdentify(piezoctl::CommandOptions& options, piezoctl::CommandIo& io);
//   const piezoctl::CommandRegistrar reg{"identify", "fit transfer functions", kUsage,
//                                        kOptions, runIdentify};
// The dispatcher reads the arguments against the options first (cli_options.h): --help
// prints the usage, a bad option is one line naming it (exit 2), and the function sees only
// what was read. Return 0 on success, 2 for bad input (bad file, bad value: one clear line
// on io.err naming what and where), 1 for a failure at run time (device error, lost link).
#include <QStringList>
#include <QTextStream>

#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace piezoctl {

struct CommandIo {
    QTextStream& out;
    QTextStream& err;
    QString command;  // the command's name, for its messages

    /// "piezoctl COMMAND: why" on err; returns rc (the exit code).
    int fail(const QString& why, int rc) {
        err << "piezoctl " << command << ": " << why << "\n";
        return rc;
    }
};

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
    // --device ADDR, the embedded controller ("sim") when absent.
    QString device() const { return text("device", QStringLiteral("sim")); }
};

// A command's work, on the options as read (it may take them apart: they are its own).
using CommandFn = std::function<int(CommandOptions& options, CommandIo& io)>;

struct CommandInfo {
    QString summary;
    std::function<QString()> usage;       // what --help prints
    std::function<OptionSpec()> options;  // what the arguments are read against
    CommandFn run;
};

std::map<QString, CommandInfo>& commandRegistry();

struct CommandRegistrar {
    CommandRegistrar(const char* name, const char* summary, const char* usage, OptionSpec options,
                     CommandFn fn)
        : CommandRegistrar(
              name, summary, [usage] { return QString::fromUtf8(usage); },
              [options = std::move(options)] { return options; }, std::move(fn)) {}
    // For a command whose usage and options are made when it runs (run: from the
    // experiments' parameters).
    CommandRegistrar(const char* name, const char* summary, std::function<QString()> usage,
                     std::function<OptionSpec()> options, CommandFn fn) {
        commandRegistry()[QString::fromLatin1(name)] = {
            QString::fromUtf8(summary), std::move(usage), std::move(options), std::move(fn)};
    }
};

}  // namespace piezoctl
