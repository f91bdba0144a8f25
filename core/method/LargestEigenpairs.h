// SPDX-License-Identifier: Apache-2.0
// The few largest eigenpairs of a symmetric matrix, without paying for the whole spectrum's vectors.
#pragma once

#include <Eigen/Core>

namespace snapid {

struct Eigenpairs {
    Eigen::VectorXd values;  ///< count eigenvalues, descending
    Eigen::MatrixXd vectors; ///< one orthonormal eigenvector per column, same order
};

/// The `count` largest eigenvalues and their eigenvectors of the symmetric matrix `symmetric`
/// (only its lower triangle is read). Throws std::invalid_argument for count outside
/// [1, rows] or a matrix that is not square.
Eigenpairs largestEigenpairs(const Eigen::Ref<const Eigen::MatrixXd>& symmetric, int count);

} // namespace snapid
