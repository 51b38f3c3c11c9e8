#include "control/hysteresis_compensation.h"

#include <algorithm>
#include <cmath>

namespace piezo::control {

SweepRecord steadyStateSweep(LoopPlant& plant, double uMin, double uMax, int pointsPerBranch,
                             double dwell, double ts) {
    const int n = std::max(pointsPerBranch, 2);
    const int hold = std::max(1, static_cast<int>(std::round(dwell / ts)));
    const int window = std::max(1, hold / 10);
    SweepRecord rec;
    rec.u.resize(2 * n - 1);
    rec.y.resize(2 * n - 1);
    plant.reset(uMin);
    for (int i = 0; i < 2 * n - 1; ++i) {
        const int level = i < n ? i : 2 * (n - 1) - i;
        const double u = uMin + (uMax - uMin) * level / (n - 1);
        double sum = 0;
        for (int k = 0; k < hold; ++k) {
            plant.step(u);
            if (k >= hold - window)
                sum += plant.output();
        }
        rec.u(i) = u;
        rec.y(i) = sum / window;
    }
    return rec;
}

const char* compensationSchemeName(CompensationScheme s) {
    switch (s) {
        case CompensationScheme::LinearInverse:
            return "open loop, linear inverse";
        case CompensationScheme::HysteresisInverse:
            return "open loop, PI inverse";
        case CompensationScheme::Pid:
            return "PID";
        case CompensationScheme::PidWithHysteresisInverse:
            return "PID + PI inverse";
    }
    return "?";
}

CompensationRun runCompensation(LoopPlant& plant, const Compensator& c, CompensationScheme scheme,
                                const Reference& triangle, int periods, double ts,
                                double outputRange) {
    CompensationRun run;
    run.scheme = scheme;
    const bool closed =
        scheme == CompensationScheme::Pid || scheme == CompensationScheme::PidWithHysteresisInverse;
    const bool usesInverse = scheme == CompensationScheme::HysteresisInverse ||
                             scheme == CompensationScheme::PidWithHysteresisInverse;

    // The plant starts at rest under the input that the scheme's own inverse gives for the
    // reference's start, so the PID's integrator starts at zero share (see
    // simulateClosedLoop) and an open-loop scheme is the inverse alone.
    const double r0 = triangle.value(triangle.start);
    PrandtlIshlinskiiInverse inverse = c.hysteresis.inverse();
    inverse.reset(r0);
    const double u0 = usesInverse ? inverse.update(r0) : c.linear.clampedInputFor(r0);

    Feedforward ff;
    if (usesInverse)
        ff = [&inverse](double, double r) { return inverse.update(r); };
    else if (scheme == CompensationScheme::LinearInverse)
        ff = [&c](double, double r) { return c.linear.clampedInputFor(r); };

    LoopOptions o;
    o.ts = ts;
    o.duration = triangle.start + periods * triangle.period;
    o.reference = triangle;
    o.limits = c.limits;
    o.initialInput = u0;
    run.response = simulateClosedLoop(plant, closed ? c.gains : PidGains{}, o, ff);
    run.error = trackingError(run.response, o.duration - triangle.period, o.duration, outputRange);
    return run;
}

}  // namespace piezo::control
