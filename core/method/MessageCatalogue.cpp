// SPDX-License-Identifier: Apache-2.0
#include "method/MessageCatalogue.h"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace snapid {

namespace {

// The texts the core writes where a Studio user reads them. The emitters build the same text
// (tests/method/tst_message_catalogue and tests/cell check each against its emitter's output).
constexpr std::array kCatalogue{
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
    MessageFormat{"run.approach", "start pose with offset dx [1] mm, dtheta_z [2] deg"},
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
    // A recovery plan's steps as they are logged (core/method/RecoveryPlanner.cpp; the Studio
    // words a live plan from its numbers, these are for run logs and refusals).
    MessageFormat{"plan.continue", "continue the insertion [1] mm in +z"},
    MessageFormat{"plan.backOff", "back off [1] mm in -z to the start height"},
    MessageFormat{"plan.correct", "correct the offset: {1}"},
    MessageFormat{"plan.dx", "[1] mm in x"},
    MessageFormat{"plan.dtheta", "[1] deg about z"},
    MessageFormat{"plan.dxDtheta", "[1] mm in x, [2] deg about z"},
    MessageFormat{"plan.insertAgain", "insert again [1] mm in +z"},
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
