// SPDX-License-Identifier: Apache-2.0
// The FT300's URCap text stream: tuples split anywhere decode the same, and malformed input is
// counted and skipped, the parser recovering after it.
#include "Ft300Frames.h"

#include "protocol/ft300/UrcapStreamParser.h"

#include <QTest>

#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

using namespace snapid::protocol;
using snapid::protocol::ft300_test::Wrench;

class TestFt300ProtocolUrcap : public QObject {
    Q_OBJECT
private slots:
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
};

QTEST_APPLESS_MAIN(TestFt300ProtocolUrcap)
#include "tst_ft300_protocol_urcap.moc"
