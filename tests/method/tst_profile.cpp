// SPDX-License-Identifier: Apache-2.0
// Profiles: appending samples and linear resampling onto the uniform grid of [0, t_span].
#include "method/Error.h"
#include "method/Profile.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <stdexcept>

using namespace snapid;

namespace {

constexpr double kRateHz = 100.0;

// Channel c carries offset_c + slope_c * t (N or N m), so linear interpolation must be exact.
double linearWrench(int channel, double tSeconds) {
    const double offset = 1.5 * channel - 4.0;
    const double slope = 0.75 * channel - 2.0;
    return offset + slope * tSeconds;
}

Profile linearProfile(const std::vector<double>& times) {
    Profile profile;
    profile.reserve(times.size());
    for (double t : times) {
        std::array<double, kChannelCount> wrench{};
        for (int c = 0; c < kChannelCount; ++c) wrench[c] = linearWrench(c, t);
        profile.append(t, wrench);
    }
    return profile;
}

std::vector<double> regularTimes(double stepSeconds, double endSeconds) {
    std::vector<double> times;
    for (int k = 0; k * stepSeconds <= endSeconds + 1e-12; ++k) times.push_back(k * stepSeconds);
    return times;
}

// Independent reference: binary search for the bracketing samples of every grid point.
double referenceInterpolation(const std::vector<double>& t, const std::vector<double>& y, double at) {
    if (at <= t.front()) return y.front();
    if (at >= t.back()) return y.back();
    const size_t upper = static_cast<size_t>(std::upper_bound(t.begin(), t.end(), at) - t.begin());
    const size_t lower = upper - 1;
    const double weight = (at - t[lower]) / (t[upper] - t[lower]);
    return (1.0 - weight) * y[lower] + weight * y[upper];
}

QString messageOf(const std::function<void()>& action) {
    try {
        action();
    } catch (const DataError& error) {
        return QString::fromStdString(error.what());
    }
    return {};
}

} // namespace

class TestProfile : public QObject {
    Q_OBJECT
private slots:
    void gridPointCountRoundsTheSpan() {
        QCOMPARE(gridPointCount(1.8, kRateHz), 181);
        QCOMPARE(gridPointCount(2.0, kRateHz), 201);
        QCOMPARE(gridPointCount(0.996, kRateHz), 101);
        QCOMPARE(gridPointCount(0.0, kRateHz), 1);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, gridPointCount(2.0, 0.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, gridPointCount(-0.1, kRateHz));
    }

    void appendKeepsChannelsAligned() {
        Profile profile;
        profile.reserve(8);
        QVERIFY(profile.empty());
        profile.append(0.0, {1, 2, 3, 4, 5, 6});
        profile.append(0.008, {7, 8, 9, 10, 11, 12});
        QCOMPARE(profile.size(), size_t(2));
        QCOMPARE(profile.durationSeconds(), 0.008);
        QCOMPARE(profile.channels[2][1], 9.0);
        QCOMPARE(profile.channels[5][0], 6.0);
        for (const auto& channel : profile.channels) QCOMPARE(channel.size(), size_t(2));
    }

    void resamplesLinearFunctionsExactly() {
        // 125 Hz sensor onto the 100 Hz grid: grid points fall between samples.
        const Profile profile = linearProfile(regularTimes(0.008, 2.1));
        const Eigen::MatrixXd grid = resampleProfile(profile, 2.0, kRateHz, "trial p001, phase assembly");
        QCOMPARE(grid.rows(), Eigen::Index(201));
        QCOMPARE(grid.cols(), Eigen::Index(kChannelCount));
        for (int k = 0; k < grid.rows(); ++k)
            for (int c = 0; c < kChannelCount; ++c)
                QVERIFY2(std::abs(grid(k, c) - linearWrench(c, k / kRateHz)) < 1e-12,
                         qPrintable(QStringLiteral("grid point %1 channel %2").arg(k).arg(c)));
    }

    void jitteredTimestampsInterpolateBetweenTheirOwnSamples() {
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> jitter(-0.004, 0.004);
        std::vector<double> times;
        for (int k = 0; k <= 215; ++k) times.push_back(std::max(0.0, k * 0.01 + jitter(rng)));
        const Profile linear = linearProfile(times);
        const Eigen::MatrixXd grid = resampleProfile(linear, 2.0, kRateHz, "jittered");
        for (int k = 0; k < grid.rows(); ++k)
            for (int c = 0; c < kChannelCount; ++c)
                QVERIFY(std::abs(grid(k, c) - linearWrench(c, k / kRateHz)) < 1e-12);

        // A curved signal: must match an independent bracket search on the same jittered samples.
        Profile curved;
        for (double t : times)
            curved.append(t, {std::sin(3 * t), std::cos(5 * t), t * t, std::exp(-t), 0.0, std::sin(11 * t)});
        const Eigen::MatrixXd resampled = resampleProfile(curved, 2.0, kRateHz, "jittered");
        for (int c = 0; c < kChannelCount; ++c)
            for (int k = 0; k < resampled.rows(); ++k)
                QVERIFY(std::abs(resampled(k, c) - referenceInterpolation(curved.t, curved.channels[c], k / kRateHz)) <
                        1e-12);
    }

    void holdsTheFirstValueBeforeTheFirstSample() {
        std::vector<double> times;
        for (int k = 0; k <= 200; ++k) times.push_back(0.025 + k * 0.01);
        const Profile profile = linearProfile(times);
        const Eigen::MatrixXd grid = resampleProfile(profile, 2.0, kRateHz, "late start");
        for (int k = 0; k <= 2; ++k) // t = 0, 0.01, 0.02 precede the first sample at 0.025 s
            for (int c = 0; c < kChannelCount; ++c) QCOMPARE(grid(k, c), linearWrench(c, 0.025));
        for (int c = 0; c < kChannelCount; ++c) QVERIFY(std::abs(grid(3, c) - linearWrench(c, 0.03)) < 1e-12);
    }

    void tooShortProfileNamesWhereLengthAndSpan() {
        const Profile profile = linearProfile(regularTimes(0.01, 1.73));
        const QString message =
            messageOf([&] { resampleProfile(profile, 2.0, kRateHz, "trial p001, phase assembly"); });
        QVERIFY2(message.startsWith(QStringLiteral("trial p001, phase assembly: profile ends at 1.73 s, "
                                                   "shorter than t_span 2.00 s")),
                 qPrintable(message));
        QVERIFY2(message.contains(QStringLiteral("174 samples")), qPrintable(message));
    }

    void endWithinOneNanosecondOfTheSpanIsAccepted() {
        std::vector<double> times = regularTimes(0.01, 1.99);
        times.push_back(2.0 - 5e-10);
        const Profile profile = linearProfile(times);
        const Eigen::MatrixXd grid = resampleProfile(profile, 2.0, kRateHz, "rounded clock");
        for (int c = 0; c < kChannelCount; ++c) QCOMPARE(grid(200, c), linearWrench(c, 2.0 - 5e-10));

        times.back() = 2.0 - 1e-6;
        const Profile shortByAMicrosecond = linearProfile(times);
        const QString message = messageOf([&] { resampleProfile(shortByAMicrosecond, 2.0, kRateHz, "p002"); });
        // Two decimals would print "2.00" twice; the message shows enough digits to differ.
        QVERIFY2(message.startsWith(QStringLiteral("p002: profile ends at 1.999999 s, shorter than t_span 2.000000 s")),
                 qPrintable(message));
    }

    void fewerThanTwoSamplesThrow() {
        Profile single;
        single.append(0.0, {});
        const QString message = messageOf([&] { resampleProfile(single, 0.0, kRateHz, "trial p003, phase probe_px"); });
        QVERIFY2(message.startsWith(QStringLiteral("trial p003, phase probe_px: profile has 1 sample")),
                 qPrintable(message));
        QVERIFY(!messageOf([&] { resampleProfile(Profile{}, 2.0, kRateHz, "empty"); }).isEmpty());
    }

    void repeatedTimestampThrowsNamingTheSample() {
        std::vector<double> times = regularTimes(0.01, 2.0);
        times[50] = times[49];
        const QString message = messageOf([&] { resampleProfile(linearProfile(times), 2.0, kRateHz, "p004"); });
        QVERIFY2(message.startsWith(QStringLiteral("p004: time stamps not strictly increasing at sample 50")),
                 qPrintable(message));
    }
};

QTEST_APPLESS_MAIN(TestProfile)
#include "tst_profile.moc"
