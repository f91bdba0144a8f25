// SPDX-License-Identifier: Apache-2.0
#include "CoreMessageText.h"

#include "common/MotionPlanText.h"
#include "common/PhaseText.h"
#include "common/SafetyLimitText.h"
#include "method/MessageCatalogue.h"
#include "method/Phase.h"

#include <QCoreApplication>

#include <cstring>

namespace snapid::studio {

namespace {

/// One message of the core's catalogue in the Studio: its text for tr() (the core's English with
/// %n for {n} and [n]) and how each argument is shown: T a core text itself (translated in turn),
/// V verbatim (numbers, units, files, ids), L a safety limit's key (its name), P a phase key.
struct CoreMessageEntry {
    const char* id;
    const char* arguments;
    const char* text;
    const char* context = "CoreMessage"; ///< another: a text a view already translates (not listed twice)
};

constexpr const char* kMotionPlanText = "snapid::widgets::MotionPlanText"; // widgets/common/MotionPlanText
constexpr const char* kRunPanelText = "snapid::studio::run::RunPanel";     // the Run dock's run words

// lupdate reads these (context "CoreMessage"); tst_studio_translations checks that every id of
// the core's catalogue is here with its English.
constexpr CoreMessageEntry kEntries[] = {
    {"envelope.refused", "LT", QT_TRANSLATE_NOOP("CoreMessage", "safety envelope: %1: %2")},
    {"envelope.over", "TVVVV", QT_TRANSLATE_NOOP("CoreMessage", "%1 is %2 %3, the limit is %4 %5")},
    {"envelope.targetX", "", QT_TRANSLATE_NOOP("CoreMessage", "target x from the nominal start pose")},
    {"envelope.targetY", "", QT_TRANSLATE_NOOP("CoreMessage", "target y from the nominal start pose")},
    {"envelope.targetAbove", "", QT_TRANSLATE_NOOP("CoreMessage", "target height above the start pose")},
    {"envelope.targetBelow", "", QT_TRANSLATE_NOOP("CoreMessage", "target depth below the start pose")},
    {"envelope.targetRotation", "", QT_TRANSLATE_NOOP("CoreMessage", "target rotation from the nominal orientation")},
    {"envelope.insertionSpeed", "", QT_TRANSLATE_NOOP("CoreMessage", "linear speed of a move below the start height")},
    {"envelope.linearSpeed", "", QT_TRANSLATE_NOOP("CoreMessage", "linear speed")},
    {"envelope.linearAccel", "", QT_TRANSLATE_NOOP("CoreMessage", "linear acceleration")},
    {"envelope.angularSpeed", "", QT_TRANSLATE_NOOP("CoreMessage", "angular speed")},
    {"envelope.angularAccel", "", QT_TRANSLATE_NOOP("CoreMessage", "angular acceleration")},
    {"envelope.poseNotFinite", "", QT_TRANSLATE_NOOP("CoreMessage", "the move's pose is not finite")},
    {"envelope.recoveryStep", "TT", QT_TRANSLATE_NOOP("CoreMessage", "the recovery step '%1': %2")},
    {"envelope.retries", "VV", QT_TRANSLATE_NOOP("CoreMessage", "the recovery asks for %1 retries, the limit is %2")},
    {"run.refused", "T", QT_TRANSLATE_NOOP("CoreMessage", "%1 (recovery refused)")},
    {"run.stepRefused", "T", QT_TRANSLATE_NOOP("CoreMessage", "%1 (recovery step refused)")},
    {"stop.latched", "T", QT_TRANSLATE_NOOP("CoreMessage", "safety stop: %1")},
    {"stop.needsAcknowledge", "T", QT_TRANSLATE_NOOP("CoreMessage", "%1 (stopped: needs the user to acknowledge before the arm moves again)")},
    {"stop.force", "VVV", QT_TRANSLATE_NOOP("CoreMessage", "abortForce_N: |F| reached %1 N, the limit is %2 N during %3")},
    {"stop.torque", "VVV", QT_TRANSLATE_NOOP("CoreMessage", "abortTorque_Nm: |T| reached %1 N m, the limit is %2 N m during %3")},
    {"stop.saturated", "VV", QT_TRANSLATE_NOOP("CoreMessage", "%1: a channel reads its full range (the sensor is overloaded) during %2")},
    {"stop.watchdog", "VVVVV", QT_TRANSLATE_NOOP("CoreMessage", "watchdogTimeout_ms: %1: the newest sample is %2 ms old, the limit is %3 ms (%4 %5)")},
    {"stop.backedOff", "TV", QT_TRANSLATE_NOOP("CoreMessage", "%1; backed off %2 mm")},
    {"stop.noBackOff", "TT", QT_TRANSLATE_NOOP("CoreMessage", "%1; no back-off: %2")},
    {"stop.backOffFailed", "TV", QT_TRANSLATE_NOOP("CoreMessage", "%1; the back-off move failed: %2")},
    {"run.reset", "", QT_TRANSLATE_NOOP("CoreMessage", "new part in the gripper")},
    {"run.approach", "VV", QT_TRANSLATE_NOOP("CoreMessage", "start pose with offset dx %1 mm, dtheta_z %2 deg")},
    {"run.assembly", "VV", QT_TRANSLATE_NOOP("CoreMessage", "assembly motion stopped at t_span %1 s, %2 mm in")},
    {"run.insertAgain", "VV", QT_TRANSLATE_NOOP("CoreMessage", "insert again, stopped at t_span %1 s, %2 mm in")},
    {"run.assemblyCertain", "V", QT_TRANSLATE_NOOP("CoreMessage", "assembly tree: state %1 (certain)")},
    {"run.assemblyUncertain", "V", QT_TRANSLATE_NOOP("CoreMessage", "assembly tree: state %1 (uncertain)")},
    {"run.probing", "VV", QT_TRANSLATE_NOOP("CoreMessage", "probing: +x tree state %1, -x tree state %2")},
    {"run.identified", "V", QT_TRANSLATE_NOOP("CoreMessage", "identified state %1")},
    {"run.identifiedProbed", "V", QT_TRANSLATE_NOOP("CoreMessage", "identified state %1 after probing")},
    {"run.identifiedNoProbing", "V", QT_TRANSLATE_NOOP("CoreMessage", "identified state %1 (uncertain, no probing model)")},
    {"run.belief", "V", QT_TRANSLATE_NOOP("CoreMessage", "with the earlier attempts: state %1")},
    {"run.seated", "", "seated", kRunPanelText},
    {"run.notSeated", "", "not seated", kRunPanelText},
    {"run.notSeatedContinued", "", QT_TRANSLATE_NOOP("CoreMessage", "not seated after continuing the insertion")},
    {"run.notSeatedNoRetries", "", QT_TRANSLATE_NOOP("CoreMessage", "not seated: no retries left")},
    {"plan.continue", "V", "continue the insertion %1 mm in +z", kMotionPlanText},
    {"plan.backOff", "V", "back off %1 mm in -z to the start height", kMotionPlanText},
    {"plan.correct", "T", "correct the offset: %1", kMotionPlanText},
    {"plan.dx", "V", "%1 mm in x", kMotionPlanText},
    {"plan.dtheta", "V", "%1 deg about z", kMotionPlanText},
    {"plan.dxDtheta", "VV", QT_TRANSLATE_NOOP("CoreMessage", "%1 mm in x, %2 deg about z")},
    {"plan.insertAgain", "V", "insert again %1 mm in +z", kMotionPlanText},
    {"training.where", "PV", QT_TRANSLATE_NOOP("CoreMessage", "phase %1, node %2")},
    {"training.loo", "TVV", QT_TRANSLATE_NOOP("CoreMessage", "%1: %2 trials: leave-one-out instead of %3 folds")},
    {"training.fewerFolds", "TVVV", QT_TRANSLATE_NOOP("CoreMessage", "%1: %2 trials: %3 folds instead of %4")},
    {"training.fewerScore", "TVVV", QT_TRANSLATE_NOOP("CoreMessage", "%1: %2 trials: %3 fPCA score instead of %4")},
    {"training.fewerScores", "TVVV", QT_TRANSLATE_NOOP("CoreMessage", "%1: %2 trials: %3 fPCA scores instead of %4")},
    {"training.leaf", "TVVV", QT_TRANSLATE_NOOP("CoreMessage", "%1: %2 trial(s) are too few to cross-validate a split: a leaf of state %3; state(s) %4 cannot be identified by this tree")},
    {"training.tooFewToSplit", "TV", QT_TRANSLATE_NOOP("CoreMessage", "%1: %2 trial(s) are too few to cross-validate a split")},
    {"training.tooFewToFit", "TVV", QT_TRANSLATE_NOOP("CoreMessage", "%1: only %2 trials left to fit %3 fPCA components; collect more trials of its states")},
    {"training.calibrationStale", "P", QT_TRANSLATE_NOOP("CoreMessage", "phase %1: edited after the self-calibration: its calibration and the chosen rule's out-of-fold figures describe the tree before the edit (kept, not refitted); retrain to self-calibrate again")},
    {"training.calibrationStaleBecause", "PT", QT_TRANSLATE_NOOP("CoreMessage", "phase %1: edited after the self-calibration: its calibration and the chosen rule's out-of-fold figures describe the tree before the edit (kept, not refitted: %2); retrain to self-calibrate again")},
    {"training.recalibrated", "PV", QT_TRANSLATE_NOOP("CoreMessage", "phase %1: edited after the self-calibration: recalibrated on %2 out-of-fold trees of the edited tree (the splits chosen by hand kept, the rest grown on the other folds), the identification rule kept (not worse than the assembly alone on them)")},
    {"training.recalibratedRuleChosenAgain", "PV", QT_TRANSLATE_NOOP("CoreMessage", "phase %1: edited after the self-calibration: recalibrated on %2 out-of-fold trees of the edited tree (the splits chosen by hand kept, the rest grown on the other folds), the identification rule chosen again on them")},
    {"recalibration.noTrainingData", "", QT_TRANSLATE_NOOP("CoreMessage", "the model's training data are not loaded")},
    {"recalibration.otherData", "VVPVP", QT_TRANSLATE_NOOP("CoreMessage", "dataset '%1' (%2 labelled %3 trials) is not the %4 trials the %5 tree was trained on")},
    {"training.noHeldOutEstimate", "P", QT_TRANSLATE_NOOP("CoreMessage", "phase %1: no held-out estimate (the out-of-fold trees could not be trained)")},
    {"cancelled", "", QT_TRANSLATE_NOOP("CoreMessage", "cancelled")},
    {"validation.folds", "V", QT_TRANSLATE_NOOP("CoreMessage", "%1-fold cross-validation")},
    {"validation.dataset", "V", QT_TRANSLATE_NOOP("CoreMessage", "validation dataset '%1'")},
    {"rule.never", "", QT_TRANSLATE_NOOP("CoreMessage", "never probe (assembly only)")},
    {"rule.probability", "VV", QT_TRANSLATE_NOOP("CoreMessage", "probe when P(assembly leaf) < %1, policy %2")},
    {"rule.scores", "VVV", QT_TRANSLATE_NOOP("CoreMessage", "probe when |score| <= %1 or accuracy <= %2, policy %3")},
    {"calibration.skipped", "T", QT_TRANSLATE_NOOP("CoreMessage", "not self-calibrated (the paper's fixed rule applies): %1")},
    {"gate.nothingValidated", "T", QT_TRANSLATE_NOOP("CoreMessage", "no labelled trial was validated (%1)")},
    {"gate.belowMinimum", "VTV", QT_TRANSLATE_NOOP("CoreMessage", "validation success %1 (%2) is below the minimum %3")},
    {"gate.nodeBelowFloor", "VVV", QT_TRANSLATE_NOOP("CoreMessage", "%1: eq. (1) accuracy %2 is below the node floor %3")},
    {"data.fileLine", "VVT", QT_TRANSLATE_NOOP("CoreMessage", "%1:%2: %3")},
    {"data.utf16", "", QT_TRANSLATE_NOOP("CoreMessage", "the file is UTF-16; save it as UTF-8")},
    {"data.blankLine", "V", QT_TRANSLATE_NOOP("CoreMessage", "blank line followed by more data on line %1 (only trailing blank lines are allowed)")},
    {"data.header", "VV", QT_TRANSLATE_NOOP("CoreMessage", "expected the header line \"%1\", got %2")},
    {"data.noHeader", "V", QT_TRANSLATE_NOOP("CoreMessage", "no header line \"%1\" (the file has no data)")},
    {"data.columns", "VV", QT_TRANSLATE_NOOP("CoreMessage", "expected %1 columns, got %2")},
    {"data.timeOrder", "VVV", QT_TRANSLATE_NOOP("CoreMessage", "t = %1 is not greater than t = %2 on line %3 (t must be strictly increasing)")},
    {"data.noSamples", "", QT_TRANSLATE_NOOP("CoreMessage", "no samples after the header line")},
    {"data.cannotOpen", "VV", QT_TRANSLATE_NOOP("CoreMessage", "%1: cannot open: %2")},
    {"json.field", "VVT", QT_TRANSLATE_NOOP("CoreMessage", "%1: %2: %3")},
    {"json.missing", "", QT_TRANSLATE_NOOP("CoreMessage", "missing")},
    {"json.missingExpected", "V", QT_TRANSLATE_NOOP("CoreMessage", "missing (expected %1)")},
    {"json.notKnown", "", QT_TRANSLATE_NOOP("CoreMessage", "not a known field (misspelt?)")},
    {"json.expectedObject", "V", QT_TRANSLATE_NOOP("CoreMessage", "expected an object, got %1")},
    {"json.expectedArray", "V", QT_TRANSLATE_NOOP("CoreMessage", "expected an array, got %1")},
    {"json.expectedNumber", "V", QT_TRANSLATE_NOOP("CoreMessage", "expected a number, got %1")},
    {"json.expectedFinite", "V", QT_TRANSLATE_NOOP("CoreMessage", "expected a finite number, got %1")},
    {"json.expectedString", "V", QT_TRANSLATE_NOOP("CoreMessage", "expected a string, got %1")},
    {"json.expectedInteger", "V", QT_TRANSLATE_NOOP("CoreMessage", "expected an integer, got %1")},
    {"json.expectedIntegerIn", "VV", QT_TRANSLATE_NOOP("CoreMessage", "expected an integer in %1, got %2")},
    {"json.integerAtLeast", "VV", QT_TRANSLATE_NOOP("CoreMessage", "expected an integer >= %1, got %2")},
    {"json.expectedBoolean", "V", QT_TRANSLATE_NOOP("CoreMessage", "expected true or false, got %1")},
    {"json.above", "VV", QT_TRANSLATE_NOOP("CoreMessage", "expected a number > %1, got %2")},
    {"json.atLeast", "VV", QT_TRANSLATE_NOOP("CoreMessage", "expected a number >= %1, got %2")},
    {"json.fraction", "V", QT_TRANSLATE_NOOP("CoreMessage", "expected a number in [0, 1], got %1")},
    {"json.outOfRange", "V", QT_TRANSLATE_NOOP("CoreMessage", "integer %1 is out of range")},
    {"json.format", "VV", QT_TRANSLATE_NOOP("CoreMessage", "expected \"%1\", got %2")},
    {"json.version", "VV", QT_TRANSLATE_NOOP("CoreMessage", "only version %1 is known, got %2")},
};

const CoreMessageEntry* entryOf(std::string_view id) {
    for (const CoreMessageEntry& e : kEntries)
        if (id == e.id) return &e;
    return nullptr;
}

QString argumentText(char kind, const std::string& arg) {
    switch (kind) {
    case 'T': return coreMessageText(arg);
    case 'L': return widgets::safetyLimitName(QString::fromStdString(arg));
    case 'P':
        if (const auto phase = phaseFromKey(arg)) return widgets::phaseLabelText(*phase);
        break;
    default: break;
    }
    return QString::fromStdString(arg);
}

/// `text` with each %1..%9 replaced once by its argument (an argument's own '%' stays as it is).
QString substituted(const QString& text, const QStringList& args) {
    QString out;
    for (qsizetype i = 0; i < text.size(); ++i) {
        const int n = i + 1 < text.size() ? text[i + 1].digitValue() : -1;
        if (text[i] == QLatin1Char('%') && n >= 1 && n <= args.size()) {
            out += args[n - 1];
            ++i;
        } else {
            out += text[i];
        }
    }
    return out;
}

// Without a translation of the core's messages (English) the core's own text is shown as it is,
// the same line as in the logs and the CLI (limit keys stay keys).
bool coreMessagesTranslated() {
    const char* probe = kEntries[0].text;
    return QCoreApplication::translate("CoreMessage", probe) != QLatin1String(probe);
}

} // namespace

QString coreMessageText(std::string_view english) {
    const auto message = coreMessagesTranslated() ? parseMessage(english) : std::nullopt;
    const CoreMessageEntry* entry = message ? entryOf(message->id) : nullptr;
    if (!entry) return QString::fromUtf8(english.data(), qsizetype(english.size()));
    QStringList args;
    for (size_t i = 0; i < message->args.size(); ++i)
        args << argumentText(i < std::strlen(entry->arguments) ? entry->arguments[i] : 'V', message->args[i]);
    return substituted(QCoreApplication::translate(entry->context, entry->text), args);
}

QString coreMessageText(const std::exception& error) { return coreMessageText(std::string_view(error.what())); }

QString recoveryStepText(const cell::RecoveryStep& step) {
    if (step.kind == cell::RecoveryStepKind::Motion && step.motion) return widgets::motionStepText(*step.motion);
    return coreMessageText(step.description);
}

QStringList coreMessageMapProblems() {
    QStringList problems;
    for (const MessageFormat& m : messageCatalogue()) {
        const CoreMessageEntry* e = entryOf(m.id);
        QString english = QString::fromUtf8(m.english.data(), qsizetype(m.english.size()));
        for (int n = 1; n <= 9; ++n)
            english.replace(QStringLiteral("{%1}").arg(n), QStringLiteral("%%1").arg(n))
                .replace(QStringLiteral("[%1]").arg(n), QStringLiteral("%%1").arg(n));
        const QString id = QString::fromUtf8(m.id.data(), qsizetype(m.id.size()));
        if (!e) problems << QStringLiteral("%1: not in the Studio's map").arg(id);
        else if (english != QLatin1String(e->text)) problems << QStringLiteral("%1: the map has '%2', the core '%3'").arg(id, QLatin1String(e->text), english);
        else if (int(std::strlen(e->arguments)) != messageArgumentCount(m.english))
            problems << QStringLiteral("%1: %2 argument kinds for %3 arguments").arg(id).arg(std::strlen(e->arguments)).arg(messageArgumentCount(m.english));
    }
    for (const CoreMessageEntry& e : kEntries) {
        bool known = false;
        for (const MessageFormat& m : messageCatalogue()) known = known || m.id == e.id;
        if (!known) problems << QStringLiteral("%1: in the Studio's map, not in the core's catalogue").arg(QLatin1String(e.id));
    }
    return problems;
}

} // namespace snapid::studio
