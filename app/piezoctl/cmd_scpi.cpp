// piezoctl scpi: sends raw SCPI lines to a controller and prints the answers.
#include "cli_device.h"
#include "cli_options.h"

namespace {

const char* const kUsage =
    "usage: piezoctl scpi [--device ADDR] COMMAND...\n"
    "  Sends each COMMAND; a query (ending in '?') prints its answer, a write\n"
    "  prints nothing unless the controller reports an error.\n"
    "  ADDR: sim[?profile=paper&speed=1&seed=1] (default), tcp://HOST[:PORT],\n"
    "        serial:/dev/ttyUSB0[?baud=115200]\n";
const piezoctl::OptionSpec kOptions{{"device"}, {}, true};

int runScpi(piezoctl::CommandOptions& options, piezoctl::CommandIo& io) {
    const QString device = options.text("device", QStringLiteral("sim"));
    const QStringList& commands = options.positional;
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

const piezoctl::CommandRegistrar registrar{"scpi", "send SCPI commands to a controller", kUsage,
                                           kOptions, runScpi};

}  // namespace
