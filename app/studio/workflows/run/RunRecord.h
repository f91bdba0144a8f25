// SPDX-License-Identifier: Apache-2.0
// One run of the Run workflow (an insertion, its decision, its plan and what became of it) and its
// log file in the project: runs/<timestamp>-<id>.json, written atomically after every change.
#pragma once

#include "workflows/collection/StartPoseShift.h"

#include "cell/RecoveryRunner.h"
#include "cell/TaskFrame.h"
#include "method/Dataset.h"
#include "method/RecoveryPlanner.h"

#include <QString>
#include <QStringList>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace snapid::studio::run {

/// Where a run stands; the log's "status" key. Discarded: the arm moved after the decision, so its
/// plan no longer starts where the arm is (message says what moved it).
enum class RunStatus { Running, Identified, Simulated, Executed, Stopped, Failed, Discarded };
QString runStatusKey(RunStatus status); ///< "running" | "identified" | "simulated" | "executed" | "stopped" | "failed" | "discarded"

struct RunRecord {
    QString id;                         ///< "r0003": unique in the project's runs/ folder
    QString started;                    ///< ISO 8601 UTC
    QString cell;                       ///< "virtual" or the cell's robot name
    QString modelVersion;               ///< the project's active model when the run started
    snapid::cell::PoseOffset offset;    ///< commanded (virtual cell) or as fixtured (real cell)
    std::uint64_t seed = 1;
    StartPoseShift startPoseShift;      ///< the project's taught start pose when the run started
    RunStatus status = RunStatus::Running;
    QString message;                    ///< why it stopped or failed
    std::optional<snapid::cell::IdentifiedInsertion> insertion;
    snapid::cell::TaskPose decisionPose; ///< the TCP where the decision was taken
    std::vector<snapid::cell::RecoveryStep> progress; ///< every step reported while the run's jobs ran
    std::optional<snapid::MotionPlan> plan;
    /// The plan carried out by the recovery loop of `snapid run` (recoverFrom: retries identified again).
    std::optional<snapid::cell::RecoveryRun> simulation; ///< on the virtual cell
    bool simulatedOnSessionCell = false;                  ///< the session's virtual cell, not a replica
    std::optional<snapid::cell::RecoveryRun> execution;  ///< on the session's cell
    QString addedAsTrial;               ///< the dataset trial made of it, once added

    /// "seated", "not seated", "stopped", "failed" or "" (nothing carried out yet).
    QString outcome() const;
};

/// runs/<started, compact>-<id>.json under the project folder.
std::filesystem::path runLogFile(const std::filesystem::path& projectFolder, const RunRecord& run);
/// The log document: offset, seed, decision (with its paths), identification steps, plan,
/// simulation and execution (attempts, decisions, steps with move ends), outcome, the recorded phases.
nlohmann::json runLogJson(const RunRecord& run);
/// Writes the log atomically. Throws std::runtime_error naming the file.
void writeRunLog(const std::filesystem::path& projectFolder, const RunRecord& run);
/// The ids of the runs logged in the project ("r0001" ...), oldest first.
std::vector<std::string> loggedRunIds(const std::filesystem::path& projectFolder);
/// The next free run id.
QString nextRunId(const std::filesystem::path& projectFolder);

/// A run as read back from its log: what the Run dock lists and shows of an earlier session's run.
struct LoggedRun {
    std::filesystem::path file;
    QString id;
    QString started;                 ///< ISO 8601 UTC
    QString cell;
    QString modelVersion;
    snapid::cell::PoseOffset offset; ///< dx and dθz
    QString status;                  ///< runStatusKey()
    QString outcome;                 ///< RunRecord::outcome()
    QString message;
    struct Decided {
        int state = 0;
        int assemblyState = 0;
        bool uncertain = false;
        bool probed = false;
        double probability = 1.0;    ///< of the decided state (decisionProbability)
    };
    std::optional<Decided> decision;
    std::optional<int> planState;
    QStringList planSteps;           ///< the steps' descriptions, in order
    QString datasetTrial;
    /// Logged as running by an earlier session that ended during the run (closed, killed).
    bool interrupted() const { return status == QStringLiteral("running"); }
};

/// Reads a run log (the fields LoggedRun holds; the rest is not looked at). Throws snapid::DataError
/// naming the file and the field (a syntax error with its line and column).
LoggedRun readRunLog(const std::filesystem::path& file);

/// The project's run logs (runs/*.json), newest first; a file that cannot be read is left out and
/// named in `errors` ("FILE: what").
struct LoggedRuns {
    std::filesystem::path projectFolder;
    std::vector<LoggedRun> runs;
    QStringList errors;
};
LoggedRuns readRunLogs(const std::filesystem::path& projectFolder);

/// The probability of a decision's state (Decision::probability): calibrated when the model is
/// self-calibrated, else the product of the Platt probabilities along the tree that decided.
double decisionProbability(const snapid::Decision& decision);

/// The run's recorded insertion as a labelled trial: its phases, its offset and the state of the
/// offset's sign rule (labelState): success when the first plan continued the insertion and the
/// part seated, else a failure in the offset's direction. Empty when the run has no insertion or
/// no outcome yet, or the label is undefined (a failure at zero offset).
std::optional<snapid::Trial> runAsTrial(const RunRecord& run, const std::string& trialId);

} // namespace snapid::studio::run
