#pragma once
// The output dock: the emergency stop (every channel to open loop and 0 V), the current
// channel, its output voltage with Apply and 0 V, and the live readout of the channel's
// displacement, output and device time. Everything goes through AppSession; the window
// only docks it.
#include "device/device_client.h"

#include <QTimer>
#include <QWidget>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace piezo::session {
class AppSession;
}

namespace piezo::ui {

class OutputPanel : public QWidget {
    Q_OBJECT
public:
    explicit OutputPanel(session::AppSession& session, QWidget* parent = nullptr);

    QDoubleSpinBox* voltageSpin() const { return voltageSpin_; }
    QPushButton* applyButton() const { return applyButton_; }
    QPushButton* stopButton() const { return stopButton_; }

private:
    void applyVoltage();
    void updateReadout();
    /// Enabled only while connected; the channel's output read then.
    void showState(device::DeviceClient::State state);
    /// The channel's requested output (SOUR:VOLT?) into the field.
    void showRequestedVoltage();

    session::AppSession& session_;
    QComboBox* channelCombo_ = nullptr;
    QDoubleSpinBox* voltageSpin_ = nullptr;
    QPushButton* applyButton_ = nullptr;
    QPushButton* zeroButton_ = nullptr;
    QPushButton* stopButton_ = nullptr;
    QLabel* positionReadout_ = nullptr;
    QLabel* voltageReadout_ = nullptr;
    QLabel* timeReadout_ = nullptr;
    // The read-out follows the samples at most ten times a second (each change re-lays
    // out its panel).
    QTimer readoutTimer_;
};

}  // namespace piezo::ui
