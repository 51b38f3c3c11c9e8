// piezoctl import: step-test data recorded by another tool (a CSV) stored as a completed
// step run of a session database (store::importStepCsv), so that the Identify page, the
// report, `piezoctl export` and `piezoctl runs` take it like a recorded one.
#include "cli_options.h"

#include "protocol/contract.h"
#include "store/session_store.h"
#include "store/step_import.h"

#include <QFile>
#include <QFileInfo>

namespace {

using namespace piezo::store;

const char* const kUsage =
    "usage: piezoctl import --db FILE --input FILE.csv [options]\n"
    "\n"
    "Stores a step test recorded elsewhere as a completed step run of the session (the file\n"
    "is made when it does not exist) and prints its run id. A run in DAC codes and sensor\n"
    "counts is identified like a recorded one (the Identify page lists it; piezoctl export\n"
    "writes it in identify's columns); one in volts and nanometres is kept, exported and\n"
    "reported, but identification works in codes and counts.\n"
    "\n"
    "  --db FILE               the session database\n"
    "  --input FILE.csv        header row, then one row per sample; other columns ignored\n"
    "  --t-col/--u-col/--y-col NAME   the columns (default t, u, y; without these and the\n"
    "                          units, a piezoctl export's t_s, dac_code, counts are taken\n"
    "                          in codes and counts when t, u, y are not there)\n"
    "  --ts SECONDS            sample time when the file has no time column\n"
    "  --u-unit U              V (default) or code: DAC codes 0..65535\n"
    "  --y-unit U              nm (default) or counts: sensor counts (nm from the channel's\n"
    "                          calibration when the session has one)\n"
    "  --channel N             the channel it was recorded on, 1..12 (default 1)\n"
    "  --recorded-by TEXT      what recorded it (the run's device field)\n";
const piezoctl::OptionSpec kOptions{
    {"db", "input", "t-col", "u-col", "y-col", "ts", "u-unit", "y-unit", "channel", "recorded-by"}};

constexpr int kChannels = piezo::protocol::kChannelCount;

int runImport(piezoctl::CommandOptions& options, piezoctl::CommandIo& io) {
    auto bad = [&](const QString& line) { return io.fail(line, 2); };
    for (const char* required : {"db", "input"})
        if (!options.has(required))
            return bad(
                QStringLiteral("--%1 is required (see --help)").arg(QLatin1String(required)));
    StepImportOptions o;
    o.tColumn = options.text("t-col", o.tColumn);
    o.uColumn = options.text("u-col", o.uColumn);
    o.yColumn = options.text("y-col", o.yColumn);
    o.deviceIdn = options.text("recorded-by");
    o.readExport = !(options.has("t-col") || options.has("u-col") || options.has("y-col") ||
                     options.has("u-unit") || options.has("y-unit"));
    if (options.has("ts")) {
        const auto ts = piezoctl::finiteNumber(options.text("ts"));
        if (!ts || *ts <= 0)
            return bad(QStringLiteral("--ts '%1' is not a positive number of seconds")
                           .arg(options.text("ts")));
        o.ts = *ts;
    }
    const QString uUnit = options.text("u-unit", QStringLiteral("V"));
    if (uUnit == QLatin1String("code"))
        o.input = StepImportOptions::Input::DacCode;
    else if (uUnit != QLatin1String("V"))
        return bad(QStringLiteral("--u-unit must be V or code, not '%1'").arg(uUnit));
    const QString yUnit = options.text("y-unit", QStringLiteral("nm"));
    if (yUnit == QLatin1String("counts"))
        o.output = StepImportOptions::Output::Counts;
    else if (yUnit != QLatin1String("nm"))
        return bad(QStringLiteral("--y-unit must be nm or counts, not '%1'").arg(yUnit));
    if (options.has("channel")) {
        const auto ch = piezoctl::wholeNumber(options.text("channel"));
        if (!ch || *ch < 1 || *ch > kChannels)
            return bad(QStringLiteral("--channel must be a channel from 1 to %1, not '%2'")
                           .arg(kChannels)
                           .arg(options.text("channel")));
        o.channel = static_cast<int>(*ch);
    }
    const QString input = options.text("input");
    if (!QFileInfo(input).isFile())
        return bad(input + QStringLiteral(": no such file"));

    // The importer writes: a session another process records into is refused up front
    // ("in use by process N"), not after the whole file has been read.
    const QString db = options.text("db");
    const bool existed = QFileInfo::exists(db);
    SessionStore store;
    if (!store.open(db, {/*create=*/true, /*allowShared=*/false}))
        return bad(store.lastError());
    QString error;
    const auto id = importStepCsv(store, input, o, &error);
    if (!id) {
        // The file (its line and column named) is the user's input; a database that
        // refuses the run is a failure at run time. A session made for this import and
        // left empty goes again.
        const int rc = store.lastError().isEmpty() ? 2 : 1;
        store.close();
        if (!existed)
            for (const char* suffix : {"", "-wal", "-shm", ".lock"})
                QFile::remove(db + QLatin1String(suffix));
        return io.fail(error, rc);
    }
    io.out << QStringLiteral("run %1: %2 samples on channel %3 from %4")
                  .arg(*id)
                  .arg(store.run(*id)->parameters[QLatin1String("rows")].toInteger())
                  .arg(o.channel)
                  .arg(QFileInfo(input).fileName())
           << "\n";
    return 0;
}

const piezoctl::CommandRegistrar reg{"import", "store a step test recorded elsewhere as a run",
                                     kUsage, kOptions, runImport};

}  // namespace
