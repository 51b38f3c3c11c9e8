#pragma once
// piezoctl sub-commands register themselves here; main.cpp dispatches by name.
//
// A command file defines a function and one static registrar:
//   static int runIdentify(const QStringList& args, CommandIo& io);
//   static const piezoctl::CommandRegistrar reg{"identify", "fit transfer functions", runIdentify};
// args excludes the program and command names. Return 0 on success, 2 for bad
// input (bad file, bad option: one clear line on io.err naming what and where),
// 1 for a failure at run time (device error, lost link).
#include <QStringList>
#include <QTextStream>

#include <functional>
#include <map>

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

using CommandFn = std::function<int(const QStringList& args, CommandIo& io)>;

struct CommandInfo {
    QString summary;
    CommandFn run;
};

std::map<QString, CommandInfo>& commandRegistry();

struct CommandRegistrar {
    CommandRegistrar(const char* name, const char* summary, CommandFn fn) {
        commandRegistry()[QString::fromLatin1(name)] = {QString::fromUtf8(summary), std::move(fn)};
    }
};

}  // namespace piezoctl
