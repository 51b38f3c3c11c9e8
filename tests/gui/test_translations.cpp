// The translations: every .ts file in translations/ is complete (no unfinished entry, the
// placeholders, HTML tags and mnemonics of each source kept), and a freshly built main
// window under zh_CN shows no English: the whole widget tree is walked (every page of the
// stack, hidden or not, tabs, docks, menus and their actions, labels, buttons, group
// boxes, combo items, item-view headers and cells, tooltips, plot titles, axes and
// legends, the window title). A shown text is "not translated" when it equals the source
// text of a zh_CN message whose translation differs from it (English where a translation
// exists), or when it still holds an English word of 3+ letters that is not a unit, a
// symbol or a name (the allowlist below) once paths, file names and device addresses are
// taken out (they are data).
#include "control/tuning.h"
#include "experiment/kinds.h"
#include "i18n.h"
#include "ident/model_table.h"
#include "main_window.h"
#include "session/run_figures.h"

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QAbstractSpinBox>
#include <QAction>
#include <QComboBox>
#include <QCoreApplication>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFontDatabase>
#include <QFontMetrics>
#include <QGroupBox>
#include <QLabel>
#include <QLibraryInfo>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QPlainTextEdit>
#include <QRegularExpression>
#include <QSet>
#include <QSpinBox>
#include <QStatusBar>
#include <QTabBar>
#include <QTemporaryDir>
#include <QTextDocument>
#include <QTextEdit>
#include <QTranslator>

#include <QXmlStreamReader>
#include <tuple>

#include <qwt_plot.h>
#include <qwt_plot_item.h>
#include <qwt_plot_marker.h>
#include <qwt_scale_draw.h>
#include <qwt_text_label.h>

#include <gtest/gtest.h>

#include <algorithm>

namespace {

struct TsMessage {
    QString context, source, location;
    QStringList translations;  // one, or the numerus forms
    bool unfinished = false;
    bool obsolete = false;  // vanished/obsolete: not shipped, not counted
};

std::vector<TsMessage> readTs(const QString& path, QString* error) {
    std::vector<TsMessage> out;
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        *error = path + QStringLiteral(": cannot open");
        return out;
    }
    QXmlStreamReader xml(&f);
    QString context;
    TsMessage m;
    bool inMessage = false;
    while (!xml.atEnd()) {
        xml.readNext();
        if (xml.isStartElement()) {
            const auto name = xml.name();
            if (name == QLatin1String("name") && !inMessage) {
                context = xml.readElementText();
            } else if (name == QLatin1String("message")) {
                m = TsMessage{};
                m.context = context;
                inMessage = true;
            } else if (inMessage && name == QLatin1String("location") && m.location.isEmpty()) {
                m.location = xml.attributes().value(QLatin1String("filename")).toString() +
                             QLatin1Char(':') +
                             xml.attributes().value(QLatin1String("line")).toString();
            } else if (inMessage && name == QLatin1String("source")) {
                m.source = xml.readElementText();
            } else if (inMessage && name == QLatin1String("translation")) {
                const auto type = xml.attributes().value(QLatin1String("type"));
                m.unfinished = type == QLatin1String("unfinished");
                m.obsolete = type == QLatin1String("vanished") || type == QLatin1String("obsolete");
                // Either the text itself or <numerusform> children.
                QString text;
                bool numerus = false;
                while (!(xml.isEndElement() && xml.name() == QLatin1String("translation")) &&
                       !xml.atEnd()) {
                    xml.readNext();
                    if (xml.isCharacters())
                        text += xml.text();
                    else if (xml.isStartElement() && xml.name() == QLatin1String("numerusform")) {
                        numerus = true;
                        m.translations << xml.readElementText();
                    }
                }
                if (!numerus)
                    m.translations << text;
            }
        } else if (xml.isEndElement() && xml.name() == QLatin1String("message")) {
            out.push_back(m);
            inMessage = false;
        }
    }
    if (xml.hasError())
        *error = QStringLiteral("%1:%2: %3").arg(path).arg(xml.lineNumber()).arg(xml.errorString());
    return out;
}

QStringList tsFiles() {
    const QDir dir(QStringLiteral(PIEZO_SOURCE_DIR "/translations"));
    QStringList files;
    for (const QString& f : dir.entryList({QStringLiteral("*.ts")}, QDir::Files, QDir::Name))
        files << dir.filePath(f);
    return files;
}

std::string describe(const TsMessage& m) {
    return QStringLiteral("  [%1] \"%2\" (%3)\n")
        .arg(m.context, m.source.left(120), m.location)
        .toStdString();
}

// The sorted %1..%99 of a text.
QStringList placeholders(const QString& s) {
    static const QRegularExpression re(QStringLiteral("%L?(\\d{1,2})"));
    QStringList out;
    for (auto it = re.globalMatch(s); it.hasNext();)
        out << it.next().captured(1);
    out.sort();
    out.removeDuplicates();
    return out;
}

// The sorted HTML tag names of a text (<b>, </b>, <br> ...).
QStringList tags(const QString& s) {
    static const QRegularExpression re(QStringLiteral("</?([a-zA-Z][a-zA-Z0-9]*)[^<>]*>"));
    QStringList out;
    for (auto it = re.globalMatch(s); it.hasNext();)
        out << it.next().captured(0).section(QLatin1Char(' '), 0, 0).remove(QLatin1Char('>'));
    out.sort();
    return out;
}

bool hasMnemonic(const QString& s) {
    static const QRegularExpression re(QStringLiteral("(^|[^&])&[^&\\s]"));
    QString t = s;
    t.replace(QStringLiteral("&&"), QString());
    return re.match(t).hasMatch();
}

TEST(Translations, NoTsFileHasAnUnfinishedEntry) {
    const QStringList files = tsFiles();
    ASSERT_GE(files.size(), 2)
        << "translations/ should hold piezodesk_de.ts and piezodesk_zh_CN.ts";
    for (const QString& file : files) {
        QString error;
        const auto messages = readTs(file, &error);
        ASSERT_TRUE(error.isEmpty()) << error.toStdString();
        std::string unfinished;
        int count = 0, shipped = 0;
        for (const auto& m : messages) {
            if (m.obsolete)
                continue;
            ++shipped;
            const bool empty = std::all_of(m.translations.begin(), m.translations.end(),
                                           [](const QString& t) { return t.isEmpty(); });
            if (m.unfinished || empty) {
                ++count;
                unfinished += describe(m);
            }
        }
        EXPECT_GT(shipped, 0) << file.toStdString() << " holds no message";
        EXPECT_EQ(count, 0)
            << QDir(QStringLiteral(PIEZO_SOURCE_DIR)).relativeFilePath(file).toStdString() << ": "
            << count << " of " << shipped
            << " entries are unfinished (translate them; "
               "`cmake --build build --target update_translations` adds new "
               "strings):\n"
            << unfinished;
    }
}

TEST(Translations, KeepPlaceholdersTagsAndMnemonics) {
    for (const QString& file : tsFiles()) {
        QString error;
        std::string bad;
        for (const auto& m : readTs(file, &error)) {
            if (m.obsolete || m.unfinished)
                continue;
            for (const QString& t : m.translations) {
                QStringList why;
                if (placeholders(t) != placeholders(m.source))
                    why << QStringLiteral("placeholders %1 instead of %2")
                               .arg(placeholders(t).join(QLatin1Char(',')),
                                    placeholders(m.source).join(QLatin1Char(',')));
                if (tags(t) != tags(m.source))
                    why << QStringLiteral("HTML tags differ");
                if (hasMnemonic(m.source) != hasMnemonic(t))
                    why << QStringLiteral("mnemonic (&X) %1")
                               .arg(hasMnemonic(t) ? QStringLiteral("added")
                                                   : QStringLiteral("lost"));
                if (!why.isEmpty())
                    bad += QStringLiteral("  [%1] \"%2\" -> \"%3\": %4\n")
                               .arg(m.context, m.source.left(100), t.left(100),
                                    why.join(QStringLiteral("; ")))
                               .toStdString();
            }
        }
        EXPECT_TRUE(bad.empty()) << file.toStdString() << ":\n" << bad;
    }
}

// ---- the widget tree under zh_CN ----

struct Shown {
    QString where;
    QString text;
};

QString nameOf(const QObject* o) {
    QStringList chain;
    for (; o; o = o->parent()) {
        const QString n = o->objectName();
        chain.prepend(n.isEmpty() ? QString::fromLatin1(o->metaObject()->className()) : n);
        if (chain.size() >= 4)
            break;
    }
    return chain.join(QLatin1Char('/'));
}

void addText(std::vector<Shown>& out, const QObject* o, const char* what, const QString& text) {
    if (!text.trimmed().isEmpty())
        out.push_back({nameOf(o) + QLatin1Char('.') + QLatin1String(what), text});
}

void collectModel(std::vector<Shown>& out, const QAbstractItemView* view) {
    const QAbstractItemModel* model = view->model();
    if (!model)
        return;
    for (int role : {int(Qt::DisplayRole), int(Qt::ToolTipRole)}) {
        for (int c = 0; c < model->columnCount(); ++c)
            addText(out, view, "header", model->headerData(c, Qt::Horizontal, role).toString());
        for (int r = 0; r < std::min(model->rowCount(), 200); ++r) {
            addText(out, view, "rowHeader", model->headerData(r, Qt::Vertical, role).toString());
            for (int c = 0; c < model->columnCount(); ++c) {
                const QVariant v = model->data(model->index(r, c), role);
                if (v.typeId() == QMetaType::QString)
                    addText(out, view, "cell", v.toString());
            }
        }
    }
}

std::vector<Shown> shownTexts(QMainWindow& w) {
    std::vector<Shown> out;
    QList<QWidget*> widgets = w.findChildren<QWidget*>();
    widgets.prepend(&w);
    for (QWidget* x : widgets) {
        addText(out, x, "windowTitle", x->windowTitle());
        addText(out, x, "toolTip", x->toolTip());
        addText(out, x, "statusTip", x->statusTip());
        addText(out, x, "whatsThis", x->whatsThis());
        addText(out, x, "accessibleName", x->accessibleName());
        addText(out, x, "accessibleDescription", x->accessibleDescription());
        if (auto* l = qobject_cast<QLabel*>(x))
            addText(out, x, "text", l->text());
        if (auto* b = qobject_cast<QAbstractButton*>(x))
            addText(out, x, "text", b->text());
        if (auto* g = qobject_cast<QGroupBox*>(x))
            addText(out, x, "title", g->title());
        if (auto* t = qobject_cast<QTabBar*>(x))
            for (int i = 0; i < t->count(); ++i) {
                addText(out, x, "tabText", t->tabText(i));
                addText(out, x, "tabToolTip", t->tabToolTip(i));
            }
        if (auto* c = qobject_cast<QComboBox*>(x))
            for (int i = 0; i < c->count(); ++i) {
                addText(out, x, "item", c->itemText(i));
                addText(out, x, "itemToolTip", c->itemData(i, Qt::ToolTipRole).toString());
            }
        if (auto* e = qobject_cast<QLineEdit*>(x))
            addText(out, x, "placeholderText", e->placeholderText());
        if (auto* s = qobject_cast<QSpinBox*>(x)) {
            addText(out, x, "prefix", s->prefix());
            addText(out, x, "suffix", s->suffix());
        }
        if (auto* s = qobject_cast<QDoubleSpinBox*>(x)) {
            addText(out, x, "prefix", s->prefix());
            addText(out, x, "suffix", s->suffix());
        }
        if (auto* s = qobject_cast<QAbstractSpinBox*>(x))
            addText(out, x, "specialValueText", s->specialValueText());
        if (auto* v = qobject_cast<QAbstractItemView*>(x))
            collectModel(out, v);
        if (auto* m = qobject_cast<QMenu*>(x))
            addText(out, x, "title", m->title());
        if (auto* p = qobject_cast<QPlainTextEdit*>(x)) {
            addText(out, x, "text", p->toPlainText());
            addText(out, x, "placeholderText", p->placeholderText());
        }
        if (auto* t = qobject_cast<QTextEdit*>(x)) {
            addText(out, x, "text", t->toPlainText());
            addText(out, x, "placeholderText", t->placeholderText());
        }
        if (auto* s = qobject_cast<QStatusBar*>(x))
            addText(out, x, "message", s->currentMessage());
        if (auto* l = qobject_cast<QwtTextLabel*>(x))
            addText(out, x, "text", l->text().text());
        if (auto* p = qobject_cast<QwtPlot*>(x)) {
            addText(out, x, "title", p->title().text());
            addText(out, x, "footer", p->footer().text());
            for (int a = 0; a < QwtAxis::AxisPositions; ++a)
                addText(out, x, "axisTitle", p->axisTitle(a).text());
            for (const QwtPlotItem* item : p->itemList()) {
                // A title is shown in the legend (a grid's "Grid" never is).
                if (item->testItemAttribute(QwtPlotItem::Legend))
                    addText(out, x, "itemTitle", item->title().text());
                if (item->rtti() == QwtPlotItem::Rtti_PlotMarker)
                    addText(out, x, "markerLabel",
                            static_cast<const QwtPlotMarker*>(item)->label().text());
            }
        }
    }
    for (QAction* a : w.findChildren<QAction*>()) {
        addText(out, a, "text", a->text());
        addText(out, a, "toolTip", a->toolTip());
        addText(out, a, "statusTip", a->statusTip());
        addText(out, a, "iconText", a->iconText());
    }
    return out;
}

QString plain(const QString& text) {
    QString t = text;
    if (Qt::mightBeRichText(t)) {
        QTextDocument doc;
        doc.setHtml(t);
        t = doc.toPlainText();
    }
    t.replace(QStringLiteral("&&"), QStringLiteral("\x01"));
    t.remove(QLatin1Char('&'));
    t.replace(QLatin1Char('\x01'), QLatin1Char('&'));
    return t;
}

// Units, symbols, names and keys that stay as they are in a Chinese window.
const QSet<QString>& allowlist() {
    static const QSet<QString> words = [] {
        QSet<QString> s;
        for (const char* w :
             {// the program, its libraries, file formats
              "piezodesk", "piezoctl", "piezosim", "qwt", "csv", "json", "pdf", "png", "svg",
              "sqlite", "rfc",
              // the device and its protocol
              "scpi", "idn", "dac", "adc", "pid", "tcp", "sim", "baud", "usb", "pc",
              // identification criteria, figures of merit, tuning methods (the paper's and
              // the literature's abbreviations)
              "aic", "aicc", "bic", "fpe", "mse", "iae", "itae", "ise", "simc", "rhp", "nrmse",
              "dof",  // 2dof: two degrees of freedom, piezoctl's method key
                      // units (like V, s and nm)
              "rad", "min", "khz", "mhz",
              // keys
              "ctrl", "shift", "alt", "esc", "enter", "return", "space", "tab", "del",
              // the transfer function's text (NUM/DEN[:DELAY])
              "num", "den", "delay"})
            s.insert(QString::fromLatin1(w));
        return s;
    }();
    return words;
}

// The English words of 3+ letters of a shown text, once data is taken out.
QStringList englishWords(const QString& shown) {
    static const QRegularExpression dataToken(
        // paths, addresses (sim?speed=10, tcp://, serial:/dev/..), units like codes/count,
        // file names and versions (plot.png, 0.1.0), *.ext patterns, and command lines
        // (piezoctl identify --format json)
        QStringLiteral("\\S*[/\\\\?=@]\\S*|\\S*\\w\\.\\w\\S*|\\*\\.\\w+|"
                       "piezo(ctl|sim|desk) [a-z-]+|--[a-z][a-z-]*"));
    static const QRegularExpression word(QStringLiteral("[A-Za-z]{3,}"));
    static const QRegularExpression roman(QStringLiteral("^[IVX]+$"));
    QString t = plain(shown);
    t.replace(dataToken, QStringLiteral(" "));
    QStringList out;
    for (auto it = word.globalMatch(t); it.hasNext();) {
        const QString w = it.next().captured(0);
        if (allowlist().contains(w.toLower()) || roman.match(w).hasMatch())
            continue;
        out << w;
    }
    return out;
}

// The zh_CN sources whose translation differs from them, as patterns (%1 matches anything).
std::vector<std::pair<QString, QRegularExpression>> translatedSources() {
    QString error;
    std::vector<std::pair<QString, QRegularExpression>> out;
    static const QRegularExpression wordRe(QStringLiteral("[A-Za-z]{3,}"));
    static const QRegularExpression placeholder(QStringLiteral("%L?\\d{1,2}"));
    for (const auto& m :
         readTs(QStringLiteral(PIEZO_SOURCE_DIR "/translations/piezodesk_zh_CN.ts"), &error)) {
        if (m.obsolete || m.translations.value(0) == m.source)
            continue;
        QString literal = m.source;
        literal.replace(placeholder, QStringLiteral(" "));
        if (!wordRe.match(literal).hasMatch())
            continue;  // "%1 nm", "G(s) = %1": nothing English of its own
        QStringList parts = m.source.split(placeholder);
        for (QString& p : parts)
            p = QRegularExpression::escape(p);
        out.emplace_back(m.source,
                         QRegularExpression(
                             QLatin1Char('^') + parts.join(QStringLiteral(".*")) + QLatin1Char('$'),
                             QRegularExpression::DotMatchesEverythingOption));
    }
    return out;
}

void removeTranslators() {
    for (QTranslator* t : QCoreApplication::instance()->findChildren<QTranslator*>()) {
        QCoreApplication::removeTranslator(t);
        delete t;
    }
}

// The names --lang, the setting and the system locale give (main.cpp passes QLocale(name)).
TEST(Translations, LanguageNamesFindTheirTranslation) {
    for (const char* name : {"zh_CN", "zh", "zh-Hans-CN", "de", "de_DE", "de_AT"}) {
        EXPECT_TRUE(piezo::ui::installTranslation(*QCoreApplication::instance(),
                                                  QLocale(QString::fromLatin1(name))))
            << name;
        removeTranslators();
    }
    for (const char* name : {"en", "en_US", "C", "fr_FR"})
        EXPECT_FALSE(piezo::ui::installTranslation(*QCoreApplication::instance(),
                                                   QLocale(QString::fromLatin1(name))))
            << name << ": English is the source language";
    // Qt's own strings come along when the distribution installed them.
    if (QFile::exists(QLibraryInfo::path(QLibraryInfo::TranslationsPath) +
                      QStringLiteral("/qtbase_zh_CN.qm"))) {
        ASSERT_TRUE(piezo::ui::installTranslation(*QCoreApplication::instance(),
                                                  QLocale(QStringLiteral("zh_CN"))));
        EXPECT_NE(QCoreApplication::translate("QPlatformTheme", "Cancel"),
                  QStringLiteral("Cancel"));
        removeTranslators();
    }
}

// A German system's locale would put "80.000" on the axes and "1,301" in the spin boxes
// beside "1.30131" in the labels; an English one "80,000", which a German reader takes for
// 80. useNumberLocale (which main.cpp and this suite's main call) overrides the system's:
// every axis and spin box of the window then reads and takes one format.
TEST(Translations, UseNumberLocaleOverridesTheSystemsForEveryAxisAndSpinBox) {
    const QLocale before;
    QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
    piezo::ui::useNumberLocale();
    QTemporaryDir dir;
    piezo::ui::MainWindow w(QStringLiteral("sim?speed=10"),
                            dir.filePath(QStringLiteral("s.sqlite")));
    w.show();
    QCoreApplication::processEvents();
    const auto plots = w.findChildren<QwtPlot*>();
    ASSERT_FALSE(plots.isEmpty());
    for (QwtPlot* p : plots)
        EXPECT_EQ(p->axisScaleDraw(QwtAxis::YLeft)->label(80000.0).text(), QStringLiteral("80000"))
            << p->objectName().toStdString();
    const auto spins = w.findChildren<QDoubleSpinBox*>();
    ASSERT_FALSE(spins.isEmpty());
    for (QDoubleSpinBox* s : spins) {
        if (s->decimals() == 0 || s->maximum() < 1.5 || s->minimum() > 1.5)
            continue;
        EXPECT_EQ(s->textFromValue(1.5), QStringLiteral("1.5") + QString(s->decimals() - 1, '0'))
            << s->objectName().toStdString();
        EXPECT_EQ(s->valueFromText(QStringLiteral("1.5")), 1.5) << s->objectName().toStdString();
    }
    QLocale::setDefault(before);
}

TEST(Translations, MainWindowUnderChineseShowsNoEnglish) {
    ASSERT_TRUE(QFile::exists(QStringLiteral(":/i18n/piezodesk_zh_CN.qm")))
        << "piezodesk_zh_CN.qm is not embedded (qt_add_translations in ui/CMakeLists.txt)";
    ASSERT_TRUE(QFile::exists(QStringLiteral(":/i18n/piezodesk_de.qm")));
    // As main.cpp does for --lang zh_CN (and for a zh_CN system locale).
    ASSERT_TRUE(piezo::ui::installTranslation(*QCoreApplication::instance(),
                                              QLocale(QStringLiteral("zh_CN"))));
    QTemporaryDir dir;
    // Not connected: nothing shown comes from a device.
    piezo::ui::MainWindow w(QStringLiteral("sim?speed=10"),
                            dir.filePath(QStringLiteral("s.sqlite")));
    w.show();
    QCoreApplication::processEvents();
    // Every page once, so pages that fill themselves when shown have done so.
    for (const QString& page : w.pageNames()) {
        w.showPage(page);
        QCoreApplication::processEvents();
    }
    const auto sources = translatedSources();
    ASSERT_GT(sources.size(), 100u);
    const auto shown = shownTexts(w);
    ASSERT_GT(shown.size(), 300u) << "the walk found too few texts";
    std::string bad;
    int count = 0;
    QSet<QString> seen;
    for (const Shown& s : shown) {
        if (seen.contains(s.where + s.text))
            continue;
        seen.insert(s.where + s.text);
        QString why;
        for (const auto& [source, pattern] : sources)
            if (s.text == source || pattern.match(s.text).hasMatch()) {
                why = QStringLiteral("the source text of \"%1\"").arg(source.left(60));
                break;
            }
        if (why.isEmpty()) {
            QStringList words = englishWords(s.text);
            words.removeDuplicates();
            if (!words.isEmpty())
                why = QStringLiteral("English: %1").arg(words.mid(0, 6).join(QStringLiteral(", ")));
        }
        if (!why.isEmpty() && ++count <= 200)
            bad += QStringLiteral("  %1: \"%2\" (%3)\n")
                       .arg(s.where,
                            s.text.left(120).replace(QLatin1Char('\n'), QStringLiteral("\\n")), why)
                       .toStdString();
    }
    EXPECT_EQ(count, 0) << count << " of " << shown.size()
                        << " shown texts are not translated under zh_CN:\n"
                        << bad;
    // Back to the source language for whatever runs after.
    removeTranslators();
}

}  // namespace

// What core says in the window (the recommendation's reason on Identify, the design's
// note on Tune PID) follows the window's language too: no English words under zh_CN.
TEST(Translations, CoresRecommendationAndDesignNotesAreTranslated) {
    ASSERT_TRUE(piezo::ui::installTranslation(*QCoreApplication::instance(),
                                              QLocale(QStringLiteral("zh_CN"))));
    QStringList said;
    // A table whose best fit is a non-minimum-phase 2p1z beside a simpler 1p0z within the
    // margin, and an unstable model left out.
    piezo::ident::ModelTable t;
    for (auto [poles, zeros, fit, stable, minimumPhase] :
         {std::tuple{1, 0, 97.0, true, true}, std::tuple{2, 1, 99.0, true, false},
          std::tuple{3, 0, 99.5, false, true}}) {
        piezo::ident::IdentifiedModel m;
        m.structure.poles = poles;
        m.structure.zeros = zeros;
        m.figures.fitPercent = fit;
        m.stable = stable;
        m.minimumPhase = minimumPhase;
        t.models.push_back(m);
    }
    piezo::ident::rankTable(&t, 4.0);
    said << QString::fromStdString(t.reason);
    t.models[0].stable = false;
    piezo::ident::rankTable(&t, 1.0);
    said << QString::fromStdString(t.reason);
    // Each tuning method's note on eq. (1) at eq. (2)'s gain, and a design that saturates.
    const piezo::ident::TransferFunction eq1{
        {-0.024 * 1.3 / 1.32267, 5.7117e-4 * 1.3 / 1.32267}, {1, 0.0277, 4.3183e-4}, 0.0};
    using piezo::control::TuningMethod;
    for (TuningMethod method :
         {TuningMethod::Paper, TuningMethod::Simc, TuningMethod::PhaseMargin, TuningMethod::Itae}) {
        piezo::control::TuningOptions o;
        o.restOutput = 0;
        o.step = 60000;  // far beyond the range: the note says where it saturates
        const auto r = piezo::control::tunePid(eq1, method, o);
        said << QString::fromStdString(r.note);
    }
    // A closed-loop run's figure table: its row names are looked up in RunFigures' context.
    const QJsonObject figures{{QStringLiteral("rise_time_s"), 110.0},
                              {QStringLiteral("overshoot_percent"), 4.5},
                              {QStringLiteral("settling_time_s"), 483.0},
                              {QStringLiteral("max_volts"), 150.0}};
    const auto run = piezo::session::RunFigures::describe(
        piezo::experiment::kindName(piezo::experiment::Kind::ClosedLoop),
        {{QStringLiteral("measured"), figures}, {QStringLiteral("predicted"), figures}}, {});
    ASSERT_FALSE(run.tables.empty());
    ASSERT_EQ(run.tables.front().rows.size(), 4u);
    for (const QStringList& row : run.tables.front().rows)
        said << row.front();
    said << run.tables.front().header;
    removeTranslators();
    for (const QString& s : said) {
        EXPECT_FALSE(s.isEmpty());
        EXPECT_TRUE(englishWords(s).isEmpty())
            << s.toStdString() << "\n  English: " << englishWords(s).join(' ').toStdString();
    }
}

// The zh_CN window needs a font with Chinese glyphs, or it shows boxes: the bootstrap
// installs one (fonts-wqy-microhei) and the .deb recommends one. A font that has the
// window's own Chinese words must be there.
TEST(Translations, AFontWithTheChineseWindowsGlyphsIsInstalled) {
    const QStringList families = QFontDatabase::families(QFontDatabase::SimplifiedChinese);
    ASSERT_FALSE(families.isEmpty()) << "no font for Simplified Chinese: scripts/bootstrap "
                                        "installs fonts-wqy-microhei";
    // "定位" (Position) and "急停" (emergency stop), from the zh_CN translation.
    const QString words = QString::fromUtf8("定位急停");
    bool covered = false;
    for (const QString& family : families) {
        const QFontMetrics fm{QFont(family)};
        bool all = true;
        for (const QChar c : words)
            all = all && fm.inFont(c);
        covered = covered || all;
    }
    EXPECT_TRUE(covered) << families.join(", ").toStdString();
}
