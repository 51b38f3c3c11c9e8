#pragma once
// Runs a Firmware's servo tick on its own thread at the servo rate, with sleeps to
// absolute deadlines (no drift), `speed` times faster than real time, or free-running.
// Measures the wake-up jitter against those deadlines.
#include "firmware/firmware.h"

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace piezo::firmware {

class ServoLoop {
public:
    /// speed: device seconds per wall second; 0 = free-running (as fast as possible).
    ServoLoop(Firmware& firmware, double speed);
    ~ServoLoop();
    ServoLoop(const ServoLoop&) = delete;
    ServoLoop& operator=(const ServoLoop&) = delete;

    /// Before start(): ask for real-time scheduling (SCHED_FIFO at `priority` for the
    /// servo thread, and mlockall of the process so no page fault stalls a tick).
    /// Either may be refused by the system; realtimeStatus() says what was obtained.
    /// Ignored (and said so) when free-running: a SCHED_FIFO thread that never sleeps
    /// would starve the machine.
    void setRealtime(bool on, int priority = 80);
    /// After start(): one sentence, e.g. "real-time: SCHED_FIFO priority 80, memory
    /// locked" or which part was refused and why. Empty when real-time was not asked for.
    std::string realtimeStatus() const { return realtimeStatus_; }
    /// True when start() obtained SCHED_FIFO for the servo thread.
    bool realtimeGranted() const { return fifoGranted_; }

    void start();
    void stop();
    bool running() const { return running_; }
    double speed() const { return speed_; }
    JitterStats jitter() const;

private:
    void run();

    Firmware& firmware_;
    double speed_;
    bool realtime_ = false;
    int priority_ = 80;
    bool fifoGranted_ = false;
    std::string realtimeStatus_;
    std::atomic<bool> running_{false};
    std::thread thread_;
    mutable std::mutex statsMutex_;
    std::vector<float> lateUs_;  // ring of recent wake-up lateness
    std::size_t lateNext_ = 0;
    double lateSum_ = 0;
    double lateMax_ = 0;
    std::uint64_t wakeups_ = 0;
};

}  // namespace piezo::firmware
