#pragma once
// PiezoDesk's main window: the connection bar, the output panel of the selected
// channel, and the live plot. Device errors and link changes go to the status bar and
// the event log: nothing here ever opens a modal dialog.
#include "data/sample_buffer.h"
#include "device/device_client.h"
#include "device/controller.h"
#include "device/recorder_stream.h"

#include <QMainWindow>

#include <memory>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;

namespace piezo::ui {

class LivePlot;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(const QString& initialAddress, QWidget* parent = nullptr);
    ~MainWindow() override;

    device::DeviceClient& client() { return client_; }
    LivePlot* plot() const { return plot_; }
    QDoubleSpinBox* voltageSpin() const { return voltageSpin_; }
    QPushButton* applyButton() const { return applyButton_; }
    QPushButton* emergencyStopButton() const { return stopButton_; }
    /// Records per second of device time the live view asks the recorder for.
    static constexpr double kLiveRecordRateHz = 100.0;
    QLineEdit* addressEdit() const { return addressEdit_; }

    /// Connects to the address in the connection bar.
    void connectToDevice();
    /// Sends the spin box's voltage to the selected channel.
    void applyVoltage();

private:
    void buildUi();
    void onStateChanged(device::DeviceClient::State s);
    void onRecords(int channel, const std::vector<device::Record>& batch);
    void startStream();
    void takeControl();
    void logEvent(const QString& text);
    int channel() const;

    data::SampleBuffer buffer_;
    device::DeviceClient client_;
    device::Controller device_{client_};
    std::unique_ptr<device::RecorderStream> stream_;

    QLineEdit* addressEdit_ = nullptr;
    QPushButton* connectButton_ = nullptr;
    QLabel* linkLamp_ = nullptr;
    QLabel* linkText_ = nullptr;
    QComboBox* channelCombo_ = nullptr;
    QDoubleSpinBox* voltageSpin_ = nullptr;
    QPushButton* applyButton_ = nullptr;
    QPushButton* zeroButton_ = nullptr;
    QPushButton* stopButton_ = nullptr;
    QLabel* controlText_ = nullptr;
    QLabel* positionReadout_ = nullptr;
    QLabel* voltageReadout_ = nullptr;
    QLabel* timeReadout_ = nullptr;
    QPlainTextEdit* eventLog_ = nullptr;
    LivePlot* plot_ = nullptr;
};

/// "M1 X" ... "M4 Z": the paper's four manipulators times three axes.
QString channelName(int channel);

}  // namespace piezo::ui
