#pragma once
// Runs a Firmware's servo tick on its own thread at the servo rate, with sleeps to
// absolute deadlines (no drift), `speed` times faster than real time, or free-running.
// Measures the wake-up jitter against those deadlines.
#include "firmware/firmware.h"

#include <atomic>
#include <cstdint>
#include <mutex>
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

    void start();
    void stop();
    bool running() const { return running_; }
    double speed() const { return speed_; }
    JitterStats jitter() const;

private:
    void run();

    Firmware& firmware_;
    double speed_;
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
