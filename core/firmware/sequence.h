#pragma once
// Timing-critical waveforms the firmware plays itself, tick by tick, so that an
// experiment's timing does not depend on the link: a step, a staircase sweep (up, down
// or up-down) and sine/triangle waves. A Sequence is a pure function of the tick count
// since its start; the firmware applies its value to a channel's output or setpoint.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace piezo::firmware {

class Sequence {
public:
    enum class Kind { Step, Staircase, Sine, Triangle };
    enum class Direction { Up, Down, UpDown };

    /// u0 until `delayTicks`, then u1; lasts delayTicks + holdTicks.
    static Sequence step(double u0, double u1, std::uint64_t delayTicks, std::uint64_t holdTicks);
    /// Levels start, start+inc, ..., up to stop (inclusive when it lands on it), each held
    /// `dwellTicks`; Down plays them from stop to start; UpDown plays up then back down
    /// (the top level once). Returns nullopt and sets *error for a bad increment or range.
    static std::optional<Sequence> staircase(double start, double stop, double increment,
                                             std::uint64_t dwellTicks, Direction direction,
                                             std::string* error);
    /// offset + amplitude * shape(2 pi t / period), starting at the offset for a sine and
    /// at the minimum for a triangle, for `cycles` whole periods.
    static Sequence wave(Kind shape, double offset, double amplitude, std::uint64_t periodTicks,
                         std::uint64_t cycles);

    double valueAt(std::uint64_t ticksSinceStart) const;
    std::uint64_t durationTicks() const { return duration_; }
    std::uint64_t levels() const { return levels_; }  ///< staircase levels played
    /// The values where the waveform turns, in the order it plays them (a step: u0, u1; a
    /// wave: its first two extrema twice over). Between two of them it is monotonic, so a
    /// rate-independent model of the stack (a PI hysteresis model) takes its extremes there.
    std::vector<double> turningPoints() const;
    double minimum() const { return min_; }
    double maximum() const { return max_; }
    Kind kind() const { return kind_; }

private:
    Kind kind_ = Kind::Step;
    Direction direction_ = Direction::Up;
    double a_ = 0, b_ = 0,
           inc_ = 0;        // step: u0,u1; staircase: start, stop, inc; wave: offset, amplitude
    std::uint64_t t1_ = 0;  // step delay, dwell, or period
    std::uint64_t upLevels_ = 0, levels_ = 0;
    std::uint64_t duration_ = 0;
    double min_ = 0, max_ = 0;
};

}  // namespace piezo::firmware
