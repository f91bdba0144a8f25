// SPDX-License-Identifier: Apache-2.0
#include "method/LargestEigenpairs.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace snapid {

namespace {

constexpr int kInverseIterations = 3;
// Accept an eigenpair when ||S v - rho v|| is within this multiple of n * eps * ||S||; otherwise
// fall back to the full solver (never expected, a guard against a pathological spectrum).
constexpr double kResidualSlack = 100.0;

// LU factorisation with partial pivoting of the tridiagonal T - shift I (LAPACK dlagtf's idea):
// U has a diagonal and two superdiagonals; each elimination step records its multiplier and
// whether rows k and k+1 were swapped. A zero pivot is replaced by a tiny one, which is what
// inverse iteration wants (the shift is an eigenvalue, so T - shift I is nearly singular).
class ShiftedTridiagonalLu {
public:
    ShiftedTridiagonalLu(const Eigen::VectorXd& diagonal, const Eigen::VectorXd& subDiagonal, double shift,
                         double tinyPivot)
        : _n(diagonal.size()), _u0(_n), _u1(_n), _u2(_n), _multiplier(_n), _swapped(static_cast<size_t>(_n)) {
        double pivotDiag = diagonal[0] - shift;
        double pivotSuper = _n > 1 ? subDiagonal[0] : 0.0;
        for (Eigen::Index k = 0; k + 1 < _n; ++k) {
            const double below = subDiagonal[k];
            const double nextDiag = diagonal[k + 1] - shift;
            const double nextSuper = k + 2 < _n ? subDiagonal[k + 1] : 0.0;
            if (std::abs(below) > std::abs(pivotDiag)) {
                // Row k+1 becomes the pivot row; row k is eliminated against it.
                _swapped[static_cast<size_t>(k)] = true;
                _u0[k] = below;
                _u1[k] = nextDiag;
                _u2[k] = nextSuper;
                const double m = pivotDiag / below;
                _multiplier[k] = m;
                pivotDiag = pivotSuper - m * nextDiag;
                pivotSuper = -m * nextSuper;
            } else {
                _swapped[static_cast<size_t>(k)] = false;
                if (pivotDiag == 0.0) pivotDiag = tinyPivot;
                _u0[k] = pivotDiag;
                _u1[k] = pivotSuper;
                _u2[k] = 0.0;
                const double m = below / pivotDiag;
                _multiplier[k] = m;
                pivotDiag = nextDiag - m * pivotSuper;
                pivotSuper = nextSuper;
            }
        }
        _u0[_n - 1] = pivotDiag == 0.0 ? tinyPivot : pivotDiag;
        _u1[_n - 1] = 0.0;
        _u2[_n - 1] = 0.0;
        for (Eigen::Index k = 0; k < _n; ++k)
            if (std::abs(_u0[k]) < tinyPivot) _u0[k] = std::copysign(tinyPivot, _u0[k]);
    }

    void solveInPlace(Eigen::VectorXd& x) const {
        for (Eigen::Index k = 0; k + 1 < _n; ++k) {
            if (_swapped[static_cast<size_t>(k)]) std::swap(x[k], x[k + 1]);
            x[k + 1] -= _multiplier[k] * x[k];
        }
        for (Eigen::Index k = _n - 1; k >= 0; --k) {
            double value = x[k];
            if (k + 1 < _n) value -= _u1[k] * x[k + 1];
            if (k + 2 < _n) value -= _u2[k] * x[k + 2];
            x[k] = value / _u0[k];
        }
    }

private:
    Eigen::Index _n;
    Eigen::VectorXd _u0, _u1, _u2, _multiplier;
    std::vector<bool> _swapped;
};

// Number of eigenvalues of the tridiagonal T below x (Sylvester's law of inertia: the negative
// pivots of the LDL' factorisation of T - x I).
Eigen::Index eigenvaluesBelow(const Eigen::VectorXd& diagonal, const Eigen::VectorXd& subDiagonal, double x,
                              double tinyPivot) {
    Eigen::Index count = 0;
    double pivot = 1.0;
    for (Eigen::Index k = 0; k < diagonal.size(); ++k) {
        const double coupling = k > 0 ? subDiagonal[k - 1] * subDiagonal[k - 1] / pivot : 0.0;
        pivot = diagonal[k] - x - coupling;
        if (std::abs(pivot) < tinyPivot) pivot = -tinyPivot;
        if (pivot < 0.0) ++count;
    }
    return count;
}

// The eigenvalue of ascending index `index` of the tridiagonal T by bisection on [lower, upper]
// (Sturm counts, O(n) each): a handful of microseconds where Eigen's QR sweep for all eigenvalues
// costs a millisecond at n = 200.
double tridiagonalEigenvalue(const Eigen::VectorXd& diagonal, const Eigen::VectorXd& subDiagonal,
                             Eigen::Index index, double lower, double upper, double tinyPivot) {
    for (int step = 0; step < 200; ++step) {
        const double middle = 0.5 * (lower + upper);
        if (middle <= lower || middle >= upper) break; // interval is one ulp wide
        if (eigenvaluesBelow(diagonal, subDiagonal, middle, tinyPivot) <= index)
            lower = middle;
        else
            upper = middle;
    }
    return 0.5 * (lower + upper);
}

Eigenpairs fullSolve(const Eigen::Ref<const Eigen::MatrixXd>& symmetric, int count) {
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(symmetric);
    if (solver.info() != Eigen::Success)
        throw std::runtime_error("largestEigenpairs: the eigen solver did not converge");
    const Eigen::Index n = symmetric.rows();
    Eigenpairs result{Eigen::VectorXd(count), Eigen::MatrixXd(n, count)};
    for (int m = 0; m < count; ++m) {
        result.values[m] = solver.eigenvalues()[n - 1 - m];
        result.vectors.col(m) = solver.eigenvectors().col(n - 1 - m);
    }
    return result;
}

} // namespace

// Why not SelfAdjointEigenSolver with vectors: it accumulates every QR rotation into an n x n
// matrix, about 9 n^3 flops, although fPCA keeps only p (typically 2) eigenvectors. Instead:
// Householder tridiagonalisation S = Q T Q' (4/3 n^3), the p largest eigenvalues of T
// (bisection), inverse iteration on T for the p largest (O(n) per solve, Gram-Schmidt against the
// ones already found so that clustered eigenvalues still give orthogonal vectors), and v = Q z.
Eigenpairs largestEigenpairs(const Eigen::Ref<const Eigen::MatrixXd>& symmetric, int count) {
    const Eigen::Index n = symmetric.rows();
    if (symmetric.cols() != n)
        throw std::invalid_argument("largestEigenpairs: matrix is " + std::to_string(n) + " x " +
                                    std::to_string(symmetric.cols()) + ", not square");
    if (count < 1 || count > n)
        throw std::invalid_argument("largestEigenpairs: " + std::to_string(count) +
                                    " eigenpairs requested from a " + std::to_string(n) + " x " +
                                    std::to_string(n) + " matrix");
    if (n <= 8 || 4 * count > n) return fullSolve(symmetric, count);

    // Eigen's tridiagonalisation, like this function, reads only the lower triangle.
    const Eigen::Tridiagonalization<Eigen::MatrixXd> tridiagonal(symmetric);
    const Eigen::VectorXd diagonal = tridiagonal.diagonal();
    const Eigen::VectorXd subDiagonal = tridiagonal.subDiagonal();
    const double eps = std::numeric_limits<double>::epsilon();
    double lower = std::numeric_limits<double>::infinity();
    double upper = -lower;
    for (Eigen::Index k = 0; k < n; ++k) { // Gershgorin discs contain the spectrum
        const double radius = (k > 0 ? std::abs(subDiagonal[k - 1]) : 0.0) +
                              (k + 1 < n ? std::abs(subDiagonal[k]) : 0.0);
        lower = std::min(lower, diagonal[k] - radius);
        upper = std::max(upper, diagonal[k] + radius);
    }
    const double norm = std::max(std::max(std::abs(lower), std::abs(upper)), std::numeric_limits<double>::min());
    const double tinyPivot = eps * norm;
    lower -= 2.0 * tinyPivot;
    upper += 2.0 * tinyPivot;
    Eigen::MatrixXd tridiagonalVectors(n, count);
    Eigenpairs result{Eigen::VectorXd(count), Eigen::MatrixXd()};
    for (int m = 0; m < count; ++m) {
        const double rho = tridiagonalEigenvalue(diagonal, subDiagonal, n - 1 - m, lower, upper, tinyPivot);
        result.values[m] = rho;
        const ShiftedTridiagonalLu lu(diagonal, subDiagonal, rho, tinyPivot);
        // Deterministic start vector with no special structure (an all-ones vector can be
        // orthogonal to the eigenvector sought).
        Eigen::VectorXd z(n);
        for (Eigen::Index k = 0; k < n; ++k) z[k] = 1.0 + 0.5 * std::sin(1.0 + 2.3 * static_cast<double>(k + m));
        z.normalize();
        for (int iteration = 0; iteration < kInverseIterations; ++iteration) {
            lu.solveInPlace(z);
            for (int previous = 0; previous < m; ++previous)
                z -= tridiagonalVectors.col(previous).dot(z) * tridiagonalVectors.col(previous);
            const double length = z.norm();
            if (!(length > 0.0) || !std::isfinite(length)) return fullSolve(symmetric, count);
            z /= length;
        }
        tridiagonalVectors.col(m) = z;
    }
    result.vectors = tridiagonal.matrixQ() * tridiagonalVectors;

    const double tolerance = kResidualSlack * static_cast<double>(n) * eps * norm;
    for (int m = 0; m < count; ++m) {
        const double residual =
            (symmetric.selfadjointView<Eigen::Lower>() * result.vectors.col(m) - result.values[m] * result.vectors.col(m)).norm();
        if (!(residual <= tolerance)) return fullSolve(symmetric, count);
    }
    return result;
}

} // namespace snapid
