#include "main_window.h"

#include "firmware/dac.h"
#include "live_plot.h"

#include <QComboBox>
#include <QDateTime>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSplitter>
#include <QStatusBar>
#include <QToolBar>
#include <QVBoxLayout>

namespace piezo::ui {

QString channelName(int channel) {
    static const char* axes[] = {"X", "Y", "Z"};
    return QStringLiteral("M%1 %2").arg((channel - 1) / 3 + 1).arg(QLatin1String(axes[(channel - 1) % 3]));
}

MainWindow::MainWindow(const QString& initialAddress, QWidget* parent) : QMainWindow(parent) {
    buildUi();
    addressEdit_->setText(initialAddress);
    connect(&client_, &device::DeviceClient::stateChanged, this, &MainWindow::onStateChanged);
    connect(&client_, &device::DeviceClient::message, this, [this](const QString& m) {
        statusBar()->showMessage(m, 8000);
        logEvent(m);
    });
    onStateChanged(client_.state());
}

MainWindow::~MainWindow() = default;

void MainWindow::buildUi() {
    setWindowTitle(tr("PiezoDesk"));
    resize(1180, 720);

    auto* bar = addToolBar(tr("Connection"));
    bar->setMovable(false);
    bar->addWidget(new QLabel(tr(" Controller ")));
    addressEdit_ = new QLineEdit;
    addressEdit_->setToolTip(tr("sim[?profile=paper&speed=10&seed=1], tcp://HOST[:PORT] or serial:/dev/ttyUSB0[?baud=115200]"));
    addressEdit_->setMinimumWidth(240);
    bar->addWidget(addressEdit_);
    connectButton_ = new QPushButton(tr("Connect"));
    bar->addWidget(connectButton_);
    bar->addSeparator();
    linkLamp_ = new QLabel;
    linkLamp_->setFixedSize(14, 14);
    bar->addWidget(linkLamp_);
    linkText_ = new QLabel;
    linkText_->setContentsMargins(6, 0, 6, 0);
    bar->addWidget(linkText_);
    bar->addSeparator();
    controlText_ = new QLabel;
    controlText_->setContentsMargins(6, 0, 6, 0);
    bar->addWidget(controlText_);
    connect(addressEdit_, &QLineEdit::returnPressed, this, &MainWindow::connectToDevice);
    connect(connectButton_, &QPushButton::clicked, this, [this] {
        if (client_.state() == device::DeviceClient::State::Disconnected) connectToDevice();
        else client_.disconnectFromDevice();
    });

    // Output panel: the channel, its voltage, and what it reads.
    auto* panel = new QWidget;
    auto* panelLayout = new QVBoxLayout(panel);
    // The emergency stop sits where the eye and the hand already are, never in a
    // toolbar overflow menu.
    stopButton_ = new QPushButton(tr("STOP  (all to 0 V)"));
    stopButton_->setToolTip(tr("Emergency stop: every channel to open loop and 0 V at its slew limit (Esc)"));
    stopButton_->setShortcut(QKeySequence(Qt::Key_Escape));
    stopButton_->setMinimumHeight(40);
    stopButton_->setStyleSheet(QStringLiteral(
        "QPushButton { background:#c62828; color:white; font-weight:bold; font-size:14px; border-radius:4px; }"
        "QPushButton:disabled { background:#e0b4b4; }"));
    panelLayout->addWidget(stopButton_);
    connect(stopButton_, &QPushButton::clicked, this, [this] {
        device_.emergencyStop([this](const device::Reply& r) {
            logEvent(r.ok ? tr("EMERGENCY STOP: every output ramped to 0 V") : tr("emergency stop failed: %1").arg(r.error));
        });
        voltageSpin_->setValue(0.0);
    });
    auto* outputBox = new QGroupBox(tr("Output"));
    auto* form = new QFormLayout(outputBox);
    channelCombo_ = new QComboBox;
    for (int c = 1; c <= 12; ++c) channelCombo_->addItem(QStringLiteral("%1  (%2)").arg(c).arg(channelName(c)), c);
    form->addRow(tr("Channel"), channelCombo_);
    voltageSpin_ = new QDoubleSpinBox;
    voltageSpin_->setRange(firmware::kVoltMin, firmware::kVoltMax);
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
    panelLayout->addWidget(outputBox);

    auto* readBox = new QGroupBox(tr("Live"));
    auto* readForm = new QFormLayout(readBox);
    positionReadout_ = new QLabel(QStringLiteral("—"));
    QFont big = positionReadout_->font();
    big.setPointSizeF(big.pointSizeF() * 1.8);
    big.setBold(true);
    positionReadout_->setFont(big);
    positionReadout_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    positionReadout_->setMinimumWidth(positionReadout_->fontMetrics().horizontalAdvance(QStringLiteral("-00000.0 nm")));
    voltageReadout_ = new QLabel(QStringLiteral("—"));
    timeReadout_ = new QLabel(QStringLiteral("—"));
    for (QLabel* l : {voltageReadout_, timeReadout_}) l->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    readForm->addRow(tr("Displacement"), positionReadout_);
    readForm->addRow(tr("Output"), voltageReadout_);
    readForm->addRow(tr("Device time"), timeReadout_);
    panelLayout->addWidget(readBox);

    auto* logBox = new QGroupBox(tr("Events"));
    auto* logLayout = new QVBoxLayout(logBox);
    eventLog_ = new QPlainTextEdit;
    eventLog_->setReadOnly(true);
    eventLog_->setMaximumBlockCount(2000);
    logLayout->addWidget(eventLog_);
    panelLayout->addWidget(logBox, 1);
    panel->setMinimumWidth(300);
    panel->setMaximumWidth(380);

    plot_ = new LivePlot(buffer_);
    plot_->setTitle(tr("Channel 1 (%1)").arg(channelName(1)));

    auto* splitter = new QSplitter;
    splitter->addWidget(panel);
    splitter->addWidget(plot_);
    splitter->setStretchFactor(1, 1);
    setCentralWidget(splitter);

    connect(applyButton_, &QPushButton::clicked, this, &MainWindow::applyVoltage);
    connect(voltageSpin_, &QDoubleSpinBox::editingFinished, this, &MainWindow::applyVoltage);
    connect(zeroButton_, &QPushButton::clicked, this, [this] {
        voltageSpin_->setValue(0.0);
        applyVoltage();
    });
    connect(channelCombo_, &QComboBox::currentIndexChanged, this, [this] {
        buffer_.clear();
        plot_->resetHistory();
        startStream();
        plot_->setTitle(tr("Channel %1 (%2)").arg(channel()).arg(channelName(channel())));
        device_.requestedVoltage(channel(), [this](std::optional<double> v, const QString&) {
            if (v) voltageSpin_->setValue(*v);
        });
    });
    statusBar()->showMessage(tr("Ready"));
}

int MainWindow::channel() const { return channelCombo_->currentData().toInt(); }

void MainWindow::connectToDevice() {
    QString error;
    const auto address = link::DeviceAddress::parse(addressEdit_->text(), &error);
    if (!address) {
        statusBar()->showMessage(error, 10000);
        logEvent(error);
        return;
    }
    buffer_.clear();
    plot_->resetHistory();
    logEvent(tr("connecting to %1").arg(address->text));
    client_.connectTo(*address);
}

void MainWindow::applyVoltage() {
    if (client_.state() != device::DeviceClient::State::Connected) return;
    const double v = voltageSpin_->value();
    const int ch = channel();
    device_.setVoltage(ch, v, [this, ch, v](const device::Reply& r) {
        if (r.ok) logEvent(tr("channel %1 set to %2 V").arg(ch).arg(v, 0, 'f', 3));
    });
}

void MainWindow::onStateChanged(device::DeviceClient::State s) {
    QString color, text;
    switch (s) {
        case device::DeviceClient::State::Disconnected:
            color = QStringLiteral("#b0b0b0");
            text = tr("Disconnected");
            connectButton_->setText(tr("Connect"));
            break;
        case device::DeviceClient::State::Connecting:
            color = QStringLiteral("#e0a020");
            text = tr("Connecting…");
            connectButton_->setText(tr("Cancel"));
            break;
        case device::DeviceClient::State::Reconnecting:
            color = QStringLiteral("#d04040");
            text = tr("Link lost: reconnecting…");
            connectButton_->setText(tr("Cancel"));
            break;
        case device::DeviceClient::State::Connected:
            color = QStringLiteral("#2ca02c");
            // The model field of *IDN? in the bar; all four fields in the tooltip.
            text = tr("Connected: %1").arg(client_.identity().section(QLatin1Char(','), 1, 1));
            linkText_->setToolTip(client_.identity());
            connectButton_->setText(tr("Disconnect"));
            logEvent(text);
            break;
    }
    linkLamp_->setStyleSheet(QStringLiteral("background:%1; border-radius:7px;").arg(color));
    linkText_->setText(text);
    const bool live = s == device::DeviceClient::State::Connected;
    applyButton_->setEnabled(live);
    zeroButton_->setEnabled(live);
    voltageSpin_->setEnabled(live);
    stopButton_->setEnabled(live);
    if (!live) {
        if (stream_) stream_->stop();
        controlText_->clear();
    }
    if (live) {
        takeControl();
        startStream();
        device_.requestedVoltage(channel(), [this](std::optional<double> v, const QString&) {
            if (v) voltageSpin_->setValue(*v);
        });
    }
}

void MainWindow::takeControl() {
    // One connection at a time may move the stack; the operator's window asks for it and
    // says plainly when another host has it (then it can still watch and record).
    device_.setLock(true, [this](const device::Reply& r) {
        controlText_->setText(r.ok ? tr("Control: this window") : tr("Read-only: another host holds control"));
        controlText_->setStyleSheet(r.ok ? QString() : QStringLiteral("color:#b06000; font-weight:bold;"));
    });
}

void MainWindow::startStream() {
    stream_.reset();
    if (client_.state() != device::DeviceClient::State::Connected) return;
    const int ch = channel();
    // Decimate the servo rate down to about kLiveRecordRateHz records per device second.
    device_.servoRate([this, ch](std::optional<double> rate, const QString&) {
        if (!rate || ch != channel() || client_.state() != device::DeviceClient::State::Connected) return;
        const int decimation = std::max(1, static_cast<int>(*rate / kLiveRecordRateHz));
        stream_ = std::make_unique<device::RecorderStream>(client_, QList<int>{ch}, decimation);
        connect(stream_.get(), &device::RecorderStream::records, this, &MainWindow::onRecords);
        connect(stream_.get(), &device::RecorderStream::gap, this, [this](int c, quint64 lost) {
            logEvent(tr("channel %1: %2 records lost by the recorder (gap in the plot)").arg(c).arg(lost));
        });
        connect(stream_.get(), &device::RecorderStream::failed, this, [this](const QString& why) { logEvent(why); });
        stream_->start();
    });
}

void MainWindow::onRecords(int ch, const std::vector<device::Record>& batch) {
    if (ch != channel() || batch.empty()) return;
    for (const device::Record& r : batch) buffer_.append({r.t, r.volts, r.positionNm});
    plot_->requestRefresh();
    const device::Record& s = batch.back();
    positionReadout_->setText(QStringLiteral("%1 nm").arg(s.positionNm, 0, 'f', 1));
    voltageReadout_->setText(QStringLiteral("%1 V").arg(s.volts, 0, 'f', 3));
    timeReadout_->setText(QStringLiteral("%1 s").arg(s.t, 0, 'f', 2));
}

void MainWindow::logEvent(const QString& text) {
    eventLog_->appendPlainText(QStringLiteral("%1  %2").arg(QDateTime::currentDateTime().toString(QStringLiteral("HH:mm:ss")), text));
}

}  // namespace piezo::ui
