// piezoctl identify: the paper's TABLE I from a recorded test, on the command line.
#include "cli_options.h"

#include "ident/model_table.h"
#include "ident/record_csv.h"
#include "ident/table_io.h"

#include <QFile>

#include <cmath>
#include <cstdio>
#include <optional>

namespace {

using namespace piezo::ident;

const char* const kUsage =
    "usage: piezoctl identify --input FILE.csv [options]\n"
    "\n"
    "Fits continuous-time transfer functions G(s) e^(-s tau) (time in seconds) to a recorded\n"
    "test by output error, ranks them and recommends the simplest adequate one.\n"
    "\n"
    "  --input FILE.csv        header row, columns t (s), u, y (or a piezoctl export's t_s,\n"
    "                          dac_code, counts); other columns are ignored\n"
    "  --structures S          paper (TABLE I, default), all (np <= 4), or a list such as\n"
    "                          2:1,3:2:d (poles:zeros, :d adds a delay)\n"
    "  --format F              table (default), json or csv; each model has its fit % (NRMSE,\n"
    "                          MATLAB's compare: ranks and recommends) and R^2 % (r2_percent:\n"
    "                          the coefficient of determination, the paper's fitting rate)\n"
    "  --t-col/--u-col/--y-col NAME   other column names\n"
    "  --ts SECONDS            sample time when the file has no time column\n"
    "  --validate FILE.csv     score every model on a second test and recommend by that\n"
    "  --margin POINTS         recommendation margin in fit points (default 4)\n"
    "  --criterion C           aicc (default), aic, bic or fpe\n"
    "  --offset M              estimate (default) or pre-step (mean of y before the step)\n"
    "  --initial C             initial condition: zero (at rest, input switched on at sample\n"
    "                          0), steady (at rest in steady state for the first input),\n"
    "                          estimate (initial state fitted) or auto (default: the best\n"
    "                          criterion); the table and JSON say which was used\n"
    "  --starts N              starting points of the output-error search per structure\n"
    "                          (default 8, 1 = SVF -> SRIVC only)\n"
    "  --stable                reject unstable steps during the whole search\n"
    "  --allow-unstable        keep an unstable fit when it is the best (it is flagged and\n"
    "                          never recommended); by default the best stable fit is kept\n"
    "  --residuals             add the residual analysis (whiteness, independence of the\n"
    "                          input, lags 0..25, 99% bounds) to the table output\n"
    "  --threads N             worker threads (default: one per core)\n"
    "  --progress              one line on stderr per finished structure\n"
    "  --output FILE           write the result there instead of stdout\n";
const piezoctl::OptionSpec kOptions{
    {"input", "structures", "format", "t-col", "u-col", "y-col", "ts", "validate", "margin",
     "criterion", "offset", "initial", "starts", "threads", "output"},
    {"stable", "allow-unstable", "residuals", "progress"}};

int runIdentify(piezoctl::CommandOptions& opt, piezoctl::CommandIo& io) {
    if (!opt.has("input")) {
        io.err << "piezoctl identify: --input FILE.csv is required (see --help)\n";
        return 2;
    }
    std::string err;
    const auto list =
        parseStructures(opt.text("structures", QStringLiteral("paper")).toStdString(), &err);
    if (!list) {
        io.err << "piezoctl identify: --structures: " << QString::fromStdString(err) << "\n";
        return 2;
    }
    const QString fmt = opt.text("format", QStringLiteral("table"));
    if (fmt != QLatin1String("table") && fmt != QLatin1String("json") &&
        fmt != QLatin1String("csv")) {
        io.err << "piezoctl identify: --format must be table, json or csv, not '" << fmt << "'\n";
        return 2;
    }
    TableOptions options;
    bool marginOk = false;
    const double marginValue = opt.text("margin", QStringLiteral("4")).toDouble(&marginOk);
    if (!marginOk || !(marginValue >= 0.0) || !std::isfinite(marginValue)) {
        io.err << "piezoctl identify: --margin must be a number of fit points >= 0\n";
        return 2;
    }
    options.marginPercent = marginValue;
    const QString crit = opt.text("criterion", QStringLiteral("aicc")).toLower();
    if (crit == QLatin1String("aicc"))
        options.criterion = Criterion::Aicc;
    else if (crit == QLatin1String("aic"))
        options.criterion = Criterion::Aic;
    else if (crit == QLatin1String("bic"))
        options.criterion = Criterion::Bic;
    else if (crit == QLatin1String("fpe"))
        options.criterion = Criterion::Fpe;
    else {
        io.err << "piezoctl identify: --criterion must be aicc, aic, bic or fpe, not '" << crit
               << "'\n";
        return 2;
    }
    const QString off = opt.text("offset", QStringLiteral("estimate"));
    if (off == QLatin1String("estimate"))
        options.estimation.offset = OffsetMode::Estimate;
    else if (off == QLatin1String("pre-step"))
        options.estimation.offset = OffsetMode::PreStepWindow;
    else {
        io.err << "piezoctl identify: --offset must be estimate or pre-step, not '" << off << "'\n";
        return 2;
    }
    options.estimation.enforceStability = opt.has("stable");
    options.estimation.allowUnstable = opt.has("allow-unstable");
    if (opt.has("stable") && opt.has("allow-unstable")) {
        io.err << "piezoctl identify: --stable and --allow-unstable contradict each other\n";
        return 2;
    }
    const auto ic =
        parseInitialCondition(opt.text("initial", QStringLiteral("auto")).toStdString());
    if (!ic) {
        io.err << "piezoctl identify: --initial must be zero, steady, estimate or auto, not '"
               << opt.text("initial", QStringLiteral("auto")) << "'\n";
        return 2;
    }
    options.estimation.initial = *ic;
    bool startsOk = false;
    options.estimation.starts = opt.text("starts", QStringLiteral("8")).toInt(&startsOk);
    constexpr int kMaxStarts = 100;
    if (!startsOk || options.estimation.starts < 1 || options.estimation.starts > kMaxStarts) {
        io.err << "piezoctl identify: --starts must be a whole number from 1 to " << kMaxStarts
               << ", not '" << opt.text("starts", QStringLiteral("8")) << "'\n";
        return 2;
    }
    bool threadsOk = false;
    options.threads = opt.text("threads", QStringLiteral("0")).toInt(&threadsOk);
    if (!threadsOk || options.threads < 0) {
        io.err << "piezoctl identify: --threads must be a whole number >= 0\n";
        return 2;
    }

    RecordColumns columns;
    columns.t = opt.text("t-col", QStringLiteral("t")).toStdString();
    columns.u = opt.text("u-col", QStringLiteral("u")).toStdString();
    columns.y = opt.text("y-col", QStringLiteral("y")).toStdString();
    if (opt.has("ts")) {
        columns.ts = piezoctl::finiteNumber(opt.text("ts"));
        if (!columns.ts || !(*columns.ts > 0)) {
            io.err << "piezoctl identify: --ts must be a positive number of seconds, not '"
                   << opt.text("ts") << "'\n";
            return 2;
        }
    }
    const auto data = loadRecordCsv(opt.text("input").toStdString(), columns, &err);
    if (!data) {
        io.err << QString::fromStdString(err) << "\n";
        return 2;
    }
    std::optional<IdentData> validation;
    if (opt.has("validate")) {
        validation = loadRecordCsv(opt.text("validate").toStdString(), columns, &err);
        if (!validation) {
            io.err << QString::fromStdString(err) << "\n";
            return 2;
        }
    }
    if (opt.has("progress"))
        options.progress = [&io](int done, int total, const Structure& s) {
            io.err << "identify: " << done << "/" << total << " "
                   << QString::fromStdString(s.label()) << "\n";
            io.err.flush();
        };

    ModelTable table;
    try {
        table = identifyTable(*data, *list, options);
        if (validation)
            validateTable(&table, *validation, options.marginPercent);
    } catch (const std::invalid_argument& e) {
        io.err << opt.text("input") << ": " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        return io.fail(e.what(), 1);
    }
    QByteArray text;
    if (fmt == QLatin1String("json"))
        text = tableToJsonText(table);
    else if (fmt == QLatin1String("csv"))
        text = QByteArray::fromStdString(tableToCsv(table));
    else
        text = QByteArray::fromStdString(
            tableToText(table) + (opt.has("residuals") ? "\n" + residualsToText(table) : ""));
    if (opt.has("output")) {
        QFile f(opt.text("output"));
        if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate) || f.write(text) != text.size()) {
            io.err << opt.text("output") << ": cannot be written (" << f.errorString() << ")\n";
            return 1;
        }
        return 0;
    }
    io.out << QString::fromUtf8(text);
    return 0;
}

const piezoctl::CommandRegistrar reg{"identify", "fit transfer functions to a test (TABLE I)",
                                     kUsage, kOptions, runIdentify};

}  // namespace
