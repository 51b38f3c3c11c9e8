// piezoctl identify and fit-static as a user runs them: CSV in, table or JSON out, and one
// clear line with exit code 2 for bad files.
#include "ident/transfer_function.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

#include "support/paper_models.h"
#include "support/piezoctl_process.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using piezo::ident::simulate;
using piezo::ident::TransferFunction;

namespace {

using piezo::test::CliRun;

CliRun piezoctl(const QStringList& args) {
    return piezo::test::runPiezoctl(args);
}

void writeFile(const QString& path, const QByteArray& text) {
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(text);
}

// A 10 ms step test of eq. (1), written with a time column and an unused column; with
// white Gaussian noise of `noise` counts RMS when given.
QByteArray stepCsv(bool withTime, int samples = 20000, double noise = 0.0, unsigned seed = 1,
                   double uHigh = 44927.0) {
    const TransferFunction g = piezo::test::eq1();
    Eigen::VectorXd u = Eigen::VectorXd::Constant(samples, uHigh);
    u.head(100).setConstant(15322.0);
    Eigen::VectorXd y = simulate(g, u, 0.01, 15322.0).array() - 2634.6;
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> n(0.0, 1.0);
    if (noise > 0.0)
        for (Eigen::Index k = 0; k < y.size(); ++k)
            y(k) += noise * n(rng);
    QByteArray csv = withTime ? "t,u,y,comment\n" : "dac,counts\n";
    for (int k = 0; k < samples; ++k) {
        if (withTime)
            csv += QByteArray::number(k * 0.01, 'f', 2) + ',';
        csv += QByteArray::number(u(k), 'g', 10) + ',' + QByteArray::number(y(k), 'g', 12);
        csv += withTime ? ",ok\n" : "\n";
    }
    return csv;
}

// Each test writes its CSV files into its own temporary directory.
class IdentCli : public ::testing::Test {
protected:
    void SetUp() override { ASSERT_TRUE(dir.isValid()); }
    QString path(const char* name) const { return dir.filePath(QString::fromLatin1(name)); }
    QTemporaryDir dir;
};

}  // namespace

TEST_F(IdentCli, PaperTableAsJsonRecommendsTheChosenModel) {
    writeFile(path("step.csv"), stepCsv(true));
    const CliRun r = piezoctl({"identify", "--input", path("step.csv"), "--format", "json"});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject root = QJsonDocument::fromJson(r.out).object();
    EXPECT_EQ(root.value("samples").toInt(), 20000);
    EXPECT_NEAR(root.value("ts").toDouble(), 0.01, 1e-12);
    const QJsonArray models = root.value("models").toArray();
    ASSERT_EQ(models.size(), 9);
    const QJsonObject rec = models[root.value("recommended").toInt()].toObject();
    EXPECT_EQ(rec.value("poles").toInt(), 2);
    EXPECT_EQ(rec.value("zeros").toInt(), 1);
    EXPECT_NEAR(rec.value("num").toArray()[0].toDouble(), -0.024, 1e-5);
    EXPECT_NEAR(rec.value("den").toArray()[2].toDouble(), 4.3183e-4, 1e-8);
    EXPECT_NEAR(rec.value("dc_gain").toDouble(), 1.32267, 1e-4);
    EXPECT_GT(rec.value("fit_percent").toDouble(), 99.9);
}

// R² beside the fit in all three formats: r2_percent on every model of the JSON (and
// validation_r2_percent on every model with --validate), 1 - R² = (1 - fit)² on every row,
// and the same figures in the text table's R² % column and the CSV's r2_percent column.
TEST_F(IdentCli, RSquaredBesideFitInJsonTextAndCsv) {
    writeFile(path("step.csv"), stepCsv(true, 12000, 3000.0, 1));
    writeFile(path("other.csv"), stepCsv(true, 12000, 3000.0, 2, 35000.0));
    const QStringList base{"identify", "--input", path("step.csv"), "--validate",
                           path("other.csv")};
    const CliRun j = piezoctl(base + QStringList{"--format", "json"});
    ASSERT_EQ(j.exitCode, 0) << j.err.toStdString();
    const QJsonArray models = QJsonDocument::fromJson(j.out).object().value("models").toArray();
    ASSERT_EQ(models.size(), 9);
    auto relationGap = [](double fit, double r2) {
        const double miss = 1.0 - fit / 100.0;
        return std::fabs((1.0 - r2 / 100.0) - miss * miss);
    };
    for (int i = 0; i < models.size(); ++i) {
        const QJsonObject m = models[i].toObject();
        ASSERT_TRUE(m.value("r2_percent").isDouble()) << "model " << i;
        ASSERT_TRUE(m.value("validation_r2_percent").isDouble()) << "model " << i;
        EXPECT_LT(relationGap(m.value("fit_percent").toDouble(), m.value("r2_percent").toDouble()),
                  1e-12)
            << i;
        EXPECT_LT(relationGap(m.value("validation_fit_percent").toDouble(),
                              m.value("validation_r2_percent").toDouble()),
                  1e-12)
            << i;
        // At this noise (about a tenth of the step) R² and fit part clearly.
        EXPECT_GT(m.value("r2_percent").toDouble(), m.value("fit_percent").toDouble() + 1.0);
    }
    // Without --validate there is no validation figure.
    const CliRun plain = piezoctl(
        {"identify", "--input", path("step.csv"), "--format", "json", "--structures", "2:1"});
    ASSERT_EQ(plain.exitCode, 0) << plain.err.toStdString();
    const QJsonObject one =
        QJsonDocument::fromJson(plain.out).object().value("models")[0].toObject();
    EXPECT_TRUE(one.value("r2_percent").isDouble());
    EXPECT_FALSE(one.contains("validation_r2_percent"));

    const CliRun t = piezoctl(base);
    ASSERT_EQ(t.exitCode, 0) << t.err.toStdString();
    const QStringList rows = QString::fromUtf8(t.out).split('\n');
    ASSERT_GT(rows.size(), 10);
    EXPECT_TRUE(rows[0].contains(QStringLiteral("Fit %    R² %     Val. fit %  Val. R² %")))
        << rows[0].toStdString();
    for (int i = 0; i < 9; ++i) {
        const QJsonObject m = models[i].toObject();
        const QString cellsOf =
            QStringLiteral(" %1").arg(m.value("fit_percent").toDouble(), -8, 'f', 2) +
            QStringLiteral(" %1").arg(m.value("r2_percent").toDouble(), -8, 'f', 2) +
            QStringLiteral(" %1").arg(m.value("validation_fit_percent").toDouble(), -11, 'f', 2) +
            QStringLiteral(" %1").arg(m.value("validation_r2_percent").toDouble(), -10, 'f', 2);
        EXPECT_TRUE(rows[i + 1].contains(cellsOf))
            << rows[i + 1].toStdString() << "\n  lacks '" << cellsOf.toStdString() << "'";
    }

    const CliRun c = piezoctl(base + QStringList{"--format", "csv"});
    ASSERT_EQ(c.exitCode, 0) << c.err.toStdString();
    const QStringList csv = QString::fromUtf8(c.out).trimmed().split('\n');
    ASSERT_EQ(csv.size(), 10);
    const QStringList header = csv[0].split(',');
    const int r2 = int(header.indexOf("r2_percent"));
    const int vr2 = int(header.indexOf("validation_r2_percent"));
    ASSERT_EQ(r2, header.indexOf("fit_percent") + 1);
    ASSERT_EQ(vr2, header.indexOf("validation_fit_percent") + 1);
    for (int i = 0; i < 9; ++i) {
        const QStringList row = csv[i + 1].split(',');
        EXPECT_NEAR(row[r2].toDouble(), models[i].toObject().value("r2_percent").toDouble(), 1e-6);
        EXPECT_NEAR(row[vr2].toDouble(),
                    models[i].toObject().value("validation_r2_percent").toDouble(), 1e-6);
    }
}

TEST_F(IdentCli, TableListAndSampleTimeOption) {
    writeFile(path("notime.csv"), stepCsv(false, 8000));
    const CliRun r = piezoctl({"identify", "--input", path("notime.csv"), "--ts", "0.01", "--u-col",
                               "dac", "--y-col", "counts", "--structures", "2:1,3:2:d"});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QString text = QString::fromUtf8(r.out);
    EXPECT_TRUE(text.contains("G(s)")) << text.toStdString();
    EXPECT_TRUE(text.contains("(-0.024 s + 0.00057117) / (s^2 + 0.0277 s + 0.00043183)"))
        << text.toStdString();
    EXPECT_TRUE(text.contains("Recommended: #1 2p1z")) << text.toStdString();
    EXPECT_TRUE(text.contains("3p2z+d")) << text.toStdString();
}

TEST_F(IdentCli, BadFilesGiveOneLineAndExitCodeTwo) {
    struct Case {
        const char* file;
        QByteArray text;
        const char* expected;
    };
    const Case cases[] = {
        {"missing.csv", "t,u\n0,1\n0.01,2\n", "missing.csv:1: no column 'y'"},
        {"text.csv", "t,u,y\n0,1,2\n0.01,x1,2\n0.02,1,2\n", "text.csv:3: column 'u' (2nd)"},
        {"nan.csv", "t,u,y\n0,1,2\n0.01,1,NaN\n", "nan.csv:3: column 'y' (3rd)"},
        {"back.csv", "t,u,y\n0,1,2\n0.02,2,2\n0.01,2,2\n", "back.csv:4: column 't'"},
        {"uneven.csv", "t,u,y\n0,1,2\n0.01,2,2\n0.03,2,2\n0.04,2,2\n", "uneven.csv:4: column 't'"},
        {"short.csv", "t,u,y\n0,1,2\n0.01,2,3\n0.02,2,3\n", "fewer"},
    };
    for (const auto& c : cases) {
        writeFile(path(c.file), c.text);
        const CliRun r = piezoctl({"identify", "--input", path(c.file)});
        EXPECT_EQ(r.exitCode, 2) << c.file;
        const QString err = QString::fromUtf8(r.err).trimmed();
        EXPECT_FALSE(err.contains('\n')) << err.toStdString();
        if (QByteArray(c.expected) == "fewer")
            EXPECT_TRUE(err.contains("too few")) << err.toStdString();
        else
            EXPECT_TRUE(err.contains(QString::fromLatin1(c.expected))) << err.toStdString();
        EXPECT_TRUE(r.out.isEmpty()) << c.file;
    }
    const CliRun noFile = piezoctl({"identify", "--input", path("absent.csv")});
    EXPECT_EQ(noFile.exitCode, 2);
    const CliRun badList =
        piezoctl({"identify", "--input", path("text.csv"), "--structures", "2:2"});
    EXPECT_EQ(badList.exitCode, 2);
    EXPECT_TRUE(badList.err.contains("--structures")) << badList.err.toStdString();
}

// A PRBS record from rest whose first input is not zero (issue 13): auto reports `zero`
// and fits exactly; --initial steady does not; --residuals adds the analysis.
TEST_F(IdentCli, InitialConditionsStartsAndResiduals) {
    const TransferFunction g{{400.0}, {1.0, 20.0, 400.0}, 0.0};
    const int n = 2000;
    Eigen::VectorXd u(n);
    unsigned state = 12345u;
    double level = 3.0;
    for (int k = 0; k < n; ++k) {
        if (k > 0 && k % 8 == 0) {
            state = state * 1103515245u + 12345u;
            level = (state >> 16) & 1 ? 3.0 : -1.0;
        }
        u(k) = level;
    }
    const Eigen::VectorXd y = simulate(g, u, 0.01, 0.0);
    QByteArray csv = "t,u,y\n";
    for (int k = 0; k < n; ++k)
        csv += QByteArray::number(k * 0.01, 'f', 2) + ',' + QByteArray::number(u(k), 'g', 10) +
               ',' + QByteArray::number(y(k), 'g', 15) + '\n';
    writeFile(path("rest.csv"), csv);
    const CliRun a = piezoctl(
        {"identify", "--input", path("rest.csv"), "--structures", "2:0", "--format", "json"});
    ASSERT_EQ(a.exitCode, 0) << a.err.toStdString();
    const QJsonObject m = QJsonDocument::fromJson(a.out).object().value("models")[0].toObject();
    EXPECT_EQ(m.value("initial").toString(), "zero");
    EXPECT_GE(m.value("fit_percent").toDouble(), 99.99);
    EXPECT_NEAR(m.value("den").toArray()[2].toDouble(), 400.0, 0.4);
    EXPECT_EQ(m.value("starts").toInt(), 8);
    EXPECT_GE(m.value("starts_converged").toInt(), 1);
    const QJsonObject res = m.value("residuals").toObject();
    EXPECT_EQ(res.value("autocorrelation").toArray().size(), 26);
    EXPECT_EQ(res.value("cross_correlation").toArray().size(), 26);
    EXPECT_GT(res.value("auto_bound").toDouble(), 0.0);

    const CliRun s = piezoctl({"identify", "--input", path("rest.csv"), "--structures", "2:0",
                               "--format", "json", "--initial", "steady", "--starts", "1"});
    ASSERT_EQ(s.exitCode, 0) << s.err.toStdString();
    const QJsonObject ms = QJsonDocument::fromJson(s.out).object().value("models")[0].toObject();
    EXPECT_EQ(ms.value("initial").toString(), "steady");
    EXPECT_EQ(ms.value("starts").toInt(), 1);
    EXPECT_LT(ms.value("fit_percent").toDouble(), 99.0);

    const CliRun t = piezoctl(
        {"identify", "--input", path("rest.csv"), "--structures", "1:0,2:0", "--residuals"});
    ASSERT_EQ(t.exitCode, 0) << t.err.toStdString();
    const QString text = QString::fromUtf8(t.out);
    EXPECT_TRUE(text.contains("Residuals on the estimation data, lags 0..25"))
        << text.toStdString();
    EXPECT_TRUE(text.contains("Init")) << text.toStdString();

    const struct {
        QStringList args;
        const char* expected;
    } bad[] = {
        {{"--initial", "rest"}, "--initial must be zero, steady, estimate or auto, not 'rest'"},
        {{"--starts", "0"}, "--starts must be a whole number from 1 to 100, not '0'"},
        {{"--starts", "1000"}, "not '1000'"},
        {{"--stable", "--allow-unstable"}, "contradict"},
    };
    for (const auto& b : bad) {
        const CliRun r = piezoctl(QStringList{"identify", "--input", path("rest.csv")} + b.args);
        EXPECT_EQ(r.exitCode, 2) << b.expected;
        EXPECT_TRUE(r.err.contains(b.expected)) << r.err.toStdString();
    }
}

TEST_F(IdentCli, FitStaticReportsEquationTwoAndHysteresis) {
    QByteArray csv = "u,y\n";
    const int half = 200;
    for (int pass = 0; pass < 2; ++pass)
        for (int k = 0; k < half; ++k) {
            const double u = 65535.0 * (pass == 0 ? k : half - 1 - k) / (half - 1);
            const double bow = 0.01 * 1.3 * 65535.0 * std::sin(M_PI * u / 65535.0);
            csv += QByteArray::number(u, 'g', 10) + ',' +
                   QByteArray::number(1.3 * u - 2634.6 + (pass == 0 ? -bow : bow), 'g', 12) + '\n';
        }
    writeFile(path("sweep.csv"), csv);
    const CliRun r = piezoctl({"fit-static", "--input", path("sweep.csv"), "--format", "json"});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject o = QJsonDocument::fromJson(r.out).object();
    const QJsonArray c = o.value("coefficients").toArray();
    ASSERT_EQ(c.size(), 2);
    EXPECT_NEAR(c[0].toDouble(), 1.3, 1e-3);
    EXPECT_NEAR(c[1].toDouble(), -2634.6, 60.0);  // the two bows cancel in the overall fit
    EXPECT_GT(o.value("r_squared").toDouble(), 0.999);
    EXPECT_TRUE(o.value("has_branches").toBool());
    // Linear branches through a sine-shaped gap see its best straight-line fit's spread.
    EXPECT_GT(o.value("hysteresis_percent").toDouble(), 0.5);
    EXPECT_LT(o.value("hysteresis_percent").toDouble(), 2.5);
    const CliRun table = piezoctl({"fit-static", "--input", path("sweep.csv")});
    ASSERT_EQ(table.exitCode, 0);
    EXPECT_TRUE(table.out.contains("y = 1.3")) << table.out.toStdString();
    EXPECT_TRUE(table.out.contains("hysteresis")) << table.out.toStdString();
    const CliRun bad = piezoctl({"fit-static", "--input", path("sweep.csv"), "--degree", "9"});
    EXPECT_EQ(bad.exitCode, 2);
}
