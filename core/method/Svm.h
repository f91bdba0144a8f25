// SPDX-License-Identifier: Apache-2.0
// Binary C-SVC with an RBF kernel on top of libsvm, with deterministic Platt probabilities.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace snapid {

struct SvmSettings {
    double C = 1.0;
    double gamma = 0.5;      ///< RBF exp(-gamma |u - v|^2) on standardised features
    bool gridSearch = false; ///< choose C and gamma by stratified k-fold inside the training data
    std::vector<double> gridC{0.1, 1.0, 10.0, 100.0};
    std::vector<double> gridGamma{0.05, 0.2, 0.5, 2.0};
    int gridFolds = 3;
};

/// Per-feature standardisation fitted on training rows: (x - mean) / scale, scale 1 for a
/// constant feature.
struct Standardiser {
    Eigen::VectorXd mean;
    Eigen::VectorXd scale;

    static Standardiser fit(const Eigen::Ref<const Eigen::MatrixXd>& rows);
    Eigen::VectorXd apply(const Eigen::Ref<const Eigen::VectorXd>& x) const;
    Eigen::MatrixXd applyRows(const Eigen::Ref<const Eigen::MatrixXd>& rows) const;
};

/// Platt's sigmoid P(+1 | f) = 1 / (1 + exp(A f + B)).
struct Sigmoid {
    double A = 0.0;
    double B = 0.0;
    double probability(double decisionValue) const;
};

/// Fits Platt's sigmoid to decision values and +1/-1 labels with the algorithm of libsvm's
/// sigmoid_train (Lin, Lin & Weng 2007): regularised targets, Newton with backtracking.
Sigmoid fitSigmoid(const std::vector<double>& decisionValues, const std::vector<int>& labels);

/// A trained binary SVM in its own (serialisable) form. Decision value > 0 means label +1.
struct SvmModel {
    double gamma = 0.5;
    double C = 1.0;
    Eigen::MatrixXd supportVectors;   ///< m x d, in the space the model was trained in
    Eigen::VectorXd coefficients;     ///< m: y_i alpha_i
    double rho = 0.0;                 ///< decision = sum coef_i K(sv_i, x) - rho
    std::vector<int> supportIndices;  ///< row of each support vector in the training data

    double decisionValue(const Eigen::Ref<const Eigen::VectorXd>& x) const;
};

/// Trains libsvm's C-SVC (RBF, no probability, shrinking on, eps 1e-3) on the rows of X with
/// labels +1/-1, already in the space to use (no standardisation here). Thread-safe. A training
/// set with one class gives a constant model whose decision value is that label (+1 or -1).
SvmModel trainSvm(const Eigen::Ref<const Eigen::MatrixXd>& X, const std::vector<int>& labels,
                  double C, double gamma);

/// Decision value of each row from a trainSvm(C, gamma) fitted on the rows of the other folds
/// (`folds[i]` in 0..k-1, e.g. from stratifiedFolds). A fold whose training part has one class
/// gives its rows that label (+1 or -1); an empty training part gives 0, as libsvm does.
std::vector<double> outOfFoldDecisionValues(const Eigen::Ref<const Eigen::MatrixXd>& X,
                                            const std::vector<int>& labels,
                                            const std::vector<int>& folds, double C, double gamma);

/// A node classifier: standardise, SVM, Platt sigmoid.
struct ProbabilisticSvm {
    Standardiser standardiser;
    SvmModel svm;
    Sigmoid sigmoid;

    int featureCount() const { return static_cast<int>(standardiser.mean.size()); }
    /// Signed decision value of a raw (unstandardised) feature vector; > 0 means label +1.
    double decisionValue(const Eigen::Ref<const Eigen::VectorXd>& x) const;
    /// P(label +1 | x).
    double probability(const Eigen::Ref<const Eigen::VectorXd>& x) const;
    /// Decision values on an nx by ny grid (rows = y, columns = x) spanning [lo, hi] in the first
    /// two raw features; further features are held at `rest` (or at the training mean when empty).
    Eigen::MatrixXd decisionGrid(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, int nx,
                                 int ny, const Eigen::VectorXd& rest = {}) const;
};

/// Trains a node classifier on raw feature rows: standardise, optional grid search, libsvm, then
/// Platt's sigmoid fitted on out-of-fold decision values from our own stratified 5-fold split
/// seeded with `seed` (deterministic and thread-safe, unlike libsvm's -b 1, which uses rand()).
ProbabilisticSvm trainProbabilisticSvm(const Eigen::Ref<const Eigen::MatrixXd>& X,
                                       const std::vector<int>& labels, const SvmSettings& settings,
                                       uint64_t seed);

} // namespace snapid
