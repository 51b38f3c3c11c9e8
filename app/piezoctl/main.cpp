// piezoctl: the headless command line of PiezoDesk. Every sub-command runs the same
// core/ code as the GUI; see `piezoctl help`.
#include "cli_options.h"
#include "command.h"

#include <QCoreApplication>

namespace piezoctl {
std::map<QString, CommandInfo>& commandRegistry() {
    static std::map<QString, CommandInfo> registry;
    return registry;
}
}  // namespace piezoctl

namespace {
void printUsage(QTextStream& s) {
    s << "usage: piezoctl <command> [options]\n\ncommands:\n";
    for (const auto& [name, info] : piezoctl::commandRegistry())
        s << "  " << name.leftJustified(14) << info.summary << "\n";
    s << "\n`piezoctl <command> --help` describes a command's options.\n";
}
}  // namespace

int main(int argc, char* argv[]) {
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("piezoctl"));
    QCoreApplication::setOrganizationName(QStringLiteral("PiezoDesk"));
    QCoreApplication::setApplicationVersion(QStringLiteral(PIEZODESK_VERSION));

    QTextStream out(stdout);
    QTextStream err(stderr);
    QStringList args = QCoreApplication::arguments().mid(1);
    if (args.isEmpty() || args.first() == QLatin1String("help") ||
        args.first() == QLatin1String("--help") || args.first() == QLatin1String("-h")) {
        printUsage(args.isEmpty() ? err : out);
        return args.isEmpty() ? 2 : 0;
    }
    if (args.first() == QLatin1String("--version")) {
        out << "piezoctl " << PIEZODESK_VERSION << "\n";
        return 0;
    }
    const QString name = args.takeFirst();
    const auto& registry = piezoctl::commandRegistry();
    const auto it = registry.find(name);
    if (it == registry.end()) {
        err << "piezoctl: unknown command '" << name << "'\n";
        printUsage(err);
        return 2;
    }
    piezoctl::CommandIo io{out, err, name};
    const int rc = piezoctl::runCommandWith(it->second, args, io);
    out.flush();
    err.flush();
    return rc;
}
