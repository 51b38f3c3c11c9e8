// piezoctl scpi: sends raw SCPI lines to a controller and prints the answers.
#include "cli_device.h"

namespace {

int runScpi(const QStringList& args, piezoctl::CommandIo& io) {
    QString device = QStringLiteral("sim");
    QStringList commands;
    for (int i = 0; i < args.size(); ++i) {
        const QString& a = args[i];
        if (a == QLatin1String("--help") || a == QLatin1String("-h")) {
            io.out << "usage: piezoctl scpi [--device ADDR] COMMAND...\n"
                      "  Sends each COMMAND; a query (ending in '?') prints its answer, a write\n"
                      "  prints nothing unless the controller reports an error.\n"
                      "  ADDR: sim[?profile=paper&speed=1&seed=1] (default), tcp://HOST[:PORT],\n"
                      "        serial:/dev/ttyUSB0[?baud=115200]\n";
            return 0;
        }
        if (a == QLatin1String("--device")) {
            if (++i >= args.size()) {
                io.err << "piezoctl scpi: --device needs an address\n";
                return 2;
            }
            device = args[i];
        } else if (a.startsWith(QLatin1String("--device="))) {
            device = a.mid(9);
        } else {
            commands << a;
        }
    }
    if (commands.isEmpty()) {
        io.err << "piezoctl scpi: no command given (try piezoctl scpi --help)\n";
        return 2;
    }
    auto client = piezoctl::connectDevice(device, io);
    if (!client)
        return 1;
    int rc = 0;
    for (const QString& c : commands) {
        const piezo::device::Reply r = piezoctl::runCommand(*client, c);
        if (!r.ok) {
            io.err << "piezoctl scpi: " << r.error << "\n";
            rc = 1;
            if (r.deviceError == 0)
                break;  // link failure: the rest cannot run
            continue;
        }
        if (c.trimmed().endsWith(QLatin1Char('?')))
            io.out << r.text << "\n";
    }
    return rc;
}

const piezoctl::CommandRegistrar registrar{"scpi", "send SCPI commands to a controller", runScpi};

}  // namespace
