#include "control/reference_shaper.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace piezo::control {

namespace {

bool finiteCoefficients(const std::vector<double>& c) {
    for (double v : c)
        if (!std::isfinite(v))
            return false;
    return true;
}

int degree(const std::vector<double>& c) {
    for (std::size_t i = 0; i < c.size(); ++i)
        if (c[i] != 0.0)
            return static_cast<int>(c.size() - 1 - i);
    return -1;  // the zero polynomial
}

std::string checkPart(const ident::TransferFunction& g, const char* name) {
    const std::string n(name);
    if (g.den.empty() || g.num.empty())
        return n + " filter needs a numerator and a denominator";
    if (!finiteCoefficients(g.num) || !finiteCoefficients(g.den))
        return n + " filter has a coefficient that is not a finite number";
    if (degree(g.den) < 0 || g.den[0] == 0.0)
        return n + " filter's denominator has a zero leading coefficient";
    if (degree(g.num) > degree(g.den))
        return n + " filter is improper (more zeros than poles)";
    if (degree(g.den) > 12)
        return n + " filter has more than 12 poles";
    if (!std::isfinite(g.delay) || g.delay < 0 || g.delay > 1e4)
        return n + " filter's delay must be 0..1e4 s";
    if (degree(g.den) > 0 && !g.isStable())
        return n + " filter is not stable (a pole with Re >= 0)";
    if (!std::isfinite(g.dcGain()))
        return n + " filter has no finite DC gain";
    return {};
}

}  // namespace

std::string validateReferenceFilter(const ReferenceFilter& f) {
    if (f.empty())
        return {};
    if (f.impulses.size() > kMaxShaperImpulses)
        return "the shaper has more than " + std::to_string(kMaxShaperImpulses) + " impulses";
    double sum = 0, scale = 0;
    for (const ShaperImpulse& i : f.impulses) {
        if (!std::isfinite(i.time) || i.time < 0 || i.time > kMaxShaperTimeS)
            return "a shaper impulse time must be 0.." + ident::formatNumber(kMaxShaperTimeS) +
                   " s";
        if (!std::isfinite(i.amplitude))
            return "a shaper impulse amplitude is not a finite number";
        sum += i.amplitude;
        scale += std::abs(i.amplitude);
    }
    if (!f.impulses.empty() && std::abs(sum - 1.0) > 1e-9 * std::max(1.0, scale))
        return "the shaper's amplitudes must sum to 1 (they sum to " +
               ident::formatNumber(sum, 10) + ")";
    if (std::string why = checkPart(f.setpoint, "the setpoint"); !why.empty())
        return why;
    if (std::string why = checkPart(f.feedforward, "the feedforward"); !why.empty())
        return why;
    if (std::abs(f.setpoint.dcGain() - 1.0) > 1e-6)
        return "the setpoint filter's DC gain must be 1 (it is " +
               ident::formatNumber(f.setpoint.dcGain(), 8) +
               "), or the loop would settle elsewhere";
    if (f.feedforward.delay != 0.0)
        return "the feedforward filter takes no delay (put it in both filters' dynamics)";
    return {};
}

std::string referenceFilterText(const ident::TransferFunction& g) {
    std::string t;
    for (std::size_t i = 0; i < g.num.size(); ++i)
        t += (i ? "," : "") + ident::formatNumber(g.num[i], 17);
    t += "/";
    for (std::size_t i = 0; i < g.den.size(); ++i)
        t += (i ? "," : "") + ident::formatNumber(g.den[i], 17);
    if (g.delay != 0.0)
        t += ":" + ident::formatNumber(g.delay, 17);
    return t;
}

std::optional<ident::TransferFunction> parseReferenceFilterPart(const std::string& text,
                                                                std::string* error) {
    std::string dummy;
    std::string& err = error ? *error : dummy;
    const auto slash = text.find('/');
    if (slash != std::string::npos && text.find_first_of(",:", slash) == std::string::npos &&
        text.find(',') == std::string::npos) {
        // A constant a/b.
        double a = 0, b = 0;
        if (!ident::parseNumber(text.substr(0, slash), &a) ||
            !ident::parseNumber(text.substr(slash + 1), &b) || b == 0.0) {
            err = "'" + text + "' is not a constant A/B with B != 0";
            return std::nullopt;
        }
        ident::TransferFunction g;
        g.num = {a / b};
        g.den = {1.0};
        return g;
    }
    return ident::parseTransferFunction(text, &err);
}

std::string shaperImpulsesText(const std::vector<ShaperImpulse>& impulses) {
    std::string t;
    for (std::size_t i = 0; i < impulses.size(); ++i)
        t += (i ? "," : "") + ident::formatNumber(impulses[i].time, 17) + ":" +
             ident::formatNumber(impulses[i].amplitude, 17);
    return t;
}

std::optional<std::vector<ShaperImpulse>> parseShaperImpulses(const std::string& text,
                                                              std::string* error) {
    std::vector<ShaperImpulse> out;
    if (text.find_first_not_of(" \t") == std::string::npos)
        return out;
    std::size_t from = 0;
    while (from <= text.size()) {
        const std::size_t comma = std::min(text.find(',', from), text.size());
        const std::string pair = text.substr(from, comma - from);
        const std::size_t colon = pair.find(':');
        ShaperImpulse i;
        if (colon == std::string::npos || !ident::parseNumber(pair.substr(0, colon), &i.time) ||
            !ident::parseNumber(pair.substr(colon + 1), &i.amplitude)) {
            const auto a = pair.find_first_not_of(" \t");
            if (error)
                *error = "'" + (a == std::string::npos ? std::string() : pair.substr(a)) +
                         "' is not T:A (a time in s and an amplitude)";
            return std::nullopt;
        }
        out.push_back(i);
        from = comma + 1;
    }
    return out;
}

double lastImpulseTime(const ReferenceFilter& f) {
    double t = 0;
    for (const ShaperImpulse& i : f.impulses)
        t = std::max(t, i.time);
    return t;
}

ReferenceShaper::Part ReferenceShaper::makePart(const ident::TransferFunction& g, double ts) {
    Part p;
    std::vector<double> den = g.den, num = g.num;
    while (!den.empty() && den.front() == 0.0)
        den.erase(den.begin());
    while (!num.empty() && num.front() == 0.0)
        num.erase(num.begin());
    if (num.empty())
        return p;  // Fu = 0
    const std::size_t n = den.size() - 1;
    if (num.size() == den.size()) {
        // Biproper: the direct term, and the strictly proper rest num - d den.
        p.direct = num[0] / den[0];
        std::vector<double> rest(n);
        for (std::size_t i = 0; i < n; ++i)
            rest[i] = num[i + 1] - p.direct * den[i + 1];
        num = rest;
        while (!num.empty() && num.front() == 0.0)
            num.erase(num.begin());
    }
    if (n == 0 || num.empty()) {
        if (g.delay > 0)
            throw std::invalid_argument("a delay needs dynamics in the setpoint filter");
        return p;
    }
    ident::TransferFunction rest;
    rest.num = num;
    rest.den = den;
    rest.delay = g.delay;
    if (p.direct != 0.0 && g.delay > 0)
        throw std::invalid_argument("a biproper filter with a delay is not supported");
    p.dynamic.emplace(rest, ts);
    return p;
}

double ReferenceShaper::Part::step(double x) {
    if (!dynamic)
        return direct * x;
    const double y = dynamic->output() + direct * x;
    dynamic->step(x);
    return y;
}

void ReferenceShaper::Part::reset() {
    if (dynamic)
        dynamic->reset(0.0);
}

ReferenceShaper::ReferenceShaper(const ReferenceFilter& f, double ts) : filter_(f) {
    if (const std::string why = validateReferenceFilter(f); !why.empty())
        throw std::invalid_argument(why);
    if (!(ts > 0) || !std::isfinite(ts))
        throw std::invalid_argument("the sample time must be > 0 s");
    if (f.empty())
        return;
    setpoint_ = makePart(f.setpoint, ts);
    feedforward_ = makePart(f.feedforward, ts);
    const double dc = f.feedforward.dcGain();
    feedforwardDcGain_ = std::isfinite(dc) ? dc : 0.0;
    std::size_t longest = 0;
    for (const ShaperImpulse& i : f.impulses) {
        const double lag = std::round(i.time / ts);
        if (lag > 2e6)
            throw std::invalid_argument("the shaper would keep more than 2e6 samples");
        lags_.push_back(static_cast<std::size_t>(lag));
        longest = std::max(longest, lags_.back());
    }
    if (!f.impulses.empty())
        history_.assign(longest + 1, 0.0);
    active_ = true;
}

double ReferenceShaper::shaped(double x) {
    if (history_.empty())
        return x;
    head_ = head_ + 1 == history_.size() ? 0 : head_ + 1;
    history_[head_] = x;
    double s = 0;
    const std::size_t n = history_.size();
    for (std::size_t j = 0; j < lags_.size(); ++j)
        s += filter_.impulses[j].amplitude * history_[(head_ + n - lags_[j]) % n];
    return s;
}

void ReferenceShaper::reset(double r) {
    r0_ = std::isfinite(r) ? r : 0.0;
    setpoint_.reset();
    feedforward_.reset();
    std::fill(history_.begin(), history_.end(), 0.0);
    last_ = {r0_, 0.0};
}

ReferenceShaper::Output ReferenceShaper::update(double r) {
    if (!active_)
        return {r, 0.0};
    if (!std::isfinite(r))
        return last_;
    const double x = shaped(r - r0_);
    last_.setpoint = r0_ + setpoint_.step(x);
    last_.feedforward = feedforward_.step(x);
    return last_;
}

void switchReferencePath(Pid& pid, ReferenceShaper& shaper, ReferenceShaper next, double r,
                         double y) {
    shaper = std::move(next);
    shaper.reset(r);
    pid.reset(pid.output(), y);
}

namespace {

bool near(double a, double b) {
    return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)) + 1e-12;
}

bool sameCoefficients(const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() != b.size())
        return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (!near(a[i], b[i]))
            return false;
    return true;
}

}  // namespace

bool sameReferenceFilter(const ReferenceFilter& a, const ReferenceFilter& b) {
    if (a.empty() || b.empty())
        return a.empty() == b.empty();
    auto samePart = [](const ident::TransferFunction& x, const ident::TransferFunction& y) {
        return sameCoefficients(x.num, y.num) && sameCoefficients(x.den, y.den) &&
               near(x.delay, y.delay);
    };
    if (!samePart(a.setpoint, b.setpoint) || !samePart(a.feedforward, b.feedforward) ||
        a.impulses.size() != b.impulses.size())
        return false;
    for (std::size_t i = 0; i < a.impulses.size(); ++i)
        if (!near(a.impulses[i].time, b.impulses[i].time) ||
            !near(a.impulses[i].amplitude, b.impulses[i].amplitude))
            return false;
    return true;
}

}  // namespace piezo::control
