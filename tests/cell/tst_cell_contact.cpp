// SPDX-License-Identifier: Apache-2.0
// Snap-fit physics of the virtual cell: symmetry, sign of the lateral forces, peak force, the
// snap-through drop, hook states, determinism, no numerical chatter at boundary offsets, the
// friction of the compliance unit's axial slide.
#include "cell/PaperCampaigns.h"
#include "cell/WristCompliance.h"
#include "VirtualTrialRun.h"

#include <QTest>

#include <algorithm>
#include <cmath>

using namespace snapid::cell;
using snapid::Phase;

namespace {

// No scatter and an ideal sensor, so that symmetry can be checked exactly.
VirtualCellSettings quietCell() {
    VirtualCellSettings s;
    // Every field named: an aggregate with fewer values would leave newer fields at their defaults.
    TrialVariationSettings& v = s.variation;
    v.startRepeatability_mm = v.startRepeatability_deg = 0.0;
    v.graspOffsetX_mm = v.graspOffsetY_mm = v.graspYaw_deg = 0.0;
    v.fixtureOffsetX_mm = v.fixtureOffsetY_mm = v.fixtureYaw_deg = 0.0;
    v.frictionRelative = v.modulusRelative = v.contactStiffnessRelative = 0.0;
    s.sensor.forceNoise_N = s.sensor.torqueNoiseXY_Nm = s.sensor.torqueNoiseZ_Nm = 0.0;
    s.sensor.biasForce_N = s.sensor.biasTorque_Nm = 0.0;
    s.sensor.driftForce_N_per_s = s.sensor.driftTorque_Nm_per_s = 0.0;
    s.sensor.timestampJitter_s = 0.0;
    return s;
}

double mean(const std::vector<double>& v) {
    double s = 0.0;
    for (double x : v) s += x;
    return s / static_cast<double>(v.size());
}

double maxAbs(const std::vector<double>& v) {
    double m = 0.0;
    for (double x : v) m = std::max(m, std::abs(x));
    return m;
}

double peakBefore(const snapid::Profile& p, double t_s) {
    double m = 0.0;
    for (size_t i = 0; i < p.size() && p.t[i] <= t_s; ++i) m = std::max(m, p.channels[2][i]);
    return m;
}

VirtualTrialRun run(VirtualCell& cell, double dx, double dtheta, bool probing = true, std::uint64_t seed = 1) {
    TrialProcedureSettings s;
    s.probing = probing;
    return runVirtualTrial(cell, "t", {dx, 0.0, 0.0, 0.0, dtheta}, seed, s);
}

const snapid::Profile& assembly(const VirtualTrialRun& t) { return t.phase(Phase::Assembly); }

} // namespace

class TestCellContact : public QObject {
    Q_OBJECT
private slots:
    void centredPartHasNoLateralForce() {
        VirtualCell cell(PartDescription::fourHookBox(), quietCell());
        const auto t = run(cell, 0.0, 0.0);
        const auto& a = assembly(t);
        QVERIFY(peakBefore(a, 2.0) > 30.0);
        QVERIFY2(maxAbs(a.channels[0]) < 0.05 && maxAbs(a.channels[1]) < 0.05, "Fx, Fy cancel in opposing hook pairs");
        for (int c = 3; c < 6; ++c) QVERIFY(maxAbs(a.channels[c]) < 0.005);
        QVERIFY(t.recorded.seated);
    }
    // The part is mirror-symmetric in x: mirroring dx mirrors Fx and Ty (and leaves Fz alone), both
    // for a guided success (0.5 mm) and a jam on the ridge (1.5 mm).
    void mirroredDxMirrorsLateralForceAndTorque() {
        VirtualCell cell(PartDescription::fourHookBox(), quietCell());
        for (double dx : {0.5, 1.5}) {
            const auto plus = run(cell, dx, 0.0);
            const auto minus = run(cell, -dx, 0.0);
            for (int c : {0, 4}) {
                const double p = mean(assembly(plus).channels[c]);
                const double m = mean(assembly(minus).channels[c]);
                QVERIFY2(std::abs(p) > (c == 0 ? 0.2 : 0.02), qPrintable(QString("dx %1 channel %2: %3").arg(dx).arg(c).arg(p)));
                QVERIFY2(std::abs(p + m) < 0.02 * std::abs(p), qPrintable(QString("dx %1 channel %2: %3 vs %4").arg(dx).arg(c).arg(p).arg(m)));
            }
            QVERIFY(std::abs(mean(assembly(plus).channels[2]) - mean(assembly(minus).channels[2])) < 0.01 * mean(assembly(plus).channels[2]));
        }
    }
    void mirroredRotationMirrorsTz() {
        VirtualCell cell(PartDescription::fourHookBox(), quietCell());
        for (double dtheta : {0.5, 1.5}) {
            const double p = mean(assembly(run(cell, 0.0, dtheta)).channels[5]);
            const double m = mean(assembly(run(cell, 0.0, -dtheta)).channels[5]);
            QVERIFY2(std::abs(p) > 0.002, qPrintable(QString::number(p)));
            QVERIFY(std::abs(p + m) < 0.02 * std::abs(p));
        }
    }
    // Before t_span the aligned part peaks at about the design value (4 x P x 1.51 = 41 N); more
    // rotation adds the notch chamfer's push. A jam rides its ridge slope on the bending arm much like
    // a good hook rides its chamfer, so it only pulls clear of the aligned peak once its tip reaches
    // the ridge floor (near the good hook's entry into the latch, ~1.8 s): by 2.0 s it is well above
    // the aligned peak and still climbing (the numbers changed with the ridge-ride model).
    void peakForceGrowsWithMisalignment() {
        VirtualCell cell(PartDescription::fourHookBox(), quietCell());
        const double aligned = peakBefore(assembly(run(cell, 0.0, 0.0, false)), 2.0);
        QVERIFY(aligned > 30.0 && aligned < 45.0);
        const double turned = peakBefore(assembly(run(cell, 0.0, 0.75, false)), 2.0);
        QVERIFY(turned > aligned);
        for (double dx : {1.0, 1.5, 2.0}) {
            const auto& a = assembly(run(cell, dx, 0.0, false));
            const double jam = peakBefore(a, 2.0);
            QVERIFY2(jam > 1.3 * aligned, qPrintable(QString("dx %1: %2").arg(dx).arg(jam)));
            QVERIFY2(peakBefore(a, 2.3) > jam + 10.0, qPrintable(QString("dx %1 keeps climbing").arg(dx)));
        }
        QVERIFY(peakBefore(assembly(run(cell, 0.0, 1.5, false)), 2.0) > 1.3 * turned);
    }
    // Success: the force collapses when the catches slip past the lips (a little after 2.0 s),
    // then rises again on seating. Jam: the force only climbs (to the force limit) and holds.
    void successShowsTheSnapThroughDropAndAJamDoesNot() {
        VirtualCell cell(PartDescription::fourHookBox(), quietCell());
        const auto good = run(cell, 0.0, 0.0, false);
        QVERIFY(good.recorded.seated);
        QVERIFY(good.snap_s.has_value());
        QVERIFY2(*good.snap_s > 2.0 && *good.snap_s < 2.4,
                 qPrintable(QString::number(*good.snap_s)));
        const auto& a = assembly(good);
        const double plateau = peakBefore(a, 2.0);
        double lowest = 1e9;
        for (size_t i = 0; i < a.size(); ++i)
            if (a.t[i] > 2.0 && a.t[i] < 2.4) lowest = std::min(lowest, a.channels[2][i]);
        QVERIFY2(lowest < 0.1 * plateau, qPrintable(QString::number(lowest)));

        const auto bad = run(cell, 1.5, 0.0, false);
        QVERIFY(!bad.recorded.seated && bad.jammed && !bad.snap_s);
        const auto& j = assembly(bad);
        double runningMax = 0.0;
        for (size_t i = 0; i < j.size(); ++i) {
            runningMax = std::max(runningMax, j.channels[2][i]);
            if (runningMax > 20.0) QVERIFY2(j.channels[2][i] > 0.8 * runningMax, qPrintable(QString::number(j.t[i])));
        }
        QVERIFY(runningMax > 0.9 * TrialProcedureSettings{}.forceLimit_N);
    }
    void hookStatesFollowTheInsertion() {
        VirtualCellWorld world(PartDescription::fourHookBox(), quietCell());
        world.resetPart(1);
        world.moveToStartPose({}, MoveOptions{20.0, 200.0});
        for (const auto& h : world.hookStates()) QCOMPARE(h.phase, HookPhase::Free);
        MoveOptions slow{3.0, 30.0};
        world.moveRelative({0.0, 0.0, 6.0}, slow); // to the plateau, before the snap
        for (const auto& h : world.hookStates()) {
            QCOMPARE(h.phase, HookPhase::Sliding);
            QVERIFY(std::abs(h.deflection_mm - world.part().hook.undercut_mm) < 0.02);
        }
        QVERIFY(!world.allHooksSnapped());
        world.moveRelative({0.0, 0.0, 3.0}, slow);
        for (const auto& h : world.hookStates()) QCOMPARE(h.phase, HookPhase::Latched);
        QVERIFY(world.seated());
    }
    void probingPressesThePartAgainstTheOpening() {
        VirtualCell cell(PartDescription::fourHookBox(), quietCell());
        const auto t = run(cell, 0.0, 0.0);
        const auto& px = t.phase(Phase::ProbePx);
        const auto& nx = t.phase(Phase::ProbeNx);
        double maxPx = 0.0, minNx = 0.0;
        for (double v : px.channels[0]) maxPx = std::max(maxPx, v);
        for (double v : nx.channels[0]) minNx = std::min(minNx, v);
        QVERIFY2(maxPx > 5.0 && minNx < -5.0, qPrintable(QString("%1 %2").arg(maxPx).arg(minNx)));
    }
    void sameSeedSameTrialDifferentSeedDifferentNoise() {
        VirtualCell a, b;
        const auto ta = run(a, 0.5, -1.0, true, 77);
        const auto tb = run(b, 0.5, -1.0, true, 77);
        for (Phase p : snapid::kAllPhases) {
            QCOMPARE(ta.phase(p).t, tb.phase(p).t);
            for (int c = 0; c < 6; ++c) QCOMPARE(ta.phase(p).channels[c], tb.phase(p).channels[c]);
        }
        // After other trials the same seed gives the same trial, bit for bit (the reset restarts
        // the cell's clock).
        run(b, -1.0, 2.0, true, 5);
        const auto tc = run(b, 0.5, -1.0, true, 77);
        for (Phase p : snapid::kAllPhases) {
            QCOMPARE(ta.phase(p).t, tc.phase(p).t);
            for (int c = 0; c < 6; ++c) QCOMPARE(ta.phase(p).channels[c], tc.phase(p).channels[c]);
        }
        const auto td = run(b, 0.5, -1.0, true, 78);
        QVERIFY(td.phase(Phase::Assembly).channels[2] != ta.phase(Phase::Assembly).channels[2]);
    }
    void landedHookForceIsContinuousAcrossTheCrest() {
        // guards: contact chatter at boundary offsets (a landed hook pushed back inside its crest
        // below the rim jumped from the slope contact to rim stiffness x tip depth, > 100 N).
        const PartDescription part = PartDescription::fourHookBox();
        SnapFitContact contact(part);
        const double crest = part.hook.leadInset_mm + part.female.latchChamfer_mm;
        const double tipDepth = 0.3;
        auto placementAt = [&](double dx) {
            PartPlacement p;
            p.translation_mm = Eigen::Vector3d(dx, 0.0, tipDepth - part.hook.tipBelowBody_mm);
            return p;
        };
        const Eigen::Vector3d zero = Eigen::Vector3d::Zero(), centre(0.0, 0.0, -50.0);
        ContactResult outside, inside;
        // Coming down beyond the crest: the two hooks whose normal is +x land on their ridge.
        contact.evaluate(placementAt(crest + 0.001), zero, zero, centre, 1.0, outside);
        int landed = 0;
        for (const auto& h : outside.hooks) landed += h.mode == HookMode::Landed;
        QCOMPARE(landed, 2);
        contact.commit(outside);
        // Dragged back inside the crest, still 0.3 mm below the rim: still landed, same force.
        contact.evaluate(placementAt(crest - 0.001), zero, zero, centre, 1.0, inside);
        landed = 0;
        for (const auto& h : inside.hooks) landed += h.mode == HookMode::Landed;
        QCOMPARE(landed, 2);
        QVERIFY2(outside.force_N.norm() > 0.5, qPrintable(QString::number(outside.force_N.norm())));
        QVERIFY2((inside.force_N - outside.force_N).norm() < 0.1 * outside.force_N.norm(),
                 qPrintable(QString("%1 -> %2 N").arg(outside.force_N.z()).arg(inside.force_N.z())));
    }
    void boundaryOffsetAssemblyHasNoForceJumps() {
        // guards: contact chatter at boundary offsets (t060 = (1.0 mm, 0.5 deg) of the paper plan
        // showed Fz 130 N / Fx -200 N spikes every ~0.06 s in its assembly phase).
        const auto plan = paperTrainingPlan(50, 1);
        const auto it = std::find_if(plan.begin(), plan.end(), [](const PlannedTrial& p) { return p.id == "t060"; });
        QVERIFY(it != plan.end());
        QCOMPARE(it->offset.dx_mm, 1.0);
        QCOMPARE(it->offset.dtheta_z_deg, 0.5);
        VirtualCell cell;
        const auto t = runVirtualTrial(cell, it->id, it->offset, it->seed);
        const auto& a = assembly(t);
        QVERIFY(a.size() > 200);
        double largestJump = 0.0, peak = 0.0;
        for (size_t i = 1; i < a.size(); ++i)
            for (int c = 0; c < 3; ++c) {
                largestJump = std::max(largestJump, std::abs(a.channels[c][i] - a.channels[c][i - 1]));
                peak = std::max(peak, std::abs(a.channels[c][i]));
            }
        QVERIFY2(largestJump < 25.0, qPrintable(QString("largest jump %1 N").arg(largestJump)));
        QVERIFY2(peak > 10.0, qPrintable(QString("peak %1 N").arg(peak))); // it does touch
    }
    void axialSlideFrictionHoldsTheCompression() {
        // The compliance unit's axial slide (Coulomb friction F_f, stiffness k): pushed with F it
        // compresses to (F - F_f)/k; unloaded it keeps F_f/k; reloaded within the friction band
        // it does not move. The transmitted force is always the contact force (massless part).
        ComplianceSettings settings;
        settings.axialFriction_N = 12.0; // the measured variant of docs/virtual-cell.md
        settings.axialStiffness_N_per_mm = 27.0;
        WristCompliance unit(settings);
        const double k = settings.axialStiffness_N_per_mm, friction = settings.axialFriction_N;
        const Eigen::Vector3d still = Eigen::Vector3d::Zero();
        auto pushFor = [&](double force_N, int steps) {
            ContactResult c;
            c.force_N = Eigen::Vector3d(0.0, 0.0, -force_N); // the fixture pushes the part up (-z)
            c.anyContact = true;
            for (int i = 0; i < steps; ++i) unit.step(c, 0.001, still);
        };
        pushFor(30.0, 3000);
        QVERIFY2(std::abs(unit.displacement()[2] + (30.0 - friction) / k) < 1e-3,
                 qPrintable(QString::number(unit.displacement()[2])));
        QVERIFY(std::abs(unit.transmittedWrench()[2] + 30.0) < 1e-6);
        pushFor(0.0, 3000);
        QVERIFY2(std::abs(unit.displacement()[2] + friction / k) < 1e-3,
                 qPrintable(QString::number(unit.displacement()[2])));
        QVERIFY(std::abs(unit.transmittedWrench()[2]) < 1e-6);
        for (int i = 0; i < 1000; ++i) unit.relax(0.001, still);
        QVERIFY(std::abs(unit.displacement()[2] + friction / k) < 1e-3);
        QVERIFY(std::abs(unit.transmittedWrench()[2]) < 1e-6);
        const double held = unit.displacement()[2];
        pushFor(10.0, 1000);
        QCOMPARE(unit.displacement()[2], held);
        QVERIFY(std::abs(unit.transmittedWrench()[2] + 10.0) < 1e-6);
        // A frictionless slide springs back.
        settings.axialFriction_N = 0.0;
        WristCompliance free(settings);
        ContactResult c;
        c.force_N = Eigen::Vector3d(0.0, 0.0, -30.0);
        c.anyContact = true;
        for (int i = 0; i < 3000; ++i) free.step(c, 0.001, still);
        QVERIFY(std::abs(free.displacement()[2] + 30.0 / k) < 1e-3);
        for (int i = 0; i < 3000; ++i) free.relax(0.001, still);
        QVERIFY(std::abs(free.displacement()[2]) < 1e-6);
    }
};

QTEST_APPLESS_MAIN(TestCellContact)
#include "tst_cell_contact.moc"
