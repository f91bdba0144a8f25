// SPDX-License-Identifier: Apache-2.0
// Numbers in files and streams under a comma-decimal locale (de_DE.UTF-8, where printf writes
// "1,83" and strtod stops at '.'): the FT300 URCap stream (the emulator's text, in process and
// from `snapid emulate ft300 --tcp`), the offset plan CSV and a dataset's CSVs
// all stay '.'. The locale is compiled into a scratch LOCPATH with
// localedef (the `locales` package's sources), so the test needs no system-wide locale.
#include "cell/OffsetPlan.h"
#include "protocol/ft300/UrcapStreamParser.h"
#include "emulators/ft300/Ft300TcpEmulator.h"
#include "method/Dataset.h"
#include "method/NumberText.h"

#include "SyntheticData.h"

#include <QProcess>
#include <QRegularExpression>
#include <QTcpSocket>
#include <QTemporaryDir>
#include <QTest>

#include <clocale>
#include <cstdio>
#include <cstdlib>
#include <fstream>

using namespace snapid;

class TestCommaLocale : public QObject {
    Q_OBJECT
    QTemporaryDir _locales;

private slots:
    void initTestCase() {
        QVERIFY(_locales.isValid());
        QProcess localedef;
        localedef.start(QStringLiteral("localedef"), {QStringLiteral("-i"), QStringLiteral("de_DE"), QStringLiteral("-f"),
                                                      QStringLiteral("UTF-8"), _locales.filePath(QStringLiteral("de_DE.UTF-8"))});
        QVERIFY2(localedef.waitForFinished(60000), "localedef did not finish");
        QVERIFY2(localedef.exitCode() <= 1, // 1: warnings only
                 qPrintable("localedef -i de_DE failed (installer/install-deps.sh installs `locales`): " +
                            QString::fromLocal8Bit(localedef.readAllStandardError())));
        qputenv("LOCPATH", _locales.path().toLocal8Bit());
        QVERIFY2(std::setlocale(LC_ALL, "de_DE.UTF-8"), "de_DE.UTF-8 cannot be set from the scratch LOCPATH");
        // The premise: this process now formats and reads numbers with a comma.
        char text[32];
        std::snprintf(text, sizeof text, "%.2f", 1.83);
        QCOMPARE(QByteArray(text), QByteArray("1,83"));
    }
    void cleanupTestCase() { std::setlocale(LC_ALL, "C"); }

    void numberTextIgnoresTheLocale() {
        QCOMPARE(QByteArray(fixedNumberText(1.83, 6).c_str()), QByteArray("1.830000"));
        QCOMPARE(QByteArray(fixedNumberText(-0.0049, 2).c_str()), QByteArray("-0.00"));
        QCOMPARE(parseNumberText("+1.5").value_or(0), 1.5);
        QVERIFY(!parseNumberText("1,5"));
        QVERIFY(!parseNumberText("1.5x"));
        QVERIFY(!parseNumberText(""));
    }

    // The plan, step, outcome and safety texts' formatter: printf's text in the C locale, for
    // every pattern they use, under the comma locale.
    void formatNumbersIsCLocalePrintf() {
        const char* patterns[] = {"back off %.2f mm in -z", "%+.2f mm in x", "state %.0f", "%.1f %%", "%f",
                                  "dx %+.2f mm, dtheta_z %+.2f deg", "peak %.1f N, below %.0f N"};
        const double values[] = {0.0, -0.0, 1.005, -2.675, 4.85, 123456.789, -0.004, 0.5, 1.5, 2.5};
        std::vector<std::string> expected, got;
        for (const char* pattern : patterns)
            for (double a : values)
                for (double b : {0.25, -7.5}) got.push_back(formatNumbers(pattern, a, b));
        std::setlocale(LC_ALL, "C");
        for (const char* pattern : patterns)
            for (double a : values)
                for (double b : {0.25, -7.5}) {
                    char text[128];
                    std::snprintf(text, sizeof text, pattern, a, b);
                    expected.push_back(text);
                }
        QVERIFY(std::setlocale(LC_ALL, "de_DE.UTF-8"));
        for (std::size_t i = 0; i < got.size(); ++i) QCOMPARE(QByteArray(got[i].c_str()), QByteArray(expected[i].c_str()));
    }

    void urcapStreamTextUsesPoints() {
        const QByteArray text = emulators::Ft300TcpEmulator::tupleText({1.83, 5.41, -12.5, 0.125, -0.031, 0.002}, {});
        QCOMPARE(text, QByteArray("( 1.830000 , 5.410000 , -12.500000 , 0.125000 , -0.031000 , 0.002000 )"));
        // And the driver's parser reads it back under the same locale.
        const auto read = protocol::UrcapStreamParser::parseTupleBody(std::string_view(text.constData() + 1, text.size() - 2));
        QVERIFY(read);
        QCOMPARE((*read)[0], 1.83);
        QCOMPARE((*read)[2], -12.5);
    }

    void offsetPlanCsvReadsPoints() {
        QTemporaryDir dir;
        const std::string file = dir.filePath(QStringLiteral("plan.csv")).toStdString();
        std::ofstream(file) << "dx_mm,dtheta_z_deg\n1.5,-0.25\n+2.75,3\n";
        const auto offsets = cell::loadOffsetCsv(file);
        QCOMPARE(offsets.size(), std::size_t(2));
        QCOMPARE(offsets[0].dx_mm, 1.5);
        QCOMPARE(offsets[0].dtheta_z_deg, -0.25);
        QCOMPARE(offsets[1].dx_mm, 2.75);
        // A comma decimal is not a number here (it is the column separator anyway).
        std::ofstream(file) << "dx_mm;dtheta_z_deg\n";
        QVERIFY_THROWS_EXCEPTION(std::exception, cell::loadOffsetCsv(file));
    }

    void datasetCsvRoundTrips() {
        testing::SyntheticSpec spec;
        spec.states = {1, 2};
        spec.trialsPerState = 1;
        const Dataset dataset = testing::syntheticDataset(spec);
        QTemporaryDir dir;
        const std::string folder = dir.filePath(QStringLiteral("d")).toStdString();
        saveDataset(dataset, folder);
        const Dataset read = loadDataset(folder);
        QCOMPARE(read.trials.size(), dataset.trials.size());
        const Profile& a = dataset.trials[0].phase(Phase::Assembly);
        const Profile& b = read.trials[0].phase(Phase::Assembly);
        QCOMPARE(b.t[7], a.t[7]);
        QCOMPARE(b.channels[2][7], a.channels[2][7]);
    }

    // The program itself, started under LC_ALL=de_DE.UTF-8: the URCap stream a client reads.
    void emulatorStreamsPointsUnderTheUsersLocale() {
        QProcess emulator;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("LC_ALL"), QStringLiteral("de_DE.UTF-8"));
        env.insert(QStringLiteral("LOCPATH"), _locales.path());
        emulator.setProcessEnvironment(env);
        emulator.start(QStringLiteral(SNAPID_CLI), {QStringLiteral("emulate"), QStringLiteral("ft300"), QStringLiteral("--tcp"),
                                                  QStringLiteral("0"), QStringLiteral("--load"),
                                                  QStringLiteral("1.83,5.41,-12.5,0.125,-0.031,0.002"),
                                                  QStringLiteral("--for"), QStringLiteral("20")});
        QVERIFY(emulator.waitForStarted());
        QString banner;
        while (!banner.contains(QStringLiteral("ready")) && emulator.waitForReadyRead(10000))
            banner += QString::fromLocal8Bit(emulator.readAllStandardOutput());
        const auto port = QRegularExpression(QStringLiteral("listening on [^ ]+:(\\d+)")).match(banner);
        QVERIFY2(port.hasMatch(), qPrintable(banner + QString::fromLocal8Bit(emulator.readAllStandardError())));
        QTcpSocket client;
        client.connectToHost(QStringLiteral("127.0.0.1"), quint16(port.captured(1).toUInt()));
        QVERIFY(client.waitForConnected(5000));
        QByteArray stream;
        while (stream.count(')') < 3 && client.waitForReadyRead(5000)) stream += client.readAll();
        emulator.terminate();
        emulator.waitForFinished(5000);
        QVERIFY2(stream.contains("( 1.830000 , 5.410000 , -12.500000 , 0.125000 , -0.031000 , 0.002000 )"),
                 stream.left(200).constData());
    }
};

QTEST_GUILESS_MAIN(TestCommaLocale)
#include "tst_comma_locale.moc"
