// SPDX-License-Identifier: Apache-2.0
// The serial FT300 driver against the pseudo-terminal emulator: real Modbus RTU through
// QModbusRtuSerialClient, the binary stream through QSerialPort, faults injected at the wire.
#include "SampleLog.h"
#include "WrenchCompare.h"
#include "protocol/ft300/Ft300Modbus.h"
#include "emulators/ft300/Ft300PtyEmulator.h"
#include "drivers/ft300/Ft300SerialSensor.h"

#include <QModbusReply>
#include <QModbusRtuSerialClient>
#include <QSerialPort>
#include <QSignalSpy>
#include <QTest>
#include <QVariant>

#include <cmath>
#include <memory>

using namespace snapid::ft300;
using namespace snapid::emulators;
using snapid::protocol::SensorSample;

namespace {
constexpr int kConnectTimeout_ms = 5000;

Ft300SerialSettings settingsFor(const QString& port) {
    Ft300SerialSettings settings;
    settings.portName = port;
    settings.listenBeforeConnect_ms = 50;
    settings.modbusTimeout_ms = 200;
    settings.modbusRetries = 1;
    settings.jamQuiet_ms = 60;
    return settings;
}

} // namespace

class TestFt300Serial : public QObject {
    Q_OBJECT

private:
    std::unique_ptr<Ft300PtyEmulator> _emulator;

    Ft300PtyEmulator& emulator(const Ft300PtyEmulatorSettings& settings = {}) {
        _emulator = std::make_unique<Ft300PtyEmulator>(settings);
        if (!_emulator->start())
            qFatal("emulator: %s", qPrintable(_emulator->errorString()));
        return *_emulator;
    }

    static bool waitForState(const Ft300SerialSensor& sensor, SensorLinkState state,
                             int timeout_ms = kConnectTimeout_ms) {
        QElapsedTimer clock;
        clock.start();
        while (sensor.state() != state && clock.elapsed() < timeout_ms)
            QTest::qWait(5);
        return sensor.state() == state;
    }

private slots:
    void cleanup() { _emulator.reset(); }

    // Before any driver logic: Qt's serial classes accept the pseudo-terminal at 19200 8N1.
    void qtSerialClassesWorkOnThePty() {
        auto& emu = emulator();
        QSerialPort port(emu.slavePath());
        port.setBaudRate(19200);
        QVERIFY2(port.open(QIODevice::ReadWrite), qPrintable(port.errorString()));
        QVERIFY(port.setDataBits(QSerialPort::Data8));
        QVERIFY(port.setParity(QSerialPort::NoParity));
        QVERIFY(port.setStopBits(QSerialPort::OneStop));
        port.close();

        QModbusRtuSerialClient client;
        client.setConnectionParameter(QModbusDevice::SerialPortNameParameter, emu.slavePath());
        client.setConnectionParameter(QModbusDevice::SerialBaudRateParameter, 19200);
        client.setTimeout(300);
        QVERIFY2(client.connectDevice(), qPrintable(client.errorString()));
        QModbusReply* reply =
            client.sendReadRequest(QModbusDataUnit(QModbusDataUnit::HoldingRegisters, 514, 1), 9);
        QVERIFY(reply);
        QSignalSpy finished(reply, &QModbusReply::finished);
        QVERIFY(finished.wait(2000));
        QCOMPARE(reply->error(), QModbusDevice::NoError);
        QCOMPARE(reply->result().value(0), quint16(2024));
        delete reply;
        client.disconnectDevice();
    }

    void worksThroughASlowLink() {
        Ft300PtyEmulatorSettings emuSettings;
        emuSettings.faults.latency_ms = 40; // every reply and frame arrives 40 ms late
        auto& emu = emulator(emuSettings);
        QVERIFY(emu.description().contains(emu.slavePath()));
        QVERIFY(emu.description().contains(QStringLiteral("local to this machine")));
        Ft300SerialSensor sensor(settingsFor(emu.slavePath()));
        SampleLog log(sensor);
        sensor.start();
        QVERIFY2(waitForState(sensor, SensorLinkState::Streaming), qPrintable(sensor.lastError()));
        QTRY_VERIFY(log.count() >= 10);
        sensor.stop();
        QVERIFY2(waitForState(sensor, SensorLinkState::Disconnected),
                 qPrintable(sensor.lastError()));
        QVERIFY(!emu.isStreaming());
    }

    void readsTheDeviceInfoOverModbus() {
        Ft300PtyEmulatorSettings emuSettings;
        emuSettings.identity.serialNumber = 1234;
        emuSettings.identity.productionYear = 2019;
        auto& emu = emulator(emuSettings);
        Ft300SerialSensor sensor(settingsFor(emu.slavePath()));
        QSignalSpy info(&sensor, &Ft300SerialSensor::deviceInfoRead);
        sensor.readDeviceInfo();
        QVERIFY(info.wait(kConnectTimeout_ms));
        const auto read = info.at(0).at(0).value<Ft300DeviceInfo>();
        QCOMPARE(read.firmware, QStringLiteral("FTS-3.0.2"));
        QCOMPARE(read.serialNumber, QStringLiteral("EMU-1234"));
        QCOMPARE(read.productionYear, 2019);
        QCOMPARE(sensor.deviceInfo().serialNumber, QStringLiteral("EMU-1234"));
        QVERIFY(waitForState(sensor, SensorLinkState::Disconnected));
        QCOMPARE(emu.modbusRepliesSent(), std::uint64_t(3));
        QVERIFY(!emu.isStreaming());
    }

    void streamsAtAbout100Hz() {
        auto& emu = emulator();
        Ft300SerialSensor sensor(settingsFor(emu.slavePath()));
        SampleLog log(sensor);
        sensor.start();
        QVERIFY2(waitForState(sensor, SensorLinkState::Streaming), qPrintable(sensor.lastError()));
        QVERIFY(emu.isStreaming());

        const std::size_t before = log.count();
        const double t0 = sensor.now_s();
        QTest::qWait(1000);
        const double elapsed_s = sensor.now_s() - t0;
        const double rate_Hz = static_cast<double>(log.count() - before) / elapsed_s;
        // Tolerant bounds: the rate is the emulator's, the machine is shared.
        QVERIFY2(rate_Hz > 70.0 && rate_Hz < 130.0, qPrintable(QString::number(rate_Hz)));

        const auto samples = log.samples();
        for (std::size_t i = 1; i < samples.size(); ++i)
            QVERIFY2(samples[i].t_s > samples[i - 1].t_s, "timestamps strictly increase");
        QVERIFY(std::abs(samples.back().t_s - sensor.now_s()) < 1.0); // the clock now_s() reports
        QCOMPARE(sensor.streamCounters().crcErrors, std::uint64_t(0));
    }

    void valuesEqualTheSource() {
        auto& emu = emulator();
        const Wrench wrench{1.25, -2.5, 10.0, 0.125, -0.05, 0.003};
        emu.setSource(constantFt300Source(wrench));
        Ft300SerialSensor sensor(settingsFor(emu.slavePath()));
        SampleLog log(sensor);
        sensor.start();
        QVERIFY2(waitForState(sensor, SensorLinkState::Streaming), qPrintable(sensor.lastError()));
        QTRY_VERIFY(log.count() >= 5);
        for (const SensorSample& s : log.samples()) {
            QVERIFY2(sameWrench(s.wrench, wrench), qPrintable(show(s.wrench)));
            QVERIFY(!s.saturated);
        }
        QVERIFY(sameWrench(sensor.lastSample().wrench, wrench));

        // Sign and scaling at the large end, and the range limit flagged.
        const Wrench large{-250.37, 299.99, -120.0, 29.999, -15.5, 1.0};
        emu.setSource(constantFt300Source(large));
        QTRY_VERIFY(sameWrench(log.last().wrench, large));
        emu.setSaturated(true);
        const Wrench fullScale{-300.0, 300.0, -300.0, 30.0, -30.0, 30.0};
        QTRY_VERIFY(sameWrench(log.last().wrench, fullScale));
        QVERIFY(log.last().saturated);
    }

    void zeroTaresTheCurrentReading() {
        auto& emu = emulator();
        const Wrench a{5.0, -3.0, 20.0, 0.2, -0.1, 0.05};
        emu.setSource(constantFt300Source(a));
        Ft300SerialSensor sensor(settingsFor(emu.slavePath()));
        SampleLog log(sensor);
        sensor.start();
        QVERIFY2(waitForState(sensor, SensorLinkState::Streaming), qPrintable(sensor.lastError()));
        QTRY_VERIFY(sameWrench(log.last().wrench, a));
        sensor.zero();
        QVERIFY(sameWrench(sensor.lastSample().wrench, {}));
        const std::size_t afterZero = log.count();
        QTRY_VERIFY(log.count() > afterZero + 2);
        QVERIFY2(sameWrench(log.last().wrench, {}), qPrintable(show(log.last().wrench)));

        const Wrench b{6.5, -3.0, 25.0, 0.2, 0.0, 0.05};
        emu.setSource(constantFt300Source(b));
        const Wrench difference{1.5, 0.0, 5.0, 0.0, 0.1, 0.0};
        QTRY_VERIFY2(sameWrench(log.last().wrench, difference),
                     qPrintable(show(log.last().wrench)));
    }

    void resynchronisesAfterGarbageAndCountsEveryBadCrc() {
        Ft300PtyEmulatorSettings emuSettings;
        emuSettings.faults.garbageEveryFrames = 7;
        emuSettings.faults.garbageLength_bytes = 5;
        emuSettings.faults.badCrcEveryFrames = 10;
        auto& emu = emulator(emuSettings);
        const Wrench wrench{1.0, 2.0, 3.0, 0.004, 0.005, 0.006};
        emu.setSource(constantFt300Source(wrench));
        Ft300SerialSensor sensor(settingsFor(emu.slavePath()));
        QSignalSpy crcSpy(&sensor, &Ft300SerialSensor::crcErrorsChanged);
        SampleLog log(sensor);
        sensor.start();
        QVERIFY2(waitForState(sensor, SensorLinkState::Streaming), qPrintable(sensor.lastError()));
        QTRY_VERIFY_WITH_TIMEOUT(emu.badCrcFramesSent() >= 8, 5000);
        emu.clearPeriodicFaults();
        // Everything sent before the faults stopped has arrived once good frames follow it.
        const std::uint64_t sent = emu.framesSent();
        QTRY_VERIFY(sensor.streamCounters().frames + emu.badCrcFramesSent() >= sent + 5);

        const auto counters = sensor.streamCounters();
        QCOMPARE(counters.crcErrors, emu.badCrcFramesSent());
        QVERIFY(counters.resyncs >= emu.badCrcFramesSent());
        QVERIFY(counters.garbageBytes >= emu.garbageBytesSent());
        QVERIFY(emu.garbageBytesSent() > 0);
        QVERIFY(!crcSpy.isEmpty());
        QCOMPARE(crcSpy.last().at(0).value<quint64>(), counters.crcErrors);
        for (const SensorSample& s : log.samples())
            QVERIFY2(sameWrench(s.wrench, wrench), "no corrupted frame gets through");
        QCOMPARE(sensor.state(), SensorLinkState::Streaming);
    }

    void detectsAStalledStreamAndItsReturn() {
        Ft300PtyEmulatorSettings emuSettings;
        emuSettings.faults.stallAfter_s = 0.3;
        emuSettings.faults.stallFor_s = 0.5;
        auto& emu = emulator(emuSettings);
        Ft300SerialSensor sensor(settingsFor(emu.slavePath()));
        QSignalSpy stalled(&sensor, &Ft300SerialSensor::streamStalled);
        QSignalSpy resumed(&sensor, &Ft300SerialSensor::streamResumed);
        QSignalSpy errors(&sensor, &Ft300SerialSensor::errorOccurred);
        sensor.start();
        QVERIFY2(waitForState(sensor, SensorLinkState::Streaming), qPrintable(sensor.lastError()));
        QVERIFY(stalled.wait(3000));
        QCOMPARE(sensor.state(), SensorLinkState::Stalled);
        const double silence_s = stalled.at(0).at(0).toDouble();
        QVERIFY2(silence_s >= 0.05 && silence_s < 0.3, qPrintable(QString::number(silence_s)));
        // The error is a second queued signal from the link's thread: it may come a moment later.
        QTRY_VERIFY_WITH_TIMEOUT(!errors.isEmpty(), 1000);
        QVERIFY2(errors.last().at(0).toString().contains(QStringLiteral("stream stalled")),
                 qPrintable(errors.last().at(0).toString()));
        QVERIFY(resumed.wait(3000));
        QCOMPARE(sensor.state(), SensorLinkState::Streaming);
        QCOMPARE(stalled.count(), 1);
    }

    void jamStopsTheStreamAndModbusAnswersAgain() {
        auto& emu = emulator();
        Ft300SerialSensor sensor(settingsFor(emu.slavePath()));
        SampleLog log(sensor);
        QSignalSpy streamStopped(&emu, &Ft300PtyEmulator::streamStopped);
        sensor.start();
        QVERIFY2(waitForState(sensor, SensorLinkState::Streaming), qPrintable(sensor.lastError()));
        QTRY_VERIFY(log.count() >= 3);
        sensor.stop();
        QVERIFY(waitForState(sensor, SensorLinkState::Disconnected));
        QCOMPARE(streamStopped.count(), 1);
        QVERIFY(!emu.isStreaming());
        const std::uint64_t framesAtStop = emu.framesSent();
        const std::size_t samplesAtStop = log.count();

        // Modbus answers again: a fresh device-info read, then a new stream.
        QSignalSpy info(&sensor, &Ft300SerialSensor::deviceInfoRead);
        const std::uint64_t replies = emu.modbusRepliesSent();
        sensor.readDeviceInfo();
        QVERIFY(info.wait(kConnectTimeout_ms));
        QCOMPARE(emu.modbusRepliesSent(), replies + 3);
        QCOMPARE(emu.framesSent(), framesAtStop); // nothing was streamed meanwhile
        QCOMPARE(log.count(), samplesAtStop);
        QVERIFY(waitForState(sensor, SensorLinkState::Disconnected));
        sensor.start();
        QVERIFY2(waitForState(sensor, SensorLinkState::Streaming), qPrintable(sensor.lastError()));
        QTRY_VERIFY(log.count() > samplesAtStop + 3);
    }

    void aStreamLeftRunningIsJammedBeforeModbus() {
        auto& emu = emulator();
        { // An earlier session started the stream and went away without stopping it.
            QSerialPort port(emu.slavePath());
            QVERIFY(port.open(QIODevice::ReadWrite));
            const auto start =
                snapid::protocol::encodeModbusRequest(snapid::protocol::ft300StartStreamRequest());
            port.write(reinterpret_cast<const char*>(start.data()), qint64(start.size()));
            QVERIFY(port.waitForBytesWritten(500));
            QTRY_VERIFY(emu.isStreaming());
        }
        Ft300SerialSensor sensor(settingsFor(emu.slavePath()));
        QSignalSpy streamStopped(&emu, &Ft300PtyEmulator::streamStopped);
        QSignalSpy info(&sensor, &Ft300SerialSensor::deviceInfoRead);
        sensor.start();
        QVERIFY2(waitForState(sensor, SensorLinkState::Streaming), qPrintable(sensor.lastError()));
        QCOMPARE(streamStopped.count(), 1); // jammed first
        QCOMPARE(info.count(), 1);          // then Modbus
        QVERIFY(emu.isStreaming());         // then streaming again
    }

    void noReplyGivesAClearError() {
        Ft300PtyEmulatorSettings emuSettings;
        emuSettings.answerModbus = false;
        auto& emu = emulator(emuSettings);
        Ft300SerialSensor sensor(settingsFor(emu.slavePath()));
        QSignalSpy errors(&sensor, &Ft300SerialSensor::errorOccurred);
        sensor.start();
        QVERIFY(errors.wait(kConnectTimeout_ms));
        const QString text = errors.at(0).at(0).toString();
        QCOMPARE(text, QStringLiteral("FT300 on %1: no reply from slave 9 (check wiring, power and "
                                      "baud rate 19200)")
                           .arg(emu.slavePath()));
        QCOMPARE(sensor.state(), SensorLinkState::Failed);
        QCOMPARE(sensor.lastError(), text);
    }

    void wrongSlaveIdGetsNoReply() {
        auto& emu = emulator();
        auto settings = settingsFor(emu.slavePath());
        settings.slaveId = 7;
        Ft300SerialSensor sensor(settings);
        QSignalSpy errors(&sensor, &Ft300SerialSensor::errorOccurred);
        sensor.start();
        QVERIFY(errors.wait(kConnectTimeout_ms));
        QVERIFY2(errors.at(0).at(0).toString().contains(QStringLiteral("no reply from slave 7")),
                 qPrintable(errors.at(0).at(0).toString()));
    }

    void anotherDeviceIsNotTakenForAnFt300() {
        Ft300PtyEmulatorSettings emuSettings;
        emuSettings.identity.firmwarePrefix = "XYZ";
        auto& emu = emulator(emuSettings);
        Ft300SerialSensor sensor(settingsFor(emu.slavePath()));
        QSignalSpy errors(&sensor, &Ft300SerialSensor::errorOccurred);
        sensor.start();
        QVERIFY(errors.wait(kConnectTimeout_ms));
        const QString text = errors.at(0).at(0).toString();
        QVERIFY2(text.contains(QStringLiteral("not an FT300: firmware register reads 'XYZ-3.0.2'")),
                 qPrintable(text));
        QVERIFY(!emu.isStreaming()); // nothing was written to a device we do not know
    }

    void missingAndBusyPortsAreNamed() {
        {
            Ft300SerialSensor sensor(settingsFor(QStringLiteral("/dev/ttySNAPID-missing")));
            QSignalSpy errors(&sensor, &Ft300SerialSensor::errorOccurred);
            sensor.start();
            QVERIFY(errors.wait(kConnectTimeout_ms));
            QCOMPARE(errors.at(0).at(0).toString(),
                     QStringLiteral("FT300 on /dev/ttySNAPID-missing: no such serial port (is the "
                                    "USB/RS-485 adapter plugged in?)"));
        }
        auto& emu = emulator();
        QSerialPort holder(emu.slavePath());
        QVERIFY(holder.open(QIODevice::ReadWrite)); // another program has the port
        Ft300SerialSensor sensor(settingsFor(emu.slavePath()));
        QSignalSpy errors(&sensor, &Ft300SerialSensor::errorOccurred);
        sensor.start();
        QVERIFY(errors.wait(kConnectTimeout_ms));
        QVERIFY2(errors.at(0).at(0).toString().contains(QStringLiteral("port busy")),
                 qPrintable(errors.at(0).at(0).toString()));
    }

    void aHangUpIsReported() {
        Ft300PtyEmulatorSettings emuSettings;
        emuSettings.faults.dropAfter_s = 0.3; // the adapter is unplugged 0.3 s into the stream
        auto& emu = emulator(emuSettings);
        Ft300SerialSensor sensor(settingsFor(emu.slavePath()));
        QSignalSpy errors(&sensor, &Ft300SerialSensor::errorOccurred);
        QSignalSpy hungUp(&emu, &Ft300PtyEmulator::hungUp);
        sensor.start();
        QVERIFY2(waitForState(sensor, SensorLinkState::Streaming), qPrintable(sensor.lastError()));
        QVERIFY(hungUp.wait(3000));
        QTRY_VERIFY(!errors.isEmpty());
        const QString text = errors.at(0).at(0).toString();
        QVERIFY2(text.startsWith(
                     QStringLiteral("FT300 on %1: the serial port went away").arg(emu.slavePath())),
                 qPrintable(text));
        QCOMPARE(sensor.state(), SensorLinkState::Failed);
    }
};

QTEST_GUILESS_MAIN(TestFt300Serial)
#include "tst_ft300_serial.moc"
