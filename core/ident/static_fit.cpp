#include "ident/static_fit.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

namespace piezo::ident {

double PolynomialFit::evaluate(double u) const {
    double acc = 0.0;
    for (double c : coefficients)
        acc = acc * u + c;
    return acc;
}

std::optional<double> PolynomialFit::inverse(double y) const {
    if (coefficients.empty())
        return std::nullopt;
    const int degree = static_cast<int>(coefficients.size()) - 1;
    if (degree == 1 && coefficients[0] != 0.0) {
        const double u = (y - coefficients[1]) / coefficients[0];
        const double slack = 1e-9 * (uMax - uMin + 1.0);
        if (u < uMin - slack || u > uMax + slack)
            return std::nullopt;
        return u;
    }
    // Scan for sign changes, then bisect each bracket; prefer the root nearest the chord,
    // which is the physically meaningful branch of a nearly linear characteristic.
    const int steps = 2000;
    const double f0 = evaluate(uMin), f1 = evaluate(uMax);
    const double chordU =
        f1 != f0 ? uMin + (y - f0) / (f1 - f0) * (uMax - uMin) : 0.5 * (uMin + uMax);
    std::optional<double> best;
    double prevU = uMin, prevF = f0 - y;
    for (int i = 1; i <= steps; ++i) {
        const double u = uMin + (uMax - uMin) * i / steps;
        const double f = evaluate(u) - y;
        if (prevF == 0.0 || (prevF < 0.0) != (f < 0.0)) {
            double lo = prevU, hi = u, flo = prevF;
            for (int k = 0; k < 100 && flo != 0.0; ++k) {
                const double mid = 0.5 * (lo + hi);
                const double fm = evaluate(mid) - y;
                if ((fm < 0.0) == (flo < 0.0)) {
                    lo = mid;
                    flo = fm;
                } else {
                    hi = mid;
                }
            }
            const double root = flo == 0.0 ? lo : 0.5 * (lo + hi);
            if (!best || std::fabs(root - chordU) < std::fabs(*best - chordU))
                best = root;
        }
        prevU = u;
        prevF = f;
    }
    return best;
}

PolynomialFit fitPolynomial(const Eigen::VectorXd& u, const Eigen::VectorXd& y, int degree) {
    if (degree < 1 || degree > 5)
        throw std::invalid_argument("the polynomial degree must be 1 to 5, not " +
                                    std::to_string(degree));
    if (u.size() != y.size())
        throw std::invalid_argument("u and y have different lengths");
    if (!u.allFinite() || !y.allFinite())
        throw std::invalid_argument("u or y contains NaN or Inf");
    const std::set<double> distinct(u.data(), u.data() + u.size());
    if (static_cast<int>(distinct.size()) < degree + 1)
        throw std::invalid_argument(std::to_string(distinct.size()) +
                                    " distinct input values are too few for degree " +
                                    std::to_string(degree));
    PolynomialFit fit;
    fit.samples = static_cast<int>(u.size());
    fit.uMin = u.minCoeff();
    fit.uMax = u.maxCoeff();
    // Powers of DAC codes (~4e4^5) are hopeless to condition; fit in x = (u - c) / h on
    // [-1, 1] and expand back.
    const double c = 0.5 * (fit.uMin + fit.uMax);
    const double h = std::max(0.5 * (fit.uMax - fit.uMin), 1e-300);
    Eigen::MatrixXd v(u.size(), degree + 1);
    for (Eigen::Index k = 0; k < u.size(); ++k) {
        const double x = (u(k) - c) / h;
        double p = 1.0;
        for (int j = degree; j >= 0; --j) {
            v(k, j) = p;
            p *= x;
        }
    }
    const Eigen::VectorXd q = v.colPivHouseholderQr().solve(y);  // q[0] for x^degree
    // Expand sum_j q_j ((u - c)/h)^(degree - j) into powers of u (Horner on polynomials).
    std::vector<double> poly{0.0};  // highest first
    const std::vector<double> lin{1.0 / h, -c / h};
    for (int j = 0; j <= degree; ++j) {
        std::vector<double> next(poly.size() + 1, 0.0);
        for (std::size_t i = 0; i < poly.size(); ++i) {
            next[i] += poly[i] * lin[0];
            next[i + 1] += poly[i] * lin[1];
        }
        next.back() += q(j);
        poly = j == 0 ? std::vector<double>{q(0)} : next;
    }
    fit.coefficients = poly;
    fit.residuals = y - v * q;
    const double sse = fit.residuals.squaredNorm();
    const double sst = (y.array() - y.mean()).matrix().squaredNorm();
    fit.rSquared = sst > 0.0 ? 1.0 - sse / sst : 1.0;
    fit.rmse = std::sqrt(sse / double(u.size()));
    return fit;
}

StaticFit fitSteadyState(const Eigen::VectorXd& u, const Eigen::VectorXd& y, int degree) {
    StaticFit out;
    out.all = fitPolynomial(u, y, degree);
    // Direction of travel: a repeated input value keeps the direction it was reached in.
    std::vector<Eigen::Index> up, down;
    int dir = 0;
    for (Eigen::Index k = 0; k < u.size(); ++k) {
        if (k > 0 && u(k) != u(k - 1))
            dir = u(k) > u(k - 1) ? 1 : -1;
        if (k + 1 < u.size() && dir == 0 && u(k + 1) != u(k))
            dir = u(k + 1) > u(k) ? 1 : -1;  // the first sample belongs to the first leg
        (dir >= 0 ? up : down).push_back(k);
    }
    auto pick = [&](const std::vector<Eigen::Index>& idx, Eigen::VectorXd* pu,
                    Eigen::VectorXd* py) {
        pu->resize(static_cast<Eigen::Index>(idx.size()));
        py->resize(static_cast<Eigen::Index>(idx.size()));
        for (std::size_t i = 0; i < idx.size(); ++i) {
            (*pu)(static_cast<Eigen::Index>(i)) = u(idx[i]);
            (*py)(static_cast<Eigen::Index>(i)) = y(idx[i]);
        }
    };
    Eigen::VectorXd uu, yu, ud, yd;
    pick(up, &uu, &yu);
    pick(down, &ud, &yd);
    auto distinct = [](const Eigen::VectorXd& v) {
        return std::set<double>(v.data(), v.data() + v.size()).size();
    };
    if (distinct(uu) < std::size_t(degree + 2) || distinct(ud) < std::size_t(degree + 2))
        return out;
    out.ascending = fitPolynomial(uu, yu, degree);
    out.descending = fitPolynomial(ud, yd, degree);
    const double lo = std::max(out.ascending.uMin, out.descending.uMin);
    const double hi = std::min(out.ascending.uMax, out.descending.uMax);
    const double range = y.maxCoeff() - y.minCoeff();
    if (!(hi > lo) || !(range > 0.0))
        return out;
    out.hasBranches = true;
    const int steps = 1000;
    for (int i = 0; i <= steps; ++i) {
        const double uu0 = lo + (hi - lo) * i / steps;
        const double w =
            std::fabs(out.descending.evaluate(uu0) - out.ascending.evaluate(uu0)) / range * 100.0;
        if (w > out.hysteresisPercent) {
            out.hysteresisPercent = w;
            out.hysteresisAtU = uu0;
        }
    }
    return out;
}

}  // namespace piezo::ident
