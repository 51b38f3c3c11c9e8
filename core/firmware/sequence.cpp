#include "firmware/sequence.h"

#include <algorithm>
#include <cmath>

namespace piezo::firmware {

Sequence Sequence::step(double u0, double u1, std::uint64_t delayTicks, std::uint64_t holdTicks) {
    Sequence s;
    s.kind_ = Kind::Step;
    s.a_ = u0;
    s.b_ = u1;
    s.t1_ = delayTicks;
    s.duration_ = delayTicks + holdTicks;
    s.min_ = std::min(u0, u1);
    s.max_ = std::max(u0, u1);
    return s;
}

std::optional<Sequence> Sequence::staircase(double start, double stop, double increment,
                                            std::uint64_t dwellTicks, Direction direction,
                                            std::string* error) {
    auto fail = [&](const char* why) -> std::optional<Sequence> {
        if (error)
            *error = why;
        return std::nullopt;
    };
    if (!(increment > 0) || !std::isfinite(increment))
        return fail("increment must be > 0");
    if (!(stop > start))
        return fail("stop must be above start");
    if (dwellTicks == 0)
        return fail("dwell must be at least one servo tick");
    const double steps = std::floor((stop - start) / increment + 1e-9);
    if (steps > 1e8)
        return fail("more than 1e8 levels");
    Sequence s;
    s.kind_ = Kind::Staircase;
    s.direction_ = direction;
    s.a_ = start;
    s.b_ = stop;
    s.inc_ = increment;
    s.t1_ = dwellTicks;
    s.upLevels_ = static_cast<std::uint64_t>(steps) + 1;
    s.levels_ = direction == Direction::UpDown ? 2 * s.upLevels_ - 1 : s.upLevels_;
    s.duration_ = s.levels_ * dwellTicks;
    s.min_ = start;
    s.max_ = start + increment * static_cast<double>(s.upLevels_ - 1);
    return s;
}

Sequence Sequence::wave(Kind shape, double offset, double amplitude, std::uint64_t periodTicks,
                        std::uint64_t cycles) {
    Sequence s;
    s.kind_ = shape;
    s.a_ = offset;
    s.b_ = amplitude;
    s.t1_ = std::max<std::uint64_t>(periodTicks, 2);
    s.duration_ = s.t1_ * cycles;
    s.min_ = offset - std::abs(amplitude);
    s.max_ = offset + std::abs(amplitude);
    return s;
}

std::vector<double> Sequence::turningPoints() const {
    switch (kind_) {
        case Kind::Step:
            return {a_, b_};
        case Kind::Staircase:
            if (direction_ == Direction::Down)
                return {max_, min_};
            if (direction_ == Direction::UpDown)
                return {min_, max_, min_};
            return {min_, max_};
        case Kind::Sine:  // from the offset to offset + amplitude first (of either sign)
            return {a_, a_ + b_, a_ - b_, a_ + b_, a_ - b_};
        case Kind::Triangle:  // from its minimum
            return {min_, max_, min_, max_};
    }
    return {a_};
}

double Sequence::valueAt(std::uint64_t t) const {
    t = std::min(t, duration_ ? duration_ - 1 : 0);
    switch (kind_) {
        case Kind::Step:
            return t < t1_ ? a_ : b_;
        case Kind::Staircase: {
            std::uint64_t level = t / t1_;
            std::uint64_t index = level;  // position on the way up
            if (direction_ == Direction::Down)
                index = upLevels_ - 1 - level;
            if (direction_ == Direction::UpDown && level >= upLevels_)
                index = 2 * (upLevels_ - 1) - level;
            return a_ + inc_ * static_cast<double>(index);
        }
        case Kind::Sine:
            return a_ + b_ * std::sin(2.0 * M_PI * static_cast<double>(t % t1_) /
                                      static_cast<double>(t1_));
        case Kind::Triangle: {
            const double phase = static_cast<double>(t % t1_) / static_cast<double>(t1_);  // 0..1
            const double tri = phase < 0.5 ? 4.0 * phase - 1.0 : 3.0 - 4.0 * phase;  // -1..1..-1
            return a_ + b_ * tri;
        }
    }
    return a_;
}

}  // namespace piezo::firmware
