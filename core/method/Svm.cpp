// SPDX-License-Identifier: Apache-2.0
// Binary C-SVC with an RBF kernel on top of libsvm, with deterministic Platt probabilities.
//
// Why our own Platt step: libsvm's -b 1 draws its 5-fold split with C rand(), which is neither
// seedable per call nor thread-safe (libsvm's svm.cpp, svm_binary_svc_probability). We keep
// libsvm for the SMO solve only (probability = 0, which never touches rand()) and do the
// cross-validated decision values and sigmoid_train ourselves with a seeded split
// (core/method/Folds.h), following the recipe of section 6 ("fit Platt on out-of-fold values").
#include "method/Svm.h"

#include "method/Folds.h"

#include <svm.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>

namespace snapid {

namespace {

constexpr double kSolverTolerance = 1e-3; // libsvm -e default
constexpr double kKernelCacheMegabytes = 4.0;
constexpr double kMinProbability = 1e-7; // libsvm's clip in svm_predict_probability
constexpr int kPlattFolds = 5;           // libsvm's svm_binary_svc_probability

// sigmoid_train constants (Lin, Lin & Weng 2007, section 5.1 of the reference).
constexpr int kSigmoidMaxIterations = 100;
constexpr double kSigmoidHessianRidge = 1e-12;
constexpr double kSigmoidMinStep = 1e-10;
constexpr double kSigmoidGradientTolerance = 1e-5;
constexpr double kArmijoFraction = 1e-4;

// Standardised vectors up to this length stay on the stack in ProbabilisticSvm::decisionValue.
constexpr Eigen::Index kStackFeatureLimit = 64;

void discardLibsvmOutput(const char*) {}

// libsvm prints progress through one global function pointer. Setting it once, before any
// training, keeps concurrent trainSvm calls from racing on that global.
void silenceLibsvmOnce()
{
    static std::once_flag silenced;
    std::call_once(silenced, [] { svm_set_print_string_function(&discardLibsvmOutput); });
}

struct LibsvmModelDeleter {
    void operator()(svm_model* model) const { svm_free_and_destroy_model(&model); }
};

// P(+1 | z) = 1 / (1 + exp(z)), written so that exp never overflows.
double positiveProbabilityOfMargin(double z)
{
    if (z >= 0.0) {
        const double e = std::exp(-z);
        return e / (1.0 + e);
    }
    return 1.0 / (1.0 + std::exp(z));
}

double softplus(double u)
{
    return u > 0.0 ? u + std::log1p(std::exp(-u)) : std::log1p(std::exp(u));
}

// softplus(u + du) - softplus(u) with softplus(u) = log(1 + e^u), accurate for small du:
// log1p(expm1(du) * logistic(u)). Near Platt's optimum a Newton step lowers F by far less than
// one ulp of F itself (F ~ 0.5 n): summing F before and after, as libsvm does, cancels to noise,
// its Armijo test fails and the fit stops with |g| well above 1e-5 for n in the thousands.
// `logisticU` is logistic(u), which the caller already has (see fitSigmoid).
double softplusChange(double u, double du, double logisticU)
{
    if (std::abs(du) > 1.0)
        return softplus(u + du) - softplus(u);
    return std::log1p(std::expm1(du) * logisticU);
}

// P(+1 | z) and 1 - P(+1 | z), each computed as positiveProbabilityOfMargin(z) and (-z) would,
// from their one shared exponential exp(-|z|).
struct MarginProbabilities {
    double positive, negative;
};
MarginProbabilities marginProbabilities(double z)
{
    const bool nonNegative = z >= 0.0;
    const double e = std::exp(nonNegative ? -z : z);
    const double small = e / (1.0 + e), large = 1.0 / (1.0 + e);
    return nonNegative ? MarginProbabilities{small, large} : MarginProbabilities{large, small};
}

Eigen::MatrixXd selectRows(const Eigen::Ref<const Eigen::MatrixXd>& X, const std::vector<int>& rows)
{
    Eigen::MatrixXd selected(static_cast<Eigen::Index>(rows.size()), X.cols());
    for (std::size_t r = 0; r < rows.size(); ++r)
        selected.row(static_cast<Eigen::Index>(r)) = X.row(rows[r]);
    return selected;
}

void checkBinaryLabels(const std::vector<int>& labels, Eigen::Index rowCount, const char* where)
{
    if (static_cast<Eigen::Index>(labels.size()) != rowCount)
        throw std::invalid_argument(std::string(where) + ": " + std::to_string(labels.size()) +
                                    " labels for " + std::to_string(rowCount) + " rows");
    for (std::size_t i = 0; i < labels.size(); ++i)
        if (labels[i] != 1 && labels[i] != -1)
            throw std::invalid_argument(std::string(where) + ": label " +
                                        std::to_string(labels[i]) + " at row " +
                                        std::to_string(i) + " is not +1 or -1");
}

// Mean of the per-class recalls of hard predictions sign(f) (0 counts as -1, as in libsvm);
// a class absent from `labels` is left out of the mean.
double balancedAccuracy(const std::vector<double>& decisionValues, const std::vector<int>& labels)
{
    int positives = 0, negatives = 0, truePositives = 0, trueNegatives = 0;
    for (std::size_t i = 0; i < labels.size(); ++i) {
        const bool predictedPositive = decisionValues[i] > 0.0;
        if (labels[i] > 0) {
            ++positives;
            truePositives += predictedPositive ? 1 : 0;
        } else {
            ++negatives;
            trueNegatives += predictedPositive ? 0 : 1;
        }
    }
    if (positives == 0 || negatives == 0)
        return positives > 0 ? double(truePositives) / positives
                             : (negatives > 0 ? double(trueNegatives) / negatives : 0.0);
    return 0.5 * (double(truePositives) / positives + double(trueNegatives) / negatives);
}

std::vector<double> sortedUnique(std::vector<double> values)
{
    std::sort(values.begin(), values.end());
    values.erase(std::unique(values.begin(), values.end()), values.end());
    return values;
}

} // namespace

// ---------------------------------------------------------------------------------------------
// Standardiser: population standard deviation (divide by n), like sklearn's StandardScaler and
// R's scale() applied by e1071 up to the n/(n-1) factor (reference section 5.3).

Standardiser Standardiser::fit(const Eigen::Ref<const Eigen::MatrixXd>& rows)
{
    if (rows.rows() == 0)
        throw std::invalid_argument("Standardiser::fit: no training rows");
    Standardiser standardiser;
    standardiser.mean = rows.colwise().mean().transpose();
    const Eigen::ArrayXd variance =
        (rows.rowwise() - standardiser.mean.transpose()).array().square().colwise().sum().transpose() /
        double(rows.rows());
    standardiser.scale.resize(rows.cols());
    for (Eigen::Index j = 0; j < rows.cols(); ++j) {
        const double std = std::sqrt(variance[j]);
        // A constant column leaves only rounding noise of the mean (~1e-16 |mean|): treat it as
        // constant and keep it unscaled, so it maps to 0 instead of noise / noise.
        const bool constant = !(std > 1e-12 * std::abs(standardiser.mean[j]));
        standardiser.scale[j] = constant ? 1.0 : std;
    }
    return standardiser;
}

Eigen::VectorXd Standardiser::apply(const Eigen::Ref<const Eigen::VectorXd>& x) const
{
    if (x.size() != mean.size())
        throw std::invalid_argument("Standardiser::apply: vector of " + std::to_string(x.size()) +
                                    " features, fitted on " + std::to_string(mean.size()));
    return (x - mean).cwiseQuotient(scale);
}

Eigen::MatrixXd Standardiser::applyRows(const Eigen::Ref<const Eigen::MatrixXd>& rows) const
{
    if (rows.cols() != mean.size())
        throw std::invalid_argument("Standardiser::applyRows: rows of " +
                                    std::to_string(rows.cols()) + " features, fitted on " +
                                    std::to_string(mean.size()));
    return ((rows.rowwise() - mean.transpose()).array().rowwise() / scale.transpose().array())
        .matrix();
}

// ---------------------------------------------------------------------------------------------
// Platt sigmoid

double Sigmoid::probability(double decisionValue) const
{
    const double p = positiveProbabilityOfMargin(A * decisionValue + B);
    return std::clamp(p, kMinProbability, 1.0 - kMinProbability);
}

// Lin, Lin & Weng (2007), as in libsvm's sigmoid_train (reference section 5.1):
// - Platt's regularised targets t+ = (N+ + 1)/(N+ + 2), t- = 1/(N- + 2) keep the minimiser finite
//   even for separable decision values;
// - start at A = 0, B = log((N- + 1)/(N+ + 1)), the prior log-odds with the same +1 smoothing;
// - minimise F(A, B) = sum t_i z_i + log(1 + exp(-z_i)), z_i = A f_i + B, never exponentiating
//   a positive number;
// - Newton steps on (A, B) with the Hessian ridged by 1e-12 (it is singular when all f_i agree),
//   Armijo backtracking from step 1 by halving, giving up below step 1e-10; unlike libsvm we
//   evaluate the Armijo test on the change of F summed term by term, not on F before and after
//   (same test in exact arithmetic; see softplusChange for why it matters at large n);
// - stop when both gradient components are below 1e-5, or after 100 iterations.
Sigmoid fitSigmoid(const std::vector<double>& decisionValues, const std::vector<int>& labels)
{
    if (decisionValues.size() != labels.size())
        throw std::invalid_argument("fitSigmoid: " + std::to_string(decisionValues.size()) +
                                    " decision values for " + std::to_string(labels.size()) +
                                    " labels");
    const std::size_t n = labels.size();
    const auto positives = static_cast<double>(
        std::count_if(labels.begin(), labels.end(), [](int label) { return label > 0; }));
    const double negatives = static_cast<double>(n) - positives;

    const double targetPositive = (positives + 1.0) / (positives + 2.0);
    const double targetNegative = 1.0 / (negatives + 2.0);
    std::vector<double> target(n);
    for (std::size_t i = 0; i < n; ++i)
        target[i] = labels[i] > 0 ? targetPositive : targetNegative;

    // F(A + step dA, B + step dB) - F(A, B), summed term by term (see softplusChange): the
    // Armijo test below is libsvm's "F_new < F + 1e-4 step g.d", evaluated on the change itself.
    // logistic(-z_i) at the current point is P(+1 | z_i), kept from the gradient loop: the line
    // search tries several steps from the same point.
    std::vector<double> probability(n);
    const auto objectiveChange = [&](double a, double b, double stepA, double stepB) {
        double change = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            const double z = a * decisionValues[i] + b;
            const double dz = stepA * decisionValues[i] + stepB;
            change += target[i] * dz + softplusChange(-z, -dz, probability[i]);
        }
        return change;
    };

    Sigmoid sigmoid;
    sigmoid.A = 0.0;
    sigmoid.B = std::log((negatives + 1.0) / (positives + 1.0));
    for (int iteration = 0; iteration < kSigmoidMaxIterations; ++iteration) {
        double gradientA = 0.0, gradientB = 0.0;
        double hessianAA = kSigmoidHessianRidge, hessianBB = kSigmoidHessianRidge, hessianAB = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            const double f = decisionValues[i];
            const double z = sigmoid.A * f + sigmoid.B;
            const auto [p, q] = marginProbabilities(z); // q = 1 - p without cancellation
            probability[i] = p;
            const double curvature = p * q;
            hessianAA += f * f * curvature;
            hessianBB += curvature;
            hessianAB += f * curvature;
            const double residual = target[i] - p; // dF/dz_i
            gradientA += f * residual;
            gradientB += residual;
        }
        if (std::abs(gradientA) < kSigmoidGradientTolerance &&
            std::abs(gradientB) < kSigmoidGradientTolerance)
            break;

        const double determinant = hessianAA * hessianBB - hessianAB * hessianAB;
        const double stepA = -(hessianBB * gradientA - hessianAB * gradientB) / determinant;
        const double stepB = -(hessianAA * gradientB - hessianAB * gradientA) / determinant;
        const double slope = gradientA * stepA + gradientB * stepB; // < 0: a descent direction

        bool accepted = false;
        for (double step = 1.0; step >= kSigmoidMinStep; step *= 0.5) {
            const double change =
                objectiveChange(sigmoid.A, sigmoid.B, step * stepA, step * stepB);
            if (change < kArmijoFraction * step * slope) {
                sigmoid.A += step * stepA;
                sigmoid.B += step * stepB;
                accepted = true;
                break;
            }
        }
        if (!accepted)
            break; // libsvm's "Line search fails": keep the best point found
    }
    return sigmoid;
}

// ---------------------------------------------------------------------------------------------
// SvmModel and trainSvm

double SvmModel::decisionValue(const Eigen::Ref<const Eigen::VectorXd>& x) const
{
    const Eigen::Index supportCount = supportVectors.rows();
    const Eigen::Index featureCount = supportVectors.cols();
    if (supportCount > 0 && x.size() != featureCount)
        throw std::invalid_argument("SvmModel::decisionValue: vector of " +
                                    std::to_string(x.size()) + " features, model has " +
                                    std::to_string(featureCount));
    // Same order of operations as libsvm's k_function / svm_predict_values: squared distance
    // summed over features, then coefficient-weighted kernel values summed over support vectors.
    double sum = 0.0;
    for (Eigen::Index i = 0; i < supportCount; ++i) {
        double squaredDistance = 0.0;
        for (Eigen::Index j = 0; j < featureCount; ++j) {
            const double difference = x[j] - supportVectors(i, j);
            squaredDistance += difference * difference;
        }
        sum += coefficients[i] * std::exp(-gamma * squaredDistance);
    }
    return sum - rho;
}

namespace {

void checkTrainingInput(const Eigen::Ref<const Eigen::MatrixXd>& X, const std::vector<int>& labels, double C,
                        double gamma)
{
    checkBinaryLabels(labels, X.rows(), "trainSvm");
    if (X.rows() == 0)
        throw std::invalid_argument("trainSvm: no training rows");
    if (!(C > 0.0) || !(gamma > 0.0))
        throw std::invalid_argument("trainSvm: C = " + std::to_string(C) + " and gamma = " +
                                    std::to_string(gamma) + " must both be > 0");
}

// libsvm's sparse rows; every feature is stored (zeros too) so the rows are exactly X's.
// `problem` points into the vectors, so this stays where it was built.
struct LibsvmProblem {
    LibsvmProblem(const Eigen::Ref<const Eigen::MatrixXd>& X, const std::vector<int>& labels)
        : nodes(static_cast<std::size_t>(X.rows() * (X.cols() + 1))),
          rows(static_cast<std::size_t>(X.rows())),
          targets(static_cast<std::size_t>(X.rows()))
    {
        const Eigen::Index n = X.rows();
        const Eigen::Index d = X.cols();
        for (Eigen::Index i = 0; i < n; ++i) {
            svm_node* row = &nodes[static_cast<std::size_t>(i * (d + 1))];
            for (Eigen::Index j = 0; j < d; ++j)
                row[j] = svm_node{static_cast<int>(j + 1), X(i, j)};
            row[d] = svm_node{-1, 0.0};
            rows[static_cast<std::size_t>(i)] = row;
            targets[static_cast<std::size_t>(i)] = double(labels[static_cast<std::size_t>(i)]);
        }
        problem.l = static_cast<int>(n);
        problem.y = targets.data();
        problem.x = rows.data();
    }
    LibsvmProblem(const LibsvmProblem&) = delete;
    LibsvmProblem& operator=(const LibsvmProblem&) = delete;

    std::vector<svm_node> nodes;
    std::vector<svm_node*> rows;
    std::vector<double> targets;
    svm_problem problem{};
};

svm_parameter rbfClassifierParameters(double C, double gamma)
{
    svm_parameter parameter{};
    parameter.svm_type = C_SVC;
    parameter.kernel_type = RBF;
    parameter.degree = 3;
    parameter.gamma = gamma;
    parameter.coef0 = 0.0;
    parameter.cache_size = kKernelCacheMegabytes;
    parameter.eps = kSolverTolerance;
    parameter.C = C;
    parameter.nr_weight = 0;
    parameter.weight_label = nullptr;
    parameter.weight = nullptr;
    parameter.nu = 0.5;
    parameter.p = 0.1;
    parameter.shrinking = 1;
    parameter.probability = 0;
    return parameter;
}

/// Copies libsvm's support vectors (rows of X), coefficients and rho into `model`.
void copySolution(const svm_model& trained, const Eigen::Ref<const Eigen::MatrixXd>& X, SvmModel& model)
{
    // libsvm's binary decision is "> 0 means label[0]". Labels are ordered by first occurrence,
    // and since 3.17 a -1/+1 pair is swapped so that label[0] = +1 (reference 5.2); we still
    // check, so that "> 0 means +1" holds with any libsvm.
    const double orientation = trained.label[0] == 1 ? 1.0 : -1.0;
    const int supportCount = trained.l;
    model.supportVectors.resize(supportCount, X.cols());
    model.coefficients.resize(supportCount);
    model.supportIndices.resize(static_cast<std::size_t>(supportCount));
    for (int s = 0; s < supportCount; ++s) {
        const int trainingRow = trained.sv_indices[s] - 1; // libsvm counts from 1
        model.supportIndices[static_cast<std::size_t>(s)] = trainingRow;
        model.supportVectors.row(s) = X.row(trainingRow);
        model.coefficients[s] = orientation * trained.sv_coef[0][s];
    }
    model.rho = orientation * trained.rho[0];
}

} // namespace

SvmModel trainSvm(const Eigen::Ref<const Eigen::MatrixXd>& X, const std::vector<int>& labels,
                  double C, double gamma)
{
    checkTrainingInput(X, labels, C, gamma);
    SvmModel model;
    model.C = C;
    model.gamma = gamma;

    // One class: libsvm would return a model that always predicts it; we make that explicit as
    // decision = 0 - rho = label, with no support vectors (as in libsvm's CV for such folds).
    const bool oneClass = std::all_of(labels.begin(), labels.end(),
                                      [&](int label) { return label == labels.front(); });
    if (oneClass) {
        model.supportVectors.resize(0, X.cols());
        model.coefficients.resize(0);
        model.rho = -double(labels.front());
        return model;
    }

    silenceLibsvmOnce();
    LibsvmProblem libsvm(X, labels);
    svm_parameter parameter = rbfClassifierParameters(C, gamma);
    if (const char* problemWithParameters = svm_check_parameter(&libsvm.problem, &parameter))
        throw std::invalid_argument(std::string("trainSvm: libsvm rejects the parameters: ") +
                                    problemWithParameters);

    // The model's SV pointers alias `libsvm.nodes` (free_sv = 0), so it must die before them; the
    // unique_ptr declared after `libsvm` guarantees that, also when a copy below throws.
    const std::unique_ptr<svm_model, LibsvmModelDeleter> trained(svm_train(&libsvm.problem, &parameter));
    if (!trained || trained->nr_class != 2)
        throw std::runtime_error("trainSvm: libsvm returned no two-class model");
    copySolution(*trained, X, model);
    return model;
}

std::vector<double> outOfFoldDecisionValues(const Eigen::Ref<const Eigen::MatrixXd>& X,
                                            const std::vector<int>& labels,
                                            const std::vector<int>& folds, double C, double gamma)
{
    checkBinaryLabels(labels, X.rows(), "outOfFoldDecisionValues");
    if (folds.size() != labels.size())
        throw std::invalid_argument("outOfFoldDecisionValues: " + std::to_string(folds.size()) +
                                    " fold indices for " + std::to_string(labels.size()) +
                                    " rows");
    const int foldCount = folds.empty() ? 0 : *std::max_element(folds.begin(), folds.end()) + 1;
    std::vector<double> values(labels.size(), 0.0);
    for (int fold = 0; fold < foldCount; ++fold) {
        std::vector<int> trainingRows, heldOutRows;
        std::vector<int> trainingLabels;
        for (std::size_t i = 0; i < folds.size(); ++i) {
            if (folds[i] == fold) {
                heldOutRows.push_back(static_cast<int>(i));
            } else {
                trainingRows.push_back(static_cast<int>(i));
                trainingLabels.push_back(labels[i]);
            }
        }
        if (heldOutRows.empty() || trainingRows.empty())
            continue; // nothing to predict, or nothing to learn from: value stays 0 (as libsvm)
        // A one-class training part gives a constant model: held-out values +1 or -1, as libsvm.
        const SvmModel foldModel = trainSvm(selectRows(X, trainingRows), trainingLabels, C, gamma);
        Eigen::VectorXd point(X.cols()); // one contiguous buffer for all held-out rows
        for (int row : heldOutRows) {
            point = X.row(row).transpose();
            values[static_cast<std::size_t>(row)] = foldModel.decisionValue(point);
        }
    }
    return values;
}

// ---------------------------------------------------------------------------------------------
// ProbabilisticSvm

double ProbabilisticSvm::decisionValue(const Eigen::Ref<const Eigen::VectorXd>& x) const
{
    const Eigen::Index d = featureCount();
    if (x.size() != d)
        throw std::invalid_argument("ProbabilisticSvm::decisionValue: vector of " +
                                    std::to_string(x.size()) + " features, node has " +
                                    std::to_string(d));
    if (d > kStackFeatureLimit)
        return svm.decisionValue(standardiser.apply(x));
    // The online path calls this per sample: standardise into a stack buffer, no allocation.
    std::array<double, kStackFeatureLimit> buffer;
    Eigen::Map<Eigen::VectorXd> standardised(buffer.data(), d);
    standardised = (x - standardiser.mean).cwiseQuotient(standardiser.scale);
    return svm.decisionValue(standardised);
}

double ProbabilisticSvm::probability(const Eigen::Ref<const Eigen::VectorXd>& x) const
{
    return sigmoid.probability(decisionValue(x));
}

Eigen::MatrixXd ProbabilisticSvm::decisionGrid(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                                               int nx, int ny, const Eigen::VectorXd& rest) const
{
    const Eigen::Index d = featureCount();
    if (d < 2)
        throw std::invalid_argument("ProbabilisticSvm::decisionGrid: needs two features, node has " +
                                    std::to_string(d));
    if (nx < 1 || ny < 1)
        throw std::invalid_argument("ProbabilisticSvm::decisionGrid: grid " + std::to_string(nx) +
                                    " x " + std::to_string(ny) + " is empty");
    // `rest` holds either features 2..d-1 or a full d-vector whose first two entries are ignored.
    Eigen::VectorXd point = standardiser.mean;
    if (rest.size() == d - 2 && d > 2)
        point.tail(d - 2) = rest;
    else if (rest.size() == d)
        point.tail(d - 2) = rest.tail(d - 2);
    else if (rest.size() != 0)
        throw std::invalid_argument("ProbabilisticSvm::decisionGrid: rest has " +
                                    std::to_string(rest.size()) + " values, expected " +
                                    std::to_string(d - 2) + " or " + std::to_string(d));

    const auto coordinate = [](double from, double to, int index, int count) {
        return count == 1 ? from : from + (to - from) * double(index) / double(count - 1);
    };
    Eigen::MatrixXd grid(ny, nx);
    for (int r = 0; r < ny; ++r) {
        point[1] = coordinate(lo[1], hi[1], r, ny);
        for (int c = 0; c < nx; ++c) {
            point[0] = coordinate(lo[0], hi[0], c, nx);
            grid(r, c) = decisionValue(point);
        }
    }
    return grid;
}

// Standardise on all training rows, pick (C, gamma), train, then fit Platt on out-of-fold
// decision values. The grid search standardises once on the whole training set (not per fold):
// the scale is a per-node preprocessing of the training data, and sharing it keeps the search
// cheap; the fPCA is the place where per-fold refitting matters (reference section 4.5).
ProbabilisticSvm trainProbabilisticSvm(const Eigen::Ref<const Eigen::MatrixXd>& X,
                                       const std::vector<int>& labels, const SvmSettings& settings,
                                       uint64_t seed)
{
    checkBinaryLabels(labels, X.rows(), "trainProbabilisticSvm");
    if (X.rows() == 0)
        throw std::invalid_argument("trainProbabilisticSvm: no training rows");

    ProbabilisticSvm node;
    node.standardiser = Standardiser::fit(X);
    const Eigen::MatrixXd standardised = node.standardiser.applyRows(X);

    double C = settings.C;
    double gamma = settings.gamma;
    const bool bothClasses =
        std::any_of(labels.begin(), labels.end(), [&](int l) { return l != labels.front(); });
    const std::vector<double> gridC = sortedUnique(settings.gridC);
    const std::vector<double> gridGamma = sortedUnique(settings.gridGamma);
    if (settings.gridSearch && bothClasses && !gridC.empty() && !gridGamma.empty()) {
        // Ascending C, then ascending gamma, replacing only on a clear improvement: ties go to
        // the smaller C, then the smaller gamma (the smoother boundary).
        constexpr double kTieTolerance = 1e-12;
        const std::vector<int> gridFolds = stratifiedFolds(labels, settings.gridFolds, seed);
        double bestAccuracy = -1.0;
        for (double candidateC : gridC) {
            for (double candidateGamma : gridGamma) {
                const double accuracy = balancedAccuracy(
                    outOfFoldDecisionValues(standardised, labels, gridFolds, candidateC,
                                            candidateGamma),
                    labels);
                if (accuracy > bestAccuracy + kTieTolerance) {
                    bestAccuracy = accuracy;
                    C = candidateC;
                    gamma = candidateGamma;
                }
            }
        }
    }

    node.svm = trainSvm(standardised, labels, C, gamma);
    const std::vector<int> plattFolds = stratifiedFolds(labels, kPlattFolds, seed);
    node.sigmoid =
        fitSigmoid(outOfFoldDecisionValues(standardised, labels, plattFolds, C, gamma), labels);
    return node;
}

} // namespace snapid
