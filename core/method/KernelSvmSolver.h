// SPDX-License-Identifier: Apache-2.0
// The C-SVC dual solved on a precomputed kernel matrix: the same SMO algorithm as libsvm
// (working-set selection by second-order information, Fan, Chen & Lin 2005), for the thousands of
// candidate splits of a node that share one kernel matrix and differ only in their labels.
#pragma once

#include <Eigen/Core>

#include <vector>

namespace snapid {

/// exp(-gamma |a_i - b_j|^2) for the rows of A (m x d) and B (n x d): an m x n matrix.
Eigen::MatrixXd rbfKernelMatrix(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                const Eigen::Ref<const Eigen::MatrixXd>& B, double gamma);

struct KernelSvmSolution {
    std::vector<double> alpha;  ///< dual variables, 0 <= alpha_i <= C
    double rho = 0.0;           ///< decision = sum_i y_i alpha_i K(x_i, x) - rho
    int iterations = 0;
};

/// Reusable work buffers, one per thread.
struct KernelSvmWorkspace {
    std::vector<double> gradient;
};

/// Solves min 1/2 a'Qa - e'a, 0 <= a <= C, y'a = 0 with Q_ij = y_i y_j K_ij, stopping when the
/// maximal KKT violation is below eps (libsvm's -e, default 1e-3). Labels are +1/-1 and both
/// must occur. `initialAlpha` (feasible: in the box and y'a = 0) seeds the solver, e.g. with a
/// neighbouring problem's solution (alpha seeding, DeCoste & Wagstaff 2000).
KernelSvmSolution solveKernelSvm(const Eigen::Ref<const Eigen::MatrixXd>& K, const std::vector<int>& y,
                                 double C, KernelSvmWorkspace& work, double eps = 1e-3,
                                 const std::vector<double>* initialAlpha = nullptr);

/// Decision values of the rows of a test kernel (m test x n train) under a solution.
void kernelSvmDecisions(const Eigen::Ref<const Eigen::MatrixXd>& Ktest, const std::vector<int>& y,
                        const KernelSvmSolution& solution, std::vector<double>& out);

} // namespace snapid
