#include "pages/position_page.h"

#include "plots/top_view.h"
#include "session/app_session.h"
#include "settings.h"
#include "widgets/manipulator_panel.h"
#include "widgets/page_parts.h"

#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QDateTime>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QStackedWidget>
#include <QTabWidget>
#include <QVBoxLayout>

#include <memory>

namespace piezo::ui {

namespace {
// "1-3, 7, 10-12": the channels as ranges.
QString channelRanges(const QList<int>& channels) {
    QStringList parts;
    for (int i = 0; i < channels.size();) {
        int j = i;
        while (j + 1 < channels.size() && channels[j + 1] == channels[j] + 1)
            ++j;
        parts << (j > i ? QStringLiteral("%1-%2").arg(channels[i]).arg(channels[j])
                        : QString::number(channels[i]));
        i = j + 1;
    }
    return parts.join(QStringLiteral(", "));
}

QString channelList(const QList<int>& channels) {
    QStringList parts;
    for (int ch : channels)
        parts << QStringLiteral("%1 (%2)").arg(ch).arg(session::channelName(ch));
    return parts.join(QStringLiteral(", "));
}
}  // namespace

PositionPage::PositionPage(session::AppSession& session, QWidget* parent)
    : QWidget(parent), session_(session), positioner_(session) {
    setFocusPolicy(Qt::ClickFocus);  // a click on the page takes the keys from a field
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);

    // After a restart that lost the session's designs: what was lost, and the offer.
    bannerBox_ = new QWidget;
    bannerBox_->setObjectName(QStringLiteral("restartBannerBox"));
    auto* bannerRow = new QHBoxLayout(bannerBox_);
    bannerRow->setContentsMargins(6, 4, 6, 4);
    banner_ = new QLabel;
    banner_->setObjectName(QStringLiteral("restartBanner"));
    banner_->setWordWrap(true);
    banner_->setStyleSheet(QStringLiteral("color:%1; font-weight:bold;").arg(warningColor(this)));
    reapplyButton_ =
        pushButton(tr("Re-apply the session's designs"), QStringLiteral("reapplyDesigns"));
    bannerRow->addWidget(banner_, 1);
    bannerRow->addWidget(reapplyButton_);
    bannerBox_->setVisible(false);
    layout->addWidget(bannerBox_);

    tabs_ = new QTabWidget;
    tabs_->setObjectName(QStringLiteral("manipulatorTabs"));
    for (int m = 1; m <= 4; ++m) {
        auto* panel = new ManipulatorPanel(positioner_, m);
        panels_[static_cast<std::size_t>(m - 1)] = panel;
        tabs_->addTab(panel, tr("M%1").arg(m));
        connect(panel, &ManipulatorPanel::message, this,
                [this](const QString& text, bool error) { showMessage(message_, text, error); });
        // One jog step for the four, remembered in the settings.
        connect(panel, &ManipulatorPanel::jogStepChanged, this, [this](double nm) {
            Settings::instance().setValue(Settings::kJogStepNm, nm);
            for (ManipulatorPanel* p : panels_)
                p->setJogStepNm(nm);
        });
    }
    layout->addWidget(tabs_);
    // Below: the selected manipulator's details beside the top view and what is kept.
    auto* row = new QHBoxLayout;
    details_ = new QStackedWidget;
    for (ManipulatorPanel* p : panels_)
        details_->addWidget(p->tabs());
    row->addWidget(details_, 1);
    auto* side = new QVBoxLayout;
    auto* viewBox = new QGroupBox(tr("Top view"));
    auto* vl = new QVBoxLayout(viewBox);
    vl->setContentsMargins(2, 2, 2, 2);
    topView_ = new TopView;
    topView_->setMinimumHeight(170);
    vl->addWidget(topView_);
    side->addWidget(viewBox, 1);
    keyboardJog_ = new QPushButton;
    keyboardJog_->setObjectName(QStringLiteral("keyboardJog"));
    keyboardJog_->setCheckable(true);
    keyboardJog_->setToolTip(
        tr("Arrow keys jog X/Y in the image frame, Page Up/Down jog Z, "
           "Shift ×10, on the selected manipulator; off: the keys do "
           "nothing here"));
    side->addWidget(keyboardJog_);
    auto* keepBox = new QGroupBox(tr("Kept by the controller"));
    auto* kl = new QVBoxLayout(keepBox);
    saveButton_ =
        pushButton(tr("Save to controller"), QStringLiteral("saveToController"),
                   tr("*SAV 0: every channel's design, PI model, velocity, on-target "
                      "test, limits and coarse drive; recalled at the controller's start"));
    keepLabel_ = noteLabel(tr("Not read yet"), QStringLiteral("keepLabel"));
    kl->addWidget(saveButton_);
    kl->addWidget(keepLabel_);
    side->addWidget(keepBox);
    auto* sideBox = new QWidget;
    sideBox->setLayout(side);
    side->setContentsMargins(0, 0, 0, 0);
    sideBox->setFixedWidth(300);
    row->addWidget(sideBox);
    layout->addLayout(row, 1);
    message_ = ui::messageLabel(QStringLiteral("positionMessage"));
    layout->addWidget(message_);

    auto setJogText = [this](bool on) {
        keyboardJog_->setText(on ? tr("Keyboard jog: ON (arrows, Page Up/Down)")
                                 : tr("Keyboard jog: off"));
        keyboardJog_->setStyleSheet(
            on ? QStringLiteral("QPushButton { font-weight:bold; color:%1; }")
                     .arg(warningColor(this))
               : QString());
    };
    setJogText(false);
    connect(keyboardJog_, &QPushButton::toggled, this, [this, setJogText](bool on) {
        setJogText(on);
        if (on)
            qApp->installEventFilter(this);
        else
            qApp->removeEventFilter(this);
        showMessage(message_,
                    on ? tr("Keyboard jog on: the arrow keys and Page Up/Down move M%1")
                             .arg(selectedManipulator())
                       : tr("Keyboard jog off"),
                    false);
    });
    connect(tabs_, &QTabWidget::currentChanged, this, [this](int index) {
        details_->setCurrentIndex(index);
        topView_->setSelected(selectedManipulator());
    });
    connect(saveButton_, &QPushButton::clicked, this, [this] {
        session_.saveToController(0, [this](const device::Reply& r) {
            if (r.ok)
                keepLabel_->setText(
                    tr("Saved to register 0 at %1: the controller recalls it when it starts")
                        .arg(QDateTime::currentDateTime().toString(QStringLiteral("HH:mm:ss"))));
            showMessage(message_,
                        r.ok ? tr("The controller saved its settings (*SAV 0)")
                             : tr("The controller did not save its settings: %1").arg(r.error),
                        !r.ok);
        });
    });
    connect(reapplyButton_, &QPushButton::clicked, this, [this] {
        const QList<int> channels = lostChannels_;
        auto pending = std::make_shared<int>(static_cast<int>(channels.size()));
        for (int ch : channels) {
            const auto design = session_.lastAppliedDesign(ch);
            if (!design) {
                --*pending;
                continue;
            }
            session_.applyServoDesign(
                ch, *design, QJsonObject{{QStringLiteral("reapplied"), true}},
                [this, ch, pending](bool ok, const QString& why, qint64) {
                    if (!ok)
                        showMessage(message_, tr("Channel %1: not re-applied: %2").arg(ch).arg(why),
                                    true);
                    if (--*pending == 0)
                        session_.readDeviceSettings();
                });
        }
        bannerBox_->setVisible(false);
    });
    connect(&session_, &session::AppSession::statusUpdated, this, &PositionPage::refresh);
    connect(&session_, &session::AppSession::stateChanged, this, &PositionPage::refresh);
    connect(&session_, &session::AppSession::deviceSettingsRead, this,
            &PositionPage::checkLostDesigns);
    connect(&positioner_, &session::Positioner::loopModeChanged, this, &PositionPage::refresh);
    connect(&session_, &session::AppSession::emergencyStopRequested, this, [this] {
        showMessage(message_,
                    tr("EMERGENCY STOP: every loop opens and every output ramps to 0 V at its "
                       "slew limit; the positions above show where each axis is"),
                    true);
    });
    connect(&session_, &session::AppSession::pidApplied, this, [this] {
        if (session_.connected())
            checkLostDesigns();
    });
    refresh();
}

PositionPage::~PositionPage() {
    qApp->removeEventFilter(this);
}

int PositionPage::selectedManipulator() const {
    return tabs_->currentIndex() + 1;
}

void PositionPage::selectManipulator(int manipulator) {
    tabs_->setCurrentIndex(manipulator - 1);
}

void PositionPage::showEvent(QShowEvent* event) {
    QWidget::showEvent(event);
    refresh();
}

void PositionPage::refresh() {
    // Hidden, the page costs nothing: it catches up when shown.
    if (!isVisible())
        return;
    QElapsedTimer t;
    t.start();
    const bool known = session_.connected() && session_.statusKnown();
    for (ManipulatorPanel* p : panels_)
        p->refresh();
    for (int m = 1; m <= 4; ++m) {
        std::array<double, 3> nm{};
        for (int a = 0; a < 3; ++a)
            nm[a] = session_.status(session::Positioner::channelOf(m, a)).positionNm;
        topView_->setTip(m, nm[0], nm[1], nm[2], panels_[m - 1]->rotationSpin()->value(), known);
    }
    topView_->replot();
    saveButton_->setEnabled(known);
    refreshNs_ += t.nsecsElapsed();
    ++refreshCount_;
}

void PositionPage::checkLostDesigns() {
    QList<int> withDesign;
    lostChannels_.clear();
    for (int ch = 1; ch <= session::AppSession::kChannels; ++ch) {
        const auto& s = session_.deviceSettings(ch);
        if (!s)
            continue;
        if (s->hasDesign())
            withDesign << ch;
        else if (session_.lastAppliedDesign(ch))
            lostChannels_ << ch;
    }
    keepLabel_->setText(
        withDesign.isEmpty()
            ? tr("Read %1: no channel runs a design")
                  .arg(QDateTime::currentDateTime().toString(QStringLiteral("HH:mm:ss")))
            : tr("Read %1: designs on channels %2")
                  .arg(QDateTime::currentDateTime().toString(QStringLiteral("HH:mm:ss")),
                       channelRanges(withDesign)));
    if (lostChannels_.isEmpty()) {
        bannerBox_->setVisible(false);
        return;
    }
    banner_->setText(tr("The controller runs no design on channel(s) %1, which this session "
                        "applied: it started without a saved state. Re-apply them, then Save "
                        "to controller to keep them.")
                         .arg(channelList(lostChannels_)));
    bannerBox_->setVisible(true);
}

bool PositionPage::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() != QEvent::KeyPress || !keyboardJog_->isChecked() || !isVisible())
        return QWidget::eventFilter(watched, event);
    auto* key = static_cast<QKeyEvent*>(event);
    QWidget* focus = QApplication::focusWidget();
    // Only for this page, and never while the operator types in a field.
    if (focus && (!isAncestorOf(focus) || qobject_cast<QLineEdit*>(focus) ||
                  qobject_cast<QAbstractSpinBox*>(focus) || qobject_cast<QComboBox*>(focus)))
        return QWidget::eventFilter(watched, event);
    if (!focus && !isActiveWindow())
        return QWidget::eventFilter(watched, event);
    const double factor = key->modifiers() & Qt::ShiftModifier ? 10.0 : 1.0;
    ManipulatorPanel* p = panel(selectedManipulator());
    const bool repeat = key->isAutoRepeat();
    switch (key->key()) {
        case Qt::Key_Left:
            p->jogImage(-factor, 0, repeat);
            return true;
        case Qt::Key_Right:
            p->jogImage(factor, 0, repeat);
            return true;
        case Qt::Key_Up:
            p->jogImage(0, factor, repeat);
            return true;
        case Qt::Key_Down:
            p->jogImage(0, -factor, repeat);
            return true;
        case Qt::Key_PageUp:
            p->jogZ(factor, repeat);
            return true;
        case Qt::Key_PageDown:
            p->jogZ(-factor, repeat);
            return true;
        default:
            break;
    }
    return QWidget::eventFilter(watched, event);
}

}  // namespace piezo::ui
