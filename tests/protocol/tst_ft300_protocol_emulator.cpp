// SPDX-License-Identifier: Apache-2.0
// The emulated FT300 sensor: its answers parse back (split requests too), it refuses what the
// real sensor cannot do, and its stream starts on register 410 and stops on the jam.
#include "Ft300Frames.h"

#include "protocol/ft300/Crc16Modbus.h"
#include "protocol/ft300/Ft300Emulation.h"
#include "protocol/ft300/Ft300Modbus.h"

#include <QTest>

#include <span>

using namespace snapid::protocol;
using namespace snapid::protocol::ft300_test;

class TestFt300ProtocolEmulator : public QObject {
    Q_OBJECT
private slots:
    void emulatorAnswersParseBack() {
        Ft300Identity identity;
        identity.firmwareMajor = 1;
        identity.firmwareMinor = 2;
        identity.firmwarePatch = 3;
        identity.serialNumber = 1234;
        identity.productionYear = 2019;
        Ft300EmulatedSensor sensor(identity);

        const auto firmware = ft300ReadFirmwareRequest();
        const Bytes firmwareReply = sensor.receive(encodeModbusRequest(firmware));
        QCOMPARE(show(firmwareReply),
                 show(hex("09 03 06 46 54 53 01 02 03 78 3A"))); // CRC computed independently
        auto parsed = parseModbusReply(firmwareReply, firmware);
        QCOMPARE(parsed.status, ModbusDecodeStatus::Ok);
        QCOMPARE(decodeFt300Firmware(parsed.registers), std::string("FTS-1.2.3"));

        const auto serial = ft300ReadSerialNumberRequest();
        parsed = parseModbusReply(sensor.receive(encodeModbusRequest(serial)), serial);
        QCOMPARE(parsed.status, ModbusDecodeStatus::Ok);
        QCOMPARE(decodeFt300SerialNumber(parsed.registers), std::string("EMU-1234"));

        const auto year = ft300ReadProductionYearRequest();
        parsed = parseModbusReply(sensor.receive(encodeModbusRequest(year)), year);
        QCOMPARE(parsed.registers, std::vector<std::uint16_t>{2019});

        // polled wrench: signed registers 180..185
        QVERIFY(sensor.tick({-1.5, 2.25, -300.0, 0.125, -0.001, 3.0})
                    .empty()); // not streaming: no frames
        const auto six = readHoldingRegistersRequest(ft300::kRegisterForceX, 6);
        parsed = parseModbusReply(sensor.receive(encodeModbusRequest(six)), six);
        QCOMPARE(parsed.status, ModbusDecodeStatus::Ok);
        std::vector<int> signedValues;
        for (auto r : parsed.registers)
            signedValues.push_back(static_cast<std::int16_t>(r));
        QCOMPARE(signedValues, (std::vector<int>{-150, 225, -30000, 125, -1, 3000}));

        // two requests in one write, split across a call: both answered, in order
        Bytes twoRequests = encodeModbusRequest(year);
        append(twoRequests, encodeModbusRequest(firmware));
        Bytes replies = sensor.receive(std::span(twoRequests).first(11));
        append(replies, sensor.receive(std::span(twoRequests).subspan(11)));
        Bytes expected = encodeReadHoldingRegistersReply(9, std::vector<std::uint16_t>{2019});
        append(expected, firmwareReply);
        QCOMPARE(show(replies), show(expected));
    }

    void emulatorRejectsWhatTheSensorCannotDo() {
        Ft300EmulatedSensor sensor;
        const auto unmapped = readHoldingRegistersRequest(300, 1);
        auto parsed = parseModbusReply(sensor.receive(encodeModbusRequest(unmapped)), unmapped);
        QCOMPARE(parsed.status, ModbusDecodeStatus::Exception);
        QCOMPARE(parsed.exceptionCode, std::uint8_t(ModbusException::IllegalDataAddress));
        QVERIFY2(parsed.error.find("read 1 register(s) at 300") != std::string::npos,
                 parsed.error.c_str());

        const auto writeForce = writeSingleRegisterRequest(ft300::kRegisterForceX, 5);
        parsed = parseModbusReply(sensor.receive(encodeModbusRequest(writeForce)), writeForce);
        QCOMPARE(parsed.status, ModbusDecodeStatus::Exception);
        QCOMPARE(parsed.exceptionCode, std::uint8_t(ModbusException::IllegalDataAddress));

        Bytes readInput = hex("09 04 00 B4 00 01"); // FC04 is not served
        appendCrc16Modbus(readInput);
        const Bytes illegal = sensor.receive(readInput);
        QCOMPARE(illegal.size(), std::size_t(5));
        QCOMPARE(illegal[1], std::uint8_t(0x84));
        QCOMPARE(illegal[2], std::uint8_t(ModbusException::IllegalFunction));

        Bytes corrupted = encodeModbusRequest(ft300ReadFirmwareRequest());
        corrupted[5] ^= 0x10;
        QVERIFY(sensor.receive(corrupted).empty()); // silent, as a slave
        QVERIFY(sensor.receive(encodeModbusRequest(readHoldingRegistersRequest(500, 3, 8)))
                    .empty()); // other slave
        QVERIFY(!sensor.receive(encodeModbusRequest(ft300ReadFirmwareRequest()))
                     .empty()); // still serving
    }

    void streamStartsOnRegister410AndStopsOnTheJam() {
        Ft300EmulatedSensor sensor;
        // the driver jams first in case a previous session left the stream on: harmless in Modbus
        // mode
        QVERIFY(sensor.receive(ft300StreamStopJam()).empty());
        QCOMPARE(show(sensor.receive(encodeModbusRequest(ft300StartStreamRequest()))),
                 show(hex(kStartStreamEcho)));
        QVERIFY(sensor.isStreaming());

        Ft300StreamParser parser;
        const Bytes frame = sensor.tick(kStreamFrameExampleWrench);
        QCOMPARE(show(frame), show(hex(kStreamFrameExample)));
        QCOMPARE(parser.feed(frame, 0.0).size(), std::size_t(1));

        QVERIFY(sensor.receive(encodeModbusRequest(ft300ReadFirmwareRequest()))
                    .empty()); // no polling while streaming
        const Bytes shortJam(49, 0xFF);
        QVERIFY(sensor.receive(shortJam).empty());
        QVERIFY(sensor.isStreaming()); // 49 plus a non-0xFF byte do not make a run of 50
        QVERIFY(sensor.receive(Bytes{0x00}).empty());
        QVERIFY(sensor.receive(shortJam).empty());
        QVERIFY(sensor.isStreaming());
        QVERIFY(sensor.receive(Bytes{0xFF}).empty());
        QVERIFY(!sensor.isStreaming());
        QVERIFY(sensor.tick(kStreamFrameExampleWrench).empty());
        const auto firmware = ft300ReadFirmwareRequest();
        QCOMPARE(parseModbusReply(sensor.receive(encodeModbusRequest(firmware)), firmware).status,
                 ModbusDecodeStatus::Ok);
    }
};

QTEST_APPLESS_MAIN(TestFt300ProtocolEmulator)
#include "tst_ft300_protocol_emulator.moc"
