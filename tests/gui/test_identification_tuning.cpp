// The identification and tuning pages through their widgets, on the offscreen platform
// against the embedded controller: TABLE I of a real step test equals core's, a bad CSV
// is refused with the reader's message, every slider move re-predicts with core's
// simulation, a preset meets its target, and gains applied to the device read back from
// the firmware, revert, refuse an unstable loop and run a closed-loop step whose measured
// settling the prediction matches. Each window has a temporary session file (and
// gui_test_main a temporary settings file).
#include "control/closed_loop.h"
#include "control/performance_limits.h"
#include "control/tuning.h"
#include "experiment/stored_runs.h"
#include "gui_support.h"
#include "ident/model_table.h"
#include "ident/record_csv.h"
#include "ident/table_io.h"
#include "main_window.h"
#include "models/model_table_model.h"
#include "models/runs_model.h"
#include "pages/experiment_page.h"
#include "pages/identification/model_table_pane.h"
#include "pages/identification/record_source.h"
#include "pages/identification_page.h"
#include "pages/result_view.h"
#include "pages/tuning_page.h"
#include "protocol/contract.h"
#include "session/online_model.h"
#include "session/run_figures.h"
#include "store/session_store.h"
#include "support/device_helpers.h"
#include "support/wait.h"
#include "widgets/log_slider.h"
#include "widgets/online_model_panel.h"
#include "widgets/parameter_form.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QHeaderView>
#include <QJsonArray>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QStatusBar>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_zoneitem.h>
#include <qwt_text.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>

using piezo::experiment::Status;
using piezo::test::waitUntil;
using piezo::ui::IdentificationPage;
using piezo::ui::MainWindow;
using piezo::ui::TuningPage;

namespace {

void setSpin(QDoubleSpinBox* spin, double v) {
    spin->setValue(v);  // keyboardTracking off: what Enter after typing does
}

// Clicks "Run closed-loop step" and waits for the run to end; true when it completed.
bool runClosedLoopStep(TuningPage* page, int timeoutMs = 60000) {
    bool ended = false, ok = false;
    const auto c = QObject::connect(page, &TuningPage::closedLoopEnded, [&](bool r) {
        ended = true;
        ok = r;
    });
    QTest::mouseClick(page->runButton(), Qt::LeftButton);
    const bool finished = page->closedLoopRunning() && waitUntil([&] { return ended; }, timeoutMs);
    QObject::disconnect(c);
    return finished && ok;
}

// Chooses `method` for Tune, clicks it and waits for the page's answer: nullopt when none
// came within timeoutMs (a refusal before tuning starts answers nothing), else whether a
// design was found.
std::optional<bool> tuneWith(TuningPage* page, const QString& method, int timeoutMs = 120000) {
    page->presetCombo()->setCurrentIndex(page->presetCombo()->findData(method));
    std::optional<bool> answer;
    const auto c = QObject::connect(page, &TuningPage::tuned, [&](bool r) { answer = r; });
    QTest::mouseClick(page->tuneButton(), Qt::LeftButton);
    if (timeoutMs > 0)
        waitUntil([&] { return answer.has_value(); }, timeoutMs);
    QObject::disconnect(c);
    return answer;
}

// Clicks Apply and waits for the page's answer: nullopt when none came within timeoutMs,
// else whether the design was applied (sent, read back, stored).
std::optional<bool> clickApply(TuningPage* page, int timeoutMs = 5000) {
    std::optional<bool> answer;
    const auto c = QObject::connect(page, &TuningPage::applied, [&](bool r) { answer = r; });
    QTest::mouseClick(page->applyButton(), Qt::LeftButton);
    waitUntil([&] { return answer.has_value(); }, timeoutMs);
    QObject::disconnect(c);
    return answer;
}

// One query's answer from the window's device client.
QString ask(MainWindow& w, const QString& query) {
    QString text;
    bool done = false;
    w.session().client().query(query, [&](const piezo::device::Reply& r) {
        text = r.text;
        done = true;
    });
    waitUntil([&] { return done; }, 3000);
    return text;
}

}  // namespace

TEST(IdentificationPage, TableOfARealStepTestIsCoresTableAndTheOverlayIsTheModelsSimulation) {
    QTemporaryDir dir;
    MainWindow w(QStringLiteral("sim?speed=500&seed=7"), dir.filePath("ident.sqlite"));
    w.resize(1280, 800);
    w.show();
    w.connectToDevice();
    ASSERT_TRUE(piezo::test::waitConnected(w));
    ASSERT_TRUE(piezo::test::runStepTest(w));
    // The status bar says how the run ended, not its last progress line (which stayed for
    // minutes: "run 1 step 43% ETA 57 s"), and names the kind as the window does.
    ASSERT_TRUE(waitUntil(
        [&] { return w.statusBar()->currentMessage().contains(QStringLiteral("completed")); },
        3000))
        << w.statusBar()->currentMessage().toStdString();
    EXPECT_EQ(w.statusBar()->currentMessage(), QStringLiteral("run 1 Step test completed"));

    auto* page = w.identificationPage();
    w.showPage(QStringLiteral("identification"));
    // Before anything was fitted the progress bar says so, not "0 / 1 structures".
    auto* progress = page->findChild<QProgressBar*>(QStringLiteral("identProgress"));
    ASSERT_TRUE(progress);
    EXPECT_EQ(progress->text(), QStringLiteral("nothing fitted yet"));
    // The newest step test is the page's source.
    ASSERT_TRUE(waitUntil([&] { return page->identifyButton()->isEnabled(); }, 8000))
        << page->messageLabel()->text().toStdString();
    EXPECT_TRUE(page->recordSource()->sourceCombo()->currentText().contains(
        QStringLiteral("Step test run")));
    const piezo::ident::IdentData data = page->selection();
    ASSERT_GT(data.u.size(), 1000);
    QTest::mouseClick(page->identifyButton(), Qt::LeftButton);
    EXPECT_TRUE(page->identifying());
    EXPECT_TRUE(page->cancelButton()->isEnabled());
    ASSERT_TRUE(waitUntil([&] { return !page->identifying(); }, 120000));

    // The nine rows of TABLE I and core's recommendation on the same data.
    const auto& table = page->modelTable()->model()->table();
    ASSERT_EQ(page->modelTable()->model()->rowCount(), 9);
    piezo::ident::TableOptions options;
    const piezo::ident::ModelTable core =
        piezo::ident::identifyTable(data, piezo::ident::paperStructures(), options);
    ASSERT_GE(core.recommended, 0);
    EXPECT_EQ(table.recommended, core.recommended);
    EXPECT_EQ(table.models[table.recommended].structure.label(),
              core.models[core.recommended].structure.label());
    EXPECT_NEAR(table.models[table.recommended].figures.fitPercent,
                core.models[core.recommended].figures.fitPercent, 1e-6);
    EXPECT_TRUE(page->modelTable()->recommendationLabel()->text().contains(
        QString::fromStdString(core.models[core.recommended].structure.label())));

    // The recommended row is selected: its overlay is the model's simulation of the record.
    auto* curve = page->overlayCurve(table.recommended);
    ASSERT_NE(curve, nullptr);
    const Eigen::VectorXd yhat = table.models[table.recommended].simulate(data.u, data.ts);
    ASSERT_EQ(static_cast<Eigen::Index>(curve->dataSize()), yhat.size());
    double worst = 0;
    for (Eigen::Index k = 0; k < yhat.size(); ++k)
        worst = std::max(worst, std::abs(curve->sample(static_cast<size_t>(k)).y() - yhat(k)));
    EXPECT_LE(worst, 1e-9);
    std::printf(
        "identification page: %d samples, 9 structures, longest event-loop stall %.1f "
        "ms\n",
        static_cast<int>(data.u.size()), page->lastStallMs());

    // Use for control: the channel's active model, kept in the session file.
    QTest::mouseClick(page->modelTable()->useButton(), Qt::LeftButton);
    const auto active = w.session().activeModel(1);
    ASSERT_TRUE(active.has_value());
    EXPECT_EQ(active->model.num, table.models[table.recommended].model.num);
    EXPECT_EQ(active->r2Percent, table.models[table.recommended].figures.r2Percent);
    EXPECT_EQ(w.pageNames().at(w.stepList()->currentRow()), QStringLiteral("tuning"));
    EXPECT_EQ(w.tuningPage()->model().den, table.models[table.recommended].model.den);
    w.session().disconnectDevice();
    const QString path = w.session().sessionPath();
    ASSERT_TRUE(w.session().newSession());
    ASSERT_TRUE(w.session().openSession(path));
    const auto restored = w.session().activeModel(1);
    ASSERT_TRUE(restored.has_value());
    EXPECT_EQ(restored->model.num, active->model.num);
    EXPECT_EQ(restored->label, active->label);
    EXPECT_EQ(restored->r2Percent, active->r2Percent);
}

// A session written before R² was kept (no r2_percent in its identification run's table or
// in its active model) still opens, and shows R² computed from the stored fit by the exact
// relation: in the run list, in the stored run's table (which the report prints too) and
// in the active model.
TEST(StoredSession, FromBeforeRSquaredOpensWithRSquaredFromTheFit) {
    QTemporaryDir dir;
    const QString path = dir.filePath("old.sqlite");
    // A real table of a noisy eq. (1) step, stored the way a session of before stored it.
    piezo::ident::IdentData d;
    d.ts = 0.1;
    const int n = 3000;
    d.u = Eigen::VectorXd::Constant(n, 44927.0);
    d.u.head(20).setConstant(15322.0);
    d.y = piezo::ident::simulate(piezo::control::paperModel(), d.u, 0.1, 15322.0);
    for (int k = 0; k < n; ++k)
        d.y(k) += 2000.0 * std::sin(0.37 * k * k);  // deterministic, noise-like
    const piezo::ident::ModelTable t =
        piezo::ident::identifyTable(d, *piezo::ident::parseStructures("1:0,2:1", nullptr), {});
    ASSERT_EQ(t.recommended, 1);
    QJsonObject json = piezo::ident::tableToJson(t);
    QJsonArray models = json.value("models").toArray();
    for (auto&& v : models) {
        QJsonObject o = v.toObject();
        ASSERT_TRUE(o.contains(QStringLiteral("r2_percent")));
        o.remove(QStringLiteral("r2_percent"));
        v = o;
    }
    json.insert(QStringLiteral("models"), models);
    const auto& rec = t.models[1];
    {
        piezo::store::SessionStore store;
        ASSERT_TRUE(store.open(path)) << store.lastError().toStdString();
        const auto run = store.beginRun({QStringLiteral("identify"), {{"channel", 1}}});
        ASSERT_TRUE(run);
        ASSERT_TRUE(store.setRunResult(*run, {{"table", json}}));
        ASSERT_TRUE(store.finishRun(*run, piezo::store::RunStatus::Completed));
        piezo::store::CalibrationRecord c;
        c.channel = 1;
        c.runId = *run;
        c.kind = QStringLiteral("model");
        c.values = {{"label", "2p1z"},
                    {"source", "step run 1"},
                    {"num", QJsonArray{rec.model.num[0], rec.model.num[1]}},
                    {"den", QJsonArray{1.0, rec.model.den[1], rec.model.den[2]}},
                    {"delay_s", 0.0},
                    {"fit_percent", rec.figures.fitPercent}};
        ASSERT_TRUE(store.addCalibration(c));
    }
    MainWindow w(QStringLiteral("sim?speed=500"), path);
    ASSERT_NE(w.session().store(), nullptr);
    const double r2 = rec.figures.r2Percent;
    ASSERT_GT(r2 - rec.figures.fitPercent, 1.0);  // the two are told apart
    const auto active = w.session().activeModel(1);
    ASSERT_TRUE(active.has_value());
    EXPECT_NEAR(active->r2Percent, r2, 1e-9);

    const auto runs = w.session().store()->runs();
    ASSERT_EQ(runs.size(), 1u);
    const QString key = piezo::ui::RunsModel::keyResult(runs[0]);
    EXPECT_TRUE(key.contains(QStringLiteral("R² %1%").arg(r2, 0, 'f', 2))) << key.toStdString();

    piezo::ui::ResultView view;
    view.show(piezo::session::RunFigures::describe(runs[0].type, runs[0].result, {}));
    // The result panel's table: fit % and R² % of every model, in their own columns.
    const QTableWidget* shown = view.table();
    ASSERT_EQ(shown->rowCount(), static_cast<int>(t.models.size()));
    int fitColumn = -1, r2Column = -1;
    for (int c = 0; c < shown->columnCount(); ++c) {
        if (shown->horizontalHeaderItem(c)->text() == QStringLiteral("fit %"))
            fitColumn = c;
        if (shown->horizontalHeaderItem(c)->text() == QStringLiteral("R² %"))
            r2Column = c;
    }
    ASSERT_GE(fitColumn, 0);
    ASSERT_GE(r2Column, 0);
    for (int i = 0; i < static_cast<int>(t.models.size()); ++i) {
        const auto& m = t.models[static_cast<std::size_t>(i)];
        EXPECT_EQ(shown->item(i, fitColumn)->text(), QString::number(m.figures.fitPercent, 'f', 2));
        EXPECT_EQ(shown->item(i, r2Column)->text(), QString::number(m.figures.r2Percent, 'f', 2));
    }
}

TEST(IdentificationPage, AMalformedCsvShowsTheReadersMessageAndChangesNothing) {
    QTemporaryDir dir;
    MainWindow w(QStringLiteral("sim?speed=500"), dir.filePath("csv.sqlite"));
    auto* page = w.identificationPage();
    const QString good = dir.filePath("good.csv");
    {
        QFile f(good);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        // 30,000 samples of eq. (1)'s step (300 s at 10 ms), the size of bench_ident's table.
        const piezo::ident::TransferFunction g = piezo::control::paperModel();
        const int n = 30000;
        Eigen::VectorXd u = Eigen::VectorXd::Constant(n, 1000.0);
        u.head(500).setZero();
        const Eigen::VectorXd y = piezo::ident::simulate(g, u, 0.01);
        QByteArray text("t,u,y\n");
        for (int k = 0; k < n; ++k)
            text += QByteArray::number(k * 0.01, 'g', 10) + "," + QByteArray::number(u(k)) + "," +
                    QByteArray::number(y(k), 'g', 12) + "\n";
        f.write(text);
    }
    ASSERT_TRUE(page->importCsv(good)) << page->messageLabel()->text().toStdString();
    ASSERT_EQ(page->selection().u.size(), 30000);
    ASSERT_TRUE(page->identify());
    ASSERT_TRUE(waitUntil([&] { return !page->identifying(); }, 120000));
    ASSERT_EQ(page->modelTable()->model()->rowCount(), 9);
    std::printf(
        "identification page: 30000 samples, 9 structures, longest event-loop stall "
        "%.1f ms\n",
        page->lastStallMs());
    const int sources = page->recordSource()->sourceCombo()->count();
    const QString current = page->recordSource()->sourceCombo()->currentText();
    const auto before = page->selection();
    const int rows = page->modelTable()->model()->rowCount();

    const QString bad = dir.filePath("bad.csv");
    {
        QFile f(bad);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write("t,u,y\n0,0,0\n0.01,0,1\n0.02,abc,2\n");
    }
    EXPECT_FALSE(page->importCsv(bad));
    std::string expected;
    EXPECT_FALSE(piezo::ident::loadRecordCsv(bad.toStdString(), {}, &expected));
    EXPECT_EQ(page->messageLabel()->text().toStdString(), expected);
    EXPECT_TRUE(page->messageLabel()->text().contains(QStringLiteral(":4:")));
    EXPECT_TRUE(page->messageLabel()->text().contains(QStringLiteral("'u'")));
    EXPECT_EQ(page->recordSource()->sourceCombo()->count(), sources);
    EXPECT_EQ(page->recordSource()->sourceCombo()->currentText(), current);
    EXPECT_EQ(page->selection().y, before.y);
    EXPECT_EQ(page->modelTable()->model()->rowCount(), rows);
}

// A step that opens in creep (tests/ident/data/step-opening-in-creep.csv, the self-test's
// step that made CI's day fail at tuning): imported and identified on the page, the
// recommended model's DC gain is the record's, no row is flagged, and the tuning page gets
// a design from it. A table identified with `estimate` by name shows each flagged row's
// DC gain in red, with why as its tooltip.
TEST(IdentificationPage, AStepOpeningInCreepGetsARecommendationThatTuningCanUse) {
    QTemporaryDir dir;
    MainWindow w(QStringLiteral("sim?speed=500"), dir.filePath("creep.sqlite"));
    w.resize(1280, 800);
    w.show();
    auto* page = w.identificationPage();
    w.showPage(QStringLiteral("identification"));
    const QString csv =
        QStringLiteral(PIEZO_SOURCE_DIR "/tests/ident/data/step-opening-in-creep.csv");
    ASSERT_TRUE(page->importCsv(csv)) << page->messageLabel()->text().toStdString();
    ASSERT_TRUE(page->identify()) << page->messageLabel()->text().toStdString();
    ASSERT_TRUE(waitUntil([&] { return !page->identifying(); }, 120000));
    auto* model = page->modelTable()->model();
    ASSERT_EQ(model->rowCount(), 9);
    const auto& table = model->table();
    ASSERT_GE(table.recommended, 0) << table.reason;
    const auto& rec = table.models[static_cast<std::size_t>(table.recommended)];
    EXPECT_NEAR(rec.model.dcGain(), 1.11, 0.06) << rec.model.toString();
    using Col = piezo::ui::ModelTableModel;
    for (int r = 0; r < 9; ++r) {
        EXPECT_FALSE(table.models[static_cast<std::size_t>(r)].startBeyondRecord) << r;
        EXPECT_FALSE(model->data(model->index(r, Col::DcGain), Qt::ForegroundRole).isValid()) << r;
    }
    const auto design = piezo::control::tunePid(rec.model, piezo::control::TuningMethod::Itae);
    EXPECT_TRUE(design.ok) << design.error;

    piezo::ident::TableOptions byName;
    byName.estimation.initial = piezo::ident::InitialCondition::Estimate;
    model->setTable(
        piezo::ident::identifyTable(page->selection(), piezo::ident::paperStructures(), byName));
    int red = 0;
    for (int r = 0; r < model->rowCount(); ++r) {
        if (!model->table().models[static_cast<std::size_t>(r)].startBeyondRecord)
            continue;
        ++red;
        const QModelIndex gain = model->index(r, Col::DcGain);
        EXPECT_TRUE(model->data(gain, Qt::ForegroundRole).isValid()) << r;
        EXPECT_TRUE(model->data(gain, Qt::ToolTipRole)
                        .toString()
                        .contains(QStringLiteral("never recommended")))
            << r;
        EXPECT_NE(r, model->table().recommended);
    }
    EXPECT_GE(red, 8);
}

// Issue 25: the R² % column beside Fit % holds core's coefficient of determination of each
// model (1 - R² = (1 - fit)² on every row) with a header tooltip saying what it is, and a
// click on its header sorts the rows by the number, not by the text ("100.00" < "91.57" as
// text).
TEST(IdentificationPage, TheRSquaredColumnBesideFitIsCoresAndSortsNumerically) {
    QTemporaryDir dir;
    MainWindow w(QStringLiteral("sim?speed=500"), dir.filePath("r2.sqlite"));
    w.resize(1280, 800);
    w.show();
    auto* page = w.identificationPage();
    w.showPage(QStringLiteral("identification"));
    const QString csv = dir.filePath("eq1.csv");
    {
        // Eq. (1)'s step, 600 s at 0.1 s: the structures that contain eq. (1) fit it to
        // 100.00, the simpler ones do not.
        QFile f(csv);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        const piezo::ident::TransferFunction g = piezo::control::paperModel();
        const int n = 6000;
        Eigen::VectorXd u = Eigen::VectorXd::Constant(n, 44927.0);
        u.head(50).setConstant(15322.0);
        const Eigen::VectorXd y = piezo::ident::simulate(g, u, 0.1, 15322.0).array() - 2634.6;
        QByteArray text("t,u,y\n");
        for (int k = 0; k < n; ++k)
            text += QByteArray::number(k * 0.1, 'f', 1) + "," + QByteArray::number(u(k)) + "," +
                    QByteArray::number(y(k), 'g', 12) + "\n";
        f.write(text);
    }
    ASSERT_TRUE(page->importCsv(csv)) << page->messageLabel()->text().toStdString();
    ASSERT_TRUE(page->identify()) << page->messageLabel()->text().toStdString();
    ASSERT_TRUE(waitUntil([&] { return !page->identifying(); }, 120000));
    auto* model = page->modelTable()->model();
    ASSERT_EQ(model->rowCount(), 9);

    using Col = piezo::ui::ModelTableModel;
    EXPECT_EQ(model->headerData(Col::R2, Qt::Horizontal, Qt::DisplayRole).toString(),
              QStringLiteral("R² %"));
    const QString tip = model->headerData(Col::R2, Qt::Horizontal, Qt::ToolTipRole).toString();
    EXPECT_TRUE(tip.contains(QStringLiteral("Coefficient of determination"))) << tip.toStdString();
    EXPECT_TRUE(tip.contains(QStringLiteral("fitting rate"))) << tip.toStdString();
    QTableView* view = page->modelTable()->view();
    QHeaderView* header = view->horizontalHeader();
    EXPECT_FALSE(view->isColumnHidden(Col::R2));
    EXPECT_EQ(header->visualIndex(Col::R2), header->visualIndex(Col::Fit) + 1);
    EXPECT_TRUE(view->isColumnHidden(Col::ValidationR2));  // no validation record

    // Each row: core's R² of the same data, and the relation to the row's fit.
    const piezo::ident::ModelTable core =
        piezo::ident::identifyTable(page->selection(), piezo::ident::paperStructures(), {});
    const auto& table = model->table();
    ASSERT_EQ(core.models.size(), 9u);
    QStringList shown;
    for (int r = 0; r < 9; ++r) {
        const auto& m = table.models[static_cast<std::size_t>(r)];
        EXPECT_NEAR(m.figures.r2Percent, core.models[static_cast<std::size_t>(r)].figures.r2Percent,
                    1e-6);
        const double miss = 1.0 - m.figures.fitPercent / 100.0;
        EXPECT_NEAR(1.0 - m.figures.r2Percent / 100.0, miss * miss, 1e-12);
        const QString cell = model->data(model->index(r, Col::R2), Qt::DisplayRole).toString();
        // TABLE I's two decimals, more where two would round it up to 100.
        EXPECT_EQ(cell, QString::number(m.figures.r2Percent, 'f',
                                        piezo::ident::percentDecimals(m.figures.r2Percent)))
            << r;
        EXPECT_FALSE(m.figures.r2Percent < 99.9999995 && cell.startsWith(QStringLiteral("100")))
            << r;
        EXPECT_EQ(model->data(model->index(r, Col::R2), Col::SortRole).typeId(), QMetaType::Double);
        shown << cell;
    }
    // The data make a text sort differ from a numeric one (else this test could not tell).
    QStringList asText = shown;
    asText.sort();
    QStringList asNumber = shown;
    std::sort(asNumber.begin(), asNumber.end(),
              [](const QString& a, const QString& b) { return a.toDouble() < b.toDouble(); });
    ASSERT_NE(asText, asNumber) << shown.join(' ').toStdString();

    // Click the header, as the operator does, then click it again for the other order.
    auto clickHeader = [&] {
        const QPoint at(header->sectionViewportPosition(Col::R2) + header->sectionSize(Col::R2) / 2,
                        header->height() / 2);
        QTest::mouseClick(header->viewport(), Qt::LeftButton, {}, at);
    };
    auto column = [&] {
        std::vector<double> v;
        for (int r = 0; r < view->model()->rowCount(); ++r)
            v.push_back(view->model()->index(r, Col::R2).data().toString().toDouble());
        return v;
    };
    for (int click = 0; click < 2; ++click) {
        clickHeader();
        ASSERT_EQ(header->sortIndicatorSection(), Col::R2);
        const Qt::SortOrder order = header->sortIndicatorOrder();
        const std::vector<double> v = column();
        ASSERT_EQ(v.size(), 9u);
        for (std::size_t k = 1; k < v.size(); ++k) {
            if (order == Qt::AscendingOrder)
                EXPECT_LE(v[k - 1], v[k]) << "click " << click << ", row " << k;
            else
                EXPECT_GE(v[k - 1], v[k]) << "click " << click << ", row " << k;
        }
        EXPECT_NE(v.front(), v.back());
    }
}

TEST(TuningPage, EverySliderMoveRepredictsWithCoresSimulationAndMetrics) {
    QTemporaryDir dir;
    MainWindow w(QStringLiteral("sim?speed=500"), dir.filePath("tune.sqlite"));
    w.resize(1280, 800);
    w.show();
    w.showPage(QStringLiteral("tuning"));
    auto* page = w.tuningPage();
    page->predictNow();
    const auto before = page->prediction().step.y;
    const double settlingBefore = page->prediction().metrics.settlingTime;
    auto* slider = page->gainSlider(TuningPage::Kp);
    slider->setFocus();
    const double kpBefore = page->gainSpin(TuningPage::Kp)->value();
    QTest::keyClick(slider, Qt::Key_PageUp);
    ASSERT_TRUE(waitUntil([&] { return !page->repaintLatenciesMs().empty(); }, 3000));
    const double kp = page->gainSpin(TuningPage::Kp)->value();
    EXPECT_GT(kp, kpBefore * 1.05);
    EXPECT_NEAR(kp, slider->valueAt(slider->value()), 5e-7);  // the spin box's 6 decimals

    // What the page shows is core's simulation and metrics for these gains.
    const piezo::control::PidGains g = page->gains();
    const auto& o = page->predictionOptions();
    piezo::control::LoopOptions lo;
    lo.ts = o.ts;
    lo.duration = page->prediction().duration;
    lo.reference = {piezo::control::ReferenceShape::Step, o.amplitude, 0.0, 1.0, 0.0};
    lo.limits = o.limits;
    lo.antiWindup = o.antiWindup;
    const auto response = piezo::control::simulateClosedLoop(page->model(), g, lo);
    const auto metrics = piezo::control::stepMetrics(response);
    ASSERT_EQ(page->prediction().step.y.size(), response.y.size());
    EXPECT_LE((page->prediction().step.y - response.y).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_NE(page->prediction().step.y, before);
    EXPECT_DOUBLE_EQ(page->prediction().metrics.settlingTime, metrics.settlingTime);
    EXPECT_NE(metrics.settlingTime, settlingBefore);
    EXPECT_EQ(page->metricsTable()->item(3, 0)->text(),
              QStringLiteral("%1 s").arg(metrics.settlingTime, 0, 'f', 1));
    EXPECT_EQ(page->metricsTable()->item(1, 0)->text(),
              QStringLiteral("%1 %").arg(metrics.overshootPercent, 0, 'f', 2));
    // The curve is drawn from data::MinMaxTrace, which keeps y as a float (7 digits).
    const double last = response.y(response.y.size() - 1);
    EXPECT_LT(
        std::abs(page->predictedCurve()->sample(page->predictedCurve()->dataSize() - 1).y() - last),
        1e-6 * std::max(1.0, std::abs(last)));

    // Slider -> repainted plot, 40 moves: the figure docs/user-guide.md quotes.
    for (int i = 0; i < 40; ++i) {
        QTest::keyClick(slider, i % 2 ? Qt::Key_PageUp : Qt::Key_PageDown);
        waitUntil([&] { return static_cast<int>(page->repaintLatenciesMs().size()) > i + 1; },
                  2000);
    }
    std::vector<double> l = page->repaintLatenciesMs();
    ASSERT_GE(l.size(), 30u);
    std::sort(l.begin(), l.end());
    std::printf(
        "tuning page: slider move -> repainted step plot, %zu moves: median %.1f ms, p95 "
        "%.1f ms, max %.1f ms\n",
        l.size(), l[l.size() / 2], l[l.size() * 95 / 100], l.back());

    // At the servo's 1 ms eq. (1)'s slow loop needs more than the prediction's samples: the
    // page says where it stops instead of showing a truncated step as if it were all.
    setSpin(page->sampleTimeSpin(), 0.001);
    page->predictNow();
    EXPECT_NEAR(page->prediction().duration, piezo::control::kMaxPredictionSamples * 0.001, 1e-9);
    EXPECT_TRUE(page->messageLabel()->text().contains(QStringLiteral("stops at 200 s")))
        << page->messageLabel()->text().toStdString();
}

TEST(TuningPage, ItaePresetOnEquationOneMeetsTheTuningTarget) {
    QTemporaryDir dir;
    MainWindow w(QStringLiteral("sim?speed=500"), dir.filePath("itae.sqlite"));
    auto* page = w.tuningPage();
    EXPECT_EQ(page->model().num, piezo::control::paperModel().num);  // eq. (1) until a model
    // A small step from mid-range: the prediction stays linear (no output limit reached).
    setSpin(page->stepSpin(), 1000);
    setSpin(page->restVoltsSpin(), 75);
    const auto tuned = tuneWith(page, QStringLiteral("itae"), 60000);
    ASSERT_TRUE(tuned.has_value());
    ASSERT_TRUE(*tuned) << page->messageLabel()->text().toStdString();
    page->predictNow();
    const auto& p = page->prediction();
    EXPECT_EQ(p.step.saturatedSamples, 0);
    EXPECT_LE(p.metrics.settlingTime, 345.0);
    EXPECT_LE(p.metrics.overshootPercent, 5.0);
    EXPECT_LE(p.margins.ms, 1.83);
    EXPECT_TRUE(p.margins.stable);
    // The fields hold what core's method designs.
    const auto design = piezo::control::tunePid(piezo::control::paperModel(),
                                                piezo::control::TuningMethod::Itae, {});
    ASSERT_TRUE(design.ok);
    EXPECT_NEAR(page->gains().kp, design.gains.kp, 1e-6 * design.gains.kp);
    EXPECT_NEAR(page->gains().kd, design.gains.kd, 1e-6 * design.gains.kd);
    std::printf(
        "itae on eq. (1): Kp %.4f Ki %.5f Kd %.3f N %.3f -> settling %.1f s, overshoot "
        "%.2f %%, Ms %.2f\n",
        page->gains().kp, page->gains().ki, page->gains().kd, page->gains().n,
        p.metrics.settlingTime, p.metrics.overshootPercent, p.margins.ms);
}

TEST(TuningPage, AppliedGainsReadBackRevertRefuseUnstableAndAClosedLoopStepMatchesItsPrediction) {
    // A first-order stack, DC gain 1.3 counts per code, 2 s time constant, no noise.
    QTemporaryDir dir;
    MainWindow w(QStringLiteral("sim?profile=linear:0.65/1,0.5&speed=200&noise=0"),
                 dir.filePath("apply.sqlite"));
    w.resize(1280, 800);
    w.show();
    w.connectToDevice();
    ASSERT_TRUE(piezo::test::waitConnected(w));
    w.showPage(QStringLiteral("tuning"));
    auto* page = w.tuningPage();
    page->modelEdit()->setText(QStringLiteral("0.65/1,0.5"));
    QTest::keyClick(page->modelEdit(), Qt::Key_Return);
    ASSERT_NEAR(page->model().dcGain(), 1.3, 1e-12);
    setSpin(page->sampleTimeSpin(), 0.001);  // the device's servo period
    piezo::control::PidGains g;
    g.kp = 0.4;
    g.ki = 0.3;
    g.kd = 0.0;
    g.n = 100;
    g.b = 1;
    g.c = 1;
    page->setGains(g);
    page->predictNow();
    ASSERT_TRUE(page->applyButton()->isEnabled()) << page->messageLabel()->text().toStdString();

    bool applied = false;
    QObject::connect(page, &TuningPage::applied, [&](bool ok) { applied = ok; });
    QTest::mouseClick(page->applyButton(), Qt::LeftButton);
    ASSERT_TRUE(waitUntil([&] { return applied; }, 5000));
    // The firmware runs exactly these gains.
    std::optional<piezo::control::PidGains> readBack;
    w.session().controller().pidGains(
        1, [&](std::optional<piezo::control::PidGains> v, const QString&) { readBack = v; });
    ASSERT_TRUE(waitUntil([&] { return readBack.has_value(); }, 5000));
    EXPECT_DOUBLE_EQ(readBack->kp, g.kp);
    EXPECT_DOUBLE_EQ(readBack->ki, g.ki);
    EXPECT_DOUBLE_EQ(readBack->kd, g.kd);
    EXPECT_DOUBLE_EQ(readBack->n, g.n);
    EXPECT_DOUBLE_EQ(readBack->b, g.b);
    EXPECT_DOUBLE_EQ(readBack->c, g.c);
    auto* store = w.session().store();
    ASSERT_EQ(store->pidTrials().size(), 1u);
    EXPECT_DOUBLE_EQ(store->pidTrials()[0].kp, g.kp);

    // An edit not applied is highlighted; Revert restores the applied gains.
    setSpin(page->gainSpin(TuningPage::Kp), 0.9);
    EXPECT_TRUE(waitUntil([&] { return page->revertButton()->isEnabled(); }, 2000));
    EXPECT_FALSE(page->gainSpin(TuningPage::Kp)->styleSheet().isEmpty());
    QTest::mouseClick(page->revertButton(), Qt::LeftButton);
    EXPECT_DOUBLE_EQ(page->gainSpin(TuningPage::Kp)->value(), g.kp);
    EXPECT_TRUE(
        waitUntil([&] { return page->gainSpin(TuningPage::Kp)->styleSheet().isEmpty(); }, 2000));
    EXPECT_FALSE(page->revertButton()->isEnabled());

    // Gains that destabilize the sampled loop cannot be applied.
    setSpin(page->gainSpin(TuningPage::Kp), 5000);
    page->predictNow();
    EXPECT_FALSE(page->stable());
    EXPECT_FALSE(page->applyButton()->isEnabled());
    EXPECT_FALSE(page->runButton()->isEnabled());
    EXPECT_FALSE(page->apply());
    EXPECT_EQ(store->pidTrials().size(), 1u);
    ASSERT_TRUE(page->revertButton()->isEnabled());
    QTest::mouseClick(page->revertButton(), Qt::LeftButton);
    page->predictNow();
    ASSERT_TRUE(page->stable());

    // The closed-loop step with these gains: a PID trial whose measured settling is the
    // predicted one within 10 %.
    ASSERT_TRUE(runClosedLoopStep(page)) << page->messageLabel()->text().toStdString();
    const auto trials = store->pidTrials();
    ASSERT_EQ(trials.size(), 2u);
    const auto& trial = trials.back();
    ASSERT_TRUE(trial.runId.has_value());
    const double measured = trial.measured[QLatin1String("settling_time_s")].toDouble();
    const double predicted = page->prediction().metrics.settlingTime;
    EXPECT_NEAR(measured, predicted, 0.1 * predicted);
    EXPECT_GT(page->measuredCurve()->dataSize(), 100u);
    // ... closed at rest at the rest output the prediction's limits assume.
    const auto run = store->run(*trial.runId);
    ASSERT_TRUE(run.has_value());
    const auto* rest = page->findChild<QDoubleSpinBox*>(QStringLiteral("restOutput"));
    ASSERT_NE(rest, nullptr);
    EXPECT_EQ(run->parameters["from_v"].toDouble(), rest->value());
    EXPECT_EQ(run->parameters["inverse"].toString(), "none");
    std::printf(
        "closed-loop step on linear:0.65/1,0.5 with Kp %.2f Ki %.2f: settling %.2f s "
        "measured, %.2f s predicted\n",
        g.kp, g.ki, measured, predicted);
}

// The 2dof method on eq. (1): the step plot marks the limit its RHP zero sets at the
// design's undershoot, Apply puts the design's reference path on the device, and a
// closed-loop step from the page runs it on a stack that is eq. (1) itself.
TEST(TuningPage, TwoDofOnEquationOneDrawsTheBoundAppliesItsPathAndRunsIt) {
    const piezo::ident::TransferFunction eq1 = piezo::control::paperModel();
    QTemporaryDir dir;
    MainWindow w(QStringLiteral("sim?profile=linear:%1&speed=500&noise=0")
                     .arg(QString::fromStdString(piezo::control::referenceFilterText(eq1))),
                 dir.filePath("twodof.sqlite"));
    w.resize(1280, 800);
    w.show();
    w.connectToDevice();
    ASSERT_TRUE(piezo::test::waitConnected(w));
    w.showPage(QStringLiteral("tuning"));
    auto* page = w.tuningPage();
    ASSERT_EQ(page->model().num, eq1.num);
    setSpin(page->stepSpin(), 2000);  // the feedforward peaks near 2.9 x its final 14 V
    ASSERT_GE(page->presetCombo()->findData(QStringLiteral("2dof")), 0)
        << "the method choice offers 2dof";
    const auto tuned = tuneWith(page, QStringLiteral("2dof"));
    ASSERT_TRUE(tuned.has_value());
    ASSERT_TRUE(*tuned) << page->messageLabel()->text().toStdString();
    page->predictNow();
    const auto& path = page->referencePath();
    ASSERT_FALSE(path.empty());
    EXPECT_EQ(page->referenceSetpointEdit()->text().toStdString(),
              piezo::control::referenceFilterText(path.setpoint));
    EXPECT_EQ(page->referenceImpulsesEdit()->text().toStdString(),
              piezo::control::shaperImpulsesText(path.impulses));
    // The prediction is the design's, reference path included (the feedback alone
    // settles after 500 s).
    const auto& p = page->prediction();
    EXPECT_LE(p.metrics.settlingTime, 150.0);
    EXPECT_LE(p.metrics.undershootPercent, 10.2 + 0.1);
    // The bound: settlingTimeBound at the prediction's undershoot for eq. (1)'s zero.
    const double z = piezo::control::smallestRhpRealZero(eq1);
    const double bound = piezo::control::settlingTimeBound(z, p.metrics.undershootPercent / 100.0);
    auto* marker = page->boundMarker();
    ASSERT_TRUE(marker->isVisible());
    EXPECT_NEAR(marker->xValue(), bound, 1e-9);
    EXPECT_NEAR(bound, 100.0, 2.0);
    EXPECT_TRUE(marker->label().text().startsWith(
        TuningPage::tr("no controller settles before this at this undershoot")));
    EXPECT_LT(bound, p.metrics.settlingTime);
    std::printf(
        "2dof on eq. (1) in the page: settling %.1f s predicted, undershoot %.2f %%, "
        "bound %.1f s, %zu impulses\n",
        p.metrics.settlingTime, p.metrics.undershootPercent, bound, path.impulses.size());
    // A slider move re-predicts through the reference path too (the figure the user guide
    // quotes); back to the design's Kp afterwards.
    const double kp = page->gainSpin(TuningPage::Kp)->value();
    const double settling = p.metrics.settlingTime;
    auto* slider = page->gainSlider(TuningPage::Kp);
    slider->setFocus();
    const std::size_t before = page->repaintLatenciesMs().size();
    for (std::size_t i = 0; i < 20; ++i) {
        QTest::keyClick(slider, i % 2 ? Qt::Key_PageDown : Qt::Key_PageUp);
        waitUntil([&] { return page->repaintLatenciesMs().size() > before + i; }, 2000);
    }
    std::vector<double> l(page->repaintLatenciesMs().begin() + static_cast<long>(before),
                          page->repaintLatenciesMs().end());
    ASSERT_GE(l.size(), 10u);
    std::sort(l.begin(), l.end());
    std::printf(
        "2dof: slider move -> repainted step plot, %zu moves: median %.1f ms, p95 %.1f ms\n",
        l.size(), l[l.size() / 2], l[l.size() * 95 / 100]);
    setSpin(page->gainSpin(TuningPage::Kp), kp);
    page->predictNow();
    EXPECT_NEAR(page->prediction().metrics.settlingTime, settling, 1e-6);

    // Apply: the device runs the design's reference path.
    bool applied = false;
    QObject::connect(page, &TuningPage::applied, [&](bool r) { applied = r; });
    ASSERT_TRUE(page->applyButton()->isEnabled());
    QTest::mouseClick(page->applyButton(), Qt::LeftButton);
    ASSERT_TRUE(waitUntil([&] { return applied; }, 5000))
        << page->messageLabel()->text().toStdString();
    const QString filter = ask(w, QStringLiteral("SERV1:REF:FILT?"));
    EXPECT_TRUE(filter.startsWith(
        QStringLiteral("\"%1\",\"%2\",")
            .arg(QString::fromStdString(piezo::control::referenceFilterText(path.setpoint)),
                 QString::fromStdString(piezo::control::referenceFilterText(path.feedforward)))))
        << filter.toStdString();
    std::optional<piezo::control::ReferenceFilter> back;
    w.session().controller().referenceFilter(
        1, [&](std::optional<piezo::control::ReferenceFilter> f, const QString&) { back = f; });
    ASSERT_TRUE(waitUntil([&] { return back.has_value(); }, 3000));
    ASSERT_EQ(back->impulses.size(), path.impulses.size());
    for (std::size_t i = 0; i < path.impulses.size(); ++i) {
        EXPECT_NEAR(back->impulses[i].time, path.impulses[i].time, 1e-9);
        EXPECT_NEAR(back->impulses[i].amplitude, path.impulses[i].amplitude, 1e-12);
    }
    EXPECT_EQ(ask(w, QStringLiteral("SERV1:REF:STAT?")), QStringLiteral("1"));
    EXPECT_EQ(page->appliedReferencePath().impulses.size(), path.impulses.size());
    auto* store = w.session().store();
    ASSERT_EQ(store->pidTrials().size(), 1u);
    EXPECT_TRUE(store->pidTrials()[0].reference[QLatin1String("path")].isObject());
    // A path the host refuses is refused before anything goes out, gains included.
    {
        int writes = 0;
        const auto c = QObject::connect(&w.client(), &piezo::device::DeviceClient::sent, &w,
                                        [&](const QString&, bool isWrite) { writes += isWrite; });
        piezo::control::ReferenceFilter bad = path;
        bad.impulses.front().amplitude += 0.1;
        bool answered = false, accepted = true;
        QString why;
        w.session().applyPidGains(1, page->gains(), bad, {},
                                  [&](bool ok, const QString& reason, qint64) {
                                      answered = true;
                                      accepted = ok;
                                      why = reason;
                                  });
        ASSERT_TRUE(waitUntil([&] { return answered; }, 3000));
        EXPECT_FALSE(accepted);
        EXPECT_TRUE(why.contains(QStringLiteral("sum to 1"))) << why.toStdString();
        waitUntil([] { return false; }, 200);
        QObject::disconnect(c);
        EXPECT_EQ(writes, 0);
        EXPECT_EQ(store->pidTrials().size(), 1u);
        EXPECT_EQ(ask(w, QStringLiteral("SERV1:REF:STAT?")), QStringLiteral("1"));
    }

    // The closed-loop step from the page runs the same path: measured where predicted.
    ASSERT_TRUE(runClosedLoopStep(page)) << page->messageLabel()->text().toStdString();
    const auto trials = store->pidTrials();
    ASSERT_EQ(trials.size(), 2u);
    const auto run = store->run(*trials.back().runId);
    ASSERT_TRUE(run);
    EXPECT_EQ(run->parameters[QLatin1String("setpoint_filter")].toString().toStdString(),
              piezo::control::referenceFilterText(path.setpoint));
    const double measured = trials.back().measured[QLatin1String("settling_time_s")].toDouble();
    EXPECT_NEAR(measured, p.metrics.settlingTime, 0.05 * p.metrics.settlingTime);
    std::printf(
        "2dof closed-loop step from the page on linear eq. (1): settling %.1f s measured, "
        "%.1f s predicted\n",
        measured, p.metrics.settlingTime);
    EXPECT_EQ(ask(w, QStringLiteral("SERV1:REF:STAT?")), QStringLiteral("0"))
        << "the run switches the path off when it ends";
    if (!qEnvironmentVariableIsEmpty("PIEZO_LAYOUT_SHOTS"))  // for a look by eye
        w.grab().save(QDir(qEnvironmentVariable("PIEZO_LAYOUT_SHOTS")).filePath("twodof.png"));

    // A model without a right-half-plane zero sets no bound: no line.
    page->modelEdit()->setText(QStringLiteral("0.65/1,0.5"));
    QTest::keyClick(page->modelEdit(), Qt::Key_Return);
    page->predictNow();
    EXPECT_TRUE(page->referencePath().empty()) << "a path is designed for its own model";
    EXPECT_FALSE(page->boundMarker()->isVisible());
}

// Issue 22 on the page: a 10 um step from rest at 0 V. The 2dof preset designs for the
// range the rest output and the step leave (no predicted sample at 0 or 65535 codes, no
// band on the u plot), while the paper's gains, the baseline, saturate: the metrics table
// says "saturates" instead of a plain 65535, and with them in the fields the u plot marks
// where and how long.
TEST(TuningPage, TwoDofFromZeroVoltsStaysInsideTheDacRangeAndTheBaselineSaysItSaturates) {
    QTemporaryDir dir;
    MainWindow w(QStringLiteral("sim?speed=500"), dir.filePath("range.sqlite"));
    auto* page = w.tuningPage();
    setSpin(page->restVoltsSpin(), 0);
    setSpin(page->stepSpin(), 10000);
    const auto tuned = tuneWith(page, QStringLiteral("2dof"));
    ASSERT_TRUE(tuned.has_value());
    ASSERT_TRUE(*tuned) << page->messageLabel()->text().toStdString();
    page->predictNow();
    const auto& p = page->prediction();
    EXPECT_EQ(p.step.saturatedSamples, 0);
    EXPECT_GE(p.step.u.minCoeff(), 0.0);  // u about the rest output 0 codes
    EXPECT_LE(p.step.u.maxCoeff(), 65535.0);
    const double settling = p.metrics.settlingTime;
    EXPECT_LE(settling, 1.2 * 122.0);
    EXPECT_FALSE(page->saturationZone()->isVisible());
    const int peakRow = 5;  // Peak u
    ASSERT_EQ(page->metricsTable()->verticalHeaderItem(peakRow)->text(), TuningPage::tr("Peak u"));
    EXPECT_FALSE(page->metricsTable()->item(peakRow, 0)->text().startsWith(QStringLiteral("sat.")));
    const QTableWidgetItem* baseline = page->metricsTable()->item(peakRow, 1);
    EXPECT_TRUE(baseline->text().startsWith(QStringLiteral("sat. ")))
        << baseline->text().toStdString();
    // The cell fits its column (no "..."), and its tool tip says where and how long.
    const QTableWidget* table = page->metricsTable();
    EXPECT_LE(table->fontMetrics().horizontalAdvance(baseline->text()) + 6, table->columnWidth(1))
        << baseline->text().toStdString() << " in " << table->columnWidth(1) << " px";
    EXPECT_TRUE(baseline->toolTip().contains(QStringLiteral("65535")))
        << baseline->toolTip().toStdString();
    EXPECT_TRUE(page->baselinePrediction().metrics.saturates());
    // The paper's gains in the fields: the band and the line at its start.
    page->setReferencePath({});
    page->setGains(piezo::control::paperGains());
    page->predictNow();
    ASSERT_TRUE(page->prediction().metrics.saturates());
    EXPECT_TRUE(page->saturationZone()->isVisible());
    EXPECT_TRUE(page->saturationMarker()->isVisible());
    EXPECT_NEAR(page->saturationMarker()->xValue(), page->prediction().metrics.saturationStart,
                1e-9);
    EXPECT_TRUE(page->saturationMarker()->label().text().contains(TuningPage::tr("at 65535 codes")))
        << page->saturationMarker()->label().text().toStdString();
    std::printf(
        "10 um from 0 V on eq. (1): 2dof settles in %.1f s inside 0..65535; the paper's "
        "gains: %s\n",
        settling, page->saturationMarker()->label().text().toStdString().c_str());
}

// Issue 22: a design through the PI inverse knows where the stack cannot come back to. The
// Tune PID page with "Run through the PI inverse" takes the session's last up-down sweep's PI
// model (none: it says so and designs nothing); its 2dof design from 0 V keeps its
// feedforward above the target code 0 gives after a rise, and says so; Apply names the
// feedforward form the design is for, on a controller left in the cascade form.
TEST(TuningPage, ThroughTheInverseTheDesignKeepsOffTargetsTheStackCannotComeBackTo) {
    QTemporaryDir dir;
    MainWindow w(QStringLiteral("sim?speed=500"), dir.filePath("inverse.sqlite"));
    w.resize(1280, 800);
    w.show();
    w.connectToDevice();
    ASSERT_TRUE(piezo::test::waitConnected(w));
    w.showPage(QStringLiteral("tuning"));
    auto* page = w.tuningPage();
    auto* through = page->findChild<QCheckBox*>(QStringLiteral("runThroughInverse"));
    ASSERT_NE(through, nullptr);
    through->setChecked(true);
    setSpin(page->restVoltsSpin(), 0);
    setSpin(page->stepSpin(), 10000);
    EXPECT_FALSE(tuneWith(page, QStringLiteral("2dof"), 0).has_value())
        << "no design without a sweep";
    EXPECT_TRUE(page->messageLabel()->text().contains(QStringLiteral("up-down sweep of channel 1")))
        << page->messageLabel()->text().toStdString();

    ASSERT_TRUE(piezo::test::runExperiment(w.session(), QStringLiteral("sweep"),
                                           {{QStringLiteral("increment"), QStringLiteral("7.5")},
                                            {QStringLiteral("dwell"), QStringLiteral("60")}}));
    const auto tuned = tuneWith(page, QStringLiteral("2dof"));
    ASSERT_TRUE(tuned.has_value()) << page->messageLabel()->text().toStdString();
    ASSERT_TRUE(*tuned) << page->messageLabel()->text().toStdString();
    const QString note = page->messageLabel()->text();
    EXPECT_TRUE(note.contains(QStringLiteral("once risen no lower than the stack comes back to")))
        << note.toStdString();
    page->predictNow();
    EXPECT_FALSE(page->prediction().metrics.saturates());
    EXPECT_LE(page->prediction().metrics.settlingTime, 150.0);

    // Apply on a controller that holds the sweep's model and was left in the cascade form.
    QString why;
    const auto inverse = piezo::experiment::sessionHysteresis(w.session().store(), 1, 0, &why);
    ASSERT_TRUE(inverse) << why.toStdString();
    bool sent = false;
    w.session().controller().setHysteresisModel(1, inverse->hysteresis,
                                                [&](const piezo::device::Reply& r) {
                                                    EXPECT_TRUE(r.ok) << r.error.toStdString();
                                                    sent = true;
                                                });
    ASSERT_TRUE(waitUntil([&] { return sent; }, 3000));
    EXPECT_EQ(ask(w, QStringLiteral("SERV1:HYST:MODE CASCADE;:SERV1:HYST:MODE?")),
              QStringLiteral("CASCADE"));
    const auto applied = clickApply(page);
    ASSERT_TRUE(applied.has_value());
    EXPECT_TRUE(*applied) << page->messageLabel()->text().toStdString();
    EXPECT_EQ(ask(w, QStringLiteral("SERV1:HYST:MODE?")), QStringLiteral("FEEDFORWARD"));
    EXPECT_EQ(ask(w, QStringLiteral("HYST1:STAT?")), QStringLiteral("1"));
}

// Issue 22: Apply is one act. A controller that refuses the reference path's read-back
// (its SERV:REF:FILT? answers nothing): the new gains and path were sent, the read-back
// failed, so the previous design goes back — the device runs the previous gains with no
// path — the page names the part that failed, and no trial is stored. Without the fault the
// same Apply succeeds and stores one.
TEST(TuningPage, ApplyRestoresThePreviousDesignWhenTheReferencePathReadBackFails) {
    QTemporaryDir dir;
    MainWindow w(QStringLiteral("sim?profile=linear:0.65/1,0.5&speed=200&noise=0"),
                 dir.filePath("atomic.sqlite"));
    w.resize(1280, 800);
    w.show();
    w.connectToDevice();
    ASSERT_TRUE(piezo::test::waitConnected(w));
    w.showPage(QStringLiteral("tuning"));
    auto* page = w.tuningPage();
    page->modelEdit()->setText(QStringLiteral("0.65/1,0.5"));
    QTest::keyClick(page->modelEdit(), Qt::Key_Return);
    setSpin(page->sampleTimeSpin(), 0.001);
    piezo::control::PidGains before;
    before.kp = 0.4;
    before.ki = 0.3;
    before.n = 100;
    before.b = 1;
    before.c = 1;
    page->setGains(before);
    page->predictNow();
    std::optional<bool> applied = clickApply(page);
    ASSERT_TRUE(applied.has_value());
    ASSERT_TRUE(*applied) << page->messageLabel()->text().toStdString();
    auto* store = w.session().store();
    ASSERT_EQ(store->pidTrials().size(), 1u);

    // A 2-DOF design on the same model: Fr = G/K, Fu = 1/K, one impulse.
    piezo::control::ReferenceFilter path;
    path.setpoint.num = {0.5};
    path.setpoint.den = {1, 0.5};
    path.feedforward.num = {1 / 1.3};
    path.feedforward.den = {1};
    path.impulses = {{0.0, 0.5}, {2.0, 0.5}};
    piezo::control::PidGains next = before;
    next.kp = 0.8;
    next.ki = 0.5;
    page->setGains(next);
    page->setReferencePath(path);
    page->predictNow();
    ASSERT_TRUE(page->applyButton()->isEnabled());
    int refused = 0;
    ASSERT_TRUE(piezo::test::failQueries(w.session().client(), "REF:FILT?", &refused));
    applied = clickApply(page);
    ASSERT_TRUE(applied.has_value());
    EXPECT_FALSE(*applied);
    EXPECT_GE(refused, 1);
    const QString message = page->messageLabel()->text();
    EXPECT_TRUE(message.contains(QStringLiteral("reference path"))) << message.toStdString();
    EXPECT_TRUE(message.contains(QStringLiteral("previous design was restored")))
        << message.toStdString();
    piezo::test::failQueries(w.session().client(), {}, &refused);
    // The previous gains run, without a path, and no trial was stored.
    std::optional<piezo::control::PidGains> running;
    w.session().controller().pidGains(
        1, [&](std::optional<piezo::control::PidGains> v, const QString&) { running = v; });
    ASSERT_TRUE(waitUntil([&] { return running.has_value(); }, 3000));
    EXPECT_DOUBLE_EQ(running->kp, before.kp);
    EXPECT_DOUBLE_EQ(running->ki, before.ki);
    EXPECT_EQ(ask(w, QStringLiteral("SERV1:REF:STAT?")), QStringLiteral("0"));
    EXPECT_EQ(store->pidTrials().size(), 1u);
    ASSERT_TRUE(page->appliedGains().has_value());
    EXPECT_DOUBLE_EQ(page->appliedGains()->kp, before.kp) << "the page still shows the old design";

    // The same Apply on a controller that answers: all parts read back, one trial more.
    applied = clickApply(page);
    ASSERT_TRUE(applied.has_value());
    EXPECT_TRUE(*applied) << page->messageLabel()->text().toStdString();
    EXPECT_EQ(ask(w, QStringLiteral("SERV1:REF:STAT?")), QStringLiteral("1"));
    EXPECT_EQ(store->pidTrials().size(), 2u);
    running.reset();
    w.session().controller().pidGains(
        1, [&](std::optional<piezo::control::PidGains> v, const QString&) { running = v; });
    ASSERT_TRUE(waitUntil([&] { return running.has_value(); }, 3000));
    EXPECT_DOUBLE_EQ(running->kp, next.kp);

    // The Closed loop page's form starts from the applied design, path included; "Paper's
    // gains" puts the paper's experiment back (no path, no inverse).
    auto* loop = w.experimentPage("closed-loop");
    ASSERT_NE(loop, nullptr);
    auto text = [&](const char* key) {
        auto* edit = qobject_cast<QLineEdit*>(loop->form()->field(QLatin1String(key)));
        return edit ? edit->text() : QStringLiteral("?");
    };
    EXPECT_TRUE(waitUntil([&] { return text("kp") == QStringLiteral("0.8"); }, 3000))
        << text("kp").toStdString();
    EXPECT_EQ(text("ki"), QStringLiteral("0.5"));
    EXPECT_EQ(text("impulses").toStdString(), piezo::control::shaperImpulsesText(path.impulses));
    EXPECT_EQ(text("setpoint-filter").toStdString(),
              piezo::control::referenceFilterText(path.setpoint));
    EXPECT_TRUE(loop->designLabel()->text().contains(QStringLiteral("reference path")));
    ASSERT_NE(loop->paperGainsButton(), nullptr);
    QTest::mouseClick(loop->paperGainsButton(), Qt::LeftButton);
    EXPECT_EQ(text("kp"), QStringLiteral("0.25"));
    EXPECT_EQ(text("ki"), QStringLiteral("0.005"));
    EXPECT_EQ(text("kd"), QStringLiteral("1"));
    EXPECT_TRUE(text("impulses").isEmpty());
    EXPECT_TRUE(text("setpoint-filter").isEmpty());
    EXPECT_TRUE(loop->validationMessage().isEmpty()) << loop->validationMessage().toStdString();
    EXPECT_EQ(w.experimentPage("verify")->paperGainsButton(), nullptr);

    // No model chosen for control: the run predicts with eq. (1). Once one is chosen, the
    // form predicts with it, as the tuning page's run does, and says so.
    EXPECT_TRUE(text("model").isEmpty()) << text("model").toStdString();
    piezo::session::ActiveModel chosen;
    chosen.model.num = {-0.0185311, 0.000466096};
    chosen.model.den = {1, 0.0274794, 0.000426416};
    chosen.label = QStringLiteral("2p1z");
    chosen.source = QStringLiteral("step run 3, channel 1");
    QString error;
    ASSERT_TRUE(w.session().setActiveModel(1, chosen, &error)) << error.toStdString();
    EXPECT_TRUE(waitUntil([&] { return !text("model").isEmpty(); }, 3000));
    EXPECT_EQ(text("model").toStdString(), piezo::ident::modelArgument(chosen.model));
    EXPECT_TRUE(
        loop->designLabel()->text().contains(QStringLiteral("2p1z (step run 3, channel 1)")))
        << loop->designLabel()->text().toStdString();
    EXPECT_TRUE(loop->validationMessage().isEmpty()) << loop->validationMessage().toStdString();
}

TEST(OnlineModelPanel, FollowsALinearStackToItsTransferFunctionAndHandsTheFitToTuning) {
    // Two poles (-0.5 and -1 1/s), one zero, DC gain 1.3 counts per code, no noise.
    const QString plant = QStringLiteral("0.325,0.65/1,1.5,0.5");
    QTemporaryDir dir;
    MainWindow w(QStringLiteral("sim?profile=linear:%1&speed=50&noise=0").arg(plant),
                 dir.filePath("online.sqlite"));
    w.resize(1280, 800);
    w.show();
    w.connectToDevice();
    ASSERT_TRUE(piezo::test::waitConnected(w));
    w.showPage(QStringLiteral("live"));
    QTest::mouseClick(w.onlineToggle(), Qt::LeftButton);
    auto* panel = w.onlinePanel();
    ASSERT_TRUE(panel->isVisible());
    ASSERT_TRUE(waitUntil([&] { return panel->startButton()->height() > 10; }, 3000));  // laid out
    panel->structureCombo()->setCurrentIndex(panel->structureCombo()->findText("2p1z"));
    panel->windowSpin()->setValue(40);
    panel->periodSpin()->setValue(5);
    // Nine levels of 10 s: every 40 s window holds steps that settle (1 s and 2 s time
    // constants), and its first step falls in its first half, where the window opens at
    // the held level before it (session::windowRecord): a window that opens in the middle
    // of a transient can mislead the estimator (docs/identification.md, "Online model").
    panel->excitePeriodSpin()->setValue(90);
    QTest::mouseClick(panel->startButton(), Qt::LeftButton);
    ASSERT_TRUE(panel->model().running()) << panel->statusLabel()->text().toStdString();
    QTest::mouseClick(panel->exciteButton(), Qt::LeftButton);
    ASSERT_TRUE(panel->model().exciting()) << panel->statusLabel()->text().toStdString();
    ASSERT_TRUE(waitUntil([&] { return panel->model().history().size() >= 4; }, 30000))
        << panel->statusLabel()->text().toStdString();
    const auto& fit = panel->model().history().back();
    EXPECT_GE(fit.fitPercent, 99.0);
    const double miss = 1.0 - fit.fitPercent / 100.0;
    EXPECT_NEAR(fit.r2Percent, 100.0 * (1.0 - miss * miss), 1e-9);
    EXPECT_EQ(fit.r2Percent, fit.model.figures.r2Percent);
    EXPECT_NEAR(fit.dcGain, 1.3, 0.013);
    EXPECT_NEAR(fit.dominantPole.real(), -0.5, 0.025);
    // Each fit is a point of the fit % curve.
    std::size_t points = 0;
    for (QwtPlotItem* item : panel->fitPlot()->itemList(QwtPlotItem::Rtti_PlotCurve))
        points = std::max(points, static_cast<QwtPlotCurve*>(item)->dataSize());
    EXPECT_EQ(points, panel->model().history().size());
    bool r2Curve = false;  // and of the R² % curve beside it
    for (QwtPlotItem* item : panel->fitPlot()->itemList(QwtPlotItem::Rtti_PlotCurve))
        if (item->title().text() == QStringLiteral("R² %")) {
            r2Curve = true;
            EXPECT_EQ(static_cast<QwtPlotCurve*>(item)->dataSize(),
                      panel->model().history().size());
        }
    EXPECT_TRUE(r2Curve);
    QTest::mouseClick(panel->useButton(), Qt::LeftButton);
    EXPECT_EQ(w.pageNames().at(w.stepList()->currentRow()), QStringLiteral("tuning"));
    EXPECT_NEAR(w.tuningPage()->model().dcGain(), fit.dcGain, 1e-9);
    panel->stop();
    EXPECT_FALSE(panel->model().running());
}
