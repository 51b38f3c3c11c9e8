#include "ident/residuals.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace piezo::ident {

namespace {

constexpr double kZ99OneSided = 2.3263478740408408;  // Phi^-1(0.99)
constexpr double kZ99TwoSided = 2.5758293035489004;  // Phi^-1(0.995)

// sum_t a(t) b(t - k) / N for k = 0..lags (b shifted back by k).
std::vector<double> correlation(const Eigen::VectorXd& a, const Eigen::VectorXd& b, int lags) {
    const Eigen::Index n = a.size();
    std::vector<double> r(static_cast<std::size_t>(lags + 1), 0.0);
    for (int k = 0; k <= lags && k < n; ++k)
        r[static_cast<std::size_t>(k)] = a.tail(n - k).dot(b.head(n - k)) / double(n);
    return r;
}

}  // namespace

double chiSquareQuantile99(int k) {
    if (k <= 0)
        return 0.0;
    if (k == 1)
        return kZ99TwoSided * kZ99TwoSided;
    const double c = 2.0 / (9.0 * k);
    const double v = 1.0 - c + kZ99OneSided * std::sqrt(c);
    return k * v * v * v;
}

ResidualAnalysis analyzeResiduals(const Eigen::VectorXd& residuals, const Eigen::VectorXd& u,
                                  int maxLag) {
    ResidualAnalysis r;
    const Eigen::Index n = residuals.size();
    if (n != u.size() || n < 2 * maxLag + 2 || maxLag < 1)
        return r;
    r.maxLag = maxLag;
    const Eigen::VectorXd e = residuals.array() - residuals.mean();
    const Eigen::VectorXd uc = u.array() - u.mean();
    const double nn = double(n);
    const std::vector<double> ree = correlation(e, e, maxLag);
    const std::vector<double> ruu = correlation(uc, uc, 2 * maxLag);
    const std::vector<double> reu = correlation(e, uc, maxLag);
    const double e0 = ree[0], u0 = ruu[0];
    r.autocorrelation.assign(static_cast<std::size_t>(maxLag + 1), 0.0);
    r.crossCorrelation.assign(static_cast<std::size_t>(maxLag + 1), 0.0);
    auto rhoE = [&](int k) {
        return e0 > 0.0 ? ree[static_cast<std::size_t>(std::abs(k))] / e0 : 0.0;
    };
    auto rhoU = [&](int k) {
        return u0 > 0.0 ? ruu[static_cast<std::size_t>(std::abs(k))] / u0 : 0.0;
    };
    for (int k = 0; k <= maxLag; ++k) {
        r.autocorrelation[static_cast<std::size_t>(k)] = rhoE(k);
        r.crossCorrelation[static_cast<std::size_t>(k)] =
            e0 > 0.0 && u0 > 0.0 ? reu[static_cast<std::size_t>(k)] / std::sqrt(e0 * u0) : 0.0;
    }
    r.autoBound = kZ99TwoSided / std::sqrt(nn);
    double q = 0.0;
    for (int k = 1; k <= maxLag; ++k) {
        const double rho = r.autocorrelation[static_cast<std::size_t>(k)];
        q += rho * rho / (nn - k);
        r.autoOutside += std::fabs(rho) > r.autoBound ? 1 : 0;
    }
    r.whiteStatistic = nn * (nn + 2.0) * q;
    r.whiteLimit = chiSquareQuantile99(maxLag);
    r.white = e0 > 0.0 ? r.whiteStatistic <= r.whiteLimit : true;

    // Bartlett: with e and u independent, N cov(rho_eu(i), rho_eu(j)) = sum_k rho_ee(k)
    // rho_uu(k + i - j), summed over |k| <= maxLag (the correlations die out by then for
    // the residuals of an adequate model).
    const int dim = maxLag + 1;
    Eigen::MatrixXd c(dim, dim);
    for (int i = 0; i < dim; ++i)
        for (int j = 0; j < dim; ++j) {
            double acc = 0.0;
            for (int k = -maxLag; k <= maxLag; ++k)
                if (std::abs(k + i - j) <= 2 * maxLag)
                    acc += rhoE(k) * rhoU(k + i - j);
            c(i, j) = acc / nn;
        }
    r.crossBound = kZ99TwoSided * std::sqrt(std::max(c(0, 0), 0.0));
    Eigen::VectorXd rho(dim);
    for (int k = 0; k < dim; ++k) {
        rho(k) = r.crossCorrelation[static_cast<std::size_t>(k)];
        r.crossOutside += std::fabs(rho(k)) > r.crossBound ? 1 : 0;
    }
    // A slowly varying input (a step) makes the lags nearly collinear: test only the
    // directions C resolves (eigenvalues above 1e-3 of the largest).
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (c + c.transpose()));
    const Eigen::VectorXd ev = es.eigenvalues();
    const double top = ev.maxCoeff();
    const Eigen::VectorXd proj = es.eigenvectors().transpose() * rho;
    double s = 0.0;
    int dof = 0;
    for (int i = 0; i < dim; ++i)
        if (top > 0.0 && ev(i) > 1e-3 * top) {
            s += proj(i) * proj(i) / ev(i);
            ++dof;
        }
    r.independenceStatistic = s;
    r.independenceDof = dof;
    r.independenceLimit = chiSquareQuantile99(dof);
    r.independent = dof == 0 || s <= r.independenceLimit;
    return r;
}

}  // namespace piezo::ident
