// SPDX-License-Identifier: Apache-2.0
// FT300 wire protocol: CRC-16/Modbus, stream frames and their resynchronisation, Modbus RTU
// requests and replies, the emulated sensor, stall detection, the URCap text stream.
#include "protocol/ft300/Crc16Modbus.h"
#include "protocol/ft300/Ft300Emulation.h"
#include "protocol/ft300/Ft300Modbus.h"
#include "protocol/ft300/Ft300StreamParser.h"
#include "protocol/StreamStallDetector.h"
#include "protocol/ft300/UrcapStreamParser.h"

#include <QTest>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

using namespace snapid::protocol;

namespace {
using Bytes = std::vector<std::uint8_t>;
using Wrench = std::array<double, 6>;

Bytes hex(const char* text) {
    Bytes out;
    unsigned value = 0;
    int digits = 0;
    for (const char* p = text; *p; ++p) {
        if (*p == ' ')
            continue;
        value = value * 16 + static_cast<unsigned>(std::isdigit(static_cast<unsigned char>(*p))
                                                       ? *p - '0'
                                                       : (std::toupper(*p) - 'A' + 10));
        if (++digits == 2) {
            out.push_back(static_cast<std::uint8_t>(value));
            value = 0;
            digits = 0;
        }
    }
    return out;
}

QString show(const Bytes& bytes) {
    QString text;
    for (auto b : bytes)
        text += QString::asprintf("%02X ", b);
    return text.trimmed();
}

Bytes frameBytes(const Wrench& w) {
    const auto frame = encodeFt300Frame(w);
    return Bytes(frame.begin(), frame.end());
}

void append(Bytes& out, const Bytes& more) {
    out.insert(out.end(), more.begin(), more.end());
}

Wrench quantised(const Wrench& w) {
    Wrench q{};
    for (int c = 0; c < 6; ++c)
        q[c] = c < 3 ? std::round(w[c] * 100.0) / 100.0 : std::round(w[c] * 1000.0) / 1000.0;
    return q;
}

bool sameCounters(const Ft300StreamCounters& a, const Ft300StreamCounters& b) {
    return a.frames == b.frames && a.crcErrors == b.crcErrors && a.resyncs == b.resyncs &&
           a.garbageBytes == b.garbageBytes;
}

// The example frames of docs/protocols.md §6.3, §6.4 (CRCs computed by hand from the rules).
const char* kReadFx = "09 03 00 B4 00 01 C5 64";
const char* kReadSixChannels = "09 03 00 B4 00 06 84 A6";
const char* kStartStream = "09 10 01 9A 00 01 02 02 00 CD CA";
const char* kStartStreamEcho = "09 10 01 9A 00 01 21 52";
const char* kFirmwareProbe = "09 03 01 F4 00 01 C5 4C";
const char* kReadFirmware = "09 03 01 F4 00 03 44 8D";
const char* kReadYear = "09 03 02 02 00 01 25 3A";
const char* kReadSerial = "09 03 01 FE 00 04 25 4D";
const char* kStreamFrameExample = "20 4E 64 00 06 FF E8 03 64 00 CE FF 00 00 8C 19";
const Wrench kStreamFrameExampleWrench{1.00, -2.50, 10.00, 0.100, -0.050, 0.0};
} // namespace

class TestFt300Protocol : public QObject {
    Q_OBJECT
private slots:
    // ---- CRC ------------------------------------------------------------------------------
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

    // ---- stream frames --------------------------------------------------------------------
    void encoderProducesTheReferenceFrame() {
        QCOMPARE(show(frameBytes(kStreamFrameExampleWrench)), show(hex(kStreamFrameExample)));
        Ft300StreamParser parser;
        const auto samples = parser.feed(hex(kStreamFrameExample), 12.5);
        QCOMPARE(samples.size(), std::size_t(1));
        QCOMPARE(samples[0].t_s, 12.5);
        for (int c = 0; c < 6; ++c)
            QCOMPARE(samples[0].wrench[c], kStreamFrameExampleWrench[c]);
        QVERIFY(!samples[0].saturated);
    }

    void randomWrenchesRoundTripAtTheQuantisation() {
        std::mt19937_64 random(20240601);
        std::uniform_real_distribution<double> force(-299.0, 299.0), torque(-29.0, 29.0);
        std::vector<Wrench> sent;
        Bytes stream;
        for (int k = 0; k < 2000; ++k) {
            const Wrench w{force(random),  force(random),  force(random),
                           torque(random), torque(random), torque(random)};
            sent.push_back(w);
            append(stream, frameBytes(w));
        }
        Ft300StreamParser parser;
        const auto samples = parser.feed(stream, 1.0);
        QCOMPARE(samples.size(), sent.size());
        for (std::size_t k = 0; k < sent.size(); ++k) {
            const Wrench q = quantised(sent[k]);
            for (int c = 0; c < 6; ++c) {
                QVERIFY2(std::abs(samples[k].wrench[c] - q[c]) < 1e-9,
                         qPrintable(QString("frame %1 channel %2").arg(k).arg(c)));
                const double halfStep = c < 3 ? 0.005 : 0.0005;
                QVERIFY(std::abs(samples[k].wrench[c] - sent[k][c]) <= halfStep + 1e-9);
            }
        }
        QCOMPARE(parser.counters().frames, std::uint64_t(2000));
        QCOMPARE(parser.counters().crcErrors + parser.counters().resyncs +
                     parser.counters().garbageBytes,
                 std::uint64_t(0));
        QCOMPARE(parser.pendingBytes(), std::size_t(0));
    }

    void valuesBeyondInt16ClampInsteadOfWrapping() {
        const Wrench beyond{400.0, -400.0, 0.0, 40.0, -40.0, 0.0};
        Ft300StreamParser parser;
        const auto samples = parser.feed(frameBytes(beyond), 0.0);
        QCOMPARE(samples.size(), std::size_t(1));
        QCOMPARE(samples[0].wrench[0], 327.67);
        QCOMPARE(samples[0].wrench[1], -327.68);
        QCOMPARE(samples[0].wrench[3], 32.767);
        QCOMPARE(samples[0].wrench[4], -32.768);
        QVERIFY(samples[0].saturated);
    }

    void resynchronisesAfterGarbage() {
        const Wrench a{1, 2, 3, 0.1, 0.2, 0.3}, b{-4, -5, -6, -0.4, -0.5, -0.6};
        Bytes stream;
        const Bytes partial = frameBytes(b);
        stream.insert(stream.end(), partial.end() - 7,
                      partial.end()); // joined mid-frame: 7 stray bytes
        append(stream, frameBytes(a));
        append(stream, hex("01 02 20 11 FF")); // a lone 0x20 that is no header
        append(stream, frameBytes(b));
        Ft300StreamParser parser;
        const auto samples = parser.feed(stream, 0.0);
        QCOMPARE(samples.size(), std::size_t(2));
        QCOMPARE(samples[0].wrench, quantised(a));
        QCOMPARE(samples[1].wrench, quantised(b));
        QCOMPARE(parser.counters().frames, std::uint64_t(2));
        QCOMPARE(parser.counters().garbageBytes, std::uint64_t(7 + 5));
        QCOMPARE(parser.counters().resyncs, std::uint64_t(2));
        QCOMPARE(parser.counters().crcErrors, std::uint64_t(0));
    }

    void falseHeaderInGarbageDoesNotCostTheNextFrame() {
        const Wrench a{7, 8, 9, 0.7, 0.8, 0.9};
        Bytes stream = hex("20 4E 11 22 33 44 55 66 77 88 99 AA"); // header-like garbage, 12 bytes
        append(stream, frameBytes(a));
        Ft300StreamParser parser;
        const auto samples = parser.feed(stream, 0.0);
        QCOMPARE(samples.size(),
                 std::size_t(1)); // a 16-byte skip on CRC failure would have lost it
        QCOMPARE(samples[0].wrench, quantised(a));
        QCOMPARE(parser.counters().crcErrors, std::uint64_t(1));
        QCOMPARE(parser.counters().garbageBytes, std::uint64_t(12));
        QCOMPARE(parser.counters().resyncs, std::uint64_t(1));
    }

    void resynchronisesAfterABadCrcFrame() {
        Ft300FrameEncoder encoder;
        const Wrench a{1, 0, 0, 0, 0, 0}, b{0, 2, 0, 0, 0, 0}, c{0, 0, 3, 0, 0, 0};
        Bytes stream = encoder.nextFrame(a);
        encoder.corruptNextCrcs(1);
        append(stream, encoder.nextFrame(b));
        append(stream, encoder.nextFrame(c));
        QCOMPARE(stream.size(), 3 * kFt300FrameSize_bytes);
        Ft300StreamParser parser;
        const auto samples = parser.feed(stream, 0.0);
        QCOMPARE(samples.size(), std::size_t(2));
        QCOMPARE(samples[0].wrench, quantised(a));
        QCOMPARE(samples[1].wrench, quantised(c));
        QCOMPARE(parser.counters().frames, std::uint64_t(2));
        QCOMPARE(parser.counters().crcErrors, std::uint64_t(1));
        QCOMPARE(parser.counters().garbageBytes, std::uint64_t(16));
        QCOMPARE(parser.counters().resyncs, std::uint64_t(1));
    }

    void chunkBoundariesAtEveryByteOffsetChangeNothing() {
        Ft300FrameEncoder encoder;
        Bytes stream;
        for (int k = 0; k < 3; ++k)
            append(stream, encoder.nextFrame({double(k), 1, 2, 0.01 * k, 0, 0}));
        const Bytes garbage = hex("20 00 13 4E 20");
        encoder.injectGarbage(garbage);
        append(stream, encoder.nextFrame({5, 5, 5, 0.5, 0.5, 0.5}));
        encoder.corruptNextCrcs(1);
        append(stream, encoder.nextFrame({6, 6, 6, 0, 0, 0}));
        append(stream, encoder.nextFrame({-7, -7, -7, 0, 0, 0}));

        Ft300StreamParser whole;
        const auto expected = whole.feed(stream, 0.0);
        QCOMPARE(expected.size(), std::size_t(5));
        QCOMPARE(whole.counters().crcErrors, std::uint64_t(1));
        QCOMPARE(whole.counters().garbageBytes, std::uint64_t(garbage.size() + 16));

        const auto check = [&](const std::vector<std::vector<SensorSample>>& parts,
                               const Ft300StreamParser& parser, const QString& where) {
            std::vector<SensorSample> all;
            for (const auto& part : parts)
                all.insert(all.end(), part.begin(), part.end());
            QVERIFY2(all.size() == expected.size(), qPrintable(where));
            for (std::size_t k = 0; k < all.size(); ++k)
                QVERIFY2(all[k].wrench == expected[k].wrench, qPrintable(where));
            QVERIFY2(sameCounters(parser.counters(), whole.counters()), qPrintable(where));
        };
        const std::span<const std::uint8_t> all(stream);
        for (std::size_t i = 0; i <= stream.size(); ++i)
            for (std::size_t j = i; j <= stream.size(); ++j) {
                Ft300StreamParser parser;
                std::vector<std::vector<SensorSample>> parts;
                parts.push_back(parser.feed(all.subspan(0, i), 0.0));
                parts.push_back(parser.feed(all.subspan(i, j - i), 0.0));
                parts.push_back(parser.feed(all.subspan(j), 0.0));
                check(parts, parser, QString("cuts at %1 and %2").arg(i).arg(j));
            }
        Ft300StreamParser byteByByte;
        std::vector<std::vector<SensorSample>> parts;
        for (std::size_t i = 0; i < stream.size(); ++i)
            parts.push_back(byteByByte.feed(all.subspan(i, 1), 0.0));
        check(parts, byteByByte, "byte by byte");
    }

    void samplesCarryTheDecodeTimeOfTheChunkThatCompletesThem() {
        const Bytes frame = frameBytes({1, 1, 1, 0, 0, 0});
        Ft300StreamParser parser;
        QVERIFY(parser.feed(std::span(frame).first(10), 1.000).empty());
        QCOMPARE(parser.pendingBytes(), std::size_t(10));
        const auto samples = parser.feed(std::span(frame).subspan(10), 1.004);
        QCOMPARE(samples.size(), std::size_t(1));
        QCOMPARE(samples[0].t_s, 1.004);
    }

    // ---- Modbus ---------------------------------------------------------------------------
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

    // ---- emulator -------------------------------------------------------------------------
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

    void periodicFaultsAreCountedExactly() {
        Ft300FrameEncoder encoder;
        encoder.setPeriodicGarbage(10, hex("AA BB CC"));
        encoder.setPeriodicBadCrc(25);
        Ft300StreamParser parser;
        for (int k = 0; k < 100; ++k)
            (void)parser.feed(encoder.nextFrame({0.01 * k, 0, 0, 0, 0, 0}), 0.0);
        // garbage before frames 0,10,...,90; bad CRC on frames 0,25,50,75
        QCOMPARE(parser.counters().frames, std::uint64_t(96));
        QCOMPARE(parser.counters().crcErrors, std::uint64_t(4));
        QCOMPARE(parser.counters().garbageBytes, std::uint64_t(10 * 3 + 4 * 16));
        // frame 0: garbage + bad CRC is one loss of sync; 10..90 garbage: 9; 25, 75: 2; 50 has
        // garbage already
        QCOMPARE(parser.counters().resyncs, std::uint64_t(1 + 9 + 2));
        QCOMPARE(encoder.framesSent(), std::uint64_t(100));
    }

    void saturationIsClippedAndFlagged() {
        Ft300FrameEncoder encoder;
        Ft300StreamParser parser;
        auto samples = parser.feed(encoder.nextFrame({500.0, -10.0, 0.0, 0.0, -45.0, 1.0}), 0.0);
        QCOMPARE(samples.size(), std::size_t(1));
        QCOMPARE(samples[0].wrench, (Wrench{300.0, -10.0, 0.0, 0.0, -30.0, 1.0}));
        QVERIFY(samples[0].saturated);
        samples = parser.feed(encoder.nextFrame({299.99, -10.0, 0.0, 0.0, -29.999, 1.0}), 0.0);
        QVERIFY(!samples[0].saturated);
        encoder.setSaturated(true);
        samples = parser.feed(encoder.nextFrame({1.0, -1.0, 0.0, 0.1, -0.1, 0.0}), 0.0);
        QCOMPARE(samples[0].wrench, (Wrench{300.0, -300.0, 300.0, 30.0, -30.0, 30.0}));
        QVERIFY(samples[0].saturated);
    }

    // ---- stall ----------------------------------------------------------------------------
    void stallIsDetectedWithin50ms() {
        StreamStallDetector detector;        // 50 ms
        QVERIFY(!detector.isStalled(100.0)); // disarmed before the stream starts
        Ft300EmulatedSensor sensor;
        Ft300StreamParser parser;
        (void)sensor.receive(encodeModbusRequest(ft300StartStreamRequest()));
        detector.start(0.0);
        double firstStall = -1.0, lastFrame = -1.0;
        for (int ms = 1; ms <= 400; ++ms) {
            const double t = ms * 0.001;
            if (ms == 205)
                sensor.encoder().setStalled(true);
            if (ms % 10 == 0)
                for (const auto& sample : parser.feed(sensor.tick({1, 0, 0, 0, 0, 0}), t)) {
                    detector.frameReceived(sample.t_s);
                    lastFrame = sample.t_s;
                }
            if (detector.isStalled(t)) {
                QVERIFY2(ms > 205, "no stall while frames arrive every 10 ms");
                if (firstStall < 0)
                    firstStall = t;
            }
        }
        QCOMPARE(lastFrame, 0.2);
        QVERIFY(!detector.isStalled(0.25)); // exactly 50 ms of silence: not yet
        QVERIFY(detector.isStalled(0.2501));
        QVERIFY2(std::abs(firstStall - 0.251) < 1e-9,
                 qPrintable(QString::number(firstStall, 'g', 12)));
        QVERIFY(std::abs(*detector.silence_s(0.3) - 0.1) < 1e-12);
        detector.stop();
        QVERIFY(!detector.isStalled(1.0));
        QVERIFY(!detector.silence_s(1.0));
    }

    // ---- URCap text stream ----------------------------------------------------------------
    void urcapTuplesSplitAnywhereDecodeTheSame() {
        const Wrench a{1.0, -2.5, 10.0, 0.1, -0.05, 0.0},
            b{-123.456789, 0.000001, 299.5, -29.75, 0.003, 12.0};
        std::string text;
        for (const Wrench& w : {a, b, a}) {
            char tuple[160];
            std::snprintf(tuple, sizeof tuple, "( %f , %f , %f , %f , %f , %f )", w[0], w[1], w[2],
                          w[3], w[4], w[5]);
            text += tuple;
        }
        const std::string firstTuple =
            "( 1.000000 , -2.500000 , 10.000000 , 0.100000 , -0.050000 , 0.000000 )";
        QCOMPARE(text.substr(0, firstTuple.size()), firstTuple); // the URCap's "%f" format
        const auto expectValues = [&](const std::vector<SensorSample>& samples,
                                      const QString& where) {
            QVERIFY2(samples.size() == 3, qPrintable(where));
            const Wrench bAt6Decimals{-123.456789, 0.000001, 299.5, -29.75, 0.003, 12.0};
            for (int c = 0; c < 6; ++c) {
                QVERIFY2(samples[0].wrench[c] == a[c] && samples[2].wrench[c] == a[c],
                         qPrintable(where));
                QVERIFY2(std::abs(samples[1].wrench[c] - bAt6Decimals[c]) < 1e-12,
                         qPrintable(where));
            }
        };
        for (std::size_t i = 0; i <= text.size(); ++i)
            for (std::size_t j = i; j <= text.size(); j += 7) {
                UrcapStreamParser parser;
                auto samples = parser.feed(std::string_view(text).substr(0, i), 1.0);
                const auto middle = parser.feed(std::string_view(text).substr(i, j - i), 1.0);
                const auto last = parser.feed(std::string_view(text).substr(j), 1.0);
                samples.insert(samples.end(), middle.begin(), middle.end());
                samples.insert(samples.end(), last.begin(), last.end());
                expectValues(samples, QString("cuts at %1 and %2").arg(i).arg(j));
                QCOMPARE(parser.counters().tuples, std::uint64_t(3));
                QCOMPARE(parser.counters().malformed + parser.counters().garbageBytes,
                         std::uint64_t(0));
            }
        UrcapStreamParser parser;
        std::vector<SensorSample> samples;
        for (std::size_t i = 0; i < text.size(); ++i) {
            const auto got = parser.feed(std::string_view(text).substr(i, 1), 0.001 * double(i));
            samples.insert(samples.end(), got.begin(), got.end());
        }
        expectValues(samples, "char by char");
        QCOMPARE(samples[0].t_s,
                 0.001 * double(firstTuple.size() - 1)); // stamped at the chunk holding ')'
    }

    void urcapMalformedInputIsCountedAndSkipped() {
        UrcapStreamParser parser;
        const std::string good =
            "( 1.000000 , 2.000000 , 3.000000 , 0.100000 , 0.200000 , 0.300000 )";
        const std::string input = "xy( 1 , 2 , 3 )"               // garbage 2, too few fields
                                  "( 1 , 2 , 3 , 4 , 5 , 6 , 7 )" // too many
                                  "( 1 , abc , 3 , 4 , 5 , 6 )"   // not a number
                                  "( 1 , 2 , nan , 4 , 5 , 6 )"   // not finite
                                  "( 1 , 2 , 3 " +                // cut by the next tuple's '('
                                  good +
                                  " ) " + good; // a stray ')' is garbage too
        const auto samples = parser.feed(input, 2.0);
        QCOMPARE(samples.size(), std::size_t(2));
        QCOMPARE(samples[1].wrench, (Wrench{1, 2, 3, 0.1, 0.2, 0.3}));
        QCOMPARE(parser.counters().tuples, std::uint64_t(2));
        QCOMPARE(parser.counters().malformed, std::uint64_t(5));
        QCOMPARE(parser.counters().garbageBytes, std::uint64_t(3));
        QVERIFY2(parser.lastError().find("not closed before the next '('") != std::string::npos,
                 parser.lastError().c_str());

        UrcapStreamParser second;
        (void)second.feed("( 1 , abc , 3 , 4 , 5 , 6 )", 0.0);
        QVERIFY2(second.lastError().find("field 2 'abc' is not a number") != std::string::npos,
                 second.lastError().c_str());
        (void)second.feed("(" + std::string(300, '1'), 0.0);
        QCOMPARE(second.counters().malformed, std::uint64_t(2));
        QCOMPARE(second.feed(good, 0.0).size(), std::size_t(1)); // recovers after an overlong span
        QVERIFY(!second.feed("( 350.0 , 0 , 0 , 0 , 0 , 0 )", 0.0).empty() &&
                second.feed("( 350.0 , 0 , 0 , 0 , 0 , 0 )", 0.0)[0].saturated);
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

QTEST_APPLESS_MAIN(TestFt300Protocol)
#include "tst_ft300_protocol.moc"
