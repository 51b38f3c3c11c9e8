#include "ident/transfer_function.h"

#include "math/polynomial.h"

#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace piezo::ident {

namespace {

// Index of the first non-zero coefficient (the polynomial's true leading term).
std::size_t firstNonZero(const std::vector<double>& p) {
    std::size_t i = 0;
    while (i + 1 < p.size() && p[i] == 0.0)
        ++i;
    return i;
}

std::complex<double> evalPoly(const std::vector<double>& p, std::complex<double> s) {
    std::complex<double> acc = 0.0;
    for (double c : p)
        acc = acc * s + c;
    return acc;
}

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r\n");
    if (b == std::string::npos)
        return {};
    const auto e = s.find_last_not_of(" \t\r\n");
    return s.substr(b, e - b + 1);
}

bool parseList(const std::string& text, const char* what, std::vector<double>* out,
               std::string* error) {
    out->clear();
    if (trim(text).empty()) {
        *error = std::string("The ") + what + " is empty.";
        return false;
    }
    std::size_t start = 0;
    int index = 1;
    while (true) {
        const auto comma = text.find(',', start);
        const std::string item =
            text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        double v = 0.0;
        if (!parseNumber(item, &v)) {
            *error = std::string("The ") + what + " coefficient " + std::to_string(index) + " ('" +
                     trim(item) + "') is not a finite number.";
            return false;
        }
        out->push_back(v);
        if (comma == std::string::npos)
            break;
        start = comma + 1;
        ++index;
    }
    return true;
}

// Plain text ("-0.024 s + 0.00057117") or HTML for rich-text views ("&minus;0.024 s +
// 5.71&times;10<sup>&minus;4</sup>", powers as superscripts).
struct TermStyle {
    bool html = false;
    int digits = 6;
};

std::string numberText(double mag, const TermStyle& st) {
    std::string t = formatNumber(mag, st.digits);
    if (!st.html)
        return t;
    const auto e = t.find_first_of("eE");
    if (e == std::string::npos)
        return t;
    const std::string mant = t.substr(0, e);
    int exponent = std::stoi(t.substr(e + 1));
    std::string out = mant == "1" ? std::string() : mant + "&times;";
    out += "10<sup>" + std::string(exponent < 0 ? "&minus;" : "") +
           std::to_string(std::abs(exponent)) + "</sup>";
    return out;
}

void appendTerm(std::string* s, double c, int power, bool first, const TermStyle& st) {
    if (c == 0.0)
        return;
    const bool negative = c < 0.0;
    const double mag = std::fabs(c);
    const char* minus = st.html ? "&minus;" : "-";
    if (first)
        *s += negative ? minus : "";
    else
        *s += negative ? std::string(" ") + minus + " " : std::string(" + ");
    if (power == 0 || mag != 1.0)
        *s += numberText(mag, st);
    if (power > 0) {
        if (mag != 1.0)
            *s += " ";
        *s += "s";
        if (power > 1)
            *s +=
                st.html ? "<sup>" + std::to_string(power) + "</sup>" : "^" + std::to_string(power);
    }
}

std::string polyToString(const std::vector<double>& p, const TermStyle& st = {}) {
    std::string s;
    const int deg = static_cast<int>(p.size()) - 1;
    int terms = 0;
    for (int i = 0; i <= deg; ++i) {
        if (p[i] == 0.0)
            continue;
        appendTerm(&s, p[i], deg - i, terms == 0, st);
        ++terms;
    }
    if (terms == 0)
        return "0";
    return terms > 1 ? "(" + s + ")" : s;
}

}  // namespace

bool parseNumber(const std::string& text, double* value) {
    std::string t = trim(text);
    if (!t.empty() && t[0] == '+')
        t.erase(0, 1);
    if (t.empty())
        return false;
    const char* end = t.data() + t.size();
    const auto res = std::from_chars(t.data(), end, *value);
    return res.ec == std::errc() && res.ptr == end && std::isfinite(*value);
}

int TransferFunction::poles() const {
    return static_cast<int>(den.size()) - 1;
}

int TransferFunction::zeros() const {
    if (num.empty())
        return 0;
    return static_cast<int>(num.size() - 1 - firstNonZero(num));
}

double TransferFunction::dcGain() const {
    const double n0 = num.empty() ? 0.0 : num.back();
    const double d0 = den.empty() ? 0.0 : den.back();
    if (d0 == 0.0)
        return n0 == 0.0 ? std::numeric_limits<double>::quiet_NaN()
                         : std::copysign(std::numeric_limits<double>::infinity(), n0);
    return n0 / d0;
}

std::vector<std::complex<double>> TransferFunction::poleValues() const {
    return math::polynomialRoots(den);
}

std::vector<std::complex<double>> TransferFunction::zeroValues() const {
    return math::polynomialRoots(num);
}

bool TransferFunction::isStable() const {
    for (const auto& p : poleValues())
        if (!(p.real() < 0.0))
            return false;
    return true;
}

bool TransferFunction::isMinimumPhase() const {
    for (const auto& z : zeroValues())
        if (z.real() > 0.0)
            return false;
    return true;
}

std::complex<double> TransferFunction::frequencyResponse(double omegaRadPerS) const {
    const std::complex<double> s(0.0, omegaRadPerS);
    return evalPoly(num, s) / evalPoly(den, s) * std::exp(-s * delay);
}

std::string TransferFunction::toString() const {
    std::string s = polyToString(num) + " / " + polyToString(den);
    if (delay > 0.0)
        s += " e^(-" + formatNumber(delay) + " s)";
    return s;
}

std::string TransferFunction::toHtml(int digits) const {
    const TermStyle st{true, digits};
    std::string s = polyToString(num, st) + " / " + polyToString(den, st);
    if (delay > 0.0)
        s += " e<sup>&minus;" + numberText(delay, {false, digits}) + " s</sup>";
    return s;
}

TransferFunction TransferFunction::inSampleUnits(double ts) const {
    // G(s) with s = s'/ts: coefficient of s^k scales by ts^-k; renormalize den to monic.
    TransferFunction g;
    const int np = poles();
    g.den.resize(den.size());
    for (int i = 0; i <= np; ++i)
        g.den[i] = den[i] * std::pow(ts, i);  // s^{np-i} term, divided by ts^{np} overall
    g.num.resize(num.size());
    const int nn = static_cast<int>(num.size()) - 1;
    for (int i = 0; i <= nn; ++i)
        g.num[i] = num[i] * std::pow(ts, np - (nn - i));
    const double lead = g.den.empty() ? 1.0 : g.den[0];
    for (double& c : g.den)
        c /= lead;
    for (double& c : g.num)
        c /= lead;
    g.delay = delay / ts;
    return g;
}

std::optional<TransferFunction> parseTransferFunction(const std::string& text, std::string* error) {
    std::string dummy;
    std::string& err = error ? *error : dummy;
    std::string body = text;
    TransferFunction g;
    const auto colon = text.find(':');
    if (colon != std::string::npos) {
        body = text.substr(0, colon);
        const std::string delayText = text.substr(colon + 1);
        double d = 0.0;
        if (!parseNumber(delayText, &d)) {
            err = "The delay ('" + trim(delayText) + "') is not a finite number of seconds.";
            return std::nullopt;
        }
        if (d < 0.0) {
            err = "The delay (" + trim(delayText) + " s) is negative; it must be >= 0.";
            return std::nullopt;
        }
        g.delay = d;
    }
    const auto slash = body.find('/');
    if (slash == std::string::npos) {
        err = "The transfer function '" + trim(text) +
              "' has no '/' between numerator and denominator (expected NUM/DEN[:DELAY]).";
        return std::nullopt;
    }
    if (body.find('/', slash + 1) != std::string::npos) {
        err = "The transfer function '" + trim(text) + "' has more than one '/'.";
        return std::nullopt;
    }
    if (!parseList(body.substr(0, slash), "numerator", &g.num, &err))
        return std::nullopt;
    if (!parseList(body.substr(slash + 1), "denominator", &g.den, &err))
        return std::nullopt;
    if (g.den[0] == 0.0) {
        err = "The leading denominator coefficient is zero; write the denominator without it.";
        return std::nullopt;
    }
    g.num.erase(g.num.begin(), g.num.begin() + static_cast<long>(firstNonZero(g.num)));
    if (g.zeros() > g.poles() || (g.poles() == 0)) {
        err = "The transfer function is improper: " + std::to_string(g.zeros()) + " zeros and " +
              std::to_string(g.poles()) + " poles (zeros must not exceed poles).";
        return std::nullopt;
    }
    const double lead = g.den[0];
    for (double& c : g.den)
        c /= lead;
    for (double& c : g.num)
        c /= lead;
    return g;
}

std::string formatNumber(double value, int digits) {
    char buf[64];
    const auto res =
        std::to_chars(buf, buf + sizeof buf, value, std::chars_format::general, digits);
    return std::string(buf, res.ptr);
}

std::string formatFixed(double value, int decimals) {
    if (!std::isfinite(value))
        return std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf");
    char buf[400];
    const auto res =
        std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed, decimals);
    if (res.ec != std::errc())
        return formatNumber(value);
    return std::string(buf, res.ptr);
}

CompanionZoh discretizeCompanion(const std::vector<double>& den, double ts, double delay) {
    const int n = static_cast<int>(den.size()) - 1;
    if (n < 1)
        throw std::invalid_argument("discretizeCompanion: the denominator has no pole");
    if (!(ts > 0.0) || !std::isfinite(ts))
        throw std::invalid_argument("discretizeCompanion: the sample time must be > 0");
    if (!(delay >= 0.0) || !std::isfinite(delay))
        throw std::invalid_argument("discretizeCompanion: the delay must be finite and >= 0");
    // Augmented exponential exp([[A, B], [0, 0]] h) = [[e^{Ah}, int_0^h e^{As} ds B], [0, 1]].
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n + 1, n + 1);
    for (int i = 0; i < n; ++i)
        m(0, i) = -den[static_cast<std::size_t>(i + 1)] / den[0];
    for (int i = 1; i < n; ++i)
        m(i, i - 1) = 1.0;
    m(0, n) = 1.0 / den[0];
    auto block = [&](double h, Eigen::MatrixXd* phi, Eigen::VectorXd* gamma) {
        if (h <= 0.0) {
            *phi = Eigen::MatrixXd::Identity(n, n);
            *gamma = Eigen::VectorXd::Zero(n);
            return;
        }
        const Eigen::MatrixXd e = (m * h).exp();
        *phi = e.topLeftCorner(n, n);
        *gamma = e.topRightCorner(n, 1);
    };
    CompanionZoh z;
    const double samples = delay / ts;
    double whole = std::floor(samples);
    double f = samples - whole;
    // A delay a hair below a whole number of samples is that whole number: splitting the
    // interval at 1e-12 Ts would only add rounding noise.
    if (f > 1.0 - 1e-12) {
        whole += 1.0;
        f = 0.0;
    } else if (f < 1e-12) {
        f = 0.0;
    }
    if (whole > 1e8)
        throw std::invalid_argument("discretizeCompanion: the delay exceeds 1e8 samples");
    z.wholeSamples = static_cast<int>(whole);
    z.fraction = f;
    Eigen::MatrixXd phiFull, phiLate, phiEarly;
    Eigen::VectorXd gFull, gLate, gEarly;
    block(ts, &phiFull, &gFull);
    z.phi = phiFull;
    if (f == 0.0) {
        z.gNew = gFull;
        z.gOld = Eigen::VectorXd::Zero(n);
    } else {
        // On [k Ts, k Ts + f Ts) the older input acts, then the newer one for (1-f) Ts.
        block(f * ts, &phiEarly, &gEarly);
        block((1.0 - f) * ts, &phiLate, &gLate);
        z.gOld = phiLate * gEarly;
        z.gNew = gLate;
    }
    return z;
}

ZohSimulator::ZohSimulator(const TransferFunction& g, double ts) : ts_(ts) {
    if (!(ts > 0.0) || !std::isfinite(ts))
        throw std::invalid_argument("ZohSimulator: the sample time must be > 0 seconds");
    if (g.den.empty() || g.den[0] == 0.0)
        throw std::invalid_argument("ZohSimulator: the denominator's leading coefficient is zero");
    if (g.poles() < 1 || g.zeros() >= g.poles())
        throw std::invalid_argument(
            "ZohSimulator: the transfer function must be strictly proper (zeros < poles)");
    for (double c : g.den)
        if (!std::isfinite(c))
            throw std::invalid_argument("ZohSimulator: a denominator coefficient is not finite");
    for (double c : g.num)
        if (!std::isfinite(c))
            throw std::invalid_argument("ZohSimulator: a numerator coefficient is not finite");
    n_ = g.poles();
    // Simulate in a time unit where the poles are of order one: the companion states then
    // have comparable magnitudes, so rounding does not depend on the user's time unit.
    std::vector<double> den(g.den);
    for (double& c : den)
        c /= g.den[0];
    double omega = 0.0;
    for (int i = n_; i >= 1 && omega == 0.0; --i)
        if (den[static_cast<std::size_t>(i)] != 0.0)
            omega = std::pow(std::fabs(den[static_cast<std::size_t>(i)]), 1.0 / i);
    if (!(omega > 0.0) || !std::isfinite(omega))
        omega = 1.0;
    std::vector<double> denScaled(den.size());
    for (int i = 0; i <= n_; ++i)
        denScaled[static_cast<std::size_t>(i)] =
            den[static_cast<std::size_t>(i)] / std::pow(omega, i);
    const CompanionZoh z = discretizeCompanion(denScaled, ts * omega, g.delay * omega);
    // y = sum_j b_j s^j w; in scaled time s = omega s', and A(s) = omega^n A'(s').
    c_.assign(static_cast<std::size_t>(n_), 0.0);
    const int nn = static_cast<int>(g.num.size()) - 1;
    for (int i = 0; i <= nn; ++i) {
        const int power = nn - i;
        if (power >= n_)
            continue;  // only zero leading coefficients reach here (zeros() < poles())
        c_[static_cast<std::size_t>(n_ - 1 - power)] =
            g.num[static_cast<std::size_t>(i)] / g.den[0] * std::pow(omega, power - n_);
    }
    phi_.resize(static_cast<std::size_t>(n_ * n_));
    for (int r = 0; r < n_; ++r)
        for (int c = 0; c < n_; ++c)
            phi_[static_cast<std::size_t>(r * n_ + c)] = z.phi(r, c);
    gOld_.assign(z.gOld.data(), z.gOld.data() + n_);
    gNew_.assign(z.gNew.data(), z.gNew.data() + n_);
    whole_ = z.wholeSamples;
    split_ = z.fraction > 0.0;
    lastDen_ = denScaled.back();
    x_.assign(static_cast<std::size_t>(n_), 0.0);
    xNext_.assign(static_cast<std::size_t>(n_), 0.0);
    line_.assign(static_cast<std::size_t>(whole_) + 2, 0.0);
    reset(0.0);
}

void ZohSimulator::reset(double u0) {
    std::fill(x_.begin(), x_.end(), 0.0);
    // At rest every derivative of w = u/A(s) vanishes and w = u0 / a_n.
    if (lastDen_ != 0.0)
        x_[static_cast<std::size_t>(n_ - 1)] = u0 / lastDen_;
    std::fill(line_.begin(), line_.end(), u0);
    head_ = 0;
    double y = 0.0;
    for (int i = 0; i < n_; ++i)
        y += c_[static_cast<std::size_t>(i)] * x_[static_cast<std::size_t>(i)];
    output_ = y;
}

double ZohSimulator::step(double u) {
    const std::size_t len = line_.size();
    head_ = head_ + 1 == len ? 0 : head_ + 1;
    line_[head_] = u;
    // u[k-d] and u[k-d-1] in the ring buffer.
    std::size_t iNew = head_ + len - static_cast<std::size_t>(whole_);
    if (iNew >= len)
        iNew -= len;
    const std::size_t iOld = iNew == 0 ? len - 1 : iNew - 1;
    const double uNew = line_[iNew];
    const double uOld = line_[iOld];
    const double* phi = phi_.data();
    double y = 0.0;
    for (int r = 0; r < n_; ++r) {
        double acc = gNew_[static_cast<std::size_t>(r)] * uNew;
        if (split_)
            acc += gOld_[static_cast<std::size_t>(r)] * uOld;
        const double* row = phi + r * n_;
        for (int c = 0; c < n_; ++c)
            acc += row[c] * x_[static_cast<std::size_t>(c)];
        xNext_[static_cast<std::size_t>(r)] = acc;
        y += c_[static_cast<std::size_t>(r)] * acc;
    }
    x_.swap(xNext_);
    output_ = y;
    return y;
}

Eigen::VectorXd simulate(const TransferFunction& g, const Eigen::VectorXd& u, double ts,
                         double u0) {
    ZohSimulator sim(g, ts);
    sim.reset(u0);
    Eigen::VectorXd y(u.size());
    for (Eigen::Index k = 0; k < u.size(); ++k) {
        y(k) = sim.output();
        sim.step(u(k));
    }
    return y;
}

}  // namespace piezo::ident
