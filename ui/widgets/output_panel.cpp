#include "widgets/output_panel.h"

#include "protocol/contract.h"
#include "session/app_session.h"
#include "widgets/page_parts.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include <initializer_list>
#include <utility>
#include <vector>

namespace piezo::ui {

using session::AppSession;

OutputPanel::OutputPanel(session::AppSession& session, QWidget* parent)
    : QWidget(parent), session_(session) {
    auto* layout = new QVBoxLayout(this);
    // The emergency stop sits where the eye and the hand already are, never in a
    // toolbar overflow menu.
    stopButton_ = pushButton(
        tr("STOP  (all to 0 V)"), QStringLiteral("stopButton"),
        tr("Emergency stop: every channel to open loop and 0 V at its slew limit (Esc)"));
    // Esc reaches keyPressEvent only when nothing in the window used it (an open list, an
    // editor, a menu close first): not a button shortcut, which would fire over them.
    stopButton_->setMinimumHeight(44);
    stopButton_->setStyleSheet(
        QStringLiteral("QPushButton { background:#c62828; color:white; font-weight:bold; "
                       "font-size:14px; border-radius:4px; }"
                       "QPushButton:disabled { background:#e0b4b4; }"));
    layout->addWidget(stopButton_);
    connect(stopButton_, &QPushButton::clicked, this, [this] {
        session_.emergencyStop();
        voltageSpin_->setValue(0.0);
    });
    auto* outputBox = new QGroupBox(tr("Output"));
    auto* form = new QFormLayout(outputBox);
    channelCombo_ = new QComboBox;
    channelCombo_->setObjectName(QStringLiteral("channelCombo"));
    for (int c = 1; c <= AppSession::kChannels; ++c)
        channelCombo_->addItem(QStringLiteral("%1  (%2)").arg(c).arg(session::channelName(c)), c);
    form->addRow(tr("Channel"), channelCombo_);
    voltageSpin_ = new QDoubleSpinBox;
    voltageSpin_->setObjectName(QStringLiteral("voltageSpin"));
    voltageSpin_->setRange(protocol::kVoltMin, protocol::kVoltMax);
    voltageSpin_->setDecimals(3);
    voltageSpin_->setSingleStep(1.0);
    voltageSpin_->setSuffix(tr(" V"));
    voltageSpin_->setKeyboardTracking(false);
    voltageSpin_->setToolTip(tr("0-150 V; the DAC resolves 2.29 mV"));
    form->addRow(tr("Voltage"), voltageSpin_);
    auto* buttons = new QHBoxLayout;
    applyButton_ = new QPushButton(tr("Apply"));
    applyButton_->setDefault(true);
    zeroButton_ = new QPushButton(tr("0 V"));
    buttons->addWidget(applyButton_);
    buttons->addWidget(zeroButton_);
    form->addRow(buttons);
    layout->addWidget(outputBox);
    auto* readBox = new QGroupBox(tr("Live"));
    auto* readForm = new QFormLayout(readBox);
    positionReadout_ = new QLabel(QStringLiteral("—"));
    QFont big = positionReadout_->font();
    big.setPointSizeF(big.pointSizeF() * 1.6);
    big.setBold(true);
    positionReadout_->setFont(big);
    positionReadout_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    voltageReadout_ = new QLabel(QStringLiteral("—"));
    timeReadout_ = new QLabel(QStringLiteral("—"));
    for (QLabel* l : {voltageReadout_, timeReadout_})
        l->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    // Fixed sizes for their widest values: a label of fixed size that changes its text
    // repaints itself without re-laying out the panel (ten times a second).
    for (auto [l, widest] : {std::pair{positionReadout_, QStringLiteral("-88888.8 nm")},
                             std::pair{voltageReadout_, QStringLiteral("150.000 V")},
                             std::pair{timeReadout_, QStringLiteral("8888888.88 s")}}) {
        const QFontMetrics fm(l->font());
        l->setFixedSize(fm.horizontalAdvance(widest) + 8, fm.height() + 4);
    }
    readForm->addRow(tr("Displacement"), positionReadout_);
    readForm->addRow(tr("Output"), voltageReadout_);
    readForm->addRow(tr("Device time"), timeReadout_);
    layout->addWidget(readBox);
    layout->addStretch(1);
    connect(applyButton_, &QPushButton::clicked, this, &OutputPanel::applyVoltage);
    connect(voltageSpin_, &QDoubleSpinBox::editingFinished, this, &OutputPanel::applyVoltage);
    connect(zeroButton_, &QPushButton::clicked, this, [this] {
        voltageSpin_->setValue(0.0);
        applyVoltage();
    });
    connect(channelCombo_, &QComboBox::currentIndexChanged, this,
            [this] { session_.setChannel(channelCombo_->currentData().toInt()); });
    readoutTimer_.setSingleShot(true);
    readoutTimer_.setInterval(100);
    connect(&readoutTimer_, &QTimer::timeout, this, &OutputPanel::updateReadout);
    connect(&session_, &AppSession::samplesArrived, this, [this](int ch) {
        if (ch == session_.channel() && !readoutTimer_.isActive())
            readoutTimer_.start();
    });
    connect(&session_, &AppSession::channelChanged, this, [this](int ch) {
        const QSignalBlocker block(channelCombo_);
        channelCombo_->setCurrentIndex(ch - 1);
        showRequestedVoltage();
        updateReadout();
    });
    connect(&session_, &AppSession::stateChanged, this, &OutputPanel::showState);
    showState(session_.state());
}

void OutputPanel::applyVoltage() {
    if (!session_.connected())
        return;
    session_.setVoltage(voltageSpin_->value());
}

void OutputPanel::updateReadout() {
    const auto& buffer = session_.buffer(session_.channel());
    const std::uint64_t end = buffer.end();
    if (end == 0) {
        positionReadout_->setText(QStringLiteral("—"));
        voltageReadout_->setText(QStringLiteral("—"));
        timeReadout_->setText(QStringLiteral("—"));
        return;
    }
    std::vector<data::Sample> last;
    buffer.copySince(end - 1, last);
    if (last.empty())
        return;
    auto show = [](QLabel* l, const QString& t) {
        if (l->text() != t)
            l->setText(t);
    };
    show(positionReadout_, QStringLiteral("%1 nm").arg(last.back().positionNm, 0, 'f', 1));
    show(voltageReadout_, QStringLiteral("%1 V").arg(last.back().volts, 0, 'f', 3));
    show(timeReadout_, QStringLiteral("%1 s").arg(last.back().t, 0, 'f', 2));
}

void OutputPanel::showState(device::DeviceClient::State s) {
    const bool live = s == device::DeviceClient::State::Connected;
    for (QWidget* w :
         std::initializer_list<QWidget*>{applyButton_, zeroButton_, voltageSpin_, stopButton_})
        w->setEnabled(live);
    if (live)
        showRequestedVoltage();
}

void OutputPanel::showRequestedVoltage() {
    session_.requestedVoltage(session_.channel(), [this](std::optional<double> v, const QString&) {
        if (v)
            voltageSpin_->setValue(*v);
    });
}

}  // namespace piezo::ui
