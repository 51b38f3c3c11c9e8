// The session report as a researcher reads it (issue 23): a session with one run of each
// kind, made on the embedded controller at high speed, then
//  (a) the report model: every figure has the curves it should, and the plot the report
//      draws it on has axes that hold its data (the old report drew on Qwt's 0..1000);
//  (b) the PDF's pages rendered by pdftoppm: wherever a figure is printed, curve pixels
//      run across most of the plot's width;
//  (c) the PDF's text by pdftotext: each run's headline figures and every TABLE I row are
//      there, every page is numbered, and no word runs past the right margin.
#include "experiment/catalog.h"
#include "experiment/experiment.h"
#include "gui_support.h"
#include "ident/model_table.h"
#include "ident/table_io.h"
#include "report.h"
#include "session/app_session.h"
#include "session/servo_design.h"
#include "session/session_report.h"
#include "store/session_store.h"
#include "support/wait.h"

#include <QDir>
#include <QFile>
#include <QImage>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>

#include <qwt_plot.h>
#include <qwt_scale_div.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

using piezo::session::AppSession;
using piezo::session::Figure;
using piezo::session::SessionReport;
using piezo::test::waitUntil;

namespace {

// Runs `kind` on channel 1 with the catalog's defaults overridden by `values`.
bool run(AppSession& session, const QString& kind, std::map<QString, QString> values = {}) {
    return piezo::test::runExperiment(session, kind, values);
}

const piezo::session::FigureSeries* seriesNamed(const Figure& f, const QString& name) {
    for (const auto& s : f.series)
        if (s.name == name)
            return &s;
    return nullptr;
}

QString tool(const QString& name) {
    const QString path = QStandardPaths::findExecutable(name);
    EXPECT_FALSE(path.isEmpty()) << name.toStdString()
                                 << " not found: scripts/bootstrap installs poppler-utils";
    return path;
}

QByteArray runTool(const QString& program, const QStringList& args) {
    QProcess p;
    p.start(program, args);
    EXPECT_TRUE(p.waitForFinished(60000)) << program.toStdString();
    EXPECT_EQ(p.exitCode(), 0) << program.toStdString() << ": " << p.readAllStandardError().data();
    return p.readAllStandardOutput();
}

}  // namespace

TEST(Report, EveryRunHasItsFiguresOnFittedAxesAndThePdfShowsThem) {
    QTemporaryDir dir;
    AppSession session;
    ASSERT_TRUE(session.openSession(dir.filePath("day.sqlite")));
    ASSERT_TRUE(session.connectTo(QStringLiteral("sim?speed=1000&seed=5")));
    ASSERT_TRUE(waitUntil([&] { return session.hasControl(); }, 8000));
    ASSERT_TRUE(run(session, "init"));
    ASSERT_TRUE(run(session, "sweep", {{"increment", "30"}, {"dwell", "300"}}));
    ASSERT_TRUE(run(session, "step", {{"to", "60"}}));
    ASSERT_TRUE(run(session, "identify", {{"to", "60"}}));
    ASSERT_TRUE(run(session, "closed-loop", {{"duration", "700"}}));
    ASSERT_TRUE(run(session, "verify"));
    auto* store = session.store();
    ASSERT_NE(store, nullptr);
    for (const auto& r : store->runs())
        ASSERT_EQ(r.status, piezo::store::RunStatus::Completed)
            << "run " << r.id << " " << r.type.toStdString() << ": " << r.message.toStdString();

    // The identified model chosen for control, as Identify's "Use for control" keeps it.
    piezo::session::ActiveModel chosen;
    chosen.model.num = {-0.0185, 0.000466};
    chosen.model.den = {1, 0.0275, 0.000426};
    chosen.label = QStringLiteral("2p1z");
    chosen.source = QStringLiteral("step run 3, channel 1");
    chosen.fitPercent = 99.65;
    chosen.r2Percent = 99.99;
    QString why;
    ASSERT_TRUE(session.setActiveModel(1, chosen, &why)) << why.toStdString();

    // (a) The model: one section per run, each figure's curves, axes that hold the data.
    const SessionReport report = SessionReport::build(*store);
    // ... and per channel the model it controls with and its PID trials: the closed-loop
    // run's trial, as the Tune PID page lists it.
    ASSERT_EQ(report.designs.size(), 1u);
    EXPECT_EQ(report.designs[0].channel, 1);
    EXPECT_TRUE(
        report.designs[0].model.startsWith(QStringLiteral("2p1z (step run 3, channel 1): G(s) = ")))
        << report.designs[0].model.toStdString();
    EXPECT_TRUE(report.designs[0].model.endsWith(QStringLiteral("fit 99.65 %, R² 99.99 %")))
        << report.designs[0].model.toStdString();
    const auto trials = store->pidTrials();
    ASSERT_EQ(report.designs[0].trials.rows.size(), trials.size());
    ASSERT_FALSE(trials.empty());
    EXPECT_EQ(report.designs[0].trials.rows.front(), piezo::session::trialRow(trials.back()));
    ASSERT_EQ(report.sections.size(), 6u);
    std::map<QString, const piezo::session::ReportSection*> byKind;
    for (const auto& s : report.sections)
        byKind[s.run.type] = &s;
    const std::map<QString, QStringList> expected{
        {"init", {"readings"}},
        {"sweep", {"ascending", "descending", "fit (eq. 2)"}},
        {"step", {"response"}},
        {"identify", {"measured", "2p1z"}},
        {"verify", {"target", "measured"}},
        {"closed-loop", {"reference", "measured", "predicted"}}};
    for (const auto& [kind, names] : expected) {
        ASSERT_TRUE(byKind.count(kind)) << kind.toStdString();
        const auto& figures = byKind[kind]->figures.figures;
        ASSERT_FALSE(figures.empty()) << kind.toStdString();
        for (const QString& name : names) {
            const auto* s = seriesNamed(figures[0], name);
            ASSERT_NE(s, nullptr) << kind.toStdString() << ": no '" << name.toStdString() << "'";
            EXPECT_GE(s->x.size(), 2u)
                << kind.toStdString() << ": '" << name.toStdString() << "' is empty";
        }
        for (const Figure& f : figures) {
            if (!f.hasData())
                continue;
            double xLo = std::numeric_limits<double>::infinity(), xHi = -xLo, yLo = xLo, yHi = -xLo;
            for (const auto& s : f.series)
                for (std::size_t i = 0; i < s.x.size(); ++i) {
                    xLo = std::min(xLo, s.x[i]);
                    xHi = std::max(xHi, s.x[i]);
                    yLo = std::min(yLo, s.y[i]);
                    yHi = std::max(yHi, s.y[i]);
                }
            auto plot = piezo::ui::reportPlot(f);
            const QwtScaleDiv x = plot->axisScaleDiv(QwtAxis::XBottom);
            const QwtScaleDiv y = plot->axisScaleDiv(QwtAxis::YLeft);
            EXPECT_LE(x.lowerBound(), xLo) << kind.toStdString() << ": " << f.title.toStdString();
            EXPECT_GE(x.upperBound(), xHi) << kind.toStdString() << ": " << f.title.toStdString();
            EXPECT_LE(y.lowerBound(), yLo) << kind.toStdString() << ": " << f.title.toStdString();
            EXPECT_GE(y.upperBound(), yHi) << kind.toStdString() << ": " << f.title.toStdString();
            // ... and not much more: the data fill most of each axis.
            EXPECT_GT(xHi - xLo, 0.8 * (x.upperBound() - x.lowerBound())) << kind.toStdString();
        }
    }
    // TABLE I: the nine structures, the recommended row marked.
    const auto& identify = byKind["identify"]->figures;
    ASSERT_FALSE(identify.tables.empty());
    const auto stored =
        piezo::ident::tableFromJson(byKind["identify"]->run.result["table"].toObject(), nullptr);
    ASSERT_TRUE(stored.has_value());
    ASSERT_EQ(identify.tables[0].rows.size(), stored->models.size());
    EXPECT_EQ(identify.tables[0].highlighted, stored->recommended);
    EXPECT_EQ(stored->byFit.size(), stored->models.size()) << "the rankings read back";

    // (b) The pages as an image: a figure's plot has curve pixels across its width.
    const QString pdf = dir.filePath("report.pdf");
    QString error;
    int pages = 0;
    ASSERT_TRUE(piezo::ui::writeSessionReport(*store, pdf, &error, &pages)) << error.toStdString();
    // PIEZO_TEST_KEEP_REPORT=FILE.pdf keeps a copy to look at.
    if (const QString keep = qEnvironmentVariable("PIEZO_TEST_KEEP_REPORT"); !keep.isEmpty())
        QFile::copy(pdf, keep);
    const QString pdftoppm = tool("pdftoppm"), pdftotext = tool("pdftotext");
    ASSERT_FALSE(pdftoppm.isEmpty() || pdftotext.isEmpty());
    // NFKC: pdftotext keeps the font's ligatures ("ﬁt").
    const QString text = QString::fromUtf8(runTool(pdftotext, {"-layout", pdf, "-"}))
                             .normalized(QString::NormalizationForm_KC);
    EXPECT_TRUE(text.contains(QStringLiteral("Model and PID trials — channel 1 (M1 X)")));
    EXPECT_TRUE(text.contains(QStringLiteral("Model for control: 2p1z (step run 3, channel 1)")));
    // The figures in the order they are printed ("Figure N"), and which are dense curves
    // (sparse ones, such as Verify's two targets, cannot fill a plot's width).
    std::vector<bool> dense;
    for (const auto& s : report.sections)
        for (const Figure& f : s.figures.figures)
            if (f.hasData())
                dense.push_back(std::any_of(f.series.begin(), f.series.end(), [](const auto& c) {
                    return c.x.size() >= 50 && c.tone != piezo::session::Tone::Reference;
                }));
    const QStringList pageTexts = text.split(QChar('\f'));
    ASSERT_GE(pageTexts.size(), pages);
    // Which page each figure is printed on: the PDF's images, in the order of the figures.
    const QString pdfimages = tool("pdfimages");
    const QStringList imageList =
        QString::fromUtf8(runTool(pdfimages, {"-list", pdf})).split('\n', Qt::SkipEmptyParts);
    // An image next to a page break is embedded on both pages (drawn clipped away on the
    // first): the same bytes on the next page are the same figure, seen on the later page.
    std::vector<std::pair<int, QString>> images;  // page, encoded size
    for (const QString& line : imageList) {
        const QStringList cols = line.simplified().split(' ');
        bool isPage = false;
        const int page = cols.value(0).toInt(&isPage);
        if (!isPage || cols.value(2) != QLatin1String("image"))
            continue;  // the header lines, soft masks
        const QString size = cols.value(14);
        if (!images.empty() && images.back().second == size && images.back().first == page - 1)
            images.back().first = page;
        else
            images.emplace_back(page, size);
    }
    ASSERT_EQ(images.size(), dense.size()) << "one image per figure";
    std::set<int> densePages;
    for (std::size_t i = 0; i < images.size(); ++i)
        if (dense[i])
            densePages.insert(images[i].first);
    runTool(pdftoppm, {"-r", "100", "-png", pdf, dir.filePath("page")});
    int figurePages = 0;
    for (int i = 0; i < pages; ++i) {
        QDir d(dir.path());
        QImage picture;
        for (const QString& f : d.entryList({QStringLiteral("page-*.png")}))
            if (QRegularExpression(QStringLiteral("^page-0*%1\\.png$").arg(i + 1))
                    .match(f)
                    .hasMatch())
                picture.load(d.filePath(f));
        ASSERT_FALSE(picture.isNull()) << "page " << i + 1;
        if (!densePages.count(i + 1))
            continue;
        ++figurePages;
        // Columns holding a saturated pixel (a curve; text, grid and frames are grey).
        std::vector<char> columns(static_cast<std::size_t>(picture.width()), 0);
        const QImage rgb = picture.convertToFormat(QImage::Format_RGB32);
        for (int yy = 0; yy < rgb.height(); ++yy) {
            const auto* line = reinterpret_cast<const QRgb*>(rgb.constScanLine(yy));
            for (int xx = 0; xx < rgb.width(); ++xx) {
                const int r = qRed(line[xx]), g = qGreen(line[xx]), b = qBlue(line[xx]);
                const int hi = std::max({r, g, b}), lo = std::min({r, g, b});
                if (hi > 60 && (hi - lo) * 255 > 80 * hi)  // HSV saturation above 80 of 255
                    columns[static_cast<std::size_t>(xx)] = 1;
            }
        }
        const auto covered = std::count(columns.begin(), columns.end(), 1);
        EXPECT_GT(static_cast<double>(covered), 0.55 * picture.width())
            << "page " << i + 1 << ": curves cover " << covered << " of " << picture.width()
            << " columns\n"
            << pageTexts[i].left(300).toStdString();
    }
    EXPECT_GE(figurePages, 4);  // init, step, identify, closed loop

    // (c) The text: headline figures, TABLE I rows, page numbers, nothing past the margin.
    auto fixed = [](const QJsonObject& r, const char* key, int prec) {
        return QString::number(r[QLatin1String(key)].toDouble(), 'f', prec);
    };
    const QString flat = QString(text).replace(QRegularExpression("\\s+"), " ");
    EXPECT_TRUE(flat.contains(fixed(byKind["init"]->run.result, "zero_nm", 2)));
    EXPECT_TRUE(flat.contains(fixed(byKind["sweep"]->run.result, "hysteresis_percent", 2)));
    EXPECT_TRUE(flat.contains(fixed(byKind["step"]->run.result, "static_gain", 4)));
    EXPECT_TRUE(
        flat.contains(fixed(byKind["verify"]->run.result, "max_error_percent_of_range", 3)));
    EXPECT_TRUE(flat.contains(fixed(byKind["closed-loop"]->run.result, "prediction_rms_nm", 2)));
    for (const auto& m : stored->models) {
        const QString fit = QString::number(m.figures.fitPercent, 'f',
                                            piezo::ident::percentDecimals(m.figures.fitPercent));
        const QString r2 = QString::number(m.figures.r2Percent, 'f',
                                           piezo::ident::percentDecimals(m.figures.r2Percent));
        const QRegularExpression line(
            QStringLiteral("%1\\s.*%2\\s+%3")
                .arg(QRegularExpression::escape(QString::fromStdString(m.structure.label())),
                     QRegularExpression::escape(fit), QRegularExpression::escape(r2)));
        EXPECT_TRUE(line.match(text).hasMatch())
            << "TABLE I row " << m.structure.label() << " (fit " << fit.toStdString() << ", R² "
            << r2.toStdString() << ") not in the report";
    }
    // The rankings are printed, best first (they were empty: the JSON did not keep them).
    QStringList byFit;
    for (int i : stored->byFit)
        byFit << QString::fromStdString(
            stored->models[static_cast<std::size_t>(i)].structure.label());
    EXPECT_TRUE(flat.contains("Ranked by fit: " + byFit.join(" > "))) << flat.toStdString();
    // Each run's parameters: on paper to six digits (a list, such as Verify's sweep
    // coefficients, was JSON's 17), the whole table on the page of its heading (a
    // closed-loop run's had left two rows at a page's foot).
    const QRegularExpression number(QStringLiteral("[0-9]+(\\.[0-9]+)?"));
    auto significant = [](QString digits) {  // of "0.000561379": 6
        digits.remove(QLatin1Char('.'));
        while (digits.startsWith(QLatin1Char('0')))
            digits.remove(0, 1);
        return digits.size();
    };
    for (const auto& s : report.sections) {
        const QString heading = QStringLiteral("Parameters of run %1").arg(s.run.id);
        const auto page = std::find_if(pageTexts.begin(), pageTexts.end(),
                                       [&](const QString& p) { return p.contains(heading); });
        ASSERT_NE(page, pageTexts.end()) << heading.toStdString();
        for (const auto& [key, value] : s.parameters) {
            for (auto it = number.globalMatch(value); it.hasNext();)
                EXPECT_LE(significant(it.next().captured(0)), 6)
                    << heading.toStdString() << ": " << key.toStdString() << " = "
                    << value.toStdString();
            EXPECT_TRUE(page->contains(key))
                << heading.toStdString() << ": " << key.toStdString() << " is not on its page";
        }
    }
    EXPECT_TRUE(byKind["verify"]->parameters.end() !=
                std::find_if(byKind["verify"]->parameters.begin(),
                             byKind["verify"]->parameters.end(),
                             [](const auto& kv) {
                                 return kv.first == QLatin1String("coefficients") &&
                                        kv.second.startsWith('[') && kv.second.contains(", ");
                             }))
        << "Verify's inverse coefficients print as a list";
    for (int i = 0; i < pages; ++i)
        EXPECT_TRUE(pageTexts[i].contains(QStringLiteral("page %1 of %2").arg(i + 1).arg(pages)))
            << "page " << i + 1 << " has no number";
    // Word boxes: none beyond the right margin (15 mm of A4's 595 pt).
    const QString boxes = QString::fromUtf8(runTool(pdftotext, {"-bbox", pdf, "-"}));
    const QRegularExpression word(QStringLiteral(
        "<word xMin=\"([0-9.]+)\" yMin=\"[0-9.]+\" xMax=\"([0-9.]+)\"[^>]*>([^<]*)</word>"));
    int words = 0;
    for (auto it = word.globalMatch(boxes); it.hasNext();) {
        const auto m = it.next();
        ++words;
        EXPECT_LE(m.captured(2).toDouble(), 595.0 - 42.0)
            << "'" << m.captured(3).toStdString() << "' runs past the right margin";
    }
    EXPECT_GT(words, 500);
}
