// SPDX-License-Identifier: Apache-2.0
// States and channels: the words and signs every view and the recovery planner rely on.
#include "method/Channel.h"
#include "method/Phase.h"
#include "method/State.h"
#include "method/StatePalette.h"

#include <QTest>

using namespace snapid;

class TestState : public QObject {
    Q_OBJECT
private slots:
    void signsRoundTrip() {
        for (int s = 1; s <= kStateCount; ++s)
            QCOMPARE(stateFromSigns(stateDxSign(s), stateDthetaSign(s)), s);
    }
    void signsFollowTheTable() {
        QCOMPARE(stateDxSign(7), +1);
        QCOMPARE(stateDthetaSign(7), -1);
        QCOMPARE(stateDxSign(8), -1);
        QCOMPARE(stateDthetaSign(8), +1);
        QCOMPARE(stateDxSign(4), 0);
        QCOMPARE(stateDthetaSign(3), 0);
    }
    void labelsNameTheOffset() {
        QCOMPARE(QString::fromStdString(stateLabel(7)), QString::fromUtf8("(7) dx > 0, d\u03b8z < 0"));
        QCOMPARE(QString::fromStdString(stateLabel(1)), QStringLiteral("(1) success"));
        QCOMPARE(QString::fromStdString(stateLabel(3)), QStringLiteral("(3) dx < 0"));
    }
    void paletteGivesEveryStateItsOwnColour() {
        for (int a = 1; a <= kStateCount; ++a) {
            QVERIFY(!(stateRgb(a) == unlabelledRgb()));
            for (int b = a + 1; b <= kStateCount; ++b) QVERIFY2(!(stateRgb(a) == stateRgb(b)), qPrintable(QString("%1 %2").arg(a).arg(b)));
        }
        const Rgb success = stateRgb(kSuccessState);
        QVERIFY2(success.g > success.r + 60 && success.g > success.b + 60, "success is green");
        const Rgb dthetaPositive = stateRgb(4);
        QVERIFY2(dthetaPositive.r > dthetaPositive.g + 60, "state 4 is red");
        QVERIFY(stateRgb(std::nullopt) == unlabelledRgb());
        QVERIFY(stateRgb(0) == unlabelledRgb());
        QVERIFY(stateRgb(10) == unlabelledRgb());
    }
    void channelsAndPhases() {
        QCOMPARE(channelIndex("Fz"), 2);
        QCOMPARE(channelIndex("tz"), 5);
        QCOMPARE(channelIndex("fw"), -1);
        QCOMPARE(QString(channelInfo(3).unit.data()), QStringLiteral("N m"));
        QVERIFY(phaseFromKey("probe_nx") == Phase::ProbeNx);
        QVERIFY(!phaseFromKey("probe_zz").has_value());
    }
};

QTEST_APPLESS_MAIN(TestState)
#include "tst_state.moc"
