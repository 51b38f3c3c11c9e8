// piezoctl scpi: sends raw SCPI lines to a controller and prints the answers.
#include "cli_device.h"
#include "cli_options.h"

#include "protocol/scpi_parser.h"

namespace {

const char* const kUsage =
    "usage: piezoctl scpi [--device ADDR] COMMAND...\n"
    "  Sends each COMMAND; a line with a query prints its answer (a field per\n"
    "  query), a write prints nothing. Any unit the controller refuses is\n"
    "  reported on stderr and the exit code is 1.\n"
    "  ADDR: sim[?profile=paper&speed=1&seed=1] (default), tcp://HOST[:PORT],\n"
    "        serial:/dev/ttyUSB0[?baud=115200]\n";
const piezoctl::OptionSpec kOptions{{"device"}, {}, true};

int runScpi(piezoctl::CommandOptions& options, piezoctl::CommandIo& io) {
    const QString device = options.device();
    const QStringList& commands = options.positional;
    if (commands.isEmpty()) {
        io.err << "piezoctl scpi: no command given (try piezoctl scpi --help)\n";
        return 2;
    }
    auto client = piezoctl::connectDevice(device, io);
    if (!client)
        return piezoctl::connectFailure(device);
    int rc = 0;
    for (const QString& c : commands) {
        const piezo::device::Reply r = piezoctl::runCommand(*client, c);
        if (!r.ok && r.deviceError == 0) {
            io.err << "piezoctl scpi: " << r.error << "\n";
            return 1;  // the link failed: the rest cannot run
        }
        // The answer, whether or not a unit beside it was refused (its field is empty).
        if (!r.block.isEmpty())
            io.out << QStringLiteral("#binary block of %1 bytes").arg(r.block.size()) << "\n";
        else if (piezo::protocol::hasQuery(c.toStdString()))
            io.out << r.text << "\n";
        if (!r.ok) {
            io.err << "piezoctl scpi: " << r.error << "\n";
            rc = 1;
        }
    }
    return rc;
}

const piezoctl::CommandRegistrar registrar{"scpi", "send SCPI commands to a controller", kUsage,
                                           kOptions, runScpi};

}  // namespace
