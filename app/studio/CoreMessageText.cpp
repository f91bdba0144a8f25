// SPDX-License-Identifier: Apache-2.0
#include "CoreMessageText.h"

#include "common/MotionPlanText.h"
#include "common/PhaseText.h"
#include "common/SafetyLimitText.h"
#include "method/MessageCatalogue.h"
#include "method/Phase.h"

#include <QCoreApplication>

#include <cstring>
#include <filesystem>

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

// lupdate reads these (context "CoreMessage"); tst_studio_translations_messages checks that every
// id of the core's catalogue is here with its English.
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
    {"run.approach", "VV", QT_TRANSLATE_NOOP("CoreMessage", "start pose with offset dx %1 mm, dθz %2°")},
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
    {"outcome.virtualSeated", "", QT_TRANSLATE_NOOP("CoreMessage", "the virtual cell: the part is seated")},
    {"outcome.virtualNotSeated", "", QT_TRANSLATE_NOOP("CoreMessage", "the virtual cell: the part is not seated")},
    {"outcome.noInsertion", "", QT_TRANSLATE_NOOP("CoreMessage", "no insertion recorded")},
    {"outcome.snapThrough", "VV", QT_TRANSLATE_NOOP("CoreMessage", "snap-through: Fz fell by %1 N from a peak of %2 N")},
    {"outcome.jam", "VV", QT_TRANSLATE_NOOP("CoreMessage", "jam: the force reached %1 N (limit %2 N) with no snap before")},
    {"outcome.noContact", "VV", QT_TRANSLATE_NOOP("CoreMessage", "unclear: hardly any contact (peak Fz %1 N, below %2 N)")},
    {"outcome.unclear", "VV", QT_TRANSLATE_NOOP("CoreMessage", "unclear: no snap and no jam (peak Fz %1 N, largest fall %2 N)")},
    {"suggest.noLabelledOffset", "", QT_TRANSLATE_NOOP("CoreMessage", "offset suggestion: the dataset has no labelled trial with an offset")},
    {"suggest.sparse", "", QT_TRANSLATE_NOOP("CoreMessage", "sparse coverage")},
    {"suggest.boundary", "V", QT_TRANSLATE_NOOP("CoreMessage", "success boundary, nearest trial %1 steps away")},
    {"suggest.unsureNear", "T", QT_TRANSLATE_NOOP("CoreMessage", "unsure near %1")},
    {"suggest.unsureNearBoundary", "TV", QT_TRANSLATE_NOOP("CoreMessage", "unsure near %1; success boundary, nearest trial %2 steps away")},
    {"suggest.trial", "VV", QT_TRANSLATE_NOOP("CoreMessage", "%1 (margin %2)")},
    {"suggest.trialWrong", "VV", QT_TRANSLATE_NOOP("CoreMessage", "%1 (margin %2, wrong)")},
    {"suggest.trialDisagree", "VV", QT_TRANSLATE_NOOP("CoreMessage", "%1 (margin %2, phases disagree)")},
    {"suggest.trialWrongDisagree", "VV", QT_TRANSLATE_NOOP("CoreMessage", "%1 (margin %2, wrong, phases disagree)")},
    {"suggest.trialAnd", "VVT", QT_TRANSLATE_NOOP("CoreMessage", "%1 (margin %2), %3")},
    {"suggest.trialWrongAnd", "VVT", QT_TRANSLATE_NOOP("CoreMessage", "%1 (margin %2, wrong), %3")},
    {"suggest.trialDisagreeAnd", "VVT", QT_TRANSLATE_NOOP("CoreMessage", "%1 (margin %2, phases disagree), %3")},
    {"suggest.trialWrongDisagreeAnd", "VVT", QT_TRANSLATE_NOOP("CoreMessage", "%1 (margin %2, wrong, phases disagree), %3")},
    {"plan.continue", "V", "continue the insertion %1 mm in +z", kMotionPlanText},
    {"plan.backOff", "V", "back off %1 mm in -z to the start height", kMotionPlanText},
    {"plan.correct", "T", "correct the offset: %1", kMotionPlanText},
    {"plan.dx", "V", "%1 mm in x", kMotionPlanText},
    {"plan.dtheta", "V", "%1° about z", kMotionPlanText},
    {"plan.dxDtheta", "VV", QT_TRANSLATE_NOOP("CoreMessage", "%1 mm in x, %2° about z")},
    {"plan.insertAgain", "V", "insert again %1 mm in +z", kMotionPlanText},
    {"run.approachDeg", "VV", QT_TRANSLATE_NOOP("CoreMessage", "start pose with offset dx %1 mm, dtheta_z %2 deg")},
    {"plan.dthetaDeg", "V", QT_TRANSLATE_NOOP("CoreMessage", "%1 deg about z")},
    {"plan.dxDthetaDeg", "VV", QT_TRANSLATE_NOOP("CoreMessage", "%1 mm in x, %2 deg about z")},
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
    {"data.cannotOpen", "VT", QT_TRANSLATE_NOOP("CoreMessage", "%1: cannot open: %2")},
    // WHERE is a file (not a catalogue text: shown as it is) or a core text ("FILE: not saved").
    {"json.field", "TVT", QT_TRANSLATE_NOOP("CoreMessage", "%1: %2: %3")},
    {"json.missing", "", QT_TRANSLATE_NOOP("CoreMessage", "missing")},
    {"json.missingExpected", "V", QT_TRANSLATE_NOOP("CoreMessage", "missing (expected %1)")},
    {"json.notKnown", "", QT_TRANSLATE_NOOP("CoreMessage", "not a known field (misspelt?)")},
    {"json.expectedObject", "T", QT_TRANSLATE_NOOP("CoreMessage", "expected an object, got %1")},
    {"json.expectedArray", "T", QT_TRANSLATE_NOOP("CoreMessage", "expected an array, got %1")},
    {"json.expectedNumber", "T", QT_TRANSLATE_NOOP("CoreMessage", "expected a number, got %1")},
    {"json.expectedFinite", "V", QT_TRANSLATE_NOOP("CoreMessage", "expected a finite number, got %1")},
    {"json.expectedString", "T", QT_TRANSLATE_NOOP("CoreMessage", "expected a string, got %1")},
    {"json.expectedInteger", "T", QT_TRANSLATE_NOOP("CoreMessage", "expected an integer, got %1")},
    {"json.expectedIntegerIn", "VT", QT_TRANSLATE_NOOP("CoreMessage", "expected an integer in %1, got %2")},
    {"json.integerAtLeast", "VV", QT_TRANSLATE_NOOP("CoreMessage", "expected an integer >= %1, got %2")},
    {"json.expectedBoolean", "T", QT_TRANSLATE_NOOP("CoreMessage", "expected true or false, got %1")},
    {"json.above", "VV", QT_TRANSLATE_NOOP("CoreMessage", "expected a number > %1, got %2")},
    {"json.atLeast", "VV", QT_TRANSLATE_NOOP("CoreMessage", "expected a number >= %1, got %2")},
    {"json.fraction", "V", QT_TRANSLATE_NOOP("CoreMessage", "expected a number in [0, 1], got %1")},
    {"json.outOfRange", "V", QT_TRANSLATE_NOOP("CoreMessage", "integer %1 is out of range")},
    {"json.format", "VT", QT_TRANSLATE_NOOP("CoreMessage", "expected \"%1\", got %2")},
    {"json.version", "VT", QT_TRANSLATE_NOOP("CoreMessage", "only version %1 is known, got %2")},
    {"json.size", "VTV", QT_TRANSLATE_NOOP("CoreMessage", "expected %1 %2, got %3")},
    {"json.sizeWhy", "VTTV", QT_TRANSLATE_NOOP("CoreMessage", "expected %1 %2 (%3), got %4")},
    {"json.numbers", "", QT_TRANSLATE_NOOP("CoreMessage", "numbers")},
    {"json.arrays", "", QT_TRANSLATE_NOOP("CoreMessage", "arrays")},
    {"json.integers", "", QT_TRANSLATE_NOOP("CoreMessage", "integers")},
    {"json.entries", "", QT_TRANSLATE_NOOP("CoreMessage", "entries")},
    {"json.aNumber", "", QT_TRANSLATE_NOOP("CoreMessage", "a number")},
    {"json.anInteger", "", QT_TRANSLATE_NOOP("CoreMessage", "an integer")},
    {"json.aTrialId", "", QT_TRANSLATE_NOOP("CoreMessage", "a trial id")},
    {"json.phaseFiles", "", QT_TRANSLATE_NOOP("CoreMessage", "an object of phase files")},
    {"json.trialsArray", "", QT_TRANSLATE_NOOP("CoreMessage", "an array of trials")},
    {"json.anObject", "", QT_TRANSLATE_NOOP("CoreMessage", "an object")},
    {"json.anArray", "", QT_TRANSLATE_NOOP("CoreMessage", "an array")},
    {"json.typeObject", "", QT_TRANSLATE_NOOP("CoreMessage", "object")},
    {"json.typeArray", "", QT_TRANSLATE_NOOP("CoreMessage", "array")},
    {"json.typeString", "", QT_TRANSLATE_NOOP("CoreMessage", "string")},
    {"json.typeNumber", "", QT_TRANSLATE_NOOP("CoreMessage", "number")},
    {"json.typeBoolean", "", QT_TRANSLATE_NOOP("CoreMessage", "boolean")},
    {"limit.reach", "", QT_TRANSLATE_NOOP("CoreMessage", "a box well inside the UR3's 500 mm reach")},
    {"limit.toolTurn", "", QT_TRANSLATE_NOOP("CoreMessage", "a tool turn that keeps the part in the gripper's hold")},
    {"limit.toolSpeed", "", QT_TRANSLATE_NOOP("CoreMessage", "the UR3's tool speed, 1 m/s")},
    {"limit.accel", "", QT_TRANSLATE_NOOP("CoreMessage", "SnapID's bound for a tool holding a part")},
    {"limit.joints", "", QT_TRANSLATE_NOOP("CoreMessage", "the UR3's slowest joints, 180 deg/s")},
    {"limit.force", "", QT_TRANSLATE_NOOP("CoreMessage", "below the FT300's range, 300 N: a saturated reading cannot reach it")},
    {"limit.torque", "", QT_TRANSLATE_NOOP("CoreMessage", "below the FT300's range, 30 N m: a saturated reading cannot reach it")},
    {"limit.shortMove", "", QT_TRANSLATE_NOOP("CoreMessage", "a short move inside the workspace box")},
    {"limit.shift", "", QT_TRANSLATE_NOOP("CoreMessage", "a shift inside the workspace box")},
    {"limit.turn", "", QT_TRANSLATE_NOOP("CoreMessage", "a turn inside the workspace rotation")},
    {"limit.presses", "", QT_TRANSLATE_NOOP("CoreMessage", "a bounded number of presses on one part")},
    {"limit.watchdog", "", QT_TRANSLATE_NOOP("CoreMessage", "two FT300 frames (10 ms each) at least, one second at most")},
    {"json.numberIn", "V", QT_TRANSLATE_NOOP("CoreMessage", "a number in %1")},
    {"json.integerIn", "V", QT_TRANSLATE_NOOP("CoreMessage", "an integer in %1")},
    {"json.integerFromTo", "VV", QT_TRANSLATE_NOOP("CoreMessage", "an integer in %1..%2")},
    {"json.numberBound", "V", QT_TRANSLATE_NOOP("CoreMessage", "a number %1")},
    {"json.integerBound", "V", QT_TRANSLATE_NOOP("CoreMessage", "an integer %1")},
    {"json.expected", "TV", QT_TRANSLATE_NOOP("CoreMessage", "expected %1, got %2")},
    {"json.expectedOneOf", "VV", QT_TRANSLATE_NOOP("CoreMessage", "expected one of %1, got \"%2\"")},
    {"json.limitRange", "VTV", QT_TRANSLATE_NOOP("CoreMessage", "must be in %1 (%2), got %3")},
    {"json.notEmpty", "", QT_TRANSLATE_NOOP("CoreMessage", "must not be empty")},
    {"json.positive", "", QT_TRANSLATE_NOOP("CoreMessage", "must be > 0")},
    {"json.nonNegative", "", QT_TRANSLATE_NOOP("CoreMessage", "must be >= 0")},
    {"json.positiveGot", "V", QT_TRANSLATE_NOOP("CoreMessage", "must be > 0 (got %1)")},
    {"json.nonNegativeGot", "V", QT_TRANSLATE_NOOP("CoreMessage", "must be >= 0 (got %1)")},
    {"json.openRangeGot", "VVV", QT_TRANSLATE_NOOP("CoreMessage", "must be in (%1, %2) (got %3)")},
    {"json.expectedQuoted", "V", QT_TRANSLATE_NOOP("CoreMessage", "expected \"%1\"")},
    {"json.mustBeQuoted", "V", QT_TRANSLATE_NOOP("CoreMessage", "must be \"%1\"")},
    {"json.mustBe", "V", QT_TRANSLATE_NOOP("CoreMessage", "must be %1")},
    {"json.versionNotSupported", "VV", QT_TRANSLATE_NOOP("CoreMessage", "version %1 is not supported (this SnapID reads version %2)")},
    {"json.expectedTrialId", "", QT_TRANSLATE_NOOP("CoreMessage", "expected a trial id ([A-Za-z0-9_.-]+)")},
    {"json.expectedTrialIdGot", "V", QT_TRANSLATE_NOOP("CoreMessage", "expected a trial id ([A-Za-z0-9_.-]+), got \"%1\"")},
    {"json.atLeastOneValue", "", QT_TRANSLATE_NOOP("CoreMessage", "expected at least one value")},
    {"model.tSpanNotField", "VV", QT_TRANSLATE_NOOP("CoreMessage", "not a field of schema %1 (a phase's t_span is settings.%2)")},
    {"model.tSpanDisagrees", "VVV", QT_TRANSLATE_NOOP("CoreMessage", "%1 disagrees with settings.%2 %3 (the copies of t_span in a model must agree)")},
    {"json.tooDeep", "VVV", QT_TRANSLATE_NOOP("CoreMessage", "%1:%2: JSON nesting deeper than %3 levels")},
    {"dataset.topLevel", "VT", QT_TRANSLATE_NOOP("CoreMessage", "%1: expected a JSON object at the top level, got %2")},
    {"dataset.interrupted", "VV", QT_TRANSLATE_NOOP("CoreMessage", "%1: missing, but an interrupted save left the previous version at %2; saving again restores it, or rename it back")},
    {"json.syntaxError", "VVV", QT_TRANSLATE_NOOP("CoreMessage", "%1:%2: JSON syntax error %3")},
    {"json.parseError", "VVV", QT_TRANSLATE_NOOP("CoreMessage", "%1:%2: JSON %3")},
    {"json.invalid", "VV", QT_TRANSLATE_NOOP("CoreMessage", "%1: invalid JSON: %2")},
    {"json.cannotOpen", "VT", QT_TRANSLATE_NOOP("CoreMessage", "%1: cannot open %2")},
    {"json.cannotRead", "VT", QT_TRANSLATE_NOOP("CoreMessage", "%1: cannot read %2")},
    {"json.tooLarge", "VTVV", QT_TRANSLATE_NOOP("CoreMessage", "%1: %2 is %3 MiB, more than the %4 MiB a SnapID JSON file may have")},
    {"file.modelRegistry", "", QT_TRANSLATE_NOOP("CoreMessage", "the model registry")},
    {"file.registryEntry", "", QT_TRANSLATE_NOOP("CoreMessage", "the registry entry")},
    {"file.campaignState", "", QT_TRANSLATE_NOOP("CoreMessage", "the campaign state")},
    {"file.partDescription", "", QT_TRANSLATE_NOOP("CoreMessage", "the part description")},
    {"file.campaignPlan", "", QT_TRANSLATE_NOOP("CoreMessage", "the campaign plan")},
    {"file.cellDescription", "", QT_TRANSLATE_NOOP("CoreMessage", "the cell description")},
    {"file.runLog", "", QT_TRANSLATE_NOOP("CoreMessage", "the run log")},
    {"file.modelFile", "", QT_TRANSLATE_NOOP("CoreMessage", "the model file")},
    {"file.offsetList", "", QT_TRANSLATE_NOOP("CoreMessage", "the offset list")},
    {"project.cannotRead", "V", QT_TRANSLATE_NOOP("CoreMessage", "%1: cannot be read (not a SnapID project folder?)")},
    {"model.tSpanDiffers", "VPVVV", QT_TRANSLATE_NOOP("CoreMessage", "model: phases[%1] (%2): t_span %3 differs from settings.%4 %5; a model stores t_span once, in its settings")},
    {"model.tSpanNull", "P", QT_TRANSLATE_NOOP("CoreMessage", "null, but the model has a %1 phase, whose t_span it holds")},
    {"model.noState", "", QT_TRANSLATE_NOOP("CoreMessage", "expected at least one state")},
    {"model.notAState", "VV", QT_TRANSLATE_NOOP("CoreMessage", "%1 is not a state (1..%2)")},
    {"model.statesOrder", "VV", QT_TRANSLATE_NOOP("CoreMessage", "states must be ascending without repeats, got %1 after %2")},
    {"model.notNodeState", "VV", QT_TRANSLATE_NOOP("CoreMessage", "state %1 is not one of the node's states %2")},
    {"model.gridSpacing", "VV", QT_TRANSLATE_NOOP("CoreMessage", "expected the phase's grid spacing 1 / rate_hz = %1, got %2")},
    {"model.gridPoints", "V", QT_TRANSLATE_NOOP("CoreMessage", "the phase grid has %1 points")},
    {"model.eigenvalueCount", "V", QT_TRANSLATE_NOOP("CoreMessage", "p = %1 eigenvalues")},
    {"model.scoreCount", "V", QT_TRANSLATE_NOOP("CoreMessage", "the node's fPCA keeps p = %1 scores")},
    {"model.supportVectors", "V", QT_TRANSLATE_NOOP("CoreMessage", "%1 support vectors")},
    {"model.globalFpcaEntries", "", QT_TRANSLATE_NOOP("CoreMessage", "one per component Fx Fy Fz Tx Ty Tz, each an fPCA or null")},
    {"model.noEigenvalue", "", QT_TRANSLATE_NOOP("CoreMessage", "expected at least one eigenvalue (p >= 1)")},
    {"model.negativeEigenvalue", "V", QT_TRANSLATE_NOOP("CoreMessage", "an eigenvalue (a variance) must be >= 0, got %1")},
    {"model.scale", "V", QT_TRANSLATE_NOOP("CoreMessage", "a scale must be > 0, got %1")},
    {"model.rowTwice", "V", QT_TRANSLATE_NOOP("CoreMessage", "training row %1 appears twice")},
    {"model.emptyTrialId", "", QT_TRANSLATE_NOOP("CoreMessage", "expected a trial id, got an empty string")},
    {"model.trialTwice", "V", QT_TRANSLATE_NOOP("CoreMessage", "trial \"%1\" appears twice")},
    {"model.splitSides", "V", QT_TRANSLATE_NOOP("CoreMessage", "a split needs states on both sides, got all of %1")},
    {"model.nodeId", "VV", QT_TRANSLATE_NOOP("CoreMessage", "expected %1 (ids equal the node's index), got %2")},
    {"model.leafHas", "V", QT_TRANSLATE_NOOP("CoreMessage", "a leaf (one state) has no %1")},
    {"model.componentLabel", "VVV", QT_TRANSLATE_NOOP("CoreMessage", "expected \"%1\" for component %2, got \"%3\"")},
    {"model.alsoPositive", "V", QT_TRANSLATE_NOOP("CoreMessage", "state %1 is also in positive_states")},
    {"model.notCovered", "VVV", QT_TRANSLATE_NOOP("CoreMessage", "positive_states %1 and negative_states %2 do not cover the node's states %3")},
    {"model.noGlobalFpca", "VV", QT_TRANSLATE_NOOP("CoreMessage", "null, but the phase has no global fPCA for component %1 (%2)")},
    {"model.rootParent", "V", QT_TRANSLATE_NOOP("CoreMessage", "expected -1 for the root (node 0), got %1")},
    {"model.earlierParent", "VV", QT_TRANSLATE_NOOP("CoreMessage", "expected an earlier node id (0..%1), got %2")},
    {"model.notAChild", "VV", QT_TRANSLATE_NOOP("CoreMessage", "node %1 does not have this node (%2) as a child")},
    {"model.laterChild", "VVV", QT_TRANSLATE_NOOP("CoreMessage", "expected a later node id (%1..%2), got %3")},
    {"model.childStates", "VVVV", QT_TRANSLATE_NOOP("CoreMessage", "node %1 holds states %2, not %3 %4")},
    {"model.childParent", "VVV", QT_TRANSLATE_NOOP("CoreMessage", "node %1 names parent %2, not this node (%3)")},
    {"model.floorBelowOne", "", QT_TRANSLATE_NOOP("CoreMessage", "expected a number in [0, 1), got 1")},
    {"model.atMostTrials", "VV", QT_TRANSLATE_NOOP("CoreMessage", "expected at most trials = %1, got %2")},
    {"model.unknownPolicy", "V", QT_TRANSLATE_NOOP("CoreMessage", "unknown policy \"%1\" (expected weakest-node-accuracy, weakest-node-score or fused)")},
    {"model.unknownPhase", "V", QT_TRANSLATE_NOOP("CoreMessage", "unknown phase \"%1\" (expected assembly, probe_px or probe_nx)")},
    {"model.gridTooLarge", "V", QT_TRANSLATE_NOOP("CoreMessage", "t_span_s * rate_hz = %1 grid intervals is implausibly many")},
    {"model.noNode", "", QT_TRANSLATE_NOOP("CoreMessage", "expected at least one node (the root)")},
    {"model.identificationPhase", "", QT_TRANSLATE_NOOP("CoreMessage", "only the assembly phase carries the identification rules")},
    {"model.searchFalse", "", QT_TRANSLATE_NOOP("CoreMessage", "expected false or an object")},
    {"model.digest", "V", QT_TRANSLATE_NOOP("CoreMessage", "expected a SHA-256 digest (64 lower-case hex digits) or \"\", got \"%1\"")},
    {"model.schemaNewer", "VV", QT_TRANSLATE_NOOP("CoreMessage", "schema %1 is newer than schema %2, the newest this SnapID reads: update SnapID to load this model")},
    {"model.noPhase", "", QT_TRANSLATE_NOOP("CoreMessage", "expected at least the assembly phase")},
    {"model.firstPhase", "P", QT_TRANSLATE_NOOP("CoreMessage", "the first phase must be assembly, got %1")},
    {"model.phaseTwice", "P", QT_TRANSLATE_NOOP("CoreMessage", "%1 appears twice")},
    {"model.notSaved", "V", QT_TRANSLATE_NOOP("CoreMessage", "%1: not saved")},
    {"model.notSavedNotUtf8", "VV", QT_TRANSLATE_NOOP("CoreMessage", "%1: not saved: [json.exception.type_error.316] %2")},
    {"dataset.trialObject", "T", QT_TRANSLATE_NOOP("CoreMessage", "expected a trial object, got %1")},
    {"dataset.badTrialId", "V", QT_TRANSLATE_NOOP("CoreMessage", "%1 is not a valid trial id (one or more of A-Z a-z 0-9 _ . -)")},
    {"dataset.offsetObject", "T", QT_TRANSLATE_NOOP("CoreMessage", "expected an object {dx_mm, dtheta_z_deg}, got %1")},
    {"dataset.outcome", "T", QT_TRANSLATE_NOOP("CoreMessage", "expected \"success\" or \"failure\", got %1")},
    {"dataset.phasesObject", "T", QT_TRANSLATE_NOOP("CoreMessage", "expected an object of phase files, got %1")},
    {"dataset.unknownPhase", "", QT_TRANSLATE_NOOP("CoreMessage", "unknown phase (expected assembly, probe_px or probe_nx)")},
    {"dataset.noAssembly", "", QT_TRANSLATE_NOOP("CoreMessage", "missing (every trial needs its assembly phase file)")},
    {"dataset.noFormat", "", QT_TRANSLATE_NOOP("CoreMessage", "missing; this is not a SnapID dataset (expected \"snapid-dataset\")")},
    {"dataset.format", "T", QT_TRANSLATE_NOOP("CoreMessage", "expected \"snapid-dataset\", got %1; this is not a SnapID dataset")},
    {"dataset.versionInteger", "T", QT_TRANSLATE_NOOP("CoreMessage", "expected the integer 1, got %1")},
    {"dataset.version", "V", QT_TRANSLATE_NOOP("CoreMessage", "unsupported dataset version %1; this SnapID reads version 1 only")},
    {"dataset.rate", "T", QT_TRANSLATE_NOOP("CoreMessage", "expected a positive number, got %1")},
    {"dataset.frame", "T", QT_TRANSLATE_NOOP("CoreMessage", "expected \"sensor\" or \"tool\", got %1")},
    {"dataset.trialsArray", "T", QT_TRANSLATE_NOOP("CoreMessage", "expected an array of trials, got %1")},
    {"dataset.duplicateId", "VV", QT_TRANSLATE_NOOP("CoreMessage", "duplicate id %1 (also trials[%2])")},
    {"dataset.trialAt", "VVT", QT_TRANSLATE_NOOP("CoreMessage", "trials[%1] (%2): %3")},
    {"dataset.writeBadId", "", QT_TRANSLATE_NOOP("CoreMessage", "the id is not valid (one or more of A-Z a-z 0-9 _ . -)")},
    {"dataset.writeOffset", "", QT_TRANSLATE_NOOP("CoreMessage", "the offset is not finite")},
    {"dataset.writeState", "V", QT_TRANSLATE_NOOP("CoreMessage", "state %1 is outside 1..9")},
    {"dataset.writeOutcome", "V", QT_TRANSLATE_NOOP("CoreMessage", "outcome %1 is neither \"success\" nor \"failure\"")},
    {"dataset.writeNoAssembly", "", QT_TRANSLATE_NOOP("CoreMessage", "no assembly phase")},
    {"dataset.writeNoSamples", "P", QT_TRANSLATE_NOOP("CoreMessage", "phase %1: no samples")},
    {"dataset.writeChannelSize", "PVVV", QT_TRANSLATE_NOOP("CoreMessage", "phase %1: channel %2 has %3 samples but t has %4")},
    {"dataset.writeTimeNotFinite", "PV", QT_TRANSLATE_NOOP("CoreMessage", "phase %1: sample %2: t is not finite")},
    {"dataset.writeTimeOrder", "PVVV", QT_TRANSLATE_NOOP("CoreMessage", "phase %1: sample %2: t = %3 is not greater than the previous t = %4")},
    {"dataset.writeNotFinite", "PVV", QT_TRANSLATE_NOOP("CoreMessage", "phase %1: sample %2: %3 is NaN or infinite")},
    {"dataset.writePath", "PT", QT_TRANSLATE_NOOP("CoreMessage", "phase %1: %2")},
    {"dataset.writeDuplicateId", "V", QT_TRANSLATE_NOOP("CoreMessage", "duplicate id (also trials[%1])")},
    {"dataset.writeFileShared", "PVV", QT_TRANSLATE_NOOP("CoreMessage", "phase %1: file %2 is also used by %3")},
    {"dataset.writeRate", "V", QT_TRANSLATE_NOOP("CoreMessage", "sample_rate_hz must be a positive number, got %1")},
    {"dataset.writeFrame", "V", QT_TRANSLATE_NOOP("CoreMessage", "frame must be \"sensor\" or \"tool\", got %1")},
    {"dataset.writeJson", "V", QT_TRANSLATE_NOOP("CoreMessage", "cannot write dataset.json: %1")},
    {"dataset.cannotCreate", "VT", QT_TRANSLATE_NOOP("CoreMessage", "cannot create the dataset %1: %2")},
    {"dataset.cannotSave", "VT", QT_TRANSLATE_NOOP("CoreMessage", "cannot save the dataset to %1: %2")},
    {"dataset.cannotAppend", "VT", QT_TRANSLATE_NOOP("CoreMessage", "cannot append to %1: %2")},
    {"dataset.isAFile", "", QT_TRANSLATE_NOOP("CoreMessage", "it is a file, not a folder")},
    {"dataset.notAFolder", "", QT_TRANSLATE_NOOP("CoreMessage", "it exists and is not a folder")},
    {"dataset.refuseReplace", "", QT_TRANSLATE_NOOP("CoreMessage", "the folder exists, is not empty and has no dataset.json; refusing to replace it")},
    {"dataset.notEmpty", "V", QT_TRANSLATE_NOOP("CoreMessage", "the folder is not empty and is not a dataset (no dataset.json; it holds %1): choose a new or empty folder, or an existing dataset")},
    {"dataset.alreadyIn", "V", QT_TRANSLATE_NOOP("CoreMessage", "trial %1 is already in the dataset")},
    {"dataset.fileUsed", "VV", QT_TRANSLATE_NOOP("CoreMessage", "trial %1: file %2 is already used by another phase file")},
    {"path.empty", "", QT_TRANSLATE_NOOP("CoreMessage", "empty path")},
    {"path.nul", "", QT_TRANSLATE_NOOP("CoreMessage", "the path contains a NUL character")},
    {"path.absolute", "V", QT_TRANSLATE_NOOP("CoreMessage", "absolute path %1 (paths are relative to the dataset folder)")},
    {"path.leaves", "V", QT_TRANSLATE_NOOP("CoreMessage", "path %1 leaves the dataset folder")},
    {"path.notAFile", "V", QT_TRANSLATE_NOOP("CoreMessage", "path %1 does not name a file")},
    {"path.datasetJson", "V", QT_TRANSLATE_NOOP("CoreMessage", "path %1 is the dataset.json file itself")},
    {"project.versionNotSupported", "VV", QT_TRANSLATE_NOOP("CoreMessage", "version %1 is not supported (this Studio reads version %2)")},
    {"project.cell", "", QT_TRANSLATE_NOOP("CoreMessage", "must be \"virtual\" or a cell description path")},
    {"project.activeDataset", "", QT_TRANSLATE_NOOP("CoreMessage", "must be a folder name under datasets/, not a path")},
    {"project.models", "", QT_TRANSLATE_NOOP("CoreMessage", "must be a folder name inside the project")},
    {"project.activeModel", "", QT_TRANSLATE_NOOP("CoreMessage", "must be a model version (a file name under models/ without .json)")},
    {"registry.activeVersion", "", QT_TRANSLATE_NOOP("CoreMessage", "must be a version number (1 or more) or null")},
    {"registry.action", "V", QT_TRANSLATE_NOOP("CoreMessage", "\"%1\" is not deploy or activate")},
    {"registry.version", "", QT_TRANSLATE_NOOP("CoreMessage", "must be 1 or more")},
    {"registry.source", "V", QT_TRANSLATE_NOOP("CoreMessage", "\"%1\" is not trained, edited or imported")},
    {"registry.digest", "", QT_TRANSLATE_NOOP("CoreMessage", "expected a SHA-256 digest (64 lower-case hex digits) or \"\"")},
    {"registry.report", "T", QT_TRANSLATE_NOOP("CoreMessage", "expected an object or null, got %1")},
    {"registry.entryWhere", "", QT_TRANSLATE_NOOP("CoreMessage", "model registry entry")},
    {"registry.notUtf8", "", QT_TRANSLATE_NOOP("CoreMessage", "not valid UTF-8 text")},
    {"campaign.idTwice", "V", QT_TRANSLATE_NOOP("CoreMessage", "'%1' appears twice")},
    {"campaign.noTrials", "", QT_TRANSLATE_NOOP("CoreMessage", "the plan has no trials")},
    {"campaign.noPlanToAppend", "V", QT_TRANSLATE_NOOP("CoreMessage", "%1: holds no campaign.json to append to")},
    {"procedure.completionStart", "V", QT_TRANSLATE_NOOP("CoreMessage", "must be \"start-pose\" or \"probe-pose\" (got \"%1\")")},
    {"procedure.nonNegativeOff", "", QT_TRANSLATE_NOOP("CoreMessage", "must be >= 0 (0: off)")},
    {"cell.port", "V", QT_TRANSLATE_NOOP("CoreMessage", "must be in 1..65535 (got %1)")},
    {"cell.vector3", "", QT_TRANSLATE_NOOP("CoreMessage", "must be an array of three numbers [x, y, z]")},
    {"cell.rtdeFrequency", "", QT_TRANSLATE_NOOP("CoreMessage", "must be in 0..500 Hz (0: the controller's rate)")},
    {"cell.slaveId", "", QT_TRANSLATE_NOOP("CoreMessage", "must be a Modbus address in 1..247")},
    {"cell.link", "V", QT_TRANSLATE_NOOP("CoreMessage", "must be \"serial\" or \"urcap\" (got \"%1\")")},
    {"cell.kind", "V", QT_TRANSLATE_NOOP("CoreMessage", "must be \"virtual\" or \"ur3\" (got \"%1\")")},
    {"cell.virtualRobot", "", QT_TRANSLATE_NOOP("CoreMessage", "a virtual cell has no robot connection (kind \"ur3\"?)")},
    {"cell.virtualSensor", "", QT_TRANSLATE_NOOP("CoreMessage", "a virtual cell has no sensor connection (kind \"ur3\"?)")},
    {"part.seatBelowPlug", "", QT_TRANSLATE_NOOP("CoreMessage", "must be below body.plugHeight_mm")},
    {"part.friction", "V", QT_TRANSLATE_NOOP("CoreMessage", "must be in [0, 1.5) (got %1)")},
    {"part.deflection", "", QT_TRANSLATE_NOOP("CoreMessage", "must exceed hook.undercut_mm")},
    {"part.selfLocks", "", QT_TRANSLATE_NOOP("CoreMessage", "self-locks with material.friction (mu tan a >= 1)")},
    {"part.catch", "V", QT_TRANSLATE_NOOP("CoreMessage", "is shorter than the catch (%1 mm)")},
    {"part.noHooks", "", QT_TRANSLATE_NOOP("CoreMessage", "must list at least one hook")},
    {"part.duplicateHook", "V", QT_TRANSLATE_NOOP("CoreMessage", "duplicate hook name '%1'")},
    {"part.hookFinite", "", QT_TRANSLATE_NOOP("CoreMessage", "position and normal must be finite")},
    {"part.seatsEarly", "V", QT_TRANSLATE_NOOP("CoreMessage", "the part seats before the hooks clear the latch lip (tips must reach %1 mm below the rim)")},
    {"errno.ENOENT", "", QT_TRANSLATE_NOOP("CoreMessage", "No such file or directory")},
    {"errno.EACCES", "", QT_TRANSLATE_NOOP("CoreMessage", "Permission denied")},
    {"errno.EPERM", "", QT_TRANSLATE_NOOP("CoreMessage", "Operation not permitted")},
    {"errno.ENOSPC", "", QT_TRANSLATE_NOOP("CoreMessage", "No space left on device")},
    {"errno.EDQUOT", "", QT_TRANSLATE_NOOP("CoreMessage", "Disk quota exceeded")},
    {"errno.EEXIST", "", QT_TRANSLATE_NOOP("CoreMessage", "File exists")},
    {"errno.ENOTDIR", "", QT_TRANSLATE_NOOP("CoreMessage", "Not a directory")},
    {"errno.EISDIR", "", QT_TRANSLATE_NOOP("CoreMessage", "Is a directory")},
    {"errno.EROFS", "", QT_TRANSLATE_NOOP("CoreMessage", "Read-only file system")},
    {"errno.ENOTEMPTY", "", QT_TRANSLATE_NOOP("CoreMessage", "Directory not empty")},
    {"errno.ENAMETOOLONG", "", QT_TRANSLATE_NOOP("CoreMessage", "File name too long")},
    {"errno.EIO", "", QT_TRANSLATE_NOOP("CoreMessage", "Input/output error")},
    {"errno.EBUSY", "", QT_TRANSLATE_NOOP("CoreMessage", "Device or resource busy")},
    {"file.systemError", "T", QT_TRANSLATE_NOOP("CoreMessage", "file system error: %1")},
    {"file.systemErrorOn", "VT", QT_TRANSLATE_NOOP("CoreMessage", "file system error on %1: %2")},
    {"file.systemErrorOnBoth", "VVT", QT_TRANSLATE_NOOP("CoreMessage", "file system error on %1 and %2: %3")},
    {"data.cannotRead", "VT", QT_TRANSLATE_NOOP("CoreMessage", "%1: cannot read: %2")},
    {"file.cannotCreate", "VT", QT_TRANSLATE_NOOP("CoreMessage", "cannot create %1: %2")},
    {"file.cannotWrite", "VT", QT_TRANSLATE_NOOP("CoreMessage", "cannot write %1: %2")},
    {"file.cannotOpen", "VT", QT_TRANSLATE_NOOP("CoreMessage", "cannot open %1: %2")},
    {"file.cannotOpenDirectory", "VT", QT_TRANSLATE_NOOP("CoreMessage", "cannot open directory %1: %2")},
    {"file.cannotFlushDirectory", "VT", QT_TRANSLATE_NOOP("CoreMessage", "cannot flush directory %1: %2")},
    {"file.cannotFlushFileSystem", "VT", QT_TRANSLATE_NOOP("CoreMessage", "cannot flush the file system of %1: %2")},
    {"file.cannotExchange", "VVT", QT_TRANSLATE_NOOP("CoreMessage", "cannot exchange %1 and %2: %3")},
    {"file.cannotRename", "VVT", QT_TRANSLATE_NOOP("CoreMessage", "cannot rename %1 to %2: %3")},
    {"file.cannotCreateIn", "VT", QT_TRANSLATE_NOOP("CoreMessage", "%1: cannot create: %2")},
    {"project.cannotCreateFolder", "VT", QT_TRANSLATE_NOOP("CoreMessage", "%1: cannot create the project folder: %2")},
    {"run.cannotCreateFolder", "VT", QT_TRANSLATE_NOOP("CoreMessage", "%1: cannot create the runs folder: %2")},
    {"registry.cannotCreateFolder", "VT", QT_TRANSLATE_NOOP("CoreMessage", "%1: cannot create the models folder: %2")},
    {"registry.cannotOpenLock", "VT", QT_TRANSLATE_NOOP("CoreMessage", "%1: cannot open the registry lock: %2")},
    {"registry.cannotLock", "VT", QT_TRANSLATE_NOOP("CoreMessage", "%1: cannot lock the registry: %2")},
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

QString coreMessageText(const std::exception& error) {
    // A file system error's what() is the library's English: its path and code instead.
    if (const auto* failure = dynamic_cast<const std::filesystem::filesystem_error*>(&error))
        return coreMessageText(filesystemErrorText(*failure));
    return coreMessageText(std::string_view(error.what()));
}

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
        else if (english != QString::fromUtf8(e->text))
            problems << QStringLiteral("%1: the map has '%2', the core '%3'").arg(id, QString::fromUtf8(e->text), english);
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
