// SPDX-License-Identifier: Apache-2.0
// The FT300's Modbus RTU: CRC-16/Modbus on known vectors, requests equal the reference frames
// (or throw naming the request), replies parse and name every failure, the identity registers
// decode as the drivers print them, and the fuzzers' oversized read count gets an exception.
#include "Ft300Frames.h"

#include "protocol/ft300/Crc16Modbus.h"
#include "protocol/ft300/Ft300Emulation.h"
#include "protocol/ft300/Ft300Modbus.h"

#include <QTest>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <string>

using namespace snapid::protocol;
using namespace snapid::protocol::ft300_test;

class TestFt300ProtocolModbus : public QObject {
    Q_OBJECT
private slots:
    void crcMatchesKnownVectors() {
        const std::string check = "123456789";
        QCOMPARE(crc16Modbus(Bytes(check.begin(), check.end())),
                 std::uint16_t(0x4B37)); // CRC-16/MODBUS check value
        QCOMPARE(crc16Modbus(Bytes{}), std::uint16_t(0xFFFF));
        for (const char* text :
             {kReadFx, kReadSixChannels, kStartStream, kStartStreamEcho, kFirmwareProbe,
              kReadFirmware, kReadYear, kReadSerial, kStreamFrameExample}) {
            const Bytes frame = hex(text);
            QVERIFY2(hasValidCrc16Modbus(frame), text);
            Bytes body(frame.begin(), frame.end() - 2);
            appendCrc16Modbus(body);
            QCOMPARE(show(body), show(frame));
        }
        Bytes corrupted = hex(kReadFx);
        corrupted[3] ^= 0x01;
        QVERIFY(!hasValidCrc16Modbus(corrupted));
        QVERIFY(!hasValidCrc16Modbus(Bytes{0x09, 0x03}));
    }

    void modbusRequestsEqualTheReferenceFrames() {
        QCOMPARE(show(encodeModbusRequest(readHoldingRegistersRequest(ft300::kRegisterForceX, 1))),
                 show(hex(kReadFx)));
        QCOMPARE(show(encodeModbusRequest(readHoldingRegistersRequest(ft300::kRegisterForceX, 6))),
                 show(hex(kReadSixChannels)));
        QCOMPARE(
            show(encodeModbusRequest(readHoldingRegistersRequest(ft300::kRegisterFirmware, 1))),
            show(hex(kFirmwareProbe)));
        QCOMPARE(show(encodeModbusRequest(ft300ReadFirmwareRequest())), show(hex(kReadFirmware)));
        QCOMPARE(show(encodeModbusRequest(ft300ReadSerialNumberRequest())), show(hex(kReadSerial)));
        QCOMPARE(show(encodeModbusRequest(ft300ReadProductionYearRequest())), show(hex(kReadYear)));
        QCOMPARE(show(encodeModbusRequest(ft300StartStreamRequest())), show(hex(kStartStream)));
        // FC06 alternative to start the stream; CRC computed independently (Python, bitwise)
        QCOMPARE(show(encodeModbusRequest(writeSingleRegisterRequest(ft300::kRegisterOutputSelect,
                                                                     ft300::kOutputSelectStream))),
                 show(hex("09 06 01 9A 02 00 A8 31")));
        const Bytes jam = ft300StreamStopJam();
        QCOMPARE(jam.size(), std::size_t(50));
        QVERIFY(std::all_of(jam.begin(), jam.end(), [](std::uint8_t b) { return b == 0xFF; }));
    }

    void unencodableRequestsThrowNamingTheRequest() {
        auto request = writeMultipleRegistersRequest(ft300::kRegisterOutputSelect, {1, 2});
        request.count = 3;
        try {
            (void)encodeModbusRequest(request);
            QFAIL("expected std::invalid_argument");
        } catch (const std::invalid_argument& error) {
            QVERIFY2(std::string(error.what()).find("slave 9, FC10 write 3 register(s) at 410") !=
                         std::string::npos,
                     error.what());
        }
        try {
            (void)encodeModbusRequest(readHoldingRegistersRequest(500, 0));
            QFAIL("expected std::invalid_argument");
        } catch (const std::invalid_argument& error) {
            QVERIFY2(std::string(error.what()).find("count must be 1..125") != std::string::npos,
                     error.what());
        }
    }

    void repliesParseAndReportEveryFailureClearly() {
        const auto year = ft300ReadProductionYearRequest();
        // exact reply, arriving in two pieces
        Bytes reply = encodeReadHoldingRegistersReply(9, std::vector<std::uint16_t>{2021});
        QCOMPARE(parseModbusReply(std::span(reply).first(4), year).status,
                 ModbusDecodeStatus::Incomplete);
        auto parsed = parseModbusReply(reply, year);
        QCOMPARE(parsed.status, ModbusDecodeStatus::Ok);
        QCOMPARE(parsed.length_bytes, std::size_t(7));
        QCOMPARE(parsed.registers, std::vector<std::uint16_t>{2021});
        QVERIFY(parsed.error.empty());

        reply[4] ^= 0x01;
        parsed = parseModbusReply(reply, year);
        QCOMPARE(parsed.status, ModbusDecodeStatus::BadCrc);
        QVERIFY2(parsed.error.find("read 1 register(s) at 514") != std::string::npos,
                 parsed.error.c_str());
        QVERIFY2(parsed.error.find("CRC mismatch") != std::string::npos, parsed.error.c_str());

        // exception reply 09 83 02 + CRC (computed independently)
        const Bytes exception = hex("09 83 02 41 33");
        QCOMPARE(show(encodeExceptionReply(9, 0x03, ModbusException::IllegalDataAddress)),
                 show(exception));
        parsed = parseModbusReply(exception, year);
        QCOMPARE(parsed.status, ModbusDecodeStatus::Exception);
        QCOMPARE(parsed.exceptionCode, std::uint8_t(2));
        QVERIFY2(parsed.error.find("illegal data address") != std::string::npos,
                 parsed.error.c_str());

        parsed = parseModbusReply(
            encodeReadHoldingRegistersReply(7, std::vector<std::uint16_t>{2021}), year);
        QCOMPARE(parsed.status, ModbusDecodeStatus::Malformed);
        QVERIFY2(parsed.error.find("answered by slave 7") != std::string::npos,
                 parsed.error.c_str());

        parsed = parseModbusReply(
            encodeReadHoldingRegistersReply(9, std::vector<std::uint16_t>{1, 2}), year);
        QCOMPARE(parsed.status, ModbusDecodeStatus::Malformed);
        QVERIFY2(parsed.error.find("4 data bytes, expected 2") != std::string::npos,
                 parsed.error.c_str());

        parsed = parseModbusReply(hex(kStartStreamEcho), ft300StartStreamRequest());
        QCOMPARE(parsed.status, ModbusDecodeStatus::Ok);
        QCOMPARE(parsed.address, ft300::kRegisterOutputSelect);
        QCOMPARE(parsed.countOrValue, std::uint16_t(1));
    }

    void identityRegistersDecodeAsTheDriversPrintThem() {
        // 'F' 'T' | 'S' 1 | 2 3  (big-endian bytes of registers 500..502)
        const std::vector<std::uint16_t> firmware{0x4654, 0x5301, 0x0203};
        QCOMPARE(decodeFt300Firmware(firmware), std::string("FTS-1.2.3"));
        QVERIFY(looksLikeFt300Firmware(firmware));
        QVERIFY(!looksLikeFt300Firmware(std::vector<std::uint16_t>{0x4154, 0x5301, 0x0203}));
        // "ABC", number 0x0001_0002 = 65538: bytes [reg513 hi, lo, reg512 hi, lo]
        QCOMPARE(
            decodeFt300SerialNumber(std::vector<std::uint16_t>{0x4142, 0x4300, 0x0002, 0x0001}),
            std::string("ABC-65538"));
        QCOMPARE(
            decodeFt300SerialNumber(std::vector<std::uint16_t>{0x4142, 0x4300, 0x0007, 0x0000}),
            std::string("ABC-0007"));
        QCOMPARE(decodeFt300SerialNumber(std::vector<std::uint16_t>{0x4142, 0x4300, 0, 0}),
                 std::string("UNKNOWN"));
    }

    // Fuzz regression input (tests/fuzz/regressions/modbus): a CRC-valid FC03 asking for 59483
    // registers decodes, and the emulated FT300 answers it with the IllegalDataValue exception
    // the driver reads, as the Modbus spec asks for a count outside 1..125.
    void oversizedReadCountGetsAnException() {
        std::ifstream in(SNAPID_FUZZ_REGRESSIONS "/modbus/fc03-count-59483.bin", std::ios::binary);
        QVERIFY(in);
        const Bytes frame((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const ModbusRequestFrame request = parseModbusRequest(frame);
        QCOMPARE(request.status, ModbusDecodeStatus::Ok);
        QCOMPARE(int(request.request.count), 59483);
        Ft300RegisterMap registers;
        const ModbusReply reply = parseModbusReply(registers.answer(request.request), request.request);
        QCOMPARE(reply.status, ModbusDecodeStatus::Exception);
        QCOMPARE(reply.exceptionCode, std::uint8_t(ModbusException::IllegalDataValue));
    }
};

QTEST_APPLESS_MAIN(TestFt300ProtocolModbus)
#include "tst_ft300_protocol_modbus.moc"
