// The window at 1280 x 800 as an operator sees it: on every page, after real runs, no
// visible label or button shows less than its text needs (clipped), every page fits the
// window (it does not grow past 1280 x 800), every plot keeps a readable canvas, and the
// keyboard reaches what the issue names (Connect, Start, Cancel, Apply gains, STOP). CMake
// runs this suite twice: as is, and with QT_SCALE_FACTOR=2 (a 2x device pixel ratio).
#include "gui_support.h"
#include "main_window.h"
#include "pages/experiment_page.h"
#include "pages/identification_page.h"
#include "pages/tuning_page.h"
#include "plots/live_view.h"
#include "plots/plot_tools.h"
#include "support/wait.h"
#include "widgets/online_model_panel.h"
#include "widgets/output_panel.h"
#include "widgets/parameter_form.h"

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenuBar>
#include <QPalette>
#include <QPushButton>
#include <QScreen>
#include <QScrollArea>
#include <QTemporaryDir>
#include <QTest>

#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_scale_div.h>
#include <qwt_scale_draw.h>
#include <qwt_scale_map.h>
#include <qwt_scale_widget.h>
#include <qwt_text.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using piezo::test::waitUntil;
using piezo::ui::MainWindow;

namespace {

// Visible labels and buttons narrower than their text (word-wrapped labels excepted:
// they grow in height), as "page: class 'text' width < needed".
QStringList clipped(QWidget* root, const QString& page) {
    // Read-outs change text 30 times a second: lay out what is pending first, so a label
    // is measured after its layout saw its latest text.
    QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
    QStringList out;
    for (QWidget* w : root->findChildren<QWidget*>()) {
        if (!w->isVisible() || w->width() <= 0)
            continue;
        QString text;
        int needed = 0;
        if (auto* l = qobject_cast<QLabel*>(w)) {
            // Rich text too ("Channel <b>1 (M1 X)</b> — choose another…" was cut): a label
            // that does not wrap needs its whole text's width.
            if (l->wordWrap() || l->text().isEmpty())
                continue;
            text = l->text();
            needed = l->minimumSizeHint().width();
        } else if (auto* b = qobject_cast<QPushButton*>(w)) {
            if (b->text().isEmpty())
                continue;
            text = b->text();
            // The text and the frame's padding (the style's minimum button width is no
            // clipping).
            needed = b->fontMetrics().horizontalAdvance(QString(text).remove('&')) + 8 +
                     (b->menu() ? 12 : 0);
        } else if (auto* c = qobject_cast<QCheckBox*>(w)) {
            if (c->text().isEmpty())
                continue;
            text = c->text();
            needed = c->minimumSizeHint().width();
        } else {
            continue;
        }
        if (w->width() + 1 < needed)
            out << QStringLiteral("%1: %2 '%3' is %4 px wide, needs %5")
                       .arg(page, QString::fromLatin1(w->metaObject()->className()), text)
                       .arg(w->width())
                       .arg(needed);
    }
    return out;
}

// Columns that cut what they hold: a scroll area without a horizontal scroll bar narrower
// than its content's minimum (a page's column of controls), and a list narrower than its
// longest item (the step list), as "page: what is W px wide, needs N".
QStringList cutColumns(QWidget* root, const QString& page) {
    QStringList out;
    for (auto* s : root->findChildren<QScrollArea*>()) {
        if (!s->isVisible() || !s->widget() ||
            s->horizontalScrollBarPolicy() != Qt::ScrollBarAlwaysOff)
            continue;
        const int needed = s->widget()->minimumSizeHint().width();
        if (s->viewport()->width() < needed)
            out << QStringLiteral("%1: a column of controls is %2 px wide, needs %3")
                       .arg(page)
                       .arg(s->viewport()->width())
                       .arg(needed);
    }
    for (auto* l : root->findChildren<QListWidget*>()) {
        if (!l->isVisible() || l->count() == 0)
            continue;
        if (l->viewport()->width() < l->sizeHintForColumn(0))
            out << QStringLiteral("%1: the list '%2' is %3 px wide, its longest item needs %4")
                       .arg(page, l->objectName())
                       .arg(l->viewport()->width())
                       .arg(l->sizeHintForColumn(0));
    }
    return out;
}

// Tick labels of a plot's axes that run into each other ("100120140160"), as
// "page: plot, axis: 'a' runs into 'b'".
QStringList crowdedTicks(QwtPlot* p, const QString& page) {
    QStringList out;
    for (QwtAxisId axis :
         {QwtAxisId(QwtAxis::XBottom), QwtAxisId(QwtAxis::YLeft), QwtAxisId(QwtAxis::YRight)}) {
        if (!p->isAxisVisible(axis))
            continue;
        const QwtScaleMap map = p->canvasMap(axis);
        const QFont font = p->axisFont(axis);
        const bool horizontal = axis == QwtAxis::XBottom;
        struct Span {
            double from, to;
            QString text;
        };
        std::vector<Span> spans;
        for (double v : p->axisScaleDiv(axis).ticks(QwtScaleDiv::MajorTick)) {
            const QwtText t = p->axisScaleDraw(axis)->label(v);
            if (t.isEmpty())
                continue;
            const QSizeF size = t.textSize(font);
            const double half = (horizontal ? size.width() : size.height()) / 2;
            const double at = map.transform(v);
            spans.push_back({at - half, at + half, t.text()});
        }
        std::sort(spans.begin(), spans.end(),
                  [](const Span& a, const Span& b) { return a.from < b.from; });
        for (std::size_t i = 1; i < spans.size(); ++i)
            if (spans[i].from < spans[i - 1].to - 0.5)
                out << QStringLiteral("%1: %2, axis %3: '%4' runs into '%5'")
                           .arg(page,
                                p->objectName().isEmpty() ? p->accessibleName() : p->objectName())
                           .arg(static_cast<int>(axis))
                           .arg(spans[i - 1].text, spans[i].text);
    }
    return out;
}

// Axis titles longer than their axis ("i [codes" on a short plot), as "page: plot, axis:
// 'title' needs W px of L".
QStringList clippedAxisTitles(QwtPlot* p, const QString& page) {
    QStringList out;
    for (QwtAxisId axis :
         {QwtAxisId(QwtAxis::XBottom), QwtAxisId(QwtAxis::YLeft), QwtAxisId(QwtAxis::YRight)}) {
        const QwtText title = p->axisTitle(axis);
        if (!p->isAxisVisible(axis) || title.isEmpty())
            continue;
        const int need = QFontMetrics(title.font()).horizontalAdvance(title.text());
        const int length =
            axis == QwtAxis::XBottom ? p->axisWidget(axis)->width() : p->axisWidget(axis)->height();
        if (need > length)
            out << QStringLiteral("%1: %2, axis %3: '%4' needs %5 px of %6")
                       .arg(page, p->objectName().isEmpty() ? p->accessibleName() : p->objectName())
                       .arg(static_cast<int>(axis))
                       .arg(title.text())
                       .arg(need)
                       .arg(length);
    }
    return out;
}

}  // namespace

TEST(Layout, EveryPageFitsTheWindowWithoutClippedTextAndReadablePlots) {
    QTemporaryDir dir;
    MainWindow w(QStringLiteral("sim?speed=500&seed=3"), dir.filePath("layout.sqlite"));
    w.resize(1280, 800);
    w.show();
    w.connectToDevice();
    ASSERT_TRUE(
        waitUntil([&] { return w.session().connected() && w.session().hasControl(); }, 8000));
    // A step test and its table, so the pages show what an operator sees after a run.
    ASSERT_TRUE(piezo::test::runStepTest(w));
    w.showPage(QStringLiteral("identification"));
    // The run is stored when the device has confirmed the safe state, a moment after its
    // status changed; then the page lists it.
    ASSERT_TRUE(
        waitUntil([&] { return w.identificationPage()->identifyButton()->isEnabled(); }, 5000));
    ASSERT_TRUE(w.identificationPage()->identify())
        << w.identificationPage()->messageLabel()->text().toStdString();
    ASSERT_TRUE(waitUntil([&] { return !w.identificationPage()->identifying(); }, 60000));

    const qreal dpr = w.devicePixelRatioF();
    std::printf("device pixel ratio %.1f\n", dpr);
    QStringList problems;
    for (const QString& name : w.pageNames()) {
        w.showPage(name);
        waitUntil([] { return false; }, 150);  // laid out and painted
        EXPECT_LE(w.width(), 1280) << name.toStdString();
        EXPECT_LE(w.height(), 800) << name.toStdString();
        problems << clipped(&w, name) << cutColumns(&w, name);
        // Plots on show keep a canvas an operator can read, and tick labels that do not
        // run into each other.
        for (QwtPlot* p : w.page(name)->findChildren<QwtPlot*>()) {
            if (p->isVisible()) {
                EXPECT_GE(p->canvas()->height(), 40)
                    << name.toStdString() << ": " << p->accessibleName().toStdString();
                problems << crowdedTicks(p, name) << clippedAxisTitles(p, name);
            }
        }
    }
    // The pixels of a page really are at the device pixel ratio.
    const QPixmap shot = w.grab();
    EXPECT_EQ(shot.width(), qRound(1280 * dpr));
    problems.removeDuplicates();
    EXPECT_TRUE(problems.isEmpty()) << problems.join('\n').toStdString();
}

// An axis title on a plot too short for it keeps its unit ("position ab… [counts]", or
// "[counts]" alone), and comes back whole when the plot grows.
TEST(Layout, AxisTitlesShortenToWhatTheirAxisHoldsAndKeepTheirUnit) {
    QwtPlot plot;
    const QString full = QStringLiteral("position about rest [counts]");
    piezo::ui::setupPlot(&plot, QStringLiteral("time [s]"), full, QStringLiteral("s"),
                         QStringLiteral("counts"));
    plot.setAxisScale(QwtAxis::YLeft, 0, 40000);
    auto shownAt = [&](int height) {
        plot.resize(400, height);
        plot.show();
        waitUntil([] { return false; }, 100);
        return plot.axisTitle(QwtAxis::YLeft);
    };
    for (int height : {150, 190}) {
        const QwtText t = shownAt(height);
        EXPECT_NE(t.text(), full) << height;
        EXPECT_TRUE(t.text().endsWith(QStringLiteral("[counts]"))) << t.text().toStdString();
        EXPECT_LE(QFontMetrics(t.font()).horizontalAdvance(t.text()), plot.canvas()->height())
            << t.text().toStdString() << " on a canvas " << plot.canvas()->height() << " px tall";
    }
    EXPECT_EQ(shownAt(600).text(), full);
    // A new title replaces the old one at once, shortened to the same room.
    piezo::ui::setAxisTitle(&plot, QwtAxis::YLeft, QStringLiteral("y [nm]"));
    EXPECT_EQ(plot.axisTitle(QwtAxis::YLeft).text(), QStringLiteral("y [nm]"));
}

TEST(Layout, TheKeyboardReachesConnectStartCancelApplyAndStop) {
    QTemporaryDir dir;
    MainWindow w(QStringLiteral("sim?speed=500"), dir.filePath("keys.sqlite"));
    w.resize(1280, 800);
    w.show();
    QApplication::setActiveWindow(&w);
    // Menus: every top-level menu has a mnemonic, and Device > Connect has a shortcut.
    QStringList titles;
    for (QAction* a : w.menuBar()->actions()) {
        titles << a->text();
        EXPECT_TRUE(a->text().contains('&')) << a->text().toStdString();
    }
    bool connectShortcut = false;
    for (QAction* a : w.findChildren<QAction*>())
        if (a->text().remove('&') == QStringLiteral("Connect") && !a->shortcut().isEmpty())
            connectShortcut = true;
    EXPECT_TRUE(connectShortcut);
    QTest::keyClick(&w, Qt::Key_K, Qt::ControlModifier);
    ASSERT_TRUE(
        waitUntil([&] { return w.session().connected() && w.session().hasControl(); }, 8000));
    // Start and Cancel on an experiment page, by key: the sweep lasts long enough to cancel.
    w.showPage(QStringLiteral("sweep"));
    auto* sweep = w.experimentPage(QStringLiteral("sweep"));
    EXPECT_FALSE(sweep->startButton()->shortcut().isEmpty());
    EXPECT_FALSE(sweep->cancelButton()->shortcut().isEmpty());
    ASSERT_TRUE(waitUntil([&] { return sweep->startButton()->isEnabled(); }, 5000))
        << sweep->validationMessage().toStdString();
    QTest::keyClick(&w, Qt::Key_R, Qt::ControlModifier);
    // A button's shortcut clicks it after its pressed look (animateClick).
    ASSERT_TRUE(waitUntil([&] { return sweep->experiment() != nullptr; }, 2000));
    EXPECT_EQ(sweep->experiment()->status(), piezo::experiment::Status::Running);
    ASSERT_TRUE(waitUntil([&] { return sweep->cancelButton()->isEnabled(); }, 2000));
    QTest::keyClick(&w, Qt::Key_Period, Qt::ControlModifier);
    EXPECT_TRUE(waitUntil(
        [&] { return sweep->experiment()->status() == piezo::experiment::Status::Cancelled; },
        5000));
    ASSERT_TRUE(waitUntil([&] { return w.session().hasControl(); }, 5000));
    // Apply gains on the tuning page, by key.
    w.showPage(QStringLiteral("tuning"));
    bool applied = false;
    QObject::connect(w.tuningPage(), &piezo::ui::TuningPage::applied,
                     [&](bool ok) { applied = ok; });
    ASSERT_TRUE(waitUntil([&] { return w.tuningPage()->applyButton()->isEnabled(); }, 5000));
    QTest::keyClick(&w, Qt::Key_A, Qt::ControlModifier | Qt::ShiftModifier);
    EXPECT_TRUE(waitUntil([&] { return applied; }, 5000));
    // STOP is on Esc (tested below), not a button shortcut that would fire over popups.
    EXPECT_TRUE(w.outputPanel()->stopButton()->shortcut().isEmpty());
    // The plots and the main controls have accessible names.
    for (QwtPlot* p : w.findChildren<QwtPlot*>())
        EXPECT_FALSE(p->accessibleName().isEmpty())
            << "a plot without an accessible name: " << p->objectName().toStdString();
}

// With the online model open under it, the live plot and the panel's own plots keep room
// for their axis titles ("displacement [nm]", "output [V]" were cut to "acement" and
// "output [V"; the panel's stacked plots showed "t, R² [%" and "le p [1/s").
TEST(Layout, ThePlotsKeepTheirAxisTitlesWithTheOnlineModelOpen) {
    QTemporaryDir dir;
    MainWindow w(QStringLiteral("sim?speed=10"), dir.filePath("online.sqlite"));
    w.resize(1280, 800);
    w.show();
    w.showPage(QStringLiteral("live"));
    QTest::mouseClick(w.onlineToggle(), Qt::LeftButton);
    waitUntil([] { return false; }, 200);  // laid out
    std::vector<QwtPlot*> plots{w.liveView()->plot()};
    for (QwtPlot* p : w.onlinePanel()->findChildren<QwtPlot*>())
        plots.push_back(p);
    ASSERT_EQ(plots.size(), 3u);
    for (QwtPlot* plot : plots) {
        ASSERT_TRUE(plot->isVisible());
        for (QwtAxisId axis : {QwtAxisId(QwtAxis::YLeft), QwtAxisId(QwtAxis::YRight)}) {
            const QwtText title = plot->axisTitle(axis);
            if (!plot->isAxisVisible(axis) || title.isEmpty())
                continue;
            const double needed = title.textSize(title.font()).width();
            EXPECT_GE(plot->canvas()->height() + 1, needed)
                << plot->accessibleName().toStdString() << ": '" << title.text().toStdString()
                << "' needs " << needed << " px, the canvas is " << plot->canvas()->height();
        }
    }
    EXPECT_LE(w.width(), 1280);
    EXPECT_LE(w.height(), 800);
}

TEST(Layout, EscClosesAnOpenListFirstAndStopsOnlyWhenNothingUsedIt) {
    QTemporaryDir dir;
    MainWindow w(QStringLiteral("sim?speed=500"), dir.filePath("esc.sqlite"));
    w.resize(1280, 800);
    w.show();
    QApplication::setActiveWindow(&w);
    w.connectToDevice();
    ASSERT_TRUE(
        waitUntil([&] { return w.session().connected() && w.session().hasControl(); }, 8000));
    int stops = 0;
    QObject::connect(&w.session().client(), &piezo::device::DeviceClient::sent,
                     [&](const QString& command, bool) {
                         if (command.contains(QLatin1String("SYST:EST")))
                             ++stops;
                     });
    // The Live page's History list, opened and closed with Esc: no stop.
    w.showPage(QStringLiteral("live"));
    auto* history = w.findChild<QComboBox*>(QStringLiteral("liveHistory"));
    ASSERT_NE(history, nullptr);
    history->setFocus();
    history->showPopup();
    ASSERT_TRUE(waitUntil([&] { return history->view()->isVisible(); }, 2000));
    QTest::keyClick(history->view(), Qt::Key_Escape);
    EXPECT_TRUE(waitUntil([&] { return !history->view()->isVisible(); }, 2000));
    waitUntil([] { return false; }, 300);
    EXPECT_EQ(stops, 0) << "Esc closed the list and must not stop the stacks";
    // Nothing open: Esc on the same list, on the step list or on the window stops.
    for (QWidget* target : std::initializer_list<QWidget*>{history, &w}) {
        stops = 0;
        target->setFocus();
        QTest::keyClick(target, Qt::Key_Escape);
        EXPECT_TRUE(waitUntil([&] { return stops == 1; }, 2000))
            << target->metaObject()->className();
    }
}

namespace {

// WCAG's contrast ratio of two colours (1 .. 21; 4.5 is "readable" for small text).
double contrast(const QColor& a, const QColor& b) {
    auto luminance = [](const QColor& c) {
        auto lin = [](double v) {
            return v <= 0.03928 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
        };
        return 0.2126 * lin(c.redF()) + 0.7152 * lin(c.greenF()) + 0.0722 * lin(c.blueF());
    };
    const double la = luminance(a), lb = luminance(b);
    return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}

}  // namespace

TEST(Layout, PlotsStayReadableOnTheDesktopsLightAndDarkPalettes) {
    const QPalette original = QApplication::palette();
    QPalette dark;
    dark.setColor(QPalette::Window, QColor(0x2b, 0x2b, 0x2e));
    dark.setColor(QPalette::WindowText, QColor(0xe8, 0xe8, 0xe8));
    dark.setColor(QPalette::Base, QColor(0x1e, 0x1e, 0x20));
    dark.setColor(QPalette::AlternateBase, QColor(0x2b, 0x2b, 0x2e));
    dark.setColor(QPalette::Text, QColor(0xe8, 0xe8, 0xe8));
    dark.setColor(QPalette::Button, QColor(0x3a, 0x3a, 0x3e));
    dark.setColor(QPalette::ButtonText, QColor(0xe8, 0xe8, 0xe8));
    dark.setColor(QPalette::Highlight, QColor(0x2a, 0x6f, 0xd0));
    dark.setColor(QPalette::HighlightedText, Qt::white);
    for (const QPalette& palette : {original, dark}) {
        QApplication::setPalette(palette);
        QTemporaryDir dir;
        MainWindow w(QStringLiteral("sim?speed=500"), dir.filePath("palette.sqlite"));
        w.resize(1280, 800);
        w.show();
        for (const QString& name : w.pageNames()) {
            w.showPage(name);
            QCoreApplication::processEvents();
            for (QwtPlot* p : w.page(name)->findChildren<QwtPlot*>()) {
                if (!p->isVisible())
                    continue;
                // Axis numbers and titles on the plot's own background...
                const QColor text = p->palette().color(QPalette::WindowText);
                const QColor back = p->palette().color(p->backgroundRole());
                EXPECT_GE(contrast(text, back), 4.5)
                    << name.toStdString() << ": " << p->accessibleName().toStdString();
                // ...and the data on the canvas: the measured (blue) and predicted (green)
                // curves and the grid's own canvas colour.
                const QColor canvas = p->canvasBackground().color();
                EXPECT_GE(contrast(QColor(0x1f, 0x5f, 0xbf), canvas), 4.5) << name.toStdString();
                EXPECT_GE(contrast(QColor(0x2c, 0xa0, 0x2c), canvas), 2.5) << name.toStdString();
            }
        }
        w.showPage(QStringLiteral("tuning"));  // a page with data without a device
        QCoreApplication::processEvents();
        if (!qEnvironmentVariableIsEmpty("PIEZO_LAYOUT_SHOTS"))  // for a look by eye
            w.grab().save(QDir(qEnvironmentVariable("PIEZO_LAYOUT_SHOTS"))
                              .filePath(palette == dark ? "dark.png" : "light.png"));
    }
    QApplication::setPalette(original);
}
