#pragma once

#include <Eigen/Core>

namespace hc::solver {

/// Numerical rank (analysis.md): the singular values σ_i > σ_1 · tolerance, given σ sorted
/// in decreasing order.
inline int numericalRank(const Eigen::VectorXd& singularValues, double tolerance)
{
    int L = 0;
    while (L < singularValues.size() && singularValues[0] > 0 && singularValues[L] > singularValues[0] * tolerance)
        ++L;
    return L;
}

} // namespace hc::solver
