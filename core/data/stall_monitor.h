#pragma once
// How long the event loop of the calling thread was kept from running: a timer asks to
// fire every `intervalMs`, and the longest gap between two firings beyond that interval
// is the worst stall. The figure the identification page and the self-test print for
// "the event loop never stalls more than 50 ms while identifying".
#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <algorithm>

namespace piezo::data {

class StallMonitor : public QObject {
public:
    explicit StallMonitor(int intervalMs = 5, QObject* parent = nullptr)
        : QObject(parent), interval_(intervalMs) {
        timer_.setTimerType(Qt::PreciseTimer);
        timer_.setInterval(intervalMs);
        QObject::connect(&timer_, &QTimer::timeout, this, [this] {
            const double now = clock_.nsecsElapsed() * 1e-6;
            maxMs_ = std::max(maxMs_, now - last_ - interval_);
            last_ = now;
            ++ticks_;
        });
    }
    void start() {
        maxMs_ = 0;
        ticks_ = 0;
        clock_.start();
        last_ = 0;
        timer_.start();
    }
    void stop() { timer_.stop(); }
    /// The longest time beyond the interval between two timer events, ms.
    double maxStallMs() const { return maxMs_; }
    int ticks() const { return ticks_; }

private:
    QTimer timer_;
    QElapsedTimer clock_;
    int interval_;
    double last_ = 0, maxMs_ = 0;
    int ticks_ = 0;
};

}  // namespace piezo::data
