// SPDX-License-Identifier: Apache-2.0
#include "method/KernelSvmSolver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace snapid {

Eigen::MatrixXd rbfKernelMatrix(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                const Eigen::Ref<const Eigen::MatrixXd>& B, double gamma) {
    if (A.cols() != B.cols()) throw std::invalid_argument("rbfKernelMatrix: feature counts differ");
    // Features as contiguous columns (d x m), distances of a whole column first, then one
    // exp loop over them that the compiler vectorises (glibc's libmvec under -ffast-math).
    const Eigen::MatrixXd At = A.transpose();
    const Eigen::MatrixXd Bt = B.transpose();
    const Eigen::Index d = A.cols(), m = A.rows();
    const bool symmetric = A.rows() == B.rows() && A.data() == B.data() && A.outerStride() == B.outerStride();
    Eigen::MatrixXd K(m, B.rows());
    std::vector<double> d2(static_cast<size_t>(m));
    for (Eigen::Index j = 0; j < B.rows(); ++j) {
        const double* b = Bt.col(j).data();
        const Eigen::Index first = symmetric ? j : 0;
        for (Eigen::Index i = first; i < m; ++i) {
            const double* x = At.col(i).data();
            double sum = 0.0;
            for (Eigen::Index k = 0; k < d; ++k) {
                const double diff = x[k] - b[k];
                sum += diff * diff;
            }
            d2[static_cast<size_t>(i)] = -gamma * sum;
        }
        double* col = K.col(j).data();
        for (Eigen::Index i = first; i < m; ++i) col[i] = std::exp(d2[static_cast<size_t>(i)]);
        if (symmetric)
            for (Eigen::Index i = 0; i < j; ++i) col[i] = K(j, i);
    }
    return K;
}

// The algorithm of libsvm's Solver (WSS 2 of Fan, Chen & Lin, JMLR 6, 2005) written for a dense,
// fully precomputed kernel: select i maximising -y_i G_i over I_up, j minimising the second-order
// decrease -(diff^2)/quad over I_low, solve the two-variable subproblem analytically, update the
// gradient. For speed it keeps v_t = -y_t G_t (the gradient update becomes a plain axpy, as
// y_t^2 = 1), and every scan is a branch-free reduction the compiler vectorises (this file is
// compiled with finite-math flags, see CMakeLists.txt: no inf or NaN may appear here, hence the
// finite sentinels), followed by a short backward search for the last index attaining the
// extreme, which is libsvm's tie rule. AVX2 and baseline versions are built and chosen at run
// time. libsvm's shrinking was tried and dropped: these problems converge in about 2n
// iterations, before shrinking (every min(n, 1000) iterations) pays for itself.
namespace {
constexpr double kBig = 1e300;  // "minus infinity" that stays finite
constexpr double kTau = 1e-12;  // libsvm's TAU for non-positive curvature

// The last t with x[t] == value (libsvm's tie rule; `value` occurs), four at a time from the end.
inline int lastIndexOf(const double* x, int n, double value) {
    int t = n;
    while (t >= 4 && !((x[t - 1] == value) | (x[t - 2] == value) | (x[t - 3] == value) | (x[t - 4] == value)))
        t -= 4;
    while (x[t - 1] != value) --t;
    return t - 1;
}

// The helpers below are always inlined so that each clone of solveKernelSvm compiles them for its
// own instruction set (a separate function would run the baseline code in the AVX2 clone too).

// The set memberships of variable t as the offsets and the mask the branch-free scans add.
[[gnu::always_inline]] inline void setMembership(int t, double at, int yt, double C, double* __restrict upOff,
                                                 double* __restrict lowOff, double* __restrict lowMask) {
    const bool atUpper = at >= C, atLower = at <= 0;
    const bool up = yt > 0 ? !atUpper : !atLower;
    const bool low = yt > 0 ? !atLower : !atUpper;
    upOff[t] = up ? 0.0 : -kBig;
    lowOff[t] = low ? 0.0 : -kBig;
    lowMask[t] = low ? 1.0 : 0.0;
}

// v_t = y_t - sum_u y_u a_u K_tu for a warm start (v was set to y, the gradient at alpha = 0).
[[gnu::always_inline]] inline void subtractWarmStart(const Eigen::Ref<const Eigen::MatrixXd>& K,
                                                     const std::vector<int>& y, const double* a, int n,
                                                     double* __restrict v) {
    for (int u = 0; u < n; ++u)
        if (a[u] != 0) {
            const double c = y[static_cast<size_t>(u)] * a[u];
            const double* Ku = K.col(u).data();
            for (int t = 0; t < n; ++t) v[t] -= c * Ku[t];
        }
}

// j of the working set: the I_low variable with the largest second-order gain against i, or -1
// when the maximal violation gmax + gmax2 is below eps (the solution is optimal).
[[gnu::always_inline]] inline int selectSecond(const double* __restrict Ki, double Kii, double gmax, double eps, int n,
                                               const double* __restrict v, const double* __restrict diag,
                                               const double* __restrict lowOff, const double* __restrict lowMask,
                                               double* __restrict score) {
    double gmax2 = -kBig, best = 0.0;
    for (int t = 0; t < n; ++t) {
        gmax2 = std::max(gmax2, lowOff[t] - v[t]);
        const double diff = std::max(gmax - v[t], 0.0);
        double quad = Kii + diag[t] - 2.0 * Ki[t];
        quad = quad > 0 ? quad : kTau;
        score[t] = lowMask[t] * (diff * diff) / quad;
        best = std::max(best, score[t]);
    }
    if (gmax + gmax2 < eps || best <= 0) return -1;
    return lastIndexOf(score, n, best);
}

// The two-variable subproblem in (a_i, a_j), solved analytically and clipped to [0, C].
[[gnu::always_inline]] inline void solvePair(double& ai, double& aj, double yi, double yj, double Gi, double Gj,
                                             double Kii, double Kjj, double Qij, double C) {
    if (yi != yj) {
        double quad = Kii + Kjj + 2.0 * Qij;
        if (quad <= 0) quad = kTau;
        const double delta = (-Gi - Gj) / quad;
        const double diff = ai - aj;
        ai += delta;
        aj += delta;
        if (diff > 0) {
            if (aj < 0) { aj = 0; ai = diff; }
        } else {
            if (ai < 0) { ai = 0; aj = -diff; }
        }
        if (diff > 0) {
            if (ai > C) { ai = C; aj = C - diff; }
        } else {
            if (aj > C) { aj = C; ai = C + diff; }
        }
    } else {
        double quad = Kii + Kjj - 2.0 * Qij;
        if (quad <= 0) quad = kTau;
        const double delta = (Gi - Gj) / quad;
        const double sum = ai + aj;
        ai -= delta;
        aj += delta;
        if (sum > C) {
            if (ai > C) { ai = C; aj = sum - C; }
        } else {
            if (aj < 0) { aj = 0; ai = sum; }
        }
        if (sum > C) {
            if (aj > C) { aj = C; ai = sum - C; }
        } else {
            if (ai < 0) { ai = 0; aj = sum; }
        }
    }
}

// v_t -= ci K_ti + cj K_tj, fused with the scan for the next i; returns max v_t over I_up.
[[gnu::always_inline]] inline double updateGradient(const double* __restrict Ki, const double* __restrict Kj,
                                                    double ci, double cj, int n, double* __restrict v,
                                                    const double* __restrict upOff, double* __restrict upValue) {
    double gmax = -kBig;
    for (int t = 0; t < n; ++t) {
        v[t] -= ci * Ki[t] + cj * Kj[t];
        upValue[t] = v[t] + upOff[t];
        gmax = std::max(gmax, upValue[t]);
    }
    return gmax;
}

// rho as libsvm computes it: the mean of y_i G_i over free variables, else the midpoint of
// the feasible interval (y_t G_t = -v_t).
[[gnu::always_inline]] inline double libsvmRho(const double* v, const double* a, const std::vector<int>& y, double C,
                                               int n) {
    double ub = kBig, lb = -kBig, sumFree = 0.0;
    int free = 0;
    for (int t = 0; t < n; ++t) {
        const double yG = -v[t];
        const bool atUpper = a[t] >= C, atLower = a[t] <= 0;
        const int yt = y[static_cast<size_t>(t)];
        if (atUpper) {
            if (yt == -1) ub = std::min(ub, yG); else lb = std::max(lb, yG);
        } else if (atLower) {
            if (yt == +1) ub = std::min(ub, yG); else lb = std::max(lb, yG);
        } else {
            ++free;
            sumFree += yG;
        }
    }
    return free > 0 ? sumFree / free : (ub + lb) / 2;
}

std::vector<double> startingAlpha(int n, const std::vector<double>* initialAlpha) {
    if (!initialAlpha) return std::vector<double>(static_cast<size_t>(n), 0.0);
    if (static_cast<int>(initialAlpha->size()) != n) throw std::invalid_argument("solveKernelSvm: initial alpha size");
    return *initialAlpha;
}
} // namespace

__attribute__((target_clones("avx2", "default")))
KernelSvmSolution solveKernelSvm(const Eigen::Ref<const Eigen::MatrixXd>& K, const std::vector<int>& y,
                                 double C, KernelSvmWorkspace& work, double eps,
                                 const std::vector<double>* initialAlpha) {
    const int n = static_cast<int>(y.size());
    if (K.rows() != n || K.cols() != n) throw std::invalid_argument("solveKernelSvm: kernel and labels differ in size");
    KernelSvmSolution s;
    s.alpha = startingAlpha(n, initialAlpha);
    double* a = s.alpha.data();
    auto& buf = work.gradient;
    buf.resize(static_cast<size_t>(7 * n));
    double* __restrict v = buf.data();          // -y_t G_t
    double* __restrict diag = v + n;            // K_tt
    double* __restrict upOff = v + 2 * n;       // 0 in I_up, -kBig outside
    double* __restrict lowOff = v + 3 * n;      // 0 in I_low, -kBig outside
    double* __restrict lowMask = v + 4 * n;     // 1 in I_low, 0 outside
    double* __restrict score = v + 5 * n;       // second-order gain of each j candidate
    double* __restrict upValue = v + 6 * n;     // v_t in I_up, about -kBig outside
    auto membership = [&](int t) { setMembership(t, a[t], y[static_cast<size_t>(t)], C, upOff, lowOff, lowMask); };
    for (int t = 0; t < n; ++t) {
        v[t] = y[static_cast<size_t>(t)]; // G = -e at alpha = 0
        diag[t] = K(t, t);
        membership(t);
    }
    if (initialAlpha) subtractWarmStart(K, y, a, n, v);
    const int maxIterations = std::max(10000000, 100 * n);

    // The scan for i of the next iteration runs fused with each gradient update (the same sums).
    double gmax = -kBig;
    for (int t = 0; t < n; ++t) {
        upValue[t] = v[t] + upOff[t];
        gmax = std::max(gmax, upValue[t]);
    }
    for (; s.iterations < maxIterations; ++s.iterations) {
        if (gmax <= -0.5 * kBig) break; // I_up is empty
        const int i = lastIndexOf(upValue, n, gmax);
        const double* __restrict Ki = K.col(i).data();
        const double Kii = diag[i];
        const int j = selectSecond(Ki, Kii, gmax, eps, n, v, diag, lowOff, lowMask, score);
        if (j < 0) break;

        const double yi = y[static_cast<size_t>(i)], yj = y[static_cast<size_t>(j)];
        const double oldAi = a[i], oldAj = a[j];
        solvePair(a[i], a[j], yi, yj, -yi * v[i], -yj * v[j], Kii, diag[j], yi * yj * Ki[j], C);
        // G_t += y_t (y_i dA_i K_ti + y_j dA_j K_tj), so v_t = -y_t G_t loses the bracket.
        const double ci = yi * (a[i] - oldAi);
        const double cj = yj * (a[j] - oldAj);
        membership(i);
        membership(j);
        gmax = updateGradient(Ki, K.col(j).data(), ci, cj, n, v, upOff, upValue);
    }
    s.rho = libsvmRho(v, a, y, C, n);
    return s;
}

void kernelSvmDecisions(const Eigen::Ref<const Eigen::MatrixXd>& Ktest, const std::vector<int>& y,
                        const KernelSvmSolution& solution, std::vector<double>& out) {
    out.assign(static_cast<size_t>(Ktest.rows()), -solution.rho);
    for (Eigen::Index i = 0; i < Ktest.cols(); ++i) {
        const double c = y[static_cast<size_t>(i)] * solution.alpha[static_cast<size_t>(i)];
        if (c == 0) continue;
        for (Eigen::Index t = 0; t < Ktest.rows(); ++t) out[static_cast<size_t>(t)] += c * Ktest(t, i);
    }
}

} // namespace snapid
