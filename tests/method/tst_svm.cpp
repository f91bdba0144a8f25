// SPDX-License-Identifier: Apache-2.0
// libsvm wrapper and Platt probabilities: agreement with Debian's svm-train/svm-predict,
// deterministic and thread-safe probabilities, sigmoid fitting, and the model's conventions.
#include "method/Svm.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>

using namespace snapid;

namespace {

struct LabelledRows {
    Eigen::MatrixXd X;
    std::vector<int> labels;
};

std::string fixturePath(const std::string& name)
{
    return std::string(SNAPID_TEST_DATA) + "/" + name;
}

// Dense rows of a libsvm-format file ("label index:value ...", indices from 1).
LabelledRows readLibsvmRows(const std::string& name, int featureCount)
{
    std::ifstream in(fixturePath(name));
    if (!in)
        throw std::runtime_error("cannot open fixture " + name);
    std::vector<std::vector<double>> rows;
    LabelledRows data;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty())
            continue;
        std::istringstream fields(line);
        double label = 0;
        fields >> label;
        data.labels.push_back(label > 0 ? 1 : -1);
        std::vector<double> row(std::size_t(featureCount), 0.0);
        std::string pair;
        while (fields >> pair) {
            const auto colon = pair.find(':');
            row[std::size_t(std::stoi(pair.substr(0, colon)) - 1)] = std::stod(pair.substr(colon + 1));
        }
        rows.push_back(row);
    }
    data.X.resize(Eigen::Index(rows.size()), featureCount);
    for (std::size_t i = 0; i < rows.size(); ++i)
        for (int j = 0; j < featureCount; ++j)
            data.X(Eigen::Index(i), j) = rows[i][std::size_t(j)];
    return data;
}

// An svm-train model file, parsed without libsvm.
struct ReferenceModel {
    double gamma = 0;
    double rho = 0;
    std::vector<int> labelOrder;
    Eigen::MatrixXd supportVectors;
    Eigen::VectorXd coefficients;

    // libsvm's rule: sum coef K - rho > 0 means labelOrder[0]; returned with > 0 meaning +1.
    double decisionValue(const Eigen::VectorXd& x) const {
        double sum = 0;
        for (Eigen::Index i = 0; i < supportVectors.rows(); ++i)
            sum += coefficients[i] * std::exp(-gamma * (supportVectors.row(i).transpose() - x).squaredNorm());
        return (labelOrder.at(0) == 1 ? 1.0 : -1.0) * (sum - rho);
    }
};

ReferenceModel readSvmTrainModel(const std::string& name, int featureCount)
{
    std::ifstream in(fixturePath(name));
    if (!in)
        throw std::runtime_error("cannot open fixture " + name);
    ReferenceModel model;
    std::string line;
    int totalSv = 0;
    while (std::getline(in, line) && line != "SV") {
        std::istringstream fields(line);
        std::string key;
        fields >> key;
        if (key == "gamma")
            fields >> model.gamma;
        else if (key == "rho")
            fields >> model.rho;
        else if (key == "total_sv")
            fields >> totalSv;
        else if (key == "label")
            for (int label; fields >> label;)
                model.labelOrder.push_back(label);
    }
    model.supportVectors = Eigen::MatrixXd::Zero(totalSv, featureCount);
    model.coefficients.resize(totalSv);
    for (int s = 0; s < totalSv && std::getline(in, line); ++s) {
        std::istringstream fields(line);
        fields >> model.coefficients[s];
        std::string pair;
        while (fields >> pair) {
            const auto colon = pair.find(':');
            model.supportVectors(s, std::stoi(pair.substr(0, colon)) - 1) =
                std::stod(pair.substr(colon + 1));
        }
    }
    return model;
}

std::vector<int> readPredictedLabels(const std::string& name)
{
    std::ifstream in(fixturePath(name));
    std::vector<int> labels;
    for (double label; in >> label;)
        labels.push_back(label > 0 ? 1 : -1);
    return labels;
}

// Two well separated blobs in the first feature; further features are noise.
LabelledRows separatedBlobs(int perClass, int featureCount, uint64_t seed)
{
    std::mt19937_64 engine(seed);
    const auto uniform = [&engine] { return double(engine() >> 11) * 0x1.0p-53; };
    LabelledRows data;
    data.X.resize(2 * perClass, featureCount);
    for (int i = 0; i < 2 * perClass; ++i) {
        const int label = i % 2 == 0 ? 1 : -1;
        data.labels.push_back(label);
        data.X(i, 0) = label * (1.0 + 2.0 * uniform());
        for (int j = 1; j < featureCount; ++j)
            data.X(i, j) = 2.0 * uniform() - 1.0;
    }
    return data;
}

// Gradient of the regularised Platt objective (targets from the labels), computed plainly.
Eigen::Vector2d plattGradient(const std::vector<double>& f, const std::vector<int>& y, double A, double B)
{
    double positives = 0;
    for (int label : y)
        positives += label > 0 ? 1 : 0;
    const double negatives = double(y.size()) - positives;
    Eigen::Vector2d g = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < f.size(); ++i) {
        const double t = y[i] > 0 ? (positives + 1) / (positives + 2) : 1 / (negatives + 2);
        const double p = 1 / (1 + std::exp(A * f[i] + B));
        g[0] += f[i] * (t - p);
        g[1] += t - p;
    }
    return g;
}

bool sameBits(double a, double b)
{
    return std::memcmp(&a, &b, sizeof a) == 0;
}

} // namespace

class TestSvm : public QObject {
    Q_OBJECT
private slots:
    void matchesSvmTrainAndSvmPredict_data() {
        QTest::addColumn<double>("C");
        QTest::addColumn<double>("gamma");
        QTest::addColumn<QString>("stem");
        QTest::newRow("C=1 gamma=0.5") << 1.0 << 0.5 << QStringLiteral("svm_c1_g0.5");
        QTest::newRow("C=10 gamma=2") << 10.0 << 2.0 << QStringLiteral("svm_c10_g2");
    }
    void matchesSvmTrainAndSvmPredict() {
        QFETCH(double, C);
        QFETCH(double, gamma);
        QFETCH(QString, stem);
        const LabelledRows train = readLibsvmRows("svm_train.libsvm", 2);
        const LabelledRows test = readLibsvmRows("svm_test.libsvm", 2);
        const ReferenceModel reference = readSvmTrainModel(stem.toStdString() + ".model", 2);
        const std::vector<int> predicted = readPredictedLabels(stem.toStdString() + ".predict");
        QCOMPARE(train.X.rows(), Eigen::Index(40));
        QCOMPARE(reference.gamma, gamma);
        QCOMPARE(int(predicted.size()), int(test.X.rows()));

        const SvmModel model = trainSvm(train.X, train.labels, C, gamma);
        QCOMPARE(model.supportVectors.rows(), reference.supportVectors.rows());
        QCOMPARE(int(model.supportIndices.size()), int(model.supportVectors.rows()));
        for (Eigen::Index s = 0; s < model.supportVectors.rows(); ++s)
            QVERIFY(model.supportVectors.row(s) == train.X.row(model.supportIndices[std::size_t(s)]));
        QVERIFY(std::abs(std::abs(model.rho) - std::abs(reference.rho)) < 1e-9);

        for (Eigen::Index i = 0; i < test.X.rows(); ++i) {
            const Eigen::VectorXd x = test.X.row(i).transpose();
            const double expected = reference.decisionValue(x);
            const double actual = model.decisionValue(x);
            QVERIFY2(std::abs(actual - expected) <= 1e-6 * std::max(1.0, std::abs(expected)),
                     qPrintable(QStringLiteral("test row %1: %2 vs svm-train %3")
                                    .arg(i).arg(actual, 0, 'g', 17).arg(expected, 0, 'g', 17)));
            QCOMPARE(actual > 0 ? 1 : -1, predicted[std::size_t(i)]);
        }
    }

    void reorderedLabelsGiveTheSameModel() {
        // The fixture's first row is -1; moving the first +1 row to the front changes libsvm's
        // first-occurrence label order but not the order within each class.
        const LabelledRows train = readLibsvmRows("svm_train.libsvm", 2);
        QCOMPARE(train.labels.front(), -1);
        const auto firstPositive = std::size_t(
            std::find(train.labels.begin(), train.labels.end(), 1) - train.labels.begin());
        std::vector<int> order{int(firstPositive)};
        for (int i = 0; i < int(train.labels.size()); ++i)
            if (i != int(firstPositive))
                order.push_back(i);
        LabelledRows reordered;
        reordered.X.resize(train.X.rows(), 2);
        for (std::size_t r = 0; r < order.size(); ++r) {
            reordered.X.row(Eigen::Index(r)) = train.X.row(order[r]);
            reordered.labels.push_back(train.labels[std::size_t(order[r])]);
        }
        const SvmModel a = trainSvm(train.X, train.labels, 1.0, 0.5);
        const SvmModel b = trainSvm(reordered.X, reordered.labels, 1.0, 0.5);
        const LabelledRows test = readLibsvmRows("svm_test.libsvm", 2);
        for (Eigen::Index i = 0; i < test.X.rows(); ++i)
            QVERIFY(std::abs(a.decisionValue(test.X.row(i).transpose()) -
                             b.decisionValue(test.X.row(i).transpose())) < 1e-9);
        // Support indices refer to each call's own rows.
        for (std::size_t s = 0; s < b.supportIndices.size(); ++s)
            QVERIFY(b.supportVectors.row(Eigen::Index(s)) == reordered.X.row(b.supportIndices[s]));
    }

    void oneClassGivesAConstantModel() {
        const LabelledRows train = readLibsvmRows("svm_train.libsvm", 2);
        for (int label : {1, -1}) {
            const SvmModel model = trainSvm(train.X, std::vector<int>(40, label), 1.0, 0.5);
            QCOMPARE(model.supportVectors.rows(), Eigen::Index(0));
            QCOMPARE(model.decisionValue(Eigen::Vector2d(0.3, -4.0)), double(label));
            QCOMPARE(model.decisionValue(Eigen::Vector2d(100.0, 2.0)), double(label));
        }
    }

    void rejectsBadInput() {
        const Eigen::MatrixXd X = Eigen::MatrixXd::Zero(3, 2);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, trainSvm(X, {1, -1}, 1.0, 0.5));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, trainSvm(X, {1, 0, -1}, 1.0, 0.5));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, trainSvm(X, {1, -1, 1}, 0.0, 0.5));
    }

    void standardiserUsesPopulationStdAndKeepsConstantsUnscaled() {
        Eigen::MatrixXd rows(4, 3);
        rows << 1, 5, 0.1,
                2, 5, 0.1,
                3, 5, 0.1,
                4, 5, 0.1;
        const Standardiser s = Standardiser::fit(rows);
        QCOMPARE(s.mean[0], 2.5);
        QCOMPARE(s.scale[0], std::sqrt(1.25)); // population: divide by n = 4
        QCOMPARE(s.scale[1], 1.0);
        QCOMPARE(s.scale[2], 1.0); // 0.1 is inexact: rounding noise must not become a scale
        const Eigen::VectorXd z = s.apply(Eigen::Vector3d(2.5 + std::sqrt(1.25), 7.0, 0.1));
        QVERIFY(std::abs(z[0] - 1.0) < 1e-15);
        QCOMPARE(z[1], 2.0);
        QVERIFY(std::abs(s.applyRows(rows).col(2).maxCoeff()) < 1e-15);
        const Eigen::Vector4d expectedColumn =
            Eigen::Vector4d(-1.5, -0.5, 0.5, 1.5) / std::sqrt(1.25);
        QVERIFY((s.applyRows(rows).col(0) - expectedColumn).cwiseAbs().maxCoeff() < 1e-15);
    }

    void sigmoidProbabilityIsClippedAndOverflowSafe() {
        const Sigmoid sigmoid{-1.0, 0.0};
        QCOMPARE(sigmoid.probability(0.0), 0.5);
        QCOMPARE(sigmoid.probability(1e300), 1.0 - 1e-7);
        QCOMPARE(sigmoid.probability(-1e300), 1e-7);
        QVERIFY(std::abs(sigmoid.probability(1.0) - 1.0 / (1.0 + std::exp(-1.0))) < 1e-15);
    }

    void fitSigmoidUsesRegularisedTargets() {
        // Separable values: plain maximum likelihood would send A to -infinity. With Platt's
        // targets t+ = 2/3, t- = 1/3 the optimum is P(+1 | f = 1) = 2/3, i.e. A = -ln 2, B = 0.
        const Sigmoid separable = fitSigmoid({-1.0, 1.0}, {-1, 1});
        QVERIFY2(std::abs(separable.A + std::log(2.0)) < 1e-6, qPrintable(QString::number(separable.A, 'g', 17)));
        QVERIFY(std::abs(separable.B) < 1e-6);
        // All values 0: only B matters and P(+1) = mean target = (2/3 + 2 * 1/4) / 3 = 7/18, so
        // B = ln(11/7) (from the start B0 = ln((N- + 1)/(N+ + 1)) = ln(3/2); unregularised: ln 2).
        // A = 0 stays exactly: its gradient and the Hessian coupling vanish.
        const Sigmoid flat = fitSigmoid({0.0, 0.0, 0.0}, {1, -1, -1});
        QCOMPARE(flat.A, 0.0);
        QVERIFY2(std::abs(flat.B - std::log(11.0 / 7.0)) < 1e-6, qPrintable(QString::number(flat.B, 'g', 17)));
        // No data: the start values, A = 0, B = ln(1/1).
        const Sigmoid empty = fitSigmoid({}, {});
        QCOMPARE(empty.A, 0.0);
        QCOMPARE(empty.B, 0.0);
    }

    void fitSigmoidRecoversAKnownSigmoid() {
        const double trueA = -2.0, trueB = 0.5;
        std::mt19937_64 engine(11);
        const auto uniform = [&engine] { return double(engine() >> 11) * 0x1.0p-53; };
        std::vector<double> f;
        std::vector<int> y;
        for (int i = 0; i < 20000; ++i) {
            const double value = -3.0 + 6.0 * uniform();
            f.push_back(value);
            y.push_back(uniform() < 1.0 / (1.0 + std::exp(trueA * value + trueB)) ? 1 : -1);
        }
        const Sigmoid fitted = fitSigmoid(f, y);
        // Standard errors at this n are about 0.015 (A) and 0.025 (B).
        QVERIFY2(std::abs(fitted.A - trueA) < 0.06, qPrintable(QString::number(fitted.A)));
        QVERIFY2(std::abs(fitted.B - trueB) < 0.1, qPrintable(QString::number(fitted.B)));
        const Eigen::Vector2d g = plattGradient(f, y, fitted.A, fitted.B);
        QVERIFY2(g.cwiseAbs().maxCoeff() < 1e-5 + 1e-9, qPrintable(QString::number(g.cwiseAbs().maxCoeff())));
    }

    void plattIsDeterministicAndThreadSafe() {
        const LabelledRows train = readLibsvmRows("svm_train.libsvm", 2);
        const LabelledRows test = readLibsvmRows("svm_test.libsvm", 2);
        SvmSettings settings;
        settings.gridSearch = true;
        const uint64_t seed = 12345;
        const ProbabilisticSvm reference = trainProbabilisticSvm(train.X, train.labels, settings, seed);
        QVERIFY(reference.sigmoid.A < 0); // larger decision value, more likely +1

        const auto sameAsReference = [&](const ProbabilisticSvm& node) {
            if (!sameBits(node.sigmoid.A, reference.sigmoid.A) || !sameBits(node.sigmoid.B, reference.sigmoid.B) ||
                !sameBits(node.svm.C, reference.svm.C) || !sameBits(node.svm.gamma, reference.svm.gamma))
                return false;
            for (Eigen::Index i = 0; i < test.X.rows(); ++i)
                if (!sameBits(node.probability(test.X.row(i).transpose()),
                              reference.probability(test.X.row(i).transpose())))
                    return false;
            return true;
        };
        QVERIFY(sameAsReference(trainProbabilisticSvm(train.X, train.labels, settings, seed)));

        constexpr int kThreads = 8;
        std::vector<ProbabilisticSvm> results(kThreads);
        std::vector<std::thread> threads;
        for (int t = 0; t < kThreads; ++t)
            threads.emplace_back([&, t] { results[std::size_t(t)] = trainProbabilisticSvm(train.X, train.labels, settings, seed); });
        for (auto& thread : threads)
            thread.join();
        for (const auto& node : results)
            QVERIFY(sameAsReference(node));

        // The seed drives the Platt folds: some other seed gives another sigmoid.
        bool anyDiffers = false;
        for (uint64_t other = 1; other <= 5 && !anyDiffers; ++other) {
            const ProbabilisticSvm node = trainProbabilisticSvm(train.X, train.labels, settings, other);
            anyDiffers = !sameBits(node.sigmoid.A, reference.sigmoid.A);
        }
        QVERIFY(anyDiffers);
    }

    void gridSearchBreaksTiesToSmallParameters() {
        // Every grid point separates these blobs perfectly: the tie rule picks the smallest C,
        // then the smallest gamma, whatever order the grid lists them in.
        const LabelledRows blobs = separatedBlobs(15, 2, 3);
        SvmSettings settings;
        settings.gridSearch = true;
        settings.gridC = {10.0, 1.0, 100.0};
        settings.gridGamma = {0.5, 0.2};
        const ProbabilisticSvm node = trainProbabilisticSvm(blobs.X, blobs.labels, settings, 8);
        QCOMPARE(node.svm.C, 1.0);
        QCOMPARE(node.svm.gamma, 0.2);
    }

    void decisionGridFollowsRowsYColumnsX() {
        const LabelledRows blobs = separatedBlobs(20, 3, 5); // class = sign of feature 0
        SvmSettings settings;
        const ProbabilisticSvm node = trainProbabilisticSvm(blobs.X, blobs.labels, settings, 1);
        const Eigen::Vector2d lo(-2.5, -1.0), hi(2.5, 1.0);
        const Eigen::MatrixXd grid = node.decisionGrid(lo, hi, 6, 4);
        QCOMPARE(grid.rows(), Eigen::Index(4));
        QCOMPARE(grid.cols(), Eigen::Index(6));
        for (Eigen::Index r = 0; r < 4; ++r) {
            QVERIFY(grid(r, 0) < 0); // x = -2.5: the -1 blob
            QVERIFY(grid(r, 5) > 0); // x = +2.5: the +1 blob
        }
        // Cell (r, c) is the raw point (x_c, y_r, training mean of feature 2).
        const double mean2 = blobs.X.col(2).mean();
        QCOMPARE(grid(3, 1), node.decisionValue(Eigen::Vector3d(-1.5, 1.0, mean2)));
        QCOMPARE(grid(1, 4), node.decisionValue(Eigen::Vector3d(1.5, -1.0 + 2.0 / 3.0, mean2)));
        const Eigen::MatrixXd held = node.decisionGrid(lo, hi, 6, 4, Eigen::VectorXd::Constant(1, 0.7));
        QCOMPARE(held(2, 5), node.decisionValue(Eigen::Vector3d(2.5, -1.0 + 4.0 / 3.0, 0.7)));
        QVERIFY(node.probability(Eigen::Vector3d(2.5, 0.0, 0.0)) > 0.5);
        QVERIFY(node.probability(Eigen::Vector3d(-2.5, 0.0, 0.0)) < 0.5);
    }
};

QTEST_APPLESS_MAIN(TestSvm)
#include "tst_svm.moc"
