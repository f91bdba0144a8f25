// SPDX-License-Identifier: Apache-2.0
#include "method/MessageCatalogue.h"

#include <algorithm>
#include <cerrno>
#include <stdexcept>

namespace snapid {

namespace {

// The texts the core writes where a Studio user reads them. The emitters build the same text
// (tests/method/tst_message_catalogue and tests/cell check each against its emitter's output).
// A plain array: std::array's deduction guide folds over every element, beyond clang's nesting limit of 256.
constexpr MessageFormat kCatalogue[] = {
    // The safety envelope's refusals (core/cell/SafetyEnvelope.cpp formats them from here).
    MessageFormat{"envelope.refused", "safety envelope: [1]: {2}"},
    MessageFormat{"envelope.over", "{1} is [2] [3], the limit is [4] [5]"},
    MessageFormat{"envelope.targetX", "target x from the nominal start pose"},
    MessageFormat{"envelope.targetY", "target y from the nominal start pose"},
    MessageFormat{"envelope.targetAbove", "target height above the start pose"},
    MessageFormat{"envelope.targetBelow", "target depth below the start pose"},
    MessageFormat{"envelope.targetRotation", "target rotation from the nominal orientation"},
    MessageFormat{"envelope.insertionSpeed", "linear speed of a move below the start height"},
    MessageFormat{"envelope.linearSpeed", "linear speed"},
    MessageFormat{"envelope.linearAccel", "linear acceleration"},
    MessageFormat{"envelope.angularSpeed", "angular speed"},
    MessageFormat{"envelope.angularAccel", "angular acceleration"},
    MessageFormat{"envelope.poseNotFinite", "the move's pose is not finite"},
    MessageFormat{"envelope.recoveryStep", "the recovery step '{1}': {2}"},
    MessageFormat{"envelope.retries", "the recovery asks for [1] retries, the limit is [2]"},
    MessageFormat{"run.refused", "{1} (recovery refused)"},
    MessageFormat{"run.stepRefused", "{1} (recovery step refused)"},
    // Safety stops (core/cell/SafeRobotArm.cpp).
    MessageFormat{"stop.latched", "safety stop: {1}"},
    MessageFormat{"stop.needsAcknowledge", "{1} (stopped: needs the user to acknowledge before the arm moves again)"},
    MessageFormat{"stop.force", "abortForce_N: |F| reached [1] N, the limit is [2] N during {3}"},
    MessageFormat{"stop.torque", "abortTorque_Nm: |T| reached [1] N m, the limit is [2] N m during {3}"},
    MessageFormat{"stop.saturated", "{1}: a channel reads its full range (the sensor is overloaded) during {2}"},
    MessageFormat{"stop.watchdog", "watchdogTimeout_ms: {1}: the newest sample is [2] ms old, the limit is [3] ms ([4] {5})"},
    MessageFormat{"stop.backedOff", "{1}; backed off [2] mm"},
    MessageFormat{"stop.noBackOff", "{1}; no back-off: {2}"},
    MessageFormat{"stop.backOffFailed", "{1}; the back-off move failed: {2}"},
    // A run's steps (core/cell/RecoveryExecution.cpp, RecoveryRunner.cpp; a plan's motion steps
    // are worded from their numbers, widgets/common/MotionPlanText).
    MessageFormat{"run.reset", "new part in the gripper"},
    MessageFormat{"run.approach", "start pose with offset dx [1] mm, dθz [2]°"},
    MessageFormat{"run.assembly", "assembly motion stopped at t_span [1] s, [2] mm in"},
    MessageFormat{"run.insertAgain", "insert again, stopped at t_span [1] s, [2] mm in"},
    MessageFormat{"run.assemblyCertain", "assembly tree: state [1] (certain)"},
    MessageFormat{"run.assemblyUncertain", "assembly tree: state [1] (uncertain)"},
    MessageFormat{"run.probing", "probing: +x tree state [1], -x tree state [2]"},
    MessageFormat{"run.identified", "identified state [1]"},
    MessageFormat{"run.identifiedProbed", "identified state [1] after probing"},
    MessageFormat{"run.identifiedNoProbing", "identified state [1] (uncertain, no probing model)"},
    MessageFormat{"run.belief", "with the earlier attempts: state [1]"},
    MessageFormat{"run.seated", "seated"},
    MessageFormat{"run.notSeated", "not seated"},
    MessageFormat{"run.notSeatedContinued", "not seated after continuing the insertion"},
    MessageFormat{"run.notSeatedNoRetries", "not seated: no retries left"},
    // The collection wizard's suggested outcome of a trial (core/cell/GuidedCampaign.cpp on the
    // virtual cell, core/cell/InsertionOutcome.cpp from the insertion's force on a real one).
    MessageFormat{"outcome.virtualSeated", "the virtual cell: the part is seated"},
    MessageFormat{"outcome.virtualNotSeated", "the virtual cell: the part is not seated"},
    MessageFormat{"outcome.noInsertion", "no insertion recorded"},
    MessageFormat{"outcome.snapThrough", "snap-through: Fz fell by [1] N from a peak of [2] N"},
    MessageFormat{"outcome.jam", "jam: the force reached [1] N (limit [2] N) with no snap before"},
    MessageFormat{"outcome.noContact", "unclear: hardly any contact (peak Fz [1] N, below [2] N)"},
    MessageFormat{"outcome.unclear", "unclear: no snap and no jam (peak Fz [1] N, largest fall [2] N)"},
    // "Suggest more" in the collection wizard's plan page (core/method/OffsetSuggestion.cpp).
    MessageFormat{"suggest.noLabelledOffset", "offset suggestion: the dataset has no labelled trial with an offset"},
    // Why an offset is suggested: the trials it is unsure near (ids and margins hold no space, so
    // a list of two parses apart), the success boundary, or sparse coverage.
    MessageFormat{"suggest.sparse", "sparse coverage"},
    MessageFormat{"suggest.boundary", "success boundary, nearest trial [1] steps away"},
    MessageFormat{"suggest.unsureNear", "unsure near {1}"},
    MessageFormat{"suggest.unsureNearBoundary", "unsure near {1}; success boundary, nearest trial [2] steps away"},
    MessageFormat{"suggest.trial", "[1] (margin [2])"},
    MessageFormat{"suggest.trialWrong", "[1] (margin [2], wrong)"},
    MessageFormat{"suggest.trialDisagree", "[1] (margin [2], phases disagree)"},
    MessageFormat{"suggest.trialWrongDisagree", "[1] (margin [2], wrong, phases disagree)"},
    MessageFormat{"suggest.trialAnd", "[1] (margin [2]), {3}"},
    MessageFormat{"suggest.trialWrongAnd", "[1] (margin [2], wrong), {3}"},
    MessageFormat{"suggest.trialDisagreeAnd", "[1] (margin [2], phases disagree), {3}"},
    MessageFormat{"suggest.trialWrongDisagreeAnd", "[1] (margin [2], wrong, phases disagree), {3}"},
    // A recovery plan's steps as they are logged (core/method/RecoveryPlanner.cpp; the Studio
    // words a live plan from its numbers, these are for run logs and refusals).
    MessageFormat{"plan.continue", "continue the insertion [1] mm in +z"},
    MessageFormat{"plan.backOff", "back off [1] mm in -z to the start height"},
    MessageFormat{"plan.correct", "correct the offset: {1}"},
    MessageFormat{"plan.dx", "[1] mm in x"},
    MessageFormat{"plan.dtheta", "[1]° about z"},
    MessageFormat{"plan.dxDtheta", "[1] mm in x, [2]° about z"},
    MessageFormat{"plan.insertAgain", "insert again [1] mm in +z"},
    // The same steps as run logs written before 0.2 keep them ("dtheta_z", "deg"), so an earlier
    // run's plan still shows translated.
    MessageFormat{"run.approachDeg", "start pose with offset dx [1] mm, dtheta_z [2] deg"},
    MessageFormat{"plan.dthetaDeg", "[1] deg about z"},
    MessageFormat{"plan.dxDthetaDeg", "[1] mm in x, [2] deg about z"},
    // Training (core/method TreeBuilder.cpp, NodeFolds.cpp, SelfCalibration.cpp, HeldOutEstimate.cpp).
    MessageFormat{"training.where", "phase [1], node [2]"},
    MessageFormat{"training.loo", "{1}: [2] trials: leave-one-out instead of [3] folds"},
    MessageFormat{"training.fewerFolds", "{1}: [2] trials: [3] folds instead of [4]"},
    MessageFormat{"training.fewerScore", "{1}: [2] trials: [3] fPCA score instead of [4]"},
    MessageFormat{"training.fewerScores", "{1}: [2] trials: [3] fPCA scores instead of [4]"},
    MessageFormat{"training.leaf", "{1}: [2] trial(s) are too few to cross-validate a split: a leaf of state [3]; "
                                   "state(s) {4} cannot be identified by this tree"},
    MessageFormat{"training.tooFewToSplit", "{1}: [2] trial(s) are too few to cross-validate a split"},
    MessageFormat{"training.tooFewToFit",
                  "{1}: only [2] trials left to fit [3] fPCA components; collect more trials of its states"},
    MessageFormat{"training.calibrationStale",
                  "phase [1]: edited after the self-calibration: its calibration and the chosen rule's out-of-fold "
                  "figures describe the tree before the edit (kept, not refitted); retrain to self-calibrate again"},
    MessageFormat{"training.calibrationStaleBecause",
                  "phase [1]: edited after the self-calibration: its calibration and the chosen rule's out-of-fold "
                  "figures describe the tree before the edit (kept, not refitted: {2}); retrain to self-calibrate "
                  "again"},
    // An edited tree recalibrated (core/method/EditRecalibration.cpp), or why not.
    MessageFormat{"training.recalibrated",
                  "phase [1]: edited after the self-calibration: recalibrated on [2] out-of-fold trees of the edited "
                  "tree (the splits chosen by hand kept, the rest grown on the other folds), the identification "
                  "rule kept (not worse than the assembly alone on them)"},
    MessageFormat{"training.recalibratedRuleChosenAgain",
                  "phase [1]: edited after the self-calibration: recalibrated on [2] out-of-fold trees of the edited "
                  "tree (the splits chosen by hand kept, the rest grown on the other folds), the identification "
                  "rule chosen again on them"},
    MessageFormat{"recalibration.noTrainingData", "the model's training data are not loaded"},
    MessageFormat{"recalibration.otherData",
                  "dataset '{1}' ([2] labelled [3] trials) is not the [4] trials the [5] tree was trained on"},
    MessageFormat{"training.noHeldOutEstimate",
                  "phase [1]: no held-out estimate (the out-of-fold trees could not be trained)"},
    MessageFormat{"cancelled", "cancelled"},
    // How a model was validated (core/project/ModelValidation.cpp), its identification rule
    // (core/method/IdentifySettings.cpp) and a self-calibration that did not apply (SelfCalibration.cpp).
    MessageFormat{"validation.folds", "[1]-fold cross-validation"},
    MessageFormat{"validation.dataset", "validation dataset '{1}'"},
    MessageFormat{"rule.never", "never probe (assembly only)"},
    MessageFormat{"rule.probability", "probe when P(assembly leaf) < [1], policy [2]"},
    MessageFormat{"rule.scores", "probe when |score| <= [1] or accuracy <= [2], policy [3]"},
    MessageFormat{"calibration.skipped", "not self-calibrated (the paper's fixed rule applies): {1}"},
    // The acceptance gate (core/project/AcceptanceGate.cpp).
    MessageFormat{"gate.nothingValidated", "no labelled trial was validated ({1})"},
    MessageFormat{"gate.belowMinimum", "validation success {1} ({2}) is below the minimum {3}"},
    MessageFormat{"gate.nodeBelowFloor", "{1}: eq. (1) accuracy {2} is below the node floor {3}"},
    // Reading a dataset's phase CSV (core/method/DatasetRead.cpp, DatasetFolder.cpp).
    MessageFormat{"data.fileLine", "{1}:[2]: {3}"},
    MessageFormat{"data.utf16", "the file is UTF-16; save it as UTF-8"},
    MessageFormat{"data.blankLine", "blank line followed by more data on line [1] (only trailing blank lines are allowed)"},
    MessageFormat{"data.header", "expected the header line \"{1}\", got {2}"},
    MessageFormat{"data.noHeader", "no header line \"{1}\" (the file has no data)"},
    MessageFormat{"data.columns", "expected [1] columns, got [2]"},
    MessageFormat{"data.timeOrder", "t = [1] is not greater than t = [2] on line [3] (t must be strictly increasing)"},
    MessageFormat{"data.noSamples", "no samples after the header line"},
    MessageFormat{"data.cannotOpen", "{1}: cannot open: {2}"},
    // A JSON file's field errors (core/method/JsonField): FILE: PATH: WHAT.
    MessageFormat{"json.field", "{1}: [2]: {3}"},
    MessageFormat{"json.missing", "missing"},
    MessageFormat{"json.missingExpected", "missing (expected {1})"},
    MessageFormat{"json.notKnown", "not a known field (misspelt?)"},
    MessageFormat{"json.expectedObject", "expected an object, got [1]"},
    MessageFormat{"json.expectedArray", "expected an array, got [1]"},
    MessageFormat{"json.expectedNumber", "expected a number, got {1}"},
    MessageFormat{"json.expectedFinite", "expected a finite number, got [1]"},
    MessageFormat{"json.expectedString", "expected a string, got {1}"},
    MessageFormat{"json.expectedInteger", "expected an integer, got {1}"},
    MessageFormat{"json.expectedIntegerIn", "expected an integer in [1], got {2}"},
    MessageFormat{"json.integerAtLeast", "expected an integer >= [1], got [2]"},
    MessageFormat{"json.expectedBoolean", "expected true or false, got {1}"},
    MessageFormat{"json.above", "expected a number > [1], got [2]"},
    MessageFormat{"json.atLeast", "expected a number >= [1], got [2]"},
    MessageFormat{"json.fraction", "expected a number in [0, 1], got [1]"},
    MessageFormat{"json.outOfRange", "integer [1] is out of range"},
    MessageFormat{"json.format", "expected \"[1]\", got {2}"},
    MessageFormat{"json.version", "only version [1] is known, got {2}"},
    // The reasons of a JSON file's field errors (callers of JsonField::fail, across the readers).
    MessageFormat{"json.size", "expected [1] [2], got [3]"},
    MessageFormat{"json.sizeWhy", "expected [1] [2] ({3}), got [4]"},
    MessageFormat{"json.numbers", "numbers"},
    MessageFormat{"json.arrays", "arrays"},
    MessageFormat{"json.integers", "integers"},
    MessageFormat{"json.entries", "entries"},
    MessageFormat{"json.aNumber", "a number"},
    MessageFormat{"json.anInteger", "an integer"},
    MessageFormat{"json.aTrialId", "a trial id"},
    MessageFormat{"json.phaseFiles", "an object of phase files"},
    MessageFormat{"json.trialsArray", "an array of trials"},
    MessageFormat{"json.anObject", "an object"},
    MessageFormat{"json.anArray", "an array"},
    MessageFormat{"json.typeObject", "object"},
    MessageFormat{"json.typeArray", "array"},
    MessageFormat{"json.typeString", "string"},
    MessageFormat{"json.typeNumber", "number"},
    MessageFormat{"json.typeBoolean", "boolean"},
    MessageFormat{"json.numberIn", "a number in {1}"},
    MessageFormat{"json.integerIn", "an integer in {1}"},
    MessageFormat{"json.integerFromTo", "an integer in [1]..[2]"},
    MessageFormat{"json.numberBound", "a number {1}"},
    MessageFormat{"json.integerBound", "an integer {1}"},
    MessageFormat{"json.expected", "expected {1}, got [2]"},
    MessageFormat{"json.expectedOneOf", "expected one of {1}, got \"{2}\""},
    MessageFormat{"json.limitRange", "must be in {1} ({2}), got [3]"},
    MessageFormat{"json.notEmpty", "must not be empty"},
    MessageFormat{"json.positive", "must be > 0"},
    MessageFormat{"json.nonNegative", "must be >= 0"},
    MessageFormat{"json.positiveGot", "must be > 0 (got [1])"},
    MessageFormat{"json.nonNegativeGot", "must be >= 0 (got [1])"},
    MessageFormat{"json.openRangeGot", "must be in ([1], [2]) (got [3])"},
    MessageFormat{"json.expectedQuoted", "expected \"[1]\""},
    MessageFormat{"json.mustBeQuoted", "must be \"[1]\""},
    MessageFormat{"json.mustBe", "must be [1]"},
    MessageFormat{"json.versionNotSupported", "version [1] is not supported (this SnapID reads version [2])"},
    MessageFormat{"json.expectedTrialId", "expected a trial id ([A-Za-z0-9_.-]+)"},
    MessageFormat{"json.expectedTrialIdGot", "expected a trial id ([A-Za-z0-9_.-]+), got \"{1}\""},
    MessageFormat{"json.atLeastOneValue", "expected at least one value"},
    // Opening a JSON file (readJsonFile; the model file, project.json) and what the file is.
    MessageFormat{"json.tooDeep", "{1}:[2]: JSON nesting deeper than [3] levels"},
    MessageFormat{"json.syntaxError", "{1}:[2]: JSON syntax error {3}"},
    MessageFormat{"json.parseError", "{1}:[2]: JSON {3}"},
    MessageFormat{"json.invalid", "{1}: invalid JSON: {2}"},
    MessageFormat{"json.cannotOpen", "{1}: cannot open {2}"},
    MessageFormat{"json.cannotRead", "{1}: cannot read {2}"},
    MessageFormat{"json.tooLarge", "{1}: {2} is [3] MiB, more than the [4] MiB a SnapID JSON file may have"},
    MessageFormat{"file.modelRegistry", "the model registry"},
    MessageFormat{"file.registryEntry", "the registry entry"},
    MessageFormat{"file.campaignState", "the campaign state"},
    MessageFormat{"file.partDescription", "the part description"},
    MessageFormat{"file.campaignPlan", "the campaign plan"},
    MessageFormat{"file.cellDescription", "the cell description"},
    MessageFormat{"file.runLog", "the run log"},
    MessageFormat{"file.modelFile", "the model file"},
    MessageFormat{"file.offsetList", "the offset list"},
    MessageFormat{"project.cannotRead", "{1}: cannot be read (not a SnapID project folder?)"},
    // The model file's reasons (core/method/ModelFormatRead.cpp, ModelFormatTSpan.cpp).
    MessageFormat{"model.tSpanNotField", "not a field of schema [1] (a phase's t_span is settings.[2])"},
    MessageFormat{"model.tSpanDisagrees", "{1} disagrees with settings.[2] {3} (the copies of t_span in a model must agree)"},
    MessageFormat{"model.tSpanDiffers",
                  "model: phases[[1]] ([2]): t_span {3} differs from settings.[4] {5}; a model stores t_span once, in its settings"},
    MessageFormat{"model.tSpanNull", "null, but the model has a [1] phase, whose t_span it holds"},
    MessageFormat{"model.noState", "expected at least one state"},
    MessageFormat{"model.notAState", "[1] is not a state (1..[2])"},
    MessageFormat{"model.statesOrder", "states must be ascending without repeats, got [1] after [2]"},
    MessageFormat{"model.notNodeState", "state [1] is not one of the node's states [2]"},
    MessageFormat{"model.gridSpacing", "expected the phase's grid spacing 1 / rate_hz = [1], got [2]"},
    MessageFormat{"model.gridPoints", "the phase grid has [1] points"},
    MessageFormat{"model.eigenvalueCount", "p = [1] eigenvalues"},
    MessageFormat{"model.scoreCount", "the node's fPCA keeps p = [1] scores"},
    MessageFormat{"model.supportVectors", "[1] support vectors"},
    MessageFormat{"model.globalFpcaEntries", "one per component Fx Fy Fz Tx Ty Tz, each an fPCA or null"},
    MessageFormat{"model.noEigenvalue", "expected at least one eigenvalue (p >= 1)"},
    MessageFormat{"model.negativeEigenvalue", "an eigenvalue (a variance) must be >= 0, got [1]"},
    MessageFormat{"model.scale", "a scale must be > 0, got [1]"},
    MessageFormat{"model.rowTwice", "training row [1] appears twice"},
    MessageFormat{"model.emptyTrialId", "expected a trial id, got an empty string"},
    MessageFormat{"model.trialTwice", "trial \"{1}\" appears twice"},
    MessageFormat{"model.splitSides", "a split needs states on both sides, got all of [1]"},
    MessageFormat{"model.nodeId", "expected [1] (ids equal the node's index), got [2]"},
    MessageFormat{"model.leafHas", "a leaf (one state) has no [1]"},
    MessageFormat{"model.componentLabel", "expected \"[1]\" for component [2], got \"{3}\""},
    MessageFormat{"model.alsoPositive", "state [1] is also in positive_states"},
    MessageFormat{"model.notCovered", "positive_states [1] and negative_states [2] do not cover the node's states [3]"},
    MessageFormat{"model.noGlobalFpca", "null, but the phase has no global fPCA for component [1] ([2])"},
    MessageFormat{"model.rootParent", "expected -1 for the root (node 0), got [1]"},
    MessageFormat{"model.earlierParent", "expected an earlier node id (0..[1]), got [2]"},
    MessageFormat{"model.notAChild", "node [1] does not have this node ([2]) as a child"},
    MessageFormat{"model.laterChild", "expected a later node id ([1]..[2]), got [3]"},
    MessageFormat{"model.childStates", "node [1] holds states [2], not [3] [4]"},
    MessageFormat{"model.childParent", "node [1] names parent [2], not this node ([3])"},
    MessageFormat{"model.floorBelowOne", "expected a number in [0, 1), got 1"},
    MessageFormat{"model.atMostTrials", "expected at most trials = [1], got [2]"},
    MessageFormat{"model.unknownPolicy", "unknown policy \"{1}\" (expected weakest-node-accuracy, weakest-node-score or fused)"},
    MessageFormat{"model.unknownPhase", "unknown phase \"{1}\" (expected assembly, probe_px or probe_nx)"},
    MessageFormat{"model.gridTooLarge", "t_span_s * rate_hz = [1] grid intervals is implausibly many"},
    MessageFormat{"model.noNode", "expected at least one node (the root)"},
    MessageFormat{"model.identificationPhase", "only the assembly phase carries the identification rules"},
    MessageFormat{"model.searchFalse", "expected false or an object"},
    MessageFormat{"model.digest", "expected a SHA-256 digest (64 lower-case hex digits) or \"\", got \"{1}\""},
    MessageFormat{"model.schemaNewer", "schema [1] is newer than schema [2], the newest this SnapID reads: update SnapID to load this model"},
    MessageFormat{"model.noPhase", "expected at least the assembly phase"},
    MessageFormat{"model.firstPhase", "the first phase must be assembly, got [1]"},
    MessageFormat{"model.phaseTwice", "[1] appears twice"},
    // saveModel's refusals: the checks loadModel makes ("FILE: not saved" is their json.field's
    // where) and a text nlohmann cannot write (its own English kept after the file).
    MessageFormat{"model.notSaved", "{1}: not saved"},
    MessageFormat{"model.notSavedNotUtf8", "{1}: not saved: [json.exception.type_error.316] {2}"},
    // dataset.json's reasons (core/method/DatasetRead.cpp, DatasetFolder.cpp).
    MessageFormat{"dataset.topLevel", "{1}: expected a JSON object at the top level, got {2}"},
    MessageFormat{"dataset.interrupted", "{1}: missing, but an interrupted save left the previous version at {2}; saving again restores it, or rename it back"},
    MessageFormat{"dataset.trialObject", "expected a trial object, got {1}"},
    MessageFormat{"dataset.badTrialId", "{1} is not a valid trial id (one or more of A-Z a-z 0-9 _ . -)"},
    MessageFormat{"dataset.offsetObject", "expected an object {dx_mm, dtheta_z_deg}, got {1}"},
    MessageFormat{"dataset.outcome", "expected \"success\" or \"failure\", got {1}"},
    MessageFormat{"dataset.phasesObject", "expected an object of phase files, got {1}"},
    MessageFormat{"dataset.unknownPhase", "unknown phase (expected assembly, probe_px or probe_nx)"},
    MessageFormat{"dataset.noAssembly", "missing (every trial needs its assembly phase file)"},
    MessageFormat{"dataset.noFormat", "missing; this is not a SnapID dataset (expected \"snapid-dataset\")"},
    MessageFormat{"dataset.format", "expected \"snapid-dataset\", got {1}; this is not a SnapID dataset"},
    MessageFormat{"dataset.versionInteger", "expected the integer 1, got {1}"},
    MessageFormat{"dataset.version", "unsupported dataset version [1]; this SnapID reads version 1 only"},
    MessageFormat{"dataset.rate", "expected a positive number, got {1}"},
    MessageFormat{"dataset.frame", "expected \"sensor\" or \"tool\", got {1}"},
    MessageFormat{"dataset.trialsArray", "expected an array of trials, got {1}"},
    MessageFormat{"dataset.duplicateId", "duplicate id {1} (also trials[[2]])"},
    // The checks of a dataset before it is written (core/method/Dataset.cpp): "WHERE: trials[N] (ID): WHY".
    MessageFormat{"dataset.trialAt", "trials[[1]] ({2}): {3}"},
    MessageFormat{"dataset.writeBadId", "the id is not valid (one or more of A-Z a-z 0-9 _ . -)"},
    MessageFormat{"dataset.writeOffset", "the offset is not finite"},
    MessageFormat{"dataset.writeState", "state [1] is outside 1..9"},
    MessageFormat{"dataset.writeOutcome", "outcome {1} is neither \"success\" nor \"failure\""},
    MessageFormat{"dataset.writeNoAssembly", "no assembly phase"},
    MessageFormat{"dataset.writeNoSamples", "phase [1]: no samples"},
    MessageFormat{"dataset.writeChannelSize", "phase [1]: channel [2] has [3] samples but t has [4]"},
    MessageFormat{"dataset.writeTimeNotFinite", "phase [1]: sample [2]: t is not finite"},
    MessageFormat{"dataset.writeTimeOrder", "phase [1]: sample [2]: t = [3] is not greater than the previous t = [4]"},
    MessageFormat{"dataset.writeNotFinite", "phase [1]: sample [2]: [3] is NaN or infinite"},
    MessageFormat{"dataset.writePath", "phase [1]: {2}"},
    MessageFormat{"dataset.writeDuplicateId", "duplicate id (also trials[[1]])"},
    MessageFormat{"dataset.writeFileShared", "phase [1]: file {2} is also used by {3}"},
    MessageFormat{"dataset.writeRate", "sample_rate_hz must be a positive number, got [1]"},
    MessageFormat{"dataset.writeFrame", "frame must be \"sensor\" or \"tool\", got {1}"},
    MessageFormat{"dataset.writeJson", "cannot write dataset.json: {1}"},
    // Saving and appending to a dataset (core/method/Dataset.cpp: the first three prefix each reason).
    MessageFormat{"dataset.cannotCreate", "cannot create the dataset {1}: {2}"},
    MessageFormat{"dataset.cannotSave", "cannot save the dataset to {1}: {2}"},
    MessageFormat{"dataset.cannotAppend", "cannot append to {1}: {2}"},
    MessageFormat{"dataset.isAFile", "it is a file, not a folder"},
    MessageFormat{"dataset.notAFolder", "it exists and is not a folder"},
    MessageFormat{"dataset.refuseReplace", "the folder exists, is not empty and has no dataset.json; refusing to replace it"},
    MessageFormat{"dataset.notEmpty", "the folder is not empty and is not a dataset (no dataset.json; it holds {1}): choose a new or empty folder, or an existing dataset"},
    MessageFormat{"dataset.alreadyIn", "trial {1} is already in the dataset"},
    MessageFormat{"dataset.fileUsed", "trial {1}: file {2} is already used by another phase file"},
    MessageFormat{"path.empty", "empty path"},
    MessageFormat{"path.nul", "the path contains a NUL character"},
    MessageFormat{"path.absolute", "absolute path {1} (paths are relative to the dataset folder)"},
    MessageFormat{"path.leaves", "path {1} leaves the dataset folder"},
    MessageFormat{"path.notAFile", "path {1} does not name a file"},
    MessageFormat{"path.datasetJson", "path {1} is the dataset.json file itself"},
    // The project and the model registry (core/project).
    MessageFormat{"project.versionNotSupported", "version [1] is not supported (this Studio reads version [2])"},
    MessageFormat{"project.cell", "must be \"virtual\" or a cell description path"},
    MessageFormat{"project.activeDataset", "must be a folder name under datasets/, not a path"},
    MessageFormat{"project.models", "must be a folder name inside the project"},
    MessageFormat{"project.activeModel", "must be a model version (a file name under models/ without .json)"},
    MessageFormat{"registry.activeVersion", "must be a version number (1 or more) or null"},
    MessageFormat{"registry.action", "\"{1}\" is not deploy or activate"},
    MessageFormat{"registry.version", "must be 1 or more"},
    MessageFormat{"registry.source", "\"{1}\" is not trained, edited or imported"},
    MessageFormat{"registry.digest", "expected a SHA-256 digest (64 lower-case hex digits) or \"\""},
    MessageFormat{"registry.report", "expected an object or null, got {1}"},
    MessageFormat{"registry.entryWhere", "model registry entry"},
    MessageFormat{"registry.notUtf8", "not valid UTF-8 text"},
    // Campaigns, procedures, cells and parts (core/cell, app/devices/cellconfig).
    MessageFormat{"campaign.idTwice", "'{1}' appears twice"},
    MessageFormat{"campaign.noTrials", "the plan has no trials"},
    MessageFormat{"campaign.noPlanToAppend", "{1}: holds no campaign.json to append to"},
    MessageFormat{"procedure.completionStart", "must be \"start-pose\" or \"probe-pose\" (got \"{1}\")"},
    MessageFormat{"procedure.nonNegativeOff", "must be >= 0 (0: off)"},
    MessageFormat{"cell.port", "must be in 1..65535 (got [1])"},
    MessageFormat{"cell.vector3", "must be an array of three numbers [x, y, z]"},
    MessageFormat{"cell.rtdeFrequency", "must be in 0..500 Hz (0: the controller's rate)"},
    MessageFormat{"cell.slaveId", "must be a Modbus address in 1..247"},
    MessageFormat{"cell.link", "must be \"serial\" or \"urcap\" (got \"{1}\")"},
    MessageFormat{"cell.kind", "must be \"virtual\" or \"ur3\" (got \"{1}\")"},
    MessageFormat{"cell.virtualRobot", "a virtual cell has no robot connection (kind \"ur3\"?)"},
    MessageFormat{"cell.virtualSensor", "a virtual cell has no sensor connection (kind \"ur3\"?)"},
    MessageFormat{"part.seatBelowPlug", "must be below body.plugHeight_mm"},
    MessageFormat{"part.friction", "must be in [0, 1.5) (got [1])"},
    MessageFormat{"part.deflection", "must exceed hook.undercut_mm"},
    MessageFormat{"part.selfLocks", "self-locks with material.friction (mu tan a >= 1)"},
    MessageFormat{"part.catch", "is shorter than the catch ([1] mm)"},
    MessageFormat{"part.noHooks", "must list at least one hook"},
    MessageFormat{"part.duplicateHook", "duplicate hook name '{1}'"},
    MessageFormat{"part.hookFinite", "position and normal must be finite"},
    MessageFormat{"part.seatsEarly", "the part seats before the hooks clear the latch lip (tips must reach [1] mm below the rim)"},
    // Why each safety limit has its range (core/cell/SafetyLimits.cpp's table; tst_cell_messages
    // checks every one is here).
    MessageFormat{"limit.reach", "a box well inside the UR3's 500 mm reach"},
    MessageFormat{"limit.toolTurn", "a tool turn that keeps the part in the gripper's hold"},
    MessageFormat{"limit.toolSpeed", "the UR3's tool speed, 1 m/s"},
    MessageFormat{"limit.accel", "SnapID's bound for a tool holding a part"},
    MessageFormat{"limit.joints", "the UR3's slowest joints, 180 deg/s"},
    MessageFormat{"limit.force", "below the FT300's range, 300 N: a saturated reading cannot reach it"},
    MessageFormat{"limit.torque", "below the FT300's range, 30 N m: a saturated reading cannot reach it"},
    MessageFormat{"limit.shortMove", "a short move inside the workspace box"},
    MessageFormat{"limit.shift", "a shift inside the workspace box"},
    MessageFormat{"limit.turn", "a turn inside the workspace rotation"},
    MessageFormat{"limit.presses", "a bounded number of presses on one part"},
    MessageFormat{"limit.watchdog", "two FT300 frames (10 ms each) at least, one second at most"},
    // The system's texts for the errors users meet (systemErrorText; glibc's English), and the
    // file operations that report them.
    MessageFormat{"errno.ENOENT", "No such file or directory"},
    MessageFormat{"errno.EACCES", "Permission denied"},
    MessageFormat{"errno.EPERM", "Operation not permitted"},
    MessageFormat{"errno.ENOSPC", "No space left on device"},
    MessageFormat{"errno.EDQUOT", "Disk quota exceeded"},
    MessageFormat{"errno.EEXIST", "File exists"},
    MessageFormat{"errno.ENOTDIR", "Not a directory"},
    MessageFormat{"errno.EISDIR", "Is a directory"},
    MessageFormat{"errno.EROFS", "Read-only file system"},
    MessageFormat{"errno.ENOTEMPTY", "Directory not empty"},
    MessageFormat{"errno.ENAMETOOLONG", "File name too long"},
    MessageFormat{"errno.EIO", "Input/output error"},
    MessageFormat{"errno.EBUSY", "Device or resource busy"},
    MessageFormat{"file.systemError", "file system error: {1}"},
    MessageFormat{"file.systemErrorOn", "file system error on {1}: {2}"},
    MessageFormat{"file.systemErrorOnBoth", "file system error on {1} and {2}: {3}"},
    MessageFormat{"data.cannotRead", "{1}: cannot read: {2}"},
    MessageFormat{"file.cannotCreate", "cannot create {1}: {2}"},
    MessageFormat{"file.cannotWrite", "cannot write {1}: {2}"},
    MessageFormat{"file.cannotOpen", "cannot open {1}: {2}"},
    MessageFormat{"file.cannotOpenDirectory", "cannot open directory {1}: {2}"},
    MessageFormat{"file.cannotFlushDirectory", "cannot flush directory {1}: {2}"},
    MessageFormat{"file.cannotFlushFileSystem", "cannot flush the file system of {1}: {2}"},
    MessageFormat{"file.cannotExchange", "cannot exchange {1} and {2}: {3}"},
    MessageFormat{"file.cannotRename", "cannot rename {1} to {2}: {3}"},
    MessageFormat{"file.cannotCreateIn", "{1}: cannot create: {2}"},
    MessageFormat{"project.cannotCreateFolder", "{1}: cannot create the project folder: {2}"},
    // The Studio's run logs (app/studio/workflows/run/RunRecord.cpp).
    MessageFormat{"run.cannotCreateFolder", "{1}: cannot create the runs folder: {2}"},
    MessageFormat{"registry.cannotCreateFolder", "{1}: cannot create the models folder: {2}"},
    MessageFormat{"registry.cannotOpenLock", "{1}: cannot open the registry lock: {2}"},
    MessageFormat{"registry.cannotLock", "{1}: cannot lock the registry: {2}"},
};

const MessageFormat* find(std::string_view id) {
    for (const MessageFormat& m : kCatalogue)
        if (m.id == id) return &m;
    return nullptr;
}

// A format as literal pieces and the placeholder numbers between them: pieces[0] {n0} pieces[1] ...
struct Pattern {
    std::vector<std::string_view> pieces;
    std::vector<int> slots;
    std::vector<bool> words; ///< [n]: the argument holds no space
};

Pattern patternOf(std::string_view f) {
    Pattern p;
    size_t start = 0;
    for (size_t i = 0; i + 2 < f.size(); ++i) {
        const bool text = f[i] == '{' && f[i + 2] == '}', word = f[i] == '[' && f[i + 2] == ']';
        if ((text || word) && f[i + 1] >= '1' && f[i + 1] <= '9') {
            p.pieces.push_back(f.substr(start, i - start));
            p.slots.push_back(f[i + 1] - '0');
            p.words.push_back(word);
            start = i + 3;
            i += 2;
        }
    }
    p.pieces.push_back(f.substr(start));
    return p;
}

// Matches text[at..] against argument k, pieces[k + 1], argument k + 1, ... (pieces[0] already
// matched): each argument non-empty and as short as lets the rest match.
bool match(const Pattern& p, size_t k, std::string_view text, size_t at, std::vector<std::string_view>& out) {
    if (k == p.slots.size()) return at == text.size();
    const std::string_view next = p.pieces[k + 1];
    if (k + 1 == p.slots.size()) { // the last argument runs up to the final piece
        if (text.size() < at + 1 + next.size() || !text.ends_with(next)) return false;
        out[k] = text.substr(at, text.size() - next.size() - at);
        return !p.words[k] || out[k].find(' ') == std::string_view::npos;
    }
    for (size_t end = text.find(next, at + 1); end != std::string_view::npos; end = text.find(next, end + 1)) {
        out[k] = text.substr(at, end - at);
        if (p.words[k] && out[k].find(' ') != std::string_view::npos) return false;
        if (match(p, k + 1, text, end + next.size(), out)) return true;
    }
    return false;
}

} // namespace

std::span<const MessageFormat> messageCatalogue() { return kCatalogue; }

std::string systemErrorText(int error) {
    constexpr std::pair<int, std::string_view> kCommon[] = {
        {ENOENT, "errno.ENOENT"}, {EACCES, "errno.EACCES"},   {EPERM, "errno.EPERM"},
        {ENOSPC, "errno.ENOSPC"}, {EDQUOT, "errno.EDQUOT"},   {EEXIST, "errno.EEXIST"},
        {ENOTDIR, "errno.ENOTDIR"}, {EISDIR, "errno.EISDIR"}, {EROFS, "errno.EROFS"},
        {ENOTEMPTY, "errno.ENOTEMPTY"}, {ENAMETOOLONG, "errno.ENAMETOOLONG"}, {EIO, "errno.EIO"},
        {EBUSY, "errno.EBUSY"}};
    for (const auto& [code, id] : kCommon)
        if (code == error) return formatMessage(id);
    return std::error_code(error, std::generic_category()).message();
}

std::string systemErrorText(const std::error_code& error) {
    if (error.category() == std::generic_category() || error.category() == std::system_category())
        return systemErrorText(error.value());
    return error.message();
}

std::string filesystemErrorText(const std::filesystem::filesystem_error& error) {
    const std::string why = systemErrorText(error.code());
    if (error.path1().empty()) return formatMessage("file.systemError", {why});
    if (error.path2().empty()) return formatMessage("file.systemErrorOn", {error.path1().string(), why});
    return formatMessage("file.systemErrorOnBoth", {error.path1().string(), error.path2().string(), why});
}

int messageArgumentCount(std::string_view english) {
    int count = 0;
    for (int slot : patternOf(english).slots) count = std::max(count, slot);
    return count;
}

std::string formatMessage(std::string_view id, const std::vector<std::string>& args) {
    const MessageFormat* m = find(id);
    if (!m) throw std::logic_error("formatMessage: unknown message id '" + std::string(id) + "'");
    if (messageArgumentCount(m->english) != static_cast<int>(args.size()))
        throw std::logic_error("formatMessage: message '" + std::string(id) + "' takes " +
                               std::to_string(messageArgumentCount(m->english)) + " arguments, got " +
                               std::to_string(args.size()));
    const Pattern p = patternOf(m->english);
    std::string text(p.pieces[0]);
    for (size_t k = 0; k < p.slots.size(); ++k) {
        text += args[static_cast<size_t>(p.slots[k] - 1)];
        text += p.pieces[k + 1];
    }
    return text;
}

std::optional<Message> parseMessage(std::string_view text) {
    std::optional<Message> best;
    std::pair<size_t, size_t> bestRank{0, 0};
    for (const MessageFormat& m : kCatalogue) {
        const Pattern p = patternOf(m.english);
        if (!text.starts_with(p.pieces[0])) continue;
        // The outermost format of a nested text is the one anchored by the most text at its ends
        // ("safety envelope: [1]: {2}" over "{1} is [2] [3], ..."), then the most literal text.
        size_t literals = 0;
        for (std::string_view piece : p.pieces) literals += piece.size();
        const size_t anchored = p.pieces.front().size() + (p.slots.empty() ? 0 : p.pieces.back().size());
        const std::pair rank{anchored, literals};
        if (best && rank <= bestRank) continue;
        std::vector<std::string_view> found(p.slots.size());
        if (!match(p, 0, text, p.pieces[0].size(), found)) continue;
        Message message{m.id, std::vector<std::string>(static_cast<size_t>(messageArgumentCount(m.english)))};
        for (size_t k = 0; k < p.slots.size(); ++k) message.args[static_cast<size_t>(p.slots[k] - 1)] = found[k];
        best = std::move(message);
        bestRank = rank;
    }
    return best;
}

} // namespace snapid
