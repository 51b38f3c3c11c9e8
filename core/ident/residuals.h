#pragma once
// Residual analysis of an identified model, like MATLAB's resid: the autocorrelation of
// the output error and its cross-correlation with the input, with 99% bounds and verdicts.
#include <Eigen/Core>

#include <vector>

namespace piezo::ident {

struct ResidualAnalysis {
    int maxLag = 0;  // lags 0..maxLag; 0 when not computed
    // rho_ee(k) = sum e(t) e(t-k) / sum e(t)^2 (lag 0 is 1), k = 0..maxLag.
    std::vector<double> autocorrelation;
    // rho_eu(k) = sum e(t) u(t-k) / sqrt(sum e^2 sum u^2), u centered, k = 0..maxLag: the
    // residual at t against the input k samples earlier.
    std::vector<double> crossCorrelation;
    double autoBound = 0.0;   // 99% per lag for rho_ee(k), k >= 1: 2.576 / sqrt(N)
    double crossBound = 0.0;  // 99% per lag for rho_eu: 2.576 sqrt(P / N), P from both
                              // autocorrelations (Bartlett), so colored u or e are allowed
    int autoOutside = 0;      // lags 1..maxLag outside autoBound
    int crossOutside = 0;     // lags 0..maxLag outside crossBound
    // Verdicts, each a joint test at 1% significance over all its lags (25 lags tested one
    // by one at 99% would flag a correct model one time in five):
    // Ljung-Box Q = N (N + 2) sum_k rho_ee(k)^2 / (N - k) against chi2(maxLag).
    double whiteStatistic = 0.0, whiteLimit = 0.0;
    bool white = false;
    // S = rho_eu' C^-1 rho_eu with C the covariance of rho_eu when e and u are independent
    // (Bartlett's formula), against chi2(rank C).
    double independenceStatistic = 0.0, independenceLimit = 0.0;
    int independenceDof = 0;
    bool independent = false;

    bool computed() const { return maxLag > 0 && !autocorrelation.empty(); }
};

// Analyzes the residuals e = y - yhat of a model on the record with input u.
ResidualAnalysis analyzeResiduals(const Eigen::VectorXd& residuals, const Eigen::VectorXd& u,
                                  int maxLag = 25);

// The upper p-quantile of the chi-square distribution with k degrees of freedom
// (Wilson-Hilferty, within 0.1% for k >= 3 at p = 0.99).
double chiSquareQuantile99(int k);

}  // namespace piezo::ident
