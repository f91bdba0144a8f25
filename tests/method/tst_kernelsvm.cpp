// SPDX-License-Identifier: Apache-2.0
// The precomputed-kernel SMO used inside cross-validation solves the same problem as libsvm:
// its decision values match libsvm's (trainSvm) to within the shared stopping tolerance.
#include "method/Folds.h"
#include "method/KernelSvmSolver.h"
#include "method/Svm.h"

#include <QTest>

#include <cmath>
#include <random>

using namespace snapid;

namespace {

struct Problem {
    Eigen::MatrixXd X;
    std::vector<int> y;
};

// Two overlapping Gaussian classes in 2-D, drawn with our own Box-Muller for reproducibility.
Problem overlapping(int n, double separation, uint64_t seed) {
    std::mt19937_64 rng(seed);
    auto u = [&] { return (static_cast<double>(rng() >> 11) + 0.5) / 9007199254740992.0; };
    auto normal = [&] { return std::sqrt(-2 * std::log(u())) * std::cos(6.283185307179586 * u()); };
    Problem p;
    p.X.resize(n, 2);
    for (int i = 0; i < n; ++i) {
        const int label = i % 3 == 0 ? +1 : -1;
        p.y.push_back(label);
        p.X(i, 0) = normal() + (label > 0 ? separation : 0.0);
        p.X(i, 1) = normal() - (label > 0 ? 0.5 * separation : 0.0);
    }
    return p;
}

} // namespace

class TestKernelSvm : public QObject {
    Q_OBJECT
private slots:
    void matchesLibsvm_data() {
        QTest::addColumn<int>("n");
        QTest::addColumn<double>("separation");
        QTest::addColumn<double>("C");
        QTest::addColumn<double>("gamma");
        QTest::newRow("overlapping, C 1") << 120 << 1.0 << 1.0 << 0.5;
        QTest::newRow("separable, C 10") << 90 << 4.0 << 10.0 << 0.5;
        QTest::newRow("large, C 1, gamma 2") << 300 << 1.5 << 1.0 << 2.0;
        QTest::newRow("tiny") << 8 << 1.0 << 1.0 << 0.5;
    }
    void matchesLibsvm() {
        QFETCH(int, n);
        QFETCH(double, separation);
        QFETCH(double, C);
        QFETCH(double, gamma);
        const Problem train = overlapping(n, separation, 5);
        const Problem test = overlapping(60, separation, 6);
        const SvmModel reference = trainSvm(train.X, train.y, C, gamma);
        KernelSvmWorkspace work;
        const KernelSvmSolution sol = solveKernelSvm(rbfKernelMatrix(train.X, train.X, gamma), train.y, C, work);
        std::vector<double> ours;
        kernelSvmDecisions(rbfKernelMatrix(test.X, train.X, gamma), train.y, sol, ours);
        int signAgreement = 0;
        for (int i = 0; i < test.X.rows(); ++i) {
            const double ref = reference.decisionValue(test.X.row(i).transpose());
            // Both stop at a KKT violation below 1e-3; their decision values agree to that order.
            QVERIFY2(std::abs(ref - ours[static_cast<size_t>(i)]) < 5e-3,
                     qPrintable(QString("point %1: libsvm %2, ours %3").arg(i).arg(ref).arg(ours[static_cast<size_t>(i)])));
            signAgreement += (ref > 0) == (ours[static_cast<size_t>(i)] > 0);
        }
        QVERIFY(signAgreement >= test.X.rows() - 1);
        // Feasibility of the dual solution: box and equality constraint.
        double balance = 0.0;
        for (size_t i = 0; i < sol.alpha.size(); ++i) {
            QVERIFY(sol.alpha[i] >= 0 && sol.alpha[i] <= C);
            balance += train.y[i] * sol.alpha[i];
        }
        QVERIFY(std::abs(balance) < 1e-9);
    }

    void seededStartReachesTheSameSolution() {
        const Problem p = overlapping(150, 1.0, 9);
        const Eigen::MatrixXd K = rbfKernelMatrix(p.X, p.X, 0.5);
        KernelSvmWorkspace work;
        const KernelSvmSolution cold = solveKernelSvm(K, p.y, 1.0, work);
        const KernelSvmSolution warm = solveKernelSvm(K, p.y, 1.0, work, 1e-3, &cold.alpha);
        QVERIFY(warm.iterations < 5); // already optimal
        QVERIFY(std::abs(warm.rho - cold.rho) < 1e-6);
    }

    void kernelMatrixIsTheRbf() {
        Eigen::MatrixXd A(2, 2), B(3, 2);
        A << 0, 0, 1, 2;
        B << 0, 0, 1, 0, 3, 4;
        const Eigen::MatrixXd K = rbfKernelMatrix(A, B, 0.5);
        QCOMPARE(K(0, 0), 1.0);
        QVERIFY(std::abs(K(1, 2) - std::exp(-0.5 * (4 + 4))) < 1e-15);
        const Eigen::MatrixXd S = rbfKernelMatrix(B, B, 0.5);
        QCOMPARE(S(0, 2), S(2, 0));
        QVERIFY(std::abs(S(1, 2) - std::exp(-0.5 * (4 + 16))) < 1e-15);
    }
};

QTEST_APPLESS_MAIN(TestKernelSvm)
#include "tst_kernelsvm.moc"
