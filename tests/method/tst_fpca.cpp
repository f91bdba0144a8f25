// SPDX-License-Identifier: Apache-2.0
// Functional PCA, both forms, against curves built from known orthonormal functions and variances.
#include "method/BSplineBasis.h"
#include "method/Fpca.h"
#include "method/LargestEigenpairs.h"

#include <Eigen/Dense>
#include <QTest>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

using namespace snapid;

namespace {

constexpr double kSpanSeconds = 2.0;
constexpr double kDtSeconds = 0.01;
constexpr int kGridSize = 201;
const double kPi = std::acos(-1.0);

Eigen::VectorXd gridTimes() { return Eigen::VectorXd::LinSpaced(kGridSize, 0.0, kSpanSeconds); }

// sqrt(2/T) sin(k pi t / T): orthonormal in L2 on [0, T], and exactly orthonormal under the
// trapezoid rule on the uniform grid (discrete sine orthogonality, zero at both ends). Odd k only,
// so that every integral is positive and the sign rule's expected answer is +phi_k.
Eigen::VectorXd sineMode(int k) {
    return (std::sqrt(2.0 / kSpanSeconds) * (k * kPi / kSpanSeconds * gridTimes().array()).sin()).matrix();
}

// A mean curve in newtons that is not in the span of the modes.
Eigen::VectorXd meanCurve() {
    const Eigen::ArrayXd t = gridTimes().array();
    return (12.0 + 4.0 * t - 3.0 * (-(t - 1.2).square() / 0.1).exp()).matrix();
}

double trapezoid(const Eigen::VectorXd& values) {
    return kDtSeconds * (values.sum() - 0.5 * (values[0] + values[values.size() - 1]));
}

double l2Distance(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    return std::sqrt(trapezoid((a - b).array().square().matrix()));
}

// Scores (N x count) with mean exactly zero and empirical covariance (divisor N) exactly
// diag(variances): centred random draws, orthonormalised by QR, rescaled.
Eigen::MatrixXd exactScores(int curveCount, const std::vector<double>& variances, unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> normal;
    const int count = static_cast<int>(variances.size());
    Eigen::MatrixXd draws(curveCount, count);
    for (int i = 0; i < curveCount; ++i)
        for (int k = 0; k < count; ++k) draws(i, k) = normal(rng);
    draws.rowwise() -= draws.colwise().mean();
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(draws);
    Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(curveCount, count);
    for (int k = 0; k < count; ++k) q.col(k) *= std::sqrt(curveCount * variances[static_cast<size_t>(k)]);
    return q;
}

struct KnownCurves {
    Eigen::MatrixXd curves; // N x n
    Eigen::MatrixXd scores; // N x K, the true coefficients
    std::vector<Eigen::VectorXd> modes;
    std::vector<double> variances;
};

KnownCurves buildCurves(int curveCount, const std::vector<int>& sineOrders, const std::vector<double>& variances,
                        unsigned seed) {
    KnownCurves known;
    known.variances = variances;
    known.scores = exactScores(curveCount, variances, seed);
    known.curves = meanCurve().transpose().replicate(curveCount, 1);
    for (size_t k = 0; k < sineOrders.size(); ++k) {
        known.modes.push_back(sineMode(sineOrders[k]));
        known.curves += known.scores.col(static_cast<Eigen::Index>(k)) * known.modes.back().transpose();
    }
    return known;
}

FpcaSettings settingsFor(FpcaMethod method, int components) {
    FpcaSettings settings;
    settings.method = method;
    settings.components = components;
    return settings;
}

double maxAbsDifference(const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return (a - b).cwiseAbs().maxCoeff(); }

} // namespace

class TestFpca : public QObject {
    Q_OBJECT
private slots:
    void discreteRecoversKnownModesExactly() {
        const KnownCurves known = buildCurves(60, {1, 3, 5}, {4.0, 1.0, 0.25}, 11);
        const FpcaFit fit = fitFpca(known.curves, kDtSeconds, settingsFor(FpcaMethod::Discrete, 3));
        QCOMPARE(fit.gridSize(), kGridSize);
        QCOMPARE(fit.componentCount(), 3);
        QVERIFY(maxAbsDifference(fit.mean, meanCurve()) < 1e-12);
        const double total = 4.0 + 1.0 + 0.25;
        for (int m = 0; m < 3; ++m) {
            QVERIFY2(std::abs(fit.eigenvalues[m] - known.variances[m]) < 1e-10 * known.variances[m],
                     qPrintable(QString::number(fit.eigenvalues[m], 'g', 17)));
            QVERIFY(std::abs(fit.explainedRatio[m] - known.variances[m] / total) < 1e-12);
            // The sign rule (positive integral) picks +phi_k, not -phi_k.
            QVERIFY2(maxAbsDifference(fit.eigenfunctions.col(m), known.modes[m]) < 1e-9,
                     qPrintable(QStringLiteral("mode %1").arg(m)));
        }
        QVERIFY((fit.scoresOfRows(known.curves) - known.scores).cwiseAbs().maxCoeff() < 1e-9);
    }

    void discreteScoresOfANewCurveAreItsCoefficients() {
        const KnownCurves known = buildCurves(40, {1, 3}, {9.0, 2.0}, 3);
        const FpcaFit fit = fitFpca(known.curves, kDtSeconds, settingsFor(FpcaMethod::Discrete, 2));
        const Eigen::VectorXd fresh = meanCurve() + 1.7 * sineMode(1) - 0.6 * sineMode(3);
        const Eigen::VectorXd scores = fit.scores(fresh);
        QVERIFY(std::abs(scores[0] - 1.7) < 1e-9);
        QVERIFY(std::abs(scores[1] + 0.6) < 1e-9);
        // A direction the training curves never showed scores zero.
        QVERIFY(fit.scores(meanCurve() + 5.0 * sineMode(7)).cwiseAbs().maxCoeff() < 1e-9);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, fit.scores(Eigen::VectorXd::Zero(kGridSize - 1)));
    }

    void discreteUsesEitherSideOfTheEigenproblem() {
        // N < n solves the N x N Gram side, N > n the n x n side; both must give the same answer.
        const KnownCurves few = buildCurves(12, {1, 3}, {3.0, 1.0}, 5);
        const KnownCurves many = buildCurves(300, {1, 3}, {3.0, 1.0}, 5);
        for (const KnownCurves* known : {&few, &many}) {
            const FpcaFit fit = fitFpca(known->curves, kDtSeconds, settingsFor(FpcaMethod::Discrete, 2));
            QVERIFY(std::abs(fit.eigenvalues[0] - 3.0) < 1e-10);
            QVERIFY(std::abs(fit.eigenvalues[1] - 1.0) < 1e-10);
            QVERIFY(maxAbsDifference(fit.eigenfunctions.col(1), sineMode(3)) < 1e-9);
        }
    }

    void bsplineRecoversKnownModes() {
        const KnownCurves known = buildCurves(60, {1, 3, 5}, {4.0, 1.0, 0.25}, 11);
        const FpcaFit fit = fitFpca(known.curves, kDtSeconds, settingsFor(FpcaMethod::BSpline, 3));
        QVERIFY(maxAbsDifference(fit.mean, meanCurve()) < 1e-12); // the raw grid mean
        for (int m = 0; m < 3; ++m) {
            QVERIFY2(std::abs(fit.eigenvalues[m] / known.variances[m] - 1.0) < 0.01,
                     qPrintable(QString::number(fit.eigenvalues[m], 'g', 17)));
            QVERIFY2(l2Distance(fit.eigenfunctions.col(m), known.modes[m]) < 0.01,
                     qPrintable(QString::number(l2Distance(fit.eigenfunctions.col(m), known.modes[m]))));
            // Harmonics are orthonormal in L2 (here by trapezoid on the grid).
            for (int k = 0; k <= m; ++k) {
                const double inner = trapezoid(fit.eigenfunctions.col(m).cwiseProduct(fit.eigenfunctions.col(k)));
                QVERIFY(std::abs(inner - (k == m ? 1.0 : 0.0)) < 1e-4);
            }
        }
        // The smoothed curves still span three modes: the three ratios take all the variance.
        QVERIFY(std::abs(fit.explainedRatio.sum() - 1.0) < 1e-9);
        QVERIFY(fit.explainedRatio[0] > fit.explainedRatio[1] && fit.explainedRatio[1] > fit.explainedRatio[2]);
        QVERIFY(std::abs(fit.explainedRatio[0] - 4.0 / 5.25) < 0.005);

        const Eigen::VectorXd scores = fit.scores(meanCurve() + 1.7 * sineMode(1) - 0.6 * sineMode(3));
        QVERIFY2(std::abs(scores[0] - 1.7) < 0.01 && std::abs(scores[1] + 0.6) < 0.01 && std::abs(scores[2]) < 0.01,
                 qPrintable(QStringLiteral("%1 %2 %3").arg(scores[0]).arg(scores[1]).arg(scores[2])));
    }

    void bsplineProjectionEqualsTheCoefficientSpaceScore() {
        // projection = B'J S: the score of a curve is int xi x_smoothed with x_smoothed = phi'(S x).
        const KnownCurves known = buildCurves(30, {1, 3}, {4.0, 1.0}, 2);
        FpcaSettings settings = settingsFor(FpcaMethod::BSpline, 2);
        const FpcaFit fit = fitFpca(known.curves, kDtSeconds, settings);
        const BSplineBasis basis(settings.basisSize, kSpanSeconds);
        const Eigen::MatrixXd phi = basis.evaluate(gridTimes());
        const Eigen::MatrixXd normal = phi.transpose() * phi + settings.roughnessPenalty * basis.roughness();
        const Eigen::VectorXd fresh = meanCurve() + 0.9 * sineMode(1) + 0.3 * sineMode(5);
        const Eigen::VectorXd coefficients = normal.ldlt().solve(phi.transpose() * (fresh - fit.mean));
        const Eigen::VectorXd harmonicCoefficients0 =
            phi.colPivHouseholderQr().solve(fit.eigenfunctions.col(0)); // xi is exactly in the basis
        const double expected = harmonicCoefficients0.dot(basis.gram() * coefficients);
        QVERIFY(std::abs(fit.scores(fresh)[0] - expected) < 1e-9);
        QVERIFY((fit.scoresOfRows(fresh.transpose()).row(0).transpose() - fit.scores(fresh)).cwiseAbs().maxCoeff() <
                1e-12);
    }

    void bsplineWithoutPenaltyAndLargeBasisApproachesDiscrete() {
        // Smooth but not sine-shaped modes, so neither form is exact by construction.
        const int curveCount = 50;
        const Eigen::ArrayXd t = gridTimes().array();
        const Eigen::VectorXd bump = (-(t - 0.7).square() / 0.08).exp().matrix();
        const Eigen::VectorXd ramp = (t * t * (kSpanSeconds - t)).matrix();
        const Eigen::MatrixXd scores = exactScores(curveCount, {2.0, 0.5}, 9);
        const Eigen::MatrixXd curves = meanCurve().transpose().replicate(curveCount, 1) +
                                       scores.col(0) * bump.transpose() + scores.col(1) * ramp.transpose();
        const FpcaFit discrete = fitFpca(curves, kDtSeconds, settingsFor(FpcaMethod::Discrete, 2));
        FpcaSettings settings = settingsFor(FpcaMethod::BSpline, 2);
        settings.basisSize = 60;
        settings.roughnessPenalty = 0.0;
        const FpcaFit bspline = fitFpca(curves, kDtSeconds, settings);
        for (int m = 0; m < 2; ++m) {
            QVERIFY2(std::abs(bspline.eigenvalues[m] / discrete.eigenvalues[m] - 1.0) < 1e-6,
                     qPrintable(QString::number(bspline.eigenvalues[m] / discrete.eigenvalues[m] - 1.0)));
            QVERIFY2(maxAbsDifference(bspline.eigenfunctions.col(m), discrete.eigenfunctions.col(m)) < 1e-4,
                     qPrintable(QString::number(
                         maxAbsDifference(bspline.eigenfunctions.col(m), discrete.eigenfunctions.col(m)))));
            QVERIFY(std::abs(bspline.explainedRatio[m] - discrete.explainedRatio[m]) < 1e-6);
        }
        QVERIFY((bspline.scoresOfRows(curves) - discrete.scoresOfRows(curves)).cwiseAbs().maxCoeff() < 1e-6);
    }

    void bsplineSmoothsSensorNoise() {
        // White noise of 0.5 N on every grid point: the discrete harmonics carry it, the smoothed
        // ones much less. Same curves for both forms.
        const KnownCurves known = buildCurves(40, {1, 3}, {4.0, 1.0}, 21);
        std::mt19937 rng(4);
        std::normal_distribution<double> noise(0.0, 0.5);
        Eigen::MatrixXd noisy = known.curves;
        for (Eigen::Index i = 0; i < noisy.size(); ++i) noisy.data()[i] += noise(rng);
        const FpcaFit discrete = fitFpca(noisy, kDtSeconds, settingsFor(FpcaMethod::Discrete, 2));
        const FpcaFit bspline = fitFpca(noisy, kDtSeconds, settingsFor(FpcaMethod::BSpline, 2));
        for (int m = 0; m < 2; ++m) {
            const double discreteError = l2Distance(discrete.eigenfunctions.col(m), known.modes[m]);
            const double bsplineError = l2Distance(bspline.eigenfunctions.col(m), known.modes[m]);
            QVERIFY2(bsplineError < 0.6 * discreteError,
                     qPrintable(QStringLiteral("mode %1: bspline %2, discrete %3").arg(m).arg(bsplineError).arg(discreteError)));
        }
        // The noise inflates the discrete total variance; the smoothed curves keep the signal's share.
        QVERIFY(bspline.explainedRatio.sum() > discrete.explainedRatio.sum());
    }

    void signRuleFallsBackToTheLargestValue() {
        // psi = sin x + 0.5 cos 2x, x = 2 pi t / T: zero integral (also under the trapezoid rule),
        // largest magnitude -1.5 at t = 3T/4. The rule must make that value positive.
        const Eigen::ArrayXd x = 2.0 * kPi / kSpanSeconds * gridTimes().array();
        Eigen::VectorXd psi = (x.sin() + 0.5 * (2.0 * x).cos()).matrix();
        psi /= std::sqrt(trapezoid(psi.cwiseAbs2()));
        QVERIFY(std::abs(trapezoid(psi)) < 1e-12);
        const Eigen::MatrixXd scores = exactScores(20, {1.0}, 8);
        for (double direction : {1.0, -1.0}) {
            const Eigen::MatrixXd curves =
                meanCurve().transpose().replicate(20, 1) + direction * scores.col(0) * psi.transpose();
            const FpcaFit fit = fitFpca(curves, kDtSeconds, settingsFor(FpcaMethod::Discrete, 1));
            QVERIFY(fit.eigenfunctions(150, 0) > 0.0); // t = 1.5 s = 3T/4
            QVERIFY(maxAbsDifference(fit.eigenfunctions.col(0), -psi) < 1e-9);
        }
    }

    void signRuleMakesTheIntegralPositive() {
        const KnownCurves known = buildCurves(30, {1, 3}, {2.0, 1.0}, 13);
        for (FpcaMethod method : {FpcaMethod::Discrete, FpcaMethod::BSpline}) {
            // Negating every curve's deviation flips nothing: the sign belongs to the rule.
            const Eigen::MatrixXd mirrored = 2.0 * meanCurve().transpose().replicate(30, 1) - known.curves;
            const FpcaFit fit = fitFpca(known.curves, kDtSeconds, settingsFor(method, 2));
            const FpcaFit mirroredFit = fitFpca(mirrored, kDtSeconds, settingsFor(method, 2));
            for (int m = 0; m < 2; ++m) {
                QVERIFY(trapezoid(fit.eigenfunctions.col(m)) > 0.0);
                QVERIFY(maxAbsDifference(fit.eigenfunctions.col(m), mirroredFit.eigenfunctions.col(m)) < 1e-9);
            }
            QVERIFY((fit.scoresOfRows(known.curves) + mirroredFit.scoresOfRows(mirrored)).cwiseAbs().maxCoeff() < 1e-8);
        }
    }

    void invalidInputThrows() {
        const KnownCurves known = buildCurves(5, {1, 3}, {2.0, 1.0}, 1);
        auto fit = [&](FpcaMethod method, int components, int basisSize = 20, double penalty = 1e-4) {
            FpcaSettings settings = settingsFor(method, components);
            settings.basisSize = basisSize;
            settings.roughnessPenalty = penalty;
            return fitFpca(known.curves, kDtSeconds, settings);
        };
        QCOMPARE(fit(FpcaMethod::Discrete, 4).componentCount(), 4); // p = N - 1 is the most allowed
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, fit(FpcaMethod::Discrete, 5));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, fit(FpcaMethod::BSpline, 5));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, fit(FpcaMethod::Discrete, 0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, fit(FpcaMethod::BSpline, 2, 3));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, fit(FpcaMethod::BSpline, 2, kGridSize + 1));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, fit(FpcaMethod::BSpline, 2, 20, -1.0));
        QCOMPARE(fit(FpcaMethod::BSpline, 4, 4).componentCount(), 4); // p = basis size = 4
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 fitFpca(known.curves.topRows(1), kDtSeconds, settingsFor(FpcaMethod::Discrete, 1)));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 fitFpca(known.curves, 0.0, settingsFor(FpcaMethod::Discrete, 1)));
        Eigen::MatrixXd broken = known.curves;
        broken(2, 40) = std::nan("");
        try {
            fitFpca(broken, kDtSeconds, settingsFor(FpcaMethod::Discrete, 1));
            QFAIL("a NaN must be rejected");
        } catch (const std::invalid_argument& error) {
            QVERIFY2(QString(error.what()).contains(QStringLiteral("curve 2, grid point 40")), error.what());
        }
    }

    void pMoreThanBasisSizeThrows() {
        const KnownCurves known = buildCurves(50, {1, 3}, {2.0, 1.0}, 1);
        FpcaSettings settings = settingsFor(FpcaMethod::BSpline, 5);
        settings.basisSize = 4;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, fitFpca(known.curves, kDtSeconds, settings));
    }

    void identicalCurvesGiveZeroVarianceNotNaN() {
        const Eigen::MatrixXd same = meanCurve().transpose().replicate(10, 1);
        for (FpcaMethod method : {FpcaMethod::Discrete, FpcaMethod::BSpline}) {
            const FpcaFit fit = fitFpca(same, kDtSeconds, settingsFor(method, 2));
            QVERIFY(fit.eigenvalues.cwiseAbs().maxCoeff() < 1e-12);
            QCOMPARE(fit.explainedRatio.sum(), 0.0);
            QVERIFY(fit.projection.allFinite());
            QVERIFY(fit.scores(meanCurve()).cwiseAbs().maxCoeff() < 1e-9);
        }
    }

    void bsplineBasisIsAPartitionOfUnityWithExactIntegrals() {
        const BSplineBasis basis(8, kSpanSeconds);
        const Eigen::MatrixXd values = basis.evaluate(gridTimes());
        QVERIFY((values.rowwise().sum().array() - 1.0).abs().maxCoeff() < 1e-14);
        QCOMPARE(values(0, 0), 1.0);
        QCOMPARE(values(kGridSize - 1, 7), 1.0);
        // Sum of all Gram entries = integral of (sum phi)^2 = T; curvature of a linear function is 0:
        // the knot-abscissa coefficients (Greville points) reproduce t, so R g = 0.
        QVERIFY(std::abs(basis.gram().sum() - kSpanSeconds) < 1e-13);
        Eigen::VectorXd greville(8);
        const double h = kSpanSeconds / 5.0;
        const std::vector<double> knots = {0, 0, 0, 0, h, 2 * h, 3 * h, 4 * h, kSpanSeconds, kSpanSeconds, kSpanSeconds, kSpanSeconds};
        for (int k = 0; k < 8; ++k) greville[k] = (knots[k + 1] + knots[k + 2] + knots[k + 3]) / 3.0;
        QVERIFY((values * greville - gridTimes()).cwiseAbs().maxCoeff() < 1e-13);
        QVERIFY((basis.roughness() * greville).cwiseAbs().maxCoeff() < 1e-10);
        // Curvature of t^2 is 2 everywhere: integral of (D2 x)^2 = 4 T. t^2 by least squares on a
        // fine grid is reproduced exactly by a cubic spline.
        const Eigen::VectorXd fine = Eigen::VectorXd::LinSpaced(1001, 0.0, kSpanSeconds);
        const Eigen::MatrixXd phiFine = basis.evaluate(fine);
        const Eigen::VectorXd square = phiFine.colPivHouseholderQr().solve(fine.cwiseAbs2());
        QVERIFY(std::abs(square.dot(basis.roughness() * square) - 4.0 * kSpanSeconds) < 1e-8);
        QVERIFY(((basis.evaluate(fine, 2) * square).array() - 2.0).abs().maxCoeff() < 1e-8);
    }

    void largestEigenpairsHandleRepeatedEigenvalues() {
        // Planted spectrum 5, 5, 3, then small values, in a random orthonormal basis.
        const int n = 60;
        std::mt19937 rng(17);
        std::normal_distribution<double> normal;
        Eigen::MatrixXd draws(n, n);
        for (Eigen::Index i = 0; i < draws.size(); ++i) draws.data()[i] = normal(rng);
        const Eigen::MatrixXd q = Eigen::HouseholderQR<Eigen::MatrixXd>(draws).householderQ();
        Eigen::VectorXd spectrum = Eigen::VectorXd::LinSpaced(n, 0.0, 1.0);
        spectrum[n - 1] = 5.0;
        spectrum[n - 2] = 5.0;
        spectrum[n - 3] = 3.0;
        const Eigen::MatrixXd symmetric = q * spectrum.asDiagonal() * q.transpose();
        Eigen::MatrixXd lowerOnly = symmetric;
        lowerOnly.triangularView<Eigen::StrictlyUpper>().setConstant(1e3); // must not be read
        const Eigenpairs pairs = largestEigenpairs(lowerOnly, 3);
        QVERIFY(std::abs(pairs.values[0] - 5.0) < 1e-12 && std::abs(pairs.values[1] - 5.0) < 1e-12);
        QVERIFY(std::abs(pairs.values[2] - 3.0) < 1e-12);
        QVERIFY((pairs.vectors.transpose() * pairs.vectors - Eigen::MatrixXd::Identity(3, 3)).cwiseAbs().maxCoeff() <
                1e-12);
        for (int m = 0; m < 3; ++m)
            QVERIFY((symmetric * pairs.vectors.col(m) - pairs.values[m] * pairs.vectors.col(m)).norm() < 1e-11);
        // The third is unique: it must be +-q's column of eigenvalue 3.
        QVERIFY(std::abs(std::abs(pairs.vectors.col(2).dot(q.col(n - 3))) - 1.0) < 1e-12);
    }
};

QTEST_APPLESS_MAIN(TestFpca)
#include "tst_fpca.moc"
