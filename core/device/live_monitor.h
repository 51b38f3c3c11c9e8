#pragma once
// Polls one channel's device time, output voltage and position at a fixed rate and
// appends them to a SampleBuffer. At most one poll is in flight, so a slow link lowers
// the sample rate instead of queueing commands without bound.
#include "data/sample_buffer.h"
#include "device/device_client.h"

#include <QObject>
#include <QTimer>

namespace piezo::device {

class LiveMonitor : public QObject {
    Q_OBJECT
public:
    LiveMonitor(DeviceClient& client, data::SampleBuffer& buffer, QObject* parent = nullptr);

    void setChannel(int channel);  ///< 1-based
    int channel() const { return channel_; }
    void setIntervalMs(int ms) { timer_.setInterval(ms); }
    quint64 polls() const { return polls_; }

Q_SIGNALS:
    void sampleAdded(const piezo::data::Sample& sample);

private:
    void poll();
    DeviceClient& client_;
    data::SampleBuffer& buffer_;
    QTimer timer_;
    int channel_ = 1;
    bool inFlight_ = false;
    quint64 polls_ = 0;
};

}  // namespace piezo::device
