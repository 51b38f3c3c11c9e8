#include "control/hysteresis_compensation.h"

#include "math/enum_names.h"

#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <stdexcept>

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

constexpr math::EnumName<CompensationScheme> kCompensationSchemeNames[] = {
    {CompensationScheme::LinearInverse, "open loop, linear inverse"},
    {CompensationScheme::HysteresisInverse, "open loop, PI inverse"},
    {CompensationScheme::Pid, "PID"},
    {CompensationScheme::PidWithHysteresisInverse, "PID + PI inverse"},
};

const char* compensationSchemeName(CompensationScheme s) {
    return math::nameOf(kCompensationSchemeNames, s);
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
    // simulateClosedLoop) and an open-loop scheme is the inverse alone. The PI inverse is
    // the device's HysteresisFeedforward: open loop its inputFor(r), as SOUR:POS runs it;
    // under the PID simulateClosedLoop's hysteresis form, as HYST:STAT 1 runs it.
    const double r0 = triangle.value(triangle.start);
    PrandtlIshlinskiiInverse atRest = c.hysteresis.inverse();
    atRest.reset(r0);
    const double u0 = usesInverse ? atRest.update(r0) : c.linear.clampedInputFor(r0);
    HysteresisFeedforward openLoop(c.hysteresis, u0);

    Feedforward ff;
    if (scheme == CompensationScheme::HysteresisInverse)
        ff = [&openLoop](double, double r) { return openLoop.inputFor(r); };
    else if (scheme == CompensationScheme::LinearInverse)
        ff = [&c](double, double r) { return c.linear.clampedInputFor(r); };

    LoopOptions o;
    o.ts = ts;
    o.duration = triangle.start + periods * triangle.period;
    o.reference = triangle;
    o.limits = c.limits;
    o.initialInput = u0;
    if (scheme == CompensationScheme::PidWithHysteresisInverse)
        o.hysteresis = c.hysteresis;
    run.response = simulateClosedLoop(plant, closed ? c.gains : PidGains{}, o, ff);
    run.error = trackingError(run.response, o.duration - triangle.period, o.duration, outputRange);
    return run;
}

SweepRecord triangleSweep(LoopPlant& plant, double uMin, double uMax, double period, int cycles,
                          int samplesPerBranch, double ts) {
    // Steps per branch rounded to a multiple of the recording stride, so that both
    // turning points are recorded: a play's state depends on the extremes it has seen.
    const long half = std::max(1L, std::lround(0.5 * period / ts));
    const long stride = std::max(1L, half / std::max(samplesPerBranch, 1));
    const long steps = stride * std::max(1L, (half + stride / 2) / stride);
    const long total = 2L * std::max(cycles, 1) * steps;
    SweepRecord rec;
    rec.u.resize(total / stride + 1);
    rec.y.resize(total / stride + 1);
    plant.reset(uMin);
    rec.u(0) = uMin;
    rec.y(0) = plant.output();
    Eigen::Index r = 1;
    for (long k = 1; k <= total; ++k) {
        const long pos = k % (2 * steps);
        const long level = pos <= steps ? pos : 2 * steps - pos;
        const double u = uMin + (uMax - uMin) * static_cast<double>(level) / steps;
        const double y = plant.step(u);
        if (k % stride == 0) {
            rec.u(r) = u;
            rec.y(r) = y;
            ++r;
        }
    }
    return rec;
}

CompensationStudy runCompensationStudy(LoopPlant& plant, const CompensationStudyOptions& o) {
    CompensationStudy st;
    st.sweep =
        triangleSweep(plant, o.uMin, o.uMax, o.period, o.sweepCycles, o.samplesPerBranch, o.ts);
    const int cycles = std::max(o.sweepCycles, 1);
    const int fitted = std::clamp(o.fitCycles, 1, cycles);
    const Eigen::Index perCycle = (st.sweep.u.size() - 1) / cycles;
    const Eigen::Index first = fitted < cycles ? 1 + (cycles - fitted) * perCycle : 0;
    const Eigen::Index n = st.sweep.u.size() - first;
    Eigen::MatrixXd a(n, 2);
    a.col(0) = st.sweep.u.tail(n);
    a.col(1).setOnes();
    const Eigen::Vector2d line = a.colPivHouseholderQr().solve(st.sweep.y.tail(n));
    st.slope = line(0);
    st.intercept = line(1);
    st.fit = fitPrandtlIshlinskii(st.sweep.u, st.sweep.y, o.operators, first);
    if (!st.fit.error.empty()) {
        st.error = "PI fit: " + st.fit.error;
        return st;
    }

    // Step test, recorded with u held over each record interval as ident expects.
    const double span = o.uMax - o.uMin;
    const double u0 = o.uMin + o.stepFrom * span, u1 = o.uMin + o.stepTo * span;
    const long steps = std::max(1L, std::lround(o.stepDuration / o.ts));
    const long stride = std::max(1L, steps / std::max(o.stepSamples, 1));
    const long records = std::max(2L, steps / stride);
    ident::IdentData data;
    data.ts = static_cast<double>(stride) * o.ts;
    data.u.resize(records);
    data.y.resize(records);
    plant.reset(u0);
    for (long r = 0; r < records; ++r) {
        const double u = r < records / 10 ? u0 : u1;
        data.u(r) = u;
        data.y(r) = plant.output();
        for (long k = 0; k < stride; ++k)
            plant.step(u);
    }
    try {
        st.model = ident::estimate(data, o.structure);
    } catch (const std::exception& e) {
        st.error = std::string("step-test identification: ") + e.what();
        return st;
    }
    TuningOptions to = o.tuning;
    to.ts = o.ts;
    st.tuning = tunePid(st.model.model, o.method, to);
    if (!st.tuning.ok) {
        st.error = "tuning: " + st.tuning.error;
        return st;
    }

    Compensator c;
    c.linear = OpenLoopInverse::fromLine(st.slope, st.intercept, o.uMin, o.uMax);
    c.hysteresis = st.fit.model;
    c.gains = st.tuning.gains;
    c.limits = {o.uMin, o.uMax, 0.0};
    const double lo = st.sweep.y.tail(n).minCoeff();
    st.outputRange = st.sweep.y.tail(n).maxCoeff() - lo;
    Reference tri;
    tri.shape = ReferenceShape::Triangle;
    tri.offset = lo + 0.1 * st.outputRange;
    tri.amplitude = 0.8 * st.outputRange;
    tri.period = o.period;
    const auto perPeriod = static_cast<Eigen::Index>(std::lround(o.period / o.ts));
    for (std::size_t i = 0; i < st.errors.size(); ++i) {
        const CompensationRun run = runCompensation(plant, c, static_cast<CompensationScheme>(i),
                                                    tri, o.periods, o.ts, st.outputRange);
        st.errors[i] = run.error;
        const Eigen::VectorXd& y = run.response.y;
        if (o.periods >= 2 && y.size() > 2 * perPeriod) {
            const double d =
                y.tail(perPeriod).mean() - y.segment(y.size() - 2 * perPeriod, perPeriod).mean();
            st.driftPercent[i] = 100.0 * std::abs(d) / st.outputRange;
        }
    }
    return st;
}

}  // namespace piezo::control
