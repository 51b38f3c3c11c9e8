#include "widgets/manipulator_panel.h"

#include "session/app_session.h"
#include "settings.h"
#include "widgets/axis_bar.h"
#include "widgets/page_parts.h"

#include <QButtonGroup>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QDoubleValidator>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QTabWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include <cmath>
#include <optional>

namespace piezo::ui {

using session::LoopMode;

namespace {
const char* const kAxisNames[3] = {"X", "Y", "Z"};
constexpr double kPi = 3.14159265358979323846;

QString um(double nm) {
    return QString::number(nm / 1000.0, 'f', 3);
}
}  // namespace

ManipulatorPanel::ManipulatorPanel(session::Positioner& positioner, int manipulator,
                                   QWidget* parent)
    : QWidget(parent),
      positioner_(positioner),
      session_(positioner.session()),
      manipulator_(manipulator) {
    setObjectName(QStringLiteral("manipulator%1").arg(manipulator));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(buildFine());
    layout->addStretch(1);
    // The details live below the page's manipulator tabs (PositionPage places them).
    tabs_ = new QTabWidget;
    tabs_->setObjectName(QStringLiteral("detailTabs%1").arg(manipulator));
    tabs_->addTab(buildPositions(), tr("Stored positions"));
    tabs_->addTab(buildCoarse(), tr("Coarse"));
    tabs_->addTab(buildLimits(), tr("Limits and image"));
    connect(&positioner_, &session::Positioner::positionsChanged, this, [this](int m) {
        if (m == manipulator_)
            loadPositions();
    });
    connect(&positioner_, &session::Positioner::goToStageStarted, this,
            [this](int m, int stage, int stages, const QString& text) {
                if (m == manipulator_)
                    say(tr("M%1 go-to, stage %2 of %3: %4").arg(m).arg(stage).arg(stages).arg(text),
                        false);
            });
    connect(&positioner_, &session::Positioner::goToEnded, this,
            [this](int m, bool arrived, const QString& text) {
                if (m == manipulator_)
                    say(text, !arrived);
            });
    connect(&session_, &session::AppSession::deviceSettingsRead, this, [this] { readLimits(); });
    connect(&session_, &session::AppSession::sessionChanged, this, [this] { loadPositions(); });
    connect(&session_, &session::AppSession::coarseRunEnded, this, [this](int ch) {
        if ((ch - 1) / 3 + 1 == manipulator_)
            readCoarse();
    });
    loadPositions();
    refresh();
}

void ManipulatorPanel::say(const QString& text, bool error) {
    Q_EMIT message(text, error);
}

// --- the fine axes ----------------------------------------------------------------------

QWidget* ManipulatorPanel::buildFine() {
    auto* box = new QWidget;
    auto* grid = new QGridLayout(box);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->setHorizontalSpacing(6);
    grid->setVerticalSpacing(3);
    const QStringList heads{tr("Axis"),  tr("Position (nm)"), tr("Target (nm)"),     QString(),
                            tr("Loop"),  tr("On target"),     tr("Output · travel"), tr("Jog"),
                            tr("Coarse")};
    for (int c = 0; c < heads.size(); ++c) {
        auto* h = new QLabel(heads[c]);
        makeSecondary(h);
        grid->addWidget(h, 0, c, c == 7 ? Qt::AlignHCenter : Qt::Alignment());
    }
    QFont big = font();
    big.setBold(true);
    big.setPointSizeF(big.pointSizeF() * 1.15);
    const int numberWidth = QFontMetrics(big).horizontalAdvance(QStringLiteral("-00000.0")) + 8;
    for (int a = 0; a < 3; ++a) {
        Axis& ax = axes_[a];
        const int row = a + 1;
        auto* name = new QLabel(QString::fromLatin1(kAxisNames[a]));
        name->setFont(big);
        name->setToolTip(
            tr("channel %1 (%2)").arg(channel(a)).arg(session::channelName(channel(a))));
        grid->addWidget(name, row, 0);
        ax.position = new QLabel(QStringLiteral("—"));
        ax.position->setObjectName(QStringLiteral("position%1").arg(kAxisNames[a]));
        ax.position->setFont(big);
        ax.position->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
        ax.position->setMinimumWidth(numberWidth);
        grid->addWidget(ax.position, row, 1);
        ax.target = new QLineEdit;
        ax.target->setObjectName(QStringLiteral("target%1").arg(kAxisNames[a]));
        ax.target->setValidator(new QDoubleValidator(-1e6, 1e6, 1, ax.target));
        ax.target->setPlaceholderText(tr("nm"));
        ax.target->setMaximumWidth(numberWidth + 10);
        ax.target->setToolTip(
            tr("Target in nm; Enter (or Go) moves the axis along its trajectory"));
        grid->addWidget(ax.target, row, 2);
        ax.go = new QPushButton(tr("Go"));
        ax.go->setObjectName(QStringLiteral("go%1").arg(kAxisNames[a]));
        ax.go->setMaximumWidth(ax.go->fontMetrics().horizontalAdvance(ax.go->text()) + 28);
        grid->addWidget(ax.go, row, 3);
        ax.loop = new QComboBox;
        ax.loop->setObjectName(QStringLiteral("loop%1").arg(kAxisNames[a]));
        for (LoopMode m : {LoopMode::Open, LoopMode::Closed, LoopMode::Inverse})
            ax.loop->addItem(session::loopModeName(m), static_cast<int>(m));
        ax.loop->setToolTip(
            tr("open: volts; closed: the design the controller runs (Tune PID); open, PI "
               "inverse: positions open loop through the PI model (Verify)"));
        grid->addWidget(ax.loop, row, 4);
        ax.lamp = new QLabel(QStringLiteral("○"));
        ax.lamp->setObjectName(QStringLiteral("onTarget%1").arg(kAxisNames[a]));
        ax.lamp->setAlignment(Qt::AlignCenter);
        QFont lampFont = font();
        lampFont.setPointSizeF(lampFont.pointSizeF() * 1.4);
        ax.lamp->setFont(lampFont);
        grid->addWidget(ax.lamp, row, 5);
        ax.bar = new AxisBar;
        grid->addWidget(ax.bar, row, 6);
        auto* jogRow = new QHBoxLayout;
        jogRow->setSpacing(2);
        ax.minus = new QPushButton(QStringLiteral("−"));
        ax.plus = new QPushButton(QStringLiteral("+"));
        for (QPushButton* b : {ax.minus, ax.plus}) {
            b->setAutoRepeat(true);  // held: repeats, dropped while the axis catches up
            b->setFixedWidth(b->fontMetrics().horizontalAdvance(QStringLiteral("+")) + 24);
            jogRow->addWidget(b);
        }
        ax.minus->setToolTip(tr("Jog %1 down by the jog step").arg(kAxisNames[a]));
        ax.plus->setToolTip(tr("Jog %1 up by the jog step").arg(kAxisNames[a]));
        grid->addLayout(jogRow, row, 7);
        ax.coarse = new QLabel(QStringLiteral("—"));
        ax.coarse->setToolTip(
            tr("The coarse axis's step count since zeroed and its estimate "
               "(count × the nominal step length): open loop"));
        grid->addWidget(ax.coarse, row, 8);
        connect(ax.target, &QLineEdit::returnPressed, this, [this, a] { goAxis(a); });
        connect(ax.go, &QPushButton::clicked, this, [this, a] { goAxis(a); });
        connect(ax.minus, &QPushButton::clicked, this,
                [this, a] { jog(a, -1, axes_[a].minus->isDown()); });
        connect(ax.plus, &QPushButton::clicked, this,
                [this, a] { jog(a, +1, axes_[a].plus->isDown()); });
        connect(ax.loop, &QComboBox::activated, this, [this, a] {
            QString why;
            const auto mode = static_cast<LoopMode>(axes_[a].loop->currentData().toInt());
            if (!positioner_.setLoopMode(channel(a), mode, &why))
                say(why, true);
            refresh();
        });
    }
    grid->setColumnStretch(6, 1);

    // The manipulator's row: Go for the three, Stop, the jog step, the image rotation.
    auto* row = new QHBoxLayout;
    goAll_ = pushButton(tr("Go X, Y, Z"), QStringLiteral("goAll"),
                        tr("Moves the three axes to their targets along one straight line "
                           "(an empty target: that axis stays)"));
    stop_ = pushButton(tr("Stop"), QStringLiteral("stopManipulator"),
                       tr("Cancel: the three axes decelerate and hold, a go-to and the coarse "
                          "runs of this manipulator stop"));
    row->addWidget(goAll_);
    row->addWidget(stop_);
    row->addSpacing(12);
    auto* jogLabel = new QLabel(tr("Jog step"));
    row->addWidget(jogLabel);
    jogGroup_ = new QButtonGroup(this);
    jogGroup_->setExclusive(true);
    for (int step : kJogSteps) {
        auto* b = new QToolButton;
        b->setText(tr("%1 nm").arg(step));
        b->setCheckable(true);
        b->setObjectName(QStringLiteral("jogStep%1").arg(step));
        jogGroup_->addButton(b, step);
        row->addWidget(b);
    }
    rotation_ = new QDoubleSpinBox;
    rotation_->setRange(-180, 180);
    rotation_->setDecimals(1);
    rotation_->setSuffix(tr(" °"));
    rotation_->setToolTip(
        tr("The SEM image's rotation of this manipulator: the arrow keys "
           "and the top view work in the image's frame"));
    rotation_->setValue(Settings::instance().imageRotationDeg(manipulator_));
    row->addStretch(1);
    connect(rotation_, &QDoubleSpinBox::valueChanged, this,
            [this](double deg) { Settings::instance().setImageRotationDeg(manipulator_, deg); });
    connect(jogGroup_, &QButtonGroup::idClicked, this,
            [this](int step) { Q_EMIT jogStepChanged(step); });
    setJogStepNm(Settings::instance().value(Settings::kJogStepNm, 10).toDouble());
    connect(goAll_, &QPushButton::clicked, this, &ManipulatorPanel::goAll);
    connect(stop_, &QPushButton::clicked, this, [this] {
        positioner_.stop(manipulator_);
        for (int a = 0; a < 3; ++a)
            if (session_.coarseRunning(channel(a)))
                session_.coarseStop(channel(a));
    });
    grid->addLayout(row, 4, 0, 1, heads.size());
    return box;
}

double ManipulatorPanel::jogStepNm() const {
    return jogGroup_->checkedId() > 0 ? jogGroup_->checkedId() : 10;
}

void ManipulatorPanel::setJogStepNm(double nm) {
    if (auto* b = jogGroup_->button(static_cast<int>(std::lround(nm))))
        b->setChecked(true);
    else
        jogGroup_->button(10)->setChecked(true);
}

namespace {
// A number of nm as typed, with a decimal point as everywhere in the window
// (ui::useNumberLocale; the field's validator takes nothing else).
std::optional<double> parseNm(const QString& typed) {
    bool ok = false;
    const double nm = typed.trimmed().toDouble(&ok);
    return ok && std::isfinite(nm) ? std::optional<double>(nm) : std::nullopt;
}
}  // namespace

void ManipulatorPanel::goAxis(int axis) {
    const auto parsed = parseNm(axes_[axis].target->text());
    if (!parsed)
        return say(tr("M%1 %2: the target '%3' is not a number of nm")
                       .arg(manipulator_)
                       .arg(kAxisNames[axis], axes_[axis].target->text()),
                   true);
    const double nm = *parsed;
    QString why;
    const bool sent = positioner_.loopMode(channel(axis)) == LoopMode::Inverse
                          ? positioner_.positionOpenLoop(channel(axis), nm, &why)
                          : positioner_.moveAxis(channel(axis), nm, &why);
    if (!sent)
        return say(why, true);
    say(tr("M%1 %2: moving to %3 nm").arg(manipulator_).arg(kAxisNames[axis]).arg(nm, 0, 'f', 1),
        false);
}

void ManipulatorPanel::goAll() {
    std::array<double, 3> nm{};
    for (int a = 0; a < 3; ++a) {
        const QString text = axes_[a].target->text().trimmed();
        const auto parsed =
            text.isEmpty() ? std::optional<double>(positioner_.target(channel(a))) : parseNm(text);
        if (parsed)
            nm[a] = *parsed;
        else
            return say(tr("M%1 %2: the target '%3' is not a number of nm")
                           .arg(manipulator_)
                           .arg(kAxisNames[a], text),
                       true);
    }
    QString why;
    if (!positioner_.moveManipulator(manipulator_, nm, &why))
        return say(why, true);
    say(tr("M%1: moving to (%2, %3, %4) nm")
            .arg(manipulator_)
            .arg(nm[0], 0, 'f', 1)
            .arg(nm[1], 0, 'f', 1)
            .arg(nm[2], 0, 'f', 1),
        false);
}

void ManipulatorPanel::jog(int axis, double steps, bool autoRepeat) {
    QString why;
    if (!positioner_.jog(channel(axis), steps * jogStepNm(), autoRepeat, &why))
        say(why, true);
}

void ManipulatorPanel::jogImage(double du, double dv, bool autoRepeat) {
    // The image frame is the stage's turned by the rotation: back by it to the stage's.
    const double a = -rotation_->value() * kPi / 180.0;
    const double dx = du * std::cos(a) - dv * std::sin(a);
    const double dy = du * std::sin(a) + dv * std::cos(a);
    if (std::abs(dx) > 1e-9)
        jog(0, dx, autoRepeat);
    if (std::abs(dy) > 1e-9)
        jog(1, dy, autoRepeat);
}

void ManipulatorPanel::jogZ(double steps, bool autoRepeat) {
    jog(2, steps, autoRepeat);
}

void ManipulatorPanel::refresh() {
    const bool known = session_.connected() && session_.statusKnown();
    for (int a = 0; a < 3; ++a) {
        Axis& ax = axes_[a];
        const int ch = channel(a);
        const auto& s = session_.status(ch);
        ax.position->setText(known ? QString::number(s.positionNm, 'f', 1) : QStringLiteral("—"));
        // The field follows each new target (Go, a jog, a stored position, Go X, Y, Z), so
        // that Go or Enter repeats where the axis was sent, not an older value; never
        // while the operator types in it.
        if (const auto t = positioner_.commandedTarget(ch);
            t && t != ax.shownTarget && !ax.target->hasFocus()) {
            ax.target->setText(QString::number(*t, 'f', 1));
            ax.shownTarget = t;
        }
        const LoopMode mode = positioner_.loopMode(ch);
        if (!ax.loop->view()->isVisible()) {
            const QSignalBlocker block(ax.loop);
            ax.loop->setCurrentIndex(ax.loop->findData(static_cast<int>(mode)));
        }
        ax.loop->setEnabled(known);
        const bool closed = known && s.closedLoop;
        const QString lamp = !closed ? QStringLiteral("○") : QStringLiteral("●");
        const QColor color = !closed      ? palette().placeholderText().color()
                             : s.onTarget ? QColor(0x2c, 0xa0, 0x2c)
                             : s.moving   ? QColor(0xd0, 0x8a, 0x10)
                                          : QColor(0xc6, 0x28, 0x28);
        ax.lamp->setText(lamp);
        ax.lamp->setStyleSheet(QStringLiteral("color:%1;").arg(color.name()));
        ax.lamp->setToolTip(!closed      ? tr("open loop: no on-target test")
                            : s.onTarget ? tr("on target")
                            : s.moving   ? tr("moving")
                                         : tr("not on target"));
        ax.lamp->setProperty("onTarget", closed && s.onTarget);
        ax.bar->setState(s.volts, s.positionNm, closed ? positioner_.target(ch) : s.positionNm,
                         positioner_.limits(ch), known);
        for (QWidget* w : {static_cast<QWidget*>(ax.go), static_cast<QWidget*>(ax.minus),
                           static_cast<QWidget*>(ax.plus)})
            w->setEnabled(known);
    }
    goAll_->setEnabled(known);
    goTo_->setEnabled(known && positions_->currentItem());
    if (tabs_->isVisible() && !positioner_.goToRunning(manipulator_))
        showPlan();  // the order depends on where Z is now
    updateCoarseLabels();
}

// --- stored positions -------------------------------------------------------------------

QWidget* ManipulatorPanel::buildPositions() {
    auto* w = new QWidget;
    auto* layout = new QHBoxLayout(w);
    positions_ = new QListWidget;
    positions_->setObjectName(QStringLiteral("positionList"));
    layout->addWidget(positions_, 1);
    auto* side = new QVBoxLayout;
    positionName_ = new QLineEdit;
    positionName_->setObjectName(QStringLiteral("positionName"));
    positionName_->setPlaceholderText(tr("name"));
    saveCurrent_ = new QPushButton(tr("Save current as"));
    goTo_ = pushButton(tr("Go to"), QStringLiteral("goToPosition"),
                       tr("Safe order: Z retracts first, then X and Y, then Z to the position"));
    rename_ = new QPushButton(tr("Rename"));
    delete_ = new QPushButton(tr("Delete"));
    auto* nameRow = new QHBoxLayout;
    nameRow->addWidget(positionName_, 1);
    nameRow->addWidget(saveCurrent_);
    side->addLayout(nameRow);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(goTo_);
    buttons->addWidget(rename_);
    buttons->addWidget(delete_);
    side->addLayout(buttons);
    auto* retractRow = new QHBoxLayout;
    retractRow->addWidget(new QLabel(tr("Retract Z first by")));
    retract_ = new QDoubleSpinBox;
    retract_->setRange(0, 20000);
    retract_->setDecimals(0);
    retract_->setSingleStep(500);
    retract_->setSuffix(tr(" nm"));
    retract_->setValue(Settings::instance().value(Settings::kRetractNm, 2000).toDouble());
    positioner_.setRetractNm(retract_->value());
    retractRow->addWidget(retract_);
    retractRow->addStretch(1);
    side->addLayout(retractRow);
    plan_ = noteLabel({}, QStringLiteral("goToPlan"));
    side->addWidget(plan_, 1);
    layout->addLayout(side, 1);
    connect(retract_, &QDoubleSpinBox::valueChanged, this, [this](double nm) {
        Settings::instance().setValue(Settings::kRetractNm, nm);
        positioner_.setRetractNm(nm);
        showPlan();
    });
    connect(positions_, &QListWidget::currentRowChanged, this, [this] {
        if (auto* item = positions_->currentItem())
            positionName_->setText(item->data(Qt::UserRole + 1).toString());
        showPlan();
        refresh();
    });
    connect(saveCurrent_, &QPushButton::clicked, this, [this] {
        QString why;
        const QString name = positionName_->text().trimmed();
        if (name.isEmpty())
            return say(tr("M%1: type a name for the position first").arg(manipulator_), true);
        if (!positioner_.saveCurrentAs(manipulator_, name, &why))
            return say(why, true);
        say(tr("M%1: position '%2' stored").arg(manipulator_).arg(name), false);
    });
    connect(goTo_, &QPushButton::clicked, this, &ManipulatorPanel::goToSelected);
    connect(rename_, &QPushButton::clicked, this, [this] {
        auto* item = positions_->currentItem();
        if (!item)
            return say(tr("M%1: select a position to rename").arg(manipulator_), true);
        QString why;
        if (!positioner_.renamePosition(item->data(Qt::UserRole).toLongLong(),
                                        positionName_->text(), &why))
            say(why, true);
    });
    connect(delete_, &QPushButton::clicked, this, [this] {
        auto* item = positions_->currentItem();
        if (!item)
            return say(tr("M%1: select a position to delete").arg(manipulator_), true);
        QString why;
        if (!positioner_.deletePosition(item->data(Qt::UserRole).toLongLong(), &why))
            say(why, true);
    });
    return w;
}

void ManipulatorPanel::loadPositions() {
    const QString selected = positions_->currentItem()
                                 ? positions_->currentItem()->data(Qt::UserRole + 1).toString()
                                 : QString();
    const QSignalBlocker block(positions_);
    positions_->clear();
    for (const auto& p : positioner_.positions(manipulator_)) {
        auto* item = new QListWidgetItem(
            tr("%1  (%2, %3, %4) µm").arg(p.name, um(p.xNm), um(p.yNm), um(p.zNm)), positions_);
        item->setData(Qt::UserRole, p.id);
        item->setData(Qt::UserRole + 1, p.name);
        item->setData(Qt::UserRole + 2, QVariantList{p.xNm, p.yNm, p.zNm});
        if (p.name == selected)
            positions_->setCurrentItem(item);
    }
    showPlan();
}

void ManipulatorPanel::showPlan() {
    auto* item = positions_->currentItem();
    if (!item) {
        plan_->setText(tr("Select a position: the order Go to runs is shown here."));
        return;
    }
    const QVariantList v = item->data(Qt::UserRole + 2).toList();
    const auto stages =
        positioner_.goToPlan(manipulator_, {v[0].toDouble(), v[1].toDouble(), v[2].toDouble()});
    QStringList lines;
    for (std::size_t i = 0; i < stages.size(); ++i)
        lines << QStringLiteral("%1. %2").arg(i + 1).arg(stages[i].text);
    plan_->setText(
        tr("Go to '%1' runs: %2")
            .arg(item->data(Qt::UserRole + 1).toString(), lines.join(QStringLiteral("; "))));
}

void ManipulatorPanel::goToSelected() {
    auto* item = positions_->currentItem();
    if (!item)
        return say(tr("M%1: select a position to go to").arg(manipulator_), true);
    const QVariantList v = item->data(Qt::UserRole + 2).toList();
    showPlan();
    QString why;
    if (!positioner_.goTo(manipulator_, {v[0].toDouble(), v[1].toDouble(), v[2].toDouble()}, &why))
        say(why, true);
}

// --- coarse axes ------------------------------------------------------------------------

QWidget* ManipulatorPanel::buildCoarse() {
    auto* w = new QWidget;
    auto* grid = new QGridLayout(w);
    grid->setHorizontalSpacing(6);
    const QStringList heads{tr("Axis"), tr("Steps"),     QString(),       QString(),
                            QString(),  tr("Frequency"), tr("Amplitude"), tr("nm / step")};
    for (int c = 0; c < heads.size(); ++c) {
        auto* h = new QLabel(heads[c]);
        makeSecondary(h);
        grid->addWidget(h, 0, c);
    }
    for (int a = 0; a < 3; ++a) {
        CoarseAxis& c = coarseAxes_[a];
        const int row = a + 1;
        grid->addWidget(new QLabel(QString::fromLatin1(kAxisNames[a])), row, 0);
        c.steps = new QSpinBox;
        c.steps->setRange(1, 100000);
        c.steps->setValue(100);
        c.steps->setObjectName(QStringLiteral("coarseSteps%1").arg(kAxisNames[a]));
        grid->addWidget(c.steps, row, 1);
        c.minus = new QPushButton(QStringLiteral("−"));
        c.plus = new QPushButton(QStringLiteral("+"));
        c.stop = new QPushButton(tr("Stop"));
        c.minus->setToolTip(tr("Step the coarse axis backward by the number of steps"));
        c.plus->setToolTip(tr("Step the coarse axis forward by the number of steps"));
        for (QPushButton* b : {c.minus, c.plus})
            b->setFixedWidth(b->fontMetrics().horizontalAdvance(QStringLiteral("+")) + 24);
        grid->addWidget(c.minus, row, 2);
        grid->addWidget(c.plus, row, 3);
        grid->addWidget(c.stop, row, 4);
        c.frequency = new QDoubleSpinBox;
        c.frequency->setRange(1, 5000);
        c.frequency->setDecimals(0);
        c.frequency->setSuffix(tr(" Hz"));
        c.amplitude = new QDoubleSpinBox;
        c.amplitude->setRange(0, 150);
        c.amplitude->setDecimals(1);
        c.amplitude->setSuffix(tr(" V"));
        c.stepNm = new QDoubleSpinBox;
        c.stepNm->setRange(0.1, 10000);
        c.stepNm->setDecimals(1);
        c.stepNm->setValue(Settings::instance().coarseStepNm(channel(a)));
        c.stepNm->setToolTip(
            tr("The nominal step length of the estimate: calibrate it from a run "
               "(N steps moved the tool D µm in the image: D × 1000 / N)"));
        grid->addWidget(c.frequency, row, 5);
        grid->addWidget(c.amplitude, row, 6);
        grid->addWidget(c.stepNm, row, 7);
        connect(c.minus, &QPushButton::clicked, this, [this, a] { coarseRun(a, -1); });
        connect(c.plus, &QPushButton::clicked, this, [this, a] { coarseRun(a, +1); });
        connect(c.stop, &QPushButton::clicked, this,
                [this, a] { session_.coarseStop(channel(a)); });
        connect(c.frequency, &QDoubleSpinBox::editingFinished, this, [this, a] {
            session_.setCoarseFrequency(channel(a), coarseAxes_[a].frequency->value());
        });
        connect(c.amplitude, &QDoubleSpinBox::editingFinished, this, [this, a] {
            session_.setCoarseAmplitude(channel(a), coarseAxes_[a].amplitude->value());
        });
        connect(c.stepNm, &QDoubleSpinBox::valueChanged, this, [this, a](double nm) {
            Settings::instance().setCoarseStepNm(channel(a), nm);
            updateCoarseLabels();
        });
    }
    auto* note =
        noteLabel(tr("Open loop: the controller times and counts the steps; nothing measures the "
                     "slider. The estimate is the count times the step length."));
    grid->addWidget(note, 4, 0, 1, heads.size());
    grid->setRowStretch(5, 1);
    grid->setColumnStretch(8, 1);
    return w;
}

void ManipulatorPanel::coarseRun(int axis, int sign) {
    const qint64 steps = sign * static_cast<qint64>(coarseAxes_[axis].steps->value());
    session_.coarseStep(channel(axis), steps, [this, axis, steps](const device::Reply& r) {
        if (!r.ok)
            say(tr("M%1 coarse %2: %3").arg(manipulator_).arg(kAxisNames[axis], r.error), true);
        else
            say(tr("M%1 coarse %2: %3 steps").arg(manipulator_).arg(kAxisNames[axis]).arg(steps),
                false);
    });
}

void ManipulatorPanel::readCoarse() {
    if (!session_.connected())
        return;
    for (int a = 0; a < 3; ++a) {
        session_.coarseCount(channel(a), [this, a](std::optional<qint64> n, const QString&) {
            coarseAxes_[a].countKnown = n.has_value();
            if (n)
                coarseAxes_[a].count = *n;
            updateCoarseLabels();
        });
        session_.coarseSettings(channel(a),
                                [this, a](std::optional<device::CoarseSettings> s, const QString&) {
                                    if (!s)
                                        return;
                                    CoarseAxis& c = coarseAxes_[a];
                                    if (!c.frequency->hasFocus())
                                        c.frequency->setValue(s->frequencyHz);
                                    if (!c.amplitude->hasFocus())
                                        c.amplitude->setValue(s->amplitudeVolts);
                                });
    }
}

void ManipulatorPanel::updateCoarseLabels() {
    for (int a = 0; a < 3; ++a) {
        const CoarseAxis& c = coarseAxes_[a];
        const bool running = session_.coarseRunning(channel(a));
        axes_[a].coarse->setText(c.countKnown && session_.connected()
                                     ? tr("%1 steps ≈ %2 µm%3")
                                           .arg(c.count)
                                           .arg(c.count * c.stepNm->value() / 1000.0, 0, 'f', 1)
                                           .arg(running ? tr(" …") : QString())
                                     : QStringLiteral("—"));
    }
}

// --- soft limits ------------------------------------------------------------------------

QWidget* ManipulatorPanel::buildLimits() {
    auto* w = new QWidget;
    auto* grid = new QGridLayout(w);
    grid->addWidget(new QLabel(tr("Axis")), 0, 0);
    grid->addWidget(new QLabel(tr("Lower limit")), 0, 1);
    grid->addWidget(new QLabel(tr("Upper limit")), 0, 2);
    for (int a = 0; a < 3; ++a) {
        LimitAxis& l = limitAxes_[a];
        grid->addWidget(new QLabel(QString::fromLatin1(kAxisNames[a])), a + 1, 0);
        l.min = new QDoubleSpinBox;
        l.max = new QDoubleSpinBox;
        for (QDoubleSpinBox* s : {l.min, l.max}) {
            s->setRange(-1e6, 1e6);
            s->setDecimals(1);
            s->setSingleStep(100);
            s->setSuffix(tr(" nm"));
        }
        l.min->setObjectName(QStringLiteral("limitMin%1").arg(kAxisNames[a]));
        l.max->setObjectName(QStringLiteral("limitMax%1").arg(kAxisNames[a]));
        grid->addWidget(l.min, a + 1, 1);
        grid->addWidget(l.max, a + 1, 2);
    }
    applyLimits_ = pushButton(tr("Send limits to the controller"), QStringLiteral("applyLimits"),
                              tr("The controller refuses a move, a step or an open-loop output "
                                 "beyond them (±1000000 nm: none)"));
    grid->addWidget(applyLimits_, 4, 0, 1, 3, Qt::AlignLeft);
    grid->addWidget(new QLabel(tr("Image rotation")), 5, 0, 1, 2);
    grid->addWidget(rotation_, 5, 2);
    grid->setRowStretch(6, 1);
    grid->setColumnStretch(3, 1);
    connect(applyLimits_, &QPushButton::clicked, this, [this] {
        for (int a = 0; a < 3; ++a) {
            QString why;
            const auto now = positioner_.limits(channel(a));
            const double lo = limitAxes_[a].min->value(), hi = limitAxes_[a].max->value();
            if (now && now->first == lo && now->second == hi)
                continue;
            if (!positioner_.setLimits(channel(a), lo, hi, &why))
                return say(why, true);
        }
        say(tr("M%1: limits sent").arg(manipulator_), false);
    });
    readLimits();
    return w;
}

void ManipulatorPanel::readLimits() {
    for (int a = 0; a < 3; ++a)
        if (const auto lim = positioner_.limits(channel(a))) {
            limitAxes_[a].min->setValue(lim->first);
            limitAxes_[a].max->setValue(lim->second);
        }
    readCoarse();
}

}  // namespace piezo::ui
