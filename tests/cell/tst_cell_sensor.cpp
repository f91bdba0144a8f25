// SPDX-License-Identifier: Apache-2.0
// FT300 model: quantisation, saturation, noise level, zeroing, timestamps, seeded determinism.
#include "cell/Ft300Model.h"
#include "cell/GaussianSource.h"

#include <QTest>

#include <cmath>
#include <vector>

using namespace snapid::cell;

namespace {
bool onGrid(double v, double step) { return std::abs(v / step - std::round(v / step)) < 1e-6; }
} // namespace

class TestCellSensor : public QObject {
    Q_OBJECT
private slots:
    void readingsAreQuantised() {
        Ft300Model sensor;
        sensor.newTrial(11, 0.0);
        for (int k = 0; k < 200; ++k) {
            const auto s = sensor.read({1.2345, -3.21987, 17.77777, 0.123456, -0.0505, 0.0011}, 0.01 * k);
            for (int c = 0; c < 3; ++c) QVERIFY2(onGrid(s.wrench[c], 0.01), qPrintable(QString::number(s.wrench[c], 'g', 17)));
            for (int c = 3; c < 6; ++c) QVERIFY(onGrid(s.wrench[c], 0.001));
        }
    }
    void rawReadingsSaturateAtTheRange() {
        Ft300Settings settings;
        settings.biasForce_N = 0.0;
        settings.biasTorque_Nm = 0.0;
        settings.driftForce_N_per_s = 0.0;
        settings.driftTorque_Nm_per_s = 0.0;
        Ft300Model sensor(settings);
        sensor.newTrial(3, 0.0);
        const auto s = sensor.read({500.0, -450.0, 10.0, 40.0, -31.0, 0.0}, 0.0);
        QVERIFY(s.saturated);
        QCOMPARE(s.wrench[0], 300.0);
        QCOMPARE(s.wrench[1], -300.0);
        QCOMPARE(s.wrench[3], 30.0);
        QCOMPARE(s.wrench[4], -30.0);
        QVERIFY(std::abs(s.wrench[2] - 10.0) < 0.6);
        QVERIFY(!sensor.read({0, 0, 0, 0, 0, 0}, 0.01).saturated);
    }
    void noiseHasTheSpecifiedSigmaAndZeroRemovesTheBias() {
        Ft300Model sensor;
        sensor.newTrial(5, 0.0);
        (void)sensor.read({0, 0, 0, 0, 0, 0}, 0.0);
        const double rawBias = sensor.rawOffset(2, 0.0);
        QVERIFY(std::abs(rawBias) > 0.05); // a per-trial offset exists before zeroing
        sensor.zero();
        const int n = 4000;
        double sum = 0.0, sumSq = 0.0, sumTz = 0.0, sumSqTz = 0.0;
        for (int k = 1; k <= n; ++k) {
            const auto s = sensor.read({0, 0, 0, 0, 0, 0}, 0.0); // same instant: no drift
            sum += s.wrench[2];
            sumSq += s.wrench[2] * s.wrench[2];
            sumTz += s.wrench[5];
            sumSqTz += s.wrench[5] * s.wrench[5];
        }
        const double mean = sum / n;
        const double sd = std::sqrt(sumSq / n - mean * mean);
        const double sdTz = std::sqrt(sumSqTz / n - (sumTz / n) * (sumTz / n));
        QVERIFY2(std::abs(sd - 0.1) < 0.01, qPrintable(QString::number(sd)));
        QVERIFY2(std::abs(sdTz - 0.003) < 0.0005, qPrintable(QString::number(sdTz)));
        // what remains after the zero is the one noise sample the zero captured (sigma 0.1 N)
        QVERIFY2(std::abs(mean) < 0.45, qPrintable(QString::number(mean)));
    }
    void timestampsJitterWithinAMillisecondAndIncrease() {
        Ft300Model sensor;
        sensor.newTrial(9, 0.0);
        double previous = -1.0, largest = 0.0;
        for (int k = 0; k < 1000; ++k) {
            const double t = 0.01 * k;
            const auto s = sensor.read({0, 0, 0, 0, 0, 0}, t);
            QVERIFY(s.t_s > previous);
            largest = std::max(largest, std::abs(s.t_s - t));
            previous = s.t_s;
        }
        QVERIFY(largest <= 0.001);
        QVERIFY(largest > 0.0008); // the jitter is really there
    }
    void sameSeedSameReadings() {
        Ft300Model a, b;
        a.newTrial(42, 0.0);
        b.newTrial(42, 0.0);
        for (int k = 0; k < 50; ++k) {
            const auto sa = a.read({1, 2, 3, 0.1, 0.2, 0.3}, 0.01 * k);
            const auto sb = b.read({1, 2, 3, 0.1, 0.2, 0.3}, 0.01 * k);
            QCOMPARE(sa.t_s, sb.t_s);
            for (int c = 0; c < 6; ++c) QCOMPARE(sa.wrench[c], sb.wrench[c]);
        }
        b.newTrial(43, 0.0);
        a.newTrial(42, 0.0);
        QVERIFY(a.read({0, 0, 0, 0, 0, 0}, 0.0).wrench != b.read({0, 0, 0, 0, 0, 0}, 0.0).wrench);
    }
    // Box-Muller on mt19937_64: the first values are fixed by the standard's engine definition,
    // so a different standard library gives the same stream (checked against its statistics).
    void gaussianSourceIsStandardNormal() {
        GaussianSource g(2024);
        const int n = 200000;
        double sum = 0.0, sumSq = 0.0, sum4 = 0.0;
        for (int i = 0; i < n; ++i) {
            const double x = g.normal();
            sum += x;
            sumSq += x * x;
            sum4 += x * x * x * x;
        }
        QVERIFY(std::abs(sum / n) < 0.01);
        QVERIFY(std::abs(sumSq / n - 1.0) < 0.01);
        QVERIFY(std::abs(sum4 / n - 3.0) < 0.05);
        GaussianSource a(7), b(7);
        QCOMPARE(a.next(), std::mt19937_64(7)());
        QCOMPARE(b.uniform(), static_cast<double>(std::mt19937_64(7)() >> 11) / 9007199254740992.0);
    }
};

QTEST_APPLESS_MAIN(TestCellSensor)
#include "tst_cell_sensor.moc"
