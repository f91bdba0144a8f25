// SPDX-License-Identifier: Apache-2.0
// The FT300 data stream: frames encode to the reference bytes and decode at the quantisation,
// clamp instead of wrapping, resynchronise after garbage and bad CRCs whatever the chunking, are
// stamped with the time of the chunk that completes them, the emulated faults are counted
// exactly, saturation is clipped and flagged, and a stalled stream is detected within 50 ms.
#include "Ft300Frames.h"

#include "protocol/StreamStallDetector.h"
#include "protocol/ft300/Ft300Emulation.h"
#include "protocol/ft300/Ft300Modbus.h"
#include "protocol/ft300/Ft300StreamParser.h"

#include <QTest>

#include <cmath>
#include <random>
#include <span>

using namespace snapid::protocol;
using namespace snapid::protocol::ft300_test;

namespace {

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

} // namespace

class TestFt300ProtocolStream : public QObject {
    Q_OBJECT
private slots:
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
};

QTEST_APPLESS_MAIN(TestFt300ProtocolStream)
#include "tst_ft300_protocol_stream.moc"
