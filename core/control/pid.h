#pragma once
// The one discrete PID of PiezoDesk: the virtual PC/104's servo loop, every closed-loop
// simulation and every tuning method call this class, never a copy of it.
//
// Continuous form (the paper's gains are in it, time in seconds, u and y in the units
// of the plant's model, e.g. DAC codes and sensor counts; see docs/control.md):
//   u = kp (b r - y) + ki integral(r - y) dt + kd s/(1 + s/n) (c r - y) + feedforward
// Discretization, chosen so that update() is exact or first-order accurate as ts -> 0
// for any n * ts (no forward-Euler filter that turns unstable when n * ts > 2):
//   - integral: forward Euler, so u[k] depends on e[0..k-1] plus the proportional term;
//   - derivative: the filter's exact response to an input linear between samples
//     (pole exp(-n ts)); as n -> infinity it becomes the backward difference.
#include <string>

namespace piezo::control {

struct PidGains {
    double kp = 0, ki = 0, kd = 0;
    double n = 100;       // derivative filter, rad/s, D(s) = kd s / (1 + s/n)
    double b = 1, c = 0;  // setpoint weights of P and D (c = 0: derivative on measurement)
    double tt = 0;        // back-calculation tracking time, s; 0 = sqrt(Ti Td), or Ti for a PI
};

// The same gains (kp, ki, kd, n, b, c; not tt, which the device does not keep) to the
// digits the device prints: SERV:PID? answers 6 decimals, so a gain sent with all its
// digits reads back within half of the last, and that is the same gain. What a read-back
// is compared with, and what the tuning page calls an edit.
bool samePidGains(const PidGains& a, const PidGains& b);

struct PidLimits {
    double uMin = 0, uMax = 150;
    double slewPerSecond = 0;  // 0 = none
};

enum class AntiWindup { None, Clamping, BackCalculation };

// Empty when the gains are usable; otherwise one line saying which value is wrong.
// Gains must be finite and >= 0 (a direct-acting plant such as a piezo stack), n > 0.
std::string validatePidGains(const PidGains& g);
// Same for limits: finite or infinite, uMin < uMax, slew >= 0.
std::string validatePidLimits(const PidLimits& l);

// Discrete parallel PID, allocation-free, real-time safe.
class Pid {
public:
    Pid(const PidGains& g, const PidLimits& l, double ts,
        AntiWindup aw = AntiWindup::BackCalculation);

    // Returns the limited output. A non-finite argument holds the last output and
    // leaves the state untouched, so a bad sensor sample never reaches the amplifier.
    double update(double setpoint, double measurement, double feedforward = 0.0);

    void setGains(const PidGains& g);  // bumpless: output does not jump
    void setLimits(const PidLimits& l);
    // Bumpless open->closed transfer: the next update() returns currentOutput (within the
    // limits) and the loop takes over from there.
    void reset(double currentOutput, double measurement);
    // Start as if the loop had rested at (setpoint, measurement) with this output: the
    // next update() reacts to any change from there, a setpoint step's kicks included.
    // Simulations call it so that a step at t = 0 is seen as a step.
    void initialize(double setpoint, double measurement, double output);

    const PidGains& gains() const { return gains_; }
    const PidLimits& limits() const { return limits_; }
    AntiWindup antiWindup() const { return antiWindup_; }
    double ts() const { return ts_; }
    bool saturated() const { return saturated_; }
    double output() const { return u_; }
    double integral() const { return integral_; }

private:
    void updateCoefficients();
    double clampOutput(double v) const;

    PidGains gains_;
    PidLimits limits_;
    double ts_;
    AntiWindup antiWindup_;

    double filterPole_ = 0;    // exp(-n ts)
    double trackingGain_ = 0;  // ts / tt, capped at 1 so back-calculation cannot overshoot

    double integral_ = 0;    // ki-scaled, so a change of ki alone does not move the output
    double derivative_ = 0;  // filtered d/dt (c r - y), without kd
    double lastDerivativeInput_ = 0;
    double lastSetpoint_ = 0, lastMeasurement_ = 0;
    double u_ = 0;
    bool haveHistory_ = false;
    bool pendingTransfer_ = false;
    bool saturated_ = false;
};

}  // namespace piezo::control
