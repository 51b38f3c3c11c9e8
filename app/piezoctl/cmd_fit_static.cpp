// piezoctl fit-static: the steady-state characteristic y = f(u) of section IV-A (eq. 2).
#include "cli_options.h"

#include "data/csv.h"
#include "ident/static_fit.h"
#include "ident/table_io.h"
#include "ident/transfer_function.h"

#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>
#include <string>

namespace {

using namespace piezo::ident;

const char* const kUsage =
    "usage: piezoctl fit-static --input sweep.csv [options]\n"
    "\n"
    "Least-squares polynomial y = f(u) through steady-state points; for an up-down sweep\n"
    "also the ascending and descending branches and the hysteresis width.\n"
    "\n"
    "  --input FILE.csv   header row with columns u and y (other columns are ignored)\n"
    "  --degree N         polynomial degree 1..5 (default 1, as eq. (2))\n"
    "  --format F         table (default) or json\n"
    "  --u-col/--y-col NAME   other column names\n";
const piezoctl::OptionSpec kOptions{{"input", "degree", "format", "u-col", "y-col"}};

std::string equation(const std::vector<double>& c) {
    std::string s = "y =";
    const int deg = static_cast<int>(c.size()) - 1;
    bool first = true;
    for (int i = 0; i <= deg; ++i) {
        const int power = deg - i;
        const double v = c[static_cast<std::size_t>(i)];
        s += first ? (v < 0 ? " -" : " ") : (v < 0 ? " - " : " + ");
        s += formatNumber(std::fabs(v), 8);
        if (power >= 1)
            s += " u";
        if (power >= 2)
            s += "^" + std::to_string(power);
        first = false;
    }
    return s;
}

int runFitStatic(piezoctl::CommandOptions& options, piezoctl::CommandIo& io) {
    if (!options.has("input")) {
        io.err << "piezoctl fit-static: --input sweep.csv is required (see --help)\n";
        return 2;
    }
    bool ok = false;
    const QString degreeText = options.text("degree", QStringLiteral("1"));
    const int deg = degreeText.toInt(&ok);
    if (!ok || deg < 1 || deg > 5) {
        io.err << "piezoctl fit-static: --degree must be 1 to 5, not '" << degreeText << "'\n";
        return 2;
    }
    const QString fmt = options.text("format", QStringLiteral("table"));
    if (fmt != QLatin1String("table") && fmt != QLatin1String("json")) {
        io.err << "piezoctl fit-static: --format must be table or json, not '" << fmt << "'\n";
        return 2;
    }
    std::string err;
    const std::string path = options.text("input").toStdString();
    const auto csv = piezo::data::readCsvColumns(
        path,
        {{options.text("u-col", QStringLiteral("u")).toStdString(), true},
         {options.text("y-col", QStringLiteral("y")).toStdString(), true}},
        &err);
    if (!csv) {
        io.err << QString::fromStdString(err) << "\n";
        return 2;
    }
    const auto& uv = csv->values[0];
    const auto& yv = csv->values[1];
    const Eigen::VectorXd u =
        Eigen::Map<const Eigen::VectorXd>(uv.data(), static_cast<Eigen::Index>(uv.size()));
    const Eigen::VectorXd y =
        Eigen::Map<const Eigen::VectorXd>(yv.data(), static_cast<Eigen::Index>(yv.size()));
    StaticFit fit;
    try {
        fit = fitSteadyState(u, y, deg);
    } catch (const std::invalid_argument& e) {
        io.err << QString::fromStdString(path) << ": " << e.what() << "\n";
        return 2;
    }
    if (fmt == QLatin1String("json")) {
        QJsonObject o = polynomialFitToJson(fit.all);
        o.insert(QStringLiteral("degree"), deg);
        o.insert(QStringLiteral("has_branches"), fit.hasBranches);
        if (fit.hasBranches) {
            o.insert(QStringLiteral("ascending"), polynomialFitToJson(fit.ascending));
            o.insert(QStringLiteral("descending"), polynomialFitToJson(fit.descending));
            o.insert(QStringLiteral("hysteresis_percent"), fit.hysteresisPercent);
            o.insert(QStringLiteral("hysteresis_at_u"), fit.hysteresisAtU);
        }
        io.out << QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Indented));
        return 0;
    }
    auto line = [&](const char* name, const PolynomialFit& f) {
        io.out << QString::fromLatin1(name).leftJustified(12)
               << QString::fromStdString(equation(f.coefficients)) << "   R^2 "
               << QString::fromStdString(formatFixed(f.rSquared, 6)) << "   RMSE "
               << QString::fromStdString(formatNumber(f.rmse, 5)) << "   (" << f.samples
               << " points)\n";
    };
    line("all", fit.all);
    if (fit.hasBranches) {
        line("ascending", fit.ascending);
        line("descending", fit.descending);
        io.out << "hysteresis  " << QString::fromStdString(formatFixed(fit.hysteresisPercent, 2))
               << "% of the output range (widest at u = "
               << QString::fromStdString(formatNumber(fit.hysteresisAtU, 6)) << ")\n";
    } else {
        io.out << "hysteresis  not measured: the sweep does not go both up and down\n";
    }
    return 0;
}

const piezoctl::CommandRegistrar reg{"fit-static", "steady-state polynomial y = f(u), hysteresis",
                                     kUsage, kOptions, runFitStatic};

}  // namespace
