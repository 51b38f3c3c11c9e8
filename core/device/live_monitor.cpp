#include "device/live_monitor.h"

namespace piezo::device {

LiveMonitor::LiveMonitor(DeviceClient& client, data::SampleBuffer& buffer, QObject* parent)
    : QObject(parent), client_(client), buffer_(buffer) {
    timer_.setInterval(20);
    connect(&timer_, &QTimer::timeout, this, &LiveMonitor::poll);
    connect(&client_, &DeviceClient::stateChanged, this, [this](DeviceClient::State s) {
        if (s == DeviceClient::State::Connected) timer_.start();
        else timer_.stop();
    });
    if (client_.state() == DeviceClient::State::Connected) timer_.start();
}

void LiveMonitor::setChannel(int channel) {
    if (channel == channel_) return;
    channel_ = channel;
    buffer_.clear();
}

void LiveMonitor::poll() {
    if (inFlight_) return;
    inFlight_ = true;
    const int ch = channel_;
    client_.query(QStringLiteral("SYST:TIME?;:MEAS%1:VOLT?;:MEAS%1:POS?").arg(ch), [this, ch](const Reply& r) {
        inFlight_ = false;
        if (!r.ok || ch != channel_) return;
        const QStringList parts = r.text.split(QLatin1Char(';'));
        if (parts.size() != 3) return;
        bool okT = false, okV = false, okP = false;
        data::Sample s;
        s.t = parts[0].toDouble(&okT);
        s.volts = parts[1].toDouble(&okV);
        s.positionNm = parts[2].toDouble(&okP);
        if (!(okT && okV && okP)) return;
        ++polls_;
        buffer_.append(s);
        Q_EMIT sampleAdded(s);
    });
}

}  // namespace piezo::device
