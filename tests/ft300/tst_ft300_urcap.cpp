// SPDX-License-Identifier: Apache-2.0
// The URCap stream driver against the TCP emulator on loopback: values, zero, faults, reconnect.
#include "SampleLog.h"
#include "WrenchCompare.h"
#include "emulators/ft300/Ft300TcpEmulator.h"
#include "drivers/ft300/UrcapStreamSensor.h"

#include <QSignalSpy>
#include <QTcpServer>
#include <QTest>

#include <cmath>
#include <memory>

using namespace snapid::ft300;
using namespace snapid::emulators;
using snapid::protocol::SensorSample;

namespace {
constexpr int kConnectTimeout_ms = 5000;

} // namespace

class TestFt300Urcap : public QObject {
    Q_OBJECT

private:
    std::unique_ptr<Ft300TcpEmulator> _emulator;

    Ft300TcpEmulator& emulator(Ft300TcpEmulatorSettings settings = {}) {
        settings.port = 0; // any free port: tests run in parallel
        _emulator = std::make_unique<Ft300TcpEmulator>(settings);
        if (!_emulator->start())
            qFatal("emulator: %s", qPrintable(_emulator->errorString()));
        return *_emulator;
    }

    UrcapStreamSettings settingsFor(const Ft300TcpEmulator& emu) {
        UrcapStreamSettings settings;
        settings.host = QStringLiteral("127.0.0.1");
        settings.port = emu.port();
        settings.reconnectDelay_ms = 100;
        return settings;
    }

    static bool waitForState(const UrcapStreamSensor& sensor, SensorLinkState state,
                             int timeout_ms = kConnectTimeout_ms) {
        QElapsedTimer clock;
        clock.start();
        while (sensor.state() != state && clock.elapsed() < timeout_ms)
            QTest::qWait(5);
        return sensor.state() == state;
    }

private slots:
    void cleanup() { _emulator.reset(); }

    void emulatorListensOnLoopbackByDefault() {
        Ft300TcpEmulatorSettings defaults;
        QVERIFY(defaults.bindAddress.isLoopback());
        QCOMPARE(defaults.port, quint16(63351));
        auto& emu = emulator();
        QVERIFY(emu.port() != 0);
        QCOMPARE(emu.description(),
                 QStringLiteral("FT300 URCap stream emulator listening on 127.0.0.1:%1 "
                                "(loopback only)")
                     .arg(emu.port()));
        QCOMPARE(Ft300TcpEmulator::tupleText({1.0, -2.5, 0.0, 0.1234, 0.0, -0.001}),
                 QByteArray("( 1.000000 , -2.500000 , 0.000000 , 0.123000 , 0.000000 , "
                            "-0.001000 )"));
    }

    void valuesEqualTheSourceAtAbout100Hz() {
        auto& emu = emulator();
        const Wrench wrench{1.25, -2.5, 10.0, 0.125, -0.05, 0.003};
        emu.setSource(constantFt300Source(wrench));
        UrcapStreamSensor sensor(settingsFor(emu));
        SampleLog log(sensor);
        sensor.start();
        QVERIFY2(waitForState(sensor, SensorLinkState::Streaming), qPrintable(sensor.lastError()));
        const std::size_t before = log.count();
        const double t0 = sensor.now_s();
        QTest::qWait(1000);
        const double rate_Hz = static_cast<double>(log.count() - before) / (sensor.now_s() - t0);
        QVERIFY2(rate_Hz > 70.0 && rate_Hz < 130.0, qPrintable(QString::number(rate_Hz)));
        const auto samples = log.samples();
        for (std::size_t i = 0; i < samples.size(); ++i) {
            QVERIFY2(sameWrench(samples[i].wrench, wrench), qPrintable(show(samples[i].wrench)));
            if (i > 0)
                QVERIFY(samples[i].t_s > samples[i - 1].t_s);
        }
        QVERIFY(std::abs(samples.back().t_s - sensor.now_s()) < 1.0);

        emu.setSaturated(true);
        QTRY_VERIFY(log.last().saturated);
        QVERIFY(sameWrench(log.last().wrench, {300.0, -300.0, 300.0, 30.0, -30.0, 30.0}));
    }

    void zeroTaresTheCurrentReading() {
        auto& emu = emulator();
        const Wrench a{5.0, -3.0, 20.0, 0.2, -0.1, 0.05};
        emu.setSource(constantFt300Source(a));
        UrcapStreamSensor sensor(settingsFor(emu));
        SampleLog log(sensor);
        sensor.start();
        QVERIFY2(waitForState(sensor, SensorLinkState::Streaming), qPrintable(sensor.lastError()));
        QTRY_VERIFY(sameWrench(log.last().wrench, a));
        sensor.zero();
        const std::size_t afterZero = log.count();
        QTRY_VERIFY(log.count() > afterZero + 2);
        QVERIFY2(sameWrench(log.last().wrench, {}), qPrintable(show(log.last().wrench)));
        emu.setSource(constantFt300Source({6.5, -3.0, 25.0, 0.2, 0.0, 0.05}));
        QTRY_VERIFY2(sameWrench(log.last().wrench, {1.5, 0.0, 5.0, 0.0, 0.1, 0.0}),
                     qPrintable(show(log.last().wrench)));
    }

    void malformedTuplesAndGarbageAreCountedAndSkipped() {
        Ft300TcpEmulatorSettings emuSettings;
        emuSettings.faults.garbageEveryFrames = 5;
        emuSettings.faults.badCrcEveryFrames = 9;
        auto& emu = emulator(emuSettings);
        const Wrench wrench{1.0, 2.0, 3.0, 0.004, 0.005, 0.006};
        emu.setSource(constantFt300Source(wrench));
        UrcapStreamSensor sensor(settingsFor(emu));
        SampleLog log(sensor);
        QSignalSpy malformed(&sensor, &UrcapStreamSensor::malformedTuplesChanged);
        sensor.start();
        QVERIFY2(waitForState(sensor, SensorLinkState::Streaming), qPrintable(sensor.lastError()));
        QTRY_VERIFY_WITH_TIMEOUT(emu.malformedTuplesSent() >= 5, 5000);
        emu.clearPeriodicFaults();
        const std::uint64_t sent = emu.tuplesSent();
        QTRY_VERIFY(sensor.streamCounters().tuples >= sent + 3);
        QCOMPARE(sensor.streamCounters().malformed, emu.malformedTuplesSent());
        QVERIFY(sensor.streamCounters().garbageBytes > 0);
        QVERIFY(!malformed.isEmpty());
        for (const SensorSample& s : log.samples())
            QVERIFY(sameWrench(s.wrench, wrench));
    }

    void aDroppedConnectionIsReportedAndReconnected() {
        Ft300TcpEmulatorSettings emuSettings;
        emuSettings.faults.dropAfter_s = 0.4;
        auto& emu = emulator(emuSettings);
        UrcapStreamSensor sensor(settingsFor(emu));
        SampleLog log(sensor);
        QSignalSpy errors(&sensor, &UrcapStreamSensor::errorOccurred);
        sensor.start();
        QVERIFY2(waitForState(sensor, SensorLinkState::Streaming), qPrintable(sensor.lastError()));
        QVERIFY(errors.wait(3000));
        QCOMPARE(errors.at(0).at(0).toString(),
                 QStringLiteral("FT300 via URCap at 127.0.0.1:%1: connection closed by the robot; "
                                "reconnecting in 100 ms")
                     .arg(emu.port()));
        const std::size_t atDrop = log.count();
        QVERIFY(waitForState(sensor, SensorLinkState::Streaming));
        QTRY_VERIFY(log.count() > atDrop + 3);
        QVERIFY(sensor.connectionsMade() >= 2);
        QVERIFY(emu.connectionsAccepted() >= 2);
        sensor.stop();
        QVERIFY(waitForState(sensor, SensorLinkState::Disconnected));
    }

    void aRefusedConnectionGivesAClearError() {
        // A port nobody listens on: take a free one and release it.
        quint16 port = 0;
        {
            QTcpServer probe;
            QVERIFY(probe.listen(QHostAddress::LocalHost, 0));
            port = probe.serverPort();
        }
        UrcapStreamSettings settings;
        settings.host = QStringLiteral("127.0.0.1");
        settings.port = port;
        settings.reconnect = false;
        UrcapStreamSensor sensor(settings);
        QSignalSpy errors(&sensor, &UrcapStreamSensor::errorOccurred);
        sensor.start();
        QVERIFY(errors.wait(kConnectTimeout_ms));
        QCOMPARE(errors.at(0).at(0).toString(),
                 QStringLiteral("FT300 via URCap at 127.0.0.1:%1: connection refused (is the "
                                "Robotiq URCap installed and the sensor running?)")
                     .arg(port));
        QCOMPARE(sensor.state(), SensorLinkState::Failed);

        UrcapStreamSensor unset{UrcapStreamSettings{}};
        QSignalSpy unsetErrors(&unset, &UrcapStreamSensor::errorOccurred);
        unset.start();
        QVERIFY(unsetErrors.wait(2000));
        QVERIFY(unsetErrors.at(0).at(0).toString().contains(QStringLiteral("no robot host set")));
    }

    void aStalledStreamIsDetected() {
        auto& emu = emulator();
        UrcapStreamSensor sensor(settingsFor(emu));
        QSignalSpy stalled(&sensor, &UrcapStreamSensor::streamStalled);
        QSignalSpy resumed(&sensor, &UrcapStreamSensor::streamResumed);
        sensor.start();
        QVERIFY2(waitForState(sensor, SensorLinkState::Streaming), qPrintable(sensor.lastError()));
        emu.setStalled(true);
        QVERIFY(stalled.wait(3000));
        QCOMPARE(sensor.state(), SensorLinkState::Stalled);
        QVERIFY(stalled.at(0).at(0).toDouble() < 0.3);
        QVERIFY(sensor.lastError().contains(QStringLiteral("stream stalled")));
        emu.setStalled(false);
        QVERIFY(resumed.wait(3000));
        QCOMPARE(sensor.state(), SensorLinkState::Streaming);
    }
};

QTEST_GUILESS_MAIN(TestFt300Urcap)
#include "tst_ft300_urcap.moc"
