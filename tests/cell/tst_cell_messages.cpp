// SPDX-License-Identifier: Apache-2.0
// The core's message catalogue (method/MessageCatalogue): every format parses back to its id and
// arguments, and the texts the core really writes where a Studio user reads them (a safety
// envelope refusal, a run's steps, training warnings, a dataset read error, the reasons of a
// field error, the system's text of a missing file) are found in it with their arguments, so
// the Studio can translate them (app/studio/CoreMessageText).
#include "cell/BatchSimulation.h"
#include "cell/CampaignAppend.h"
#include "cell/GuidedCampaign.h"
#include "cell/InsertionOutcome.h"
#include "cell/OffsetPlan.h"
#include "cell/PaperCampaigns.h"
#include "cell/RecoveryRunner.h"
#include "cell/SafetyEnvelope.h"
#include "cell/VirtualCell.h"
#include "method/Dataset.h"
#include "method/Error.h"
#include "method/IdentifySettings.h"
#include "method/JsonField.h"
#include "method/MessageCatalogue.h"
#include "method/ModelFormat.h"
#include "method/SettingSpec.h"
#include "cell/PartDescription.h"
#include "cell/SafetyLimits.h"
#include "cell/SettingsJson.h"
#include "method/RecoveryPlanner.h"
#include "method/Trainer.h"

#include <QDir>
#include <QTemporaryDir>
#include <QTest>

#include <cerrno>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <set>

using namespace snapid::cell;

namespace {

/// The id `text` parses to, "" when it is not in the catalogue.
std::string idOf(const std::string& text) {
    const auto m = snapid::parseMessage(text);
    return m ? std::string(m->id) : std::string();
}

/// A profile of |Fz| samples at 100 Hz.
snapid::Profile fzProfile(const std::vector<double>& fz) {
    snapid::Profile p;
    for (size_t i = 0; i < fz.size(); ++i) p.append(0.01 * static_cast<double>(i), {0.0, 0.0, fz[i], 0.0, 0.0, 0.0});
    return p;
}

/// The message saving `dataset` to a new folder under `dir` fails with ("" when it saves).
std::string saveError(const snapid::Dataset& dataset, const QTemporaryDir& dir) {
    try {
        snapid::saveDataset(dataset, dir.filePath("out").toStdString());
    } catch (const std::exception& e) {
        return e.what();
    }
    return {};
}

/// The id of the reason nested as the last argument of `text`, `depth` levels down.
std::string nestedId(const std::string& text, int depth) {
    std::string inner = text;
    for (int level = 0; level < depth; ++level) {
        const auto m = snapid::parseMessage(inner);
        if (!m || m->args.empty()) return {};
        inner = m->args.back();
    }
    return idOf(inner);
}

/// The dataset with at most `keep[state]` trials of each state.
snapid::Dataset fewTrials(const snapid::Dataset& all, std::map<int, int> keep) {
    snapid::Dataset few = all;
    few.trials.clear();
    for (const snapid::Trial& t : all.trials)
        if (t.state && keep[*t.state]-- > 0) few.trials.push_back(t);
    return few;
}

} // namespace

class TestCellMessages : public QObject {
    Q_OBJECT
    snapid::Dataset _campaign;

private slots:
    void initTestCase() { _campaign = simulatePlan(paperTrainingPlan(50, 21), "train"); }

    void everyFormatParsesBackToItsIdAndArguments() {
        std::set<std::string_view> ids;
        for (const snapid::MessageFormat& m : snapid::messageCatalogue()) {
            QVERIFY2(ids.insert(m.id).second, m.id.data());
            std::vector<std::string> args;
            for (int i = 1; i <= snapid::messageArgumentCount(m.english); ++i) args.push_back("arg" + std::to_string(i) + "x");
            const std::string text = snapid::formatMessage(m.id, args);
            const auto parsed = snapid::parseMessage(text);
            QVERIFY2(parsed, text.c_str());
            QCOMPARE(std::string(parsed->id), std::string(m.id));
            QCOMPARE(parsed->args, args);
            // A text argument ({n}) may hold spaces ("a number in [0, 1)"): still this format.
            const auto spaced = [&](int i) {
                const std::string marker = "{" + std::to_string(i) + "}";
                return m.english.find(marker) != std::string_view::npos ? "arg " + std::to_string(i) + " x" : args[size_t(i - 1)];
            };
            std::vector<std::string> words;
            for (int i = 1; i <= snapid::messageArgumentCount(m.english); ++i) words.push_back(spaced(i));
            const auto parsedSpaced = snapid::parseMessage(snapid::formatMessage(m.id, words));
            QVERIFY2(parsedSpaced && parsedSpaced->id == m.id, snapid::formatMessage(m.id, words).c_str());
            QCOMPARE(parsedSpaced->args, words);
        }
        QVERIFY(!snapid::parseMessage("an English line the core never writes"));
        QVERIFY_THROWS_EXCEPTION(std::logic_error, snapid::formatMessage("no.such.id"));
        QVERIFY_THROWS_EXCEPTION(std::logic_error, snapid::formatMessage("envelope.refused", {"one"}));
        // Arguments holding the next piece's text: the shortest that lets the rest match.
        const auto nested = snapid::parseMessage("safety envelope: maxRetries: a: b");
        QVERIFY(nested);
        QCOMPARE(nested->args, (std::vector<std::string>{"maxRetries", "a: b"}));
        // A nested text yields its outermost format.
        const auto outer = snapid::parseMessage("safety envelope: maxRetries: the recovery asks for 5 retries, the limit is "
                                                "3 (recovery refused)");
        QVERIFY(outer);
        QCOMPARE(std::string(outer->id), std::string("run.refused"));
        QCOMPARE(idOf(outer->args[0]), std::string("envelope.refused"));
    }

    void anEnvelopeRefusalParsesToTheLimitAndItsQuantity() {
        const SafetyEnvelope envelope;
        const SafetyVerdict retries = envelope.checkRetries(envelope.limits().maxRetries + 2);
        QVERIFY(!retries.allowed);
        const auto refused = snapid::parseMessage(retries.reason);
        QVERIFY2(refused, retries.reason.c_str());
        QCOMPARE(std::string(refused->id), std::string("envelope.refused"));
        QCOMPARE(refused->args[0], std::string("maxRetries"));
        QCOMPARE(idOf(refused->args[1]), std::string("envelope.retries"));

        MoveRequest far;
        far.from = envelope.nominalStart();
        far.to = envelope.nominalStart();
        far.to.position_mm.x() += envelope.limits().workspaceX_mm + 5.0;
        far.speed.speed_mm_s = 10.0;
        far.speed.accel_mm_s2 = 100.0;
        far.speed.angularSpeed_deg_s = 10.0;
        far.speed.angularAccel_deg_s2 = 100.0;
        const SafetyVerdict v = envelope.check(far);
        QVERIFY(!v.allowed);
        const auto m = snapid::parseMessage(v.reason);
        QVERIFY2(m && m->id == "envelope.refused", v.reason.c_str());
        QCOMPARE(m->args[0], std::string("workspaceX_mm"));
        const auto over = snapid::parseMessage(m->args[1]);
        QVERIFY2(over && over->id == "envelope.over", m->args[1].c_str());
        QCOMPARE(idOf(over->args[0]), std::string("envelope.targetX"));
        QCOMPARE(over->args[2], std::string("mm"));
    }

    void everyStepOfARunIsInTheCatalogue() {
        const snapid::Model model = snapid::trainModel(_campaign, snapid::TrainingSettings{});
        std::set<std::string> seen;
        for (const auto& [dx, dth] : {std::pair{0.0, 0.0}, {1.5, 0.0}, {-1.5, 0.0}, {0.0, 1.5}, {1.25, -1.25}}) {
            VirtualCell cell;
            PoseOffset o;
            o.dx_mm = dx;
            o.dtheta_z_deg = dth;
            const RecoveryRun run = runRecovery({cell.arm(), cell.sensor(), cell.fixture()}, model, o, 7, {});
            for (const RecoveryStep& step : run.steps) {
                if (step.kind == RecoveryStepKind::Motion) continue; // worded from step.motion
                const std::string id = idOf(step.description);
                QVERIFY2(id.starts_with("run."), step.description.c_str());
                seen.insert(id);
            }
        }
        for (const char* id : {"run.reset", "run.approach", "run.assembly", "run.identified", "run.seated"})
            QVERIFY2(seen.count(id), id);
    }

    void theRunAndPlanStepsReadAsTheUserReadsThem() {
        // "dθz" and "°" as the Studio and the docs write an offset, not the key dtheta_z and "deg".
        const snapid::Model model = snapid::trainModel(_campaign, snapid::TrainingSettings{});
        VirtualCell cell;
        PoseOffset o;
        o.dx_mm = 1.5;
        o.dtheta_z_deg = -1.5;
        const RecoveryRun run = runRecovery({cell.arm(), cell.sensor(), cell.fixture()}, model, o, 7, {});
        QVERIFY(!run.steps.empty());
        std::string approach, shift;
        for (const RecoveryStep& step : run.steps) {
            if (idOf(step.description) == "run.approach") approach = step.description;
            if (step.motion && step.motion->kind == snapid::MotionKind::Shift) shift = step.description;
        }
        QCOMPARE(approach, std::string("start pose with offset dx +1.50 mm, dθz -1.50°"));
        QVERIFY2(shift.find("° about z") != std::string::npos && shift.find("deg") == std::string::npos, shift.c_str());
        for (int state = 2; state <= 9; ++state)
            for (const snapid::MotionStep& step : snapid::planRecovery(state, 4.85, snapid::RecoverySettings{}).steps)
                QVERIFY2(step.description.find("deg") == std::string::npos, step.description.c_str());
    }

    void theSuggestedOutcomesAreInTheCatalogue() {
        // The collection wizard's suggestion: the virtual cell's truth ...
        QTemporaryDir dir;
        CampaignSettings settings;
        settings.name = "outcome";
        settings.patterns = {PoseOffset{}};
        settings.procedure.probing = false;
        GuidedCampaign campaign(dir.filePath("campaign").toStdString(), makeCampaignPlan(settings, PartDescription::fourHookBox()));
        VirtualCellOptions fast;
        fast.pacing = Pacing::Fast;
        VirtualCell cell(PartDescription::fourHookBox(), {}, fast);
        const RecordedTrial recorded = campaign.run({cell.arm(), cell.sensor(), cell.fixture()}, *campaign.nextTrial());
        QCOMPARE(idOf(campaign.suggestOutcome(recorded, true).reason),
                 std::string(recorded.seated ? "outcome.virtualSeated" : "outcome.virtualNotSeated"));
        QVERIFY(idOf(campaign.suggestOutcome(recorded, false).reason).starts_with("outcome."));
        // ... and the force profile's reading on a real cell, each case (tst_guided_campaign's profiles).
        const InsertionOutcomeSettings s;
        std::vector<double> snap, jam;
        for (int i = 0; i <= 40; ++i) snap.push_back(i * 1.0);
        for (int i = 0; i < 5; ++i) snap.push_back(40.0 - 7.0 * (i + 1));
        for (int i = 0; i <= 80; ++i) jam.push_back(i * 2.0);
        const std::string snapReason = classifyInsertion(fzProfile(snap), s).reason;
        QCOMPARE(snapReason, std::string("snap-through: Fz fell by 35 N from a peak of 40 N"));
        QCOMPARE(idOf(snapReason), std::string("outcome.snapThrough"));
        QCOMPARE(idOf(classifyInsertion(fzProfile(jam), s).reason), std::string("outcome.jam"));
        QCOMPARE(idOf(classifyInsertion(fzProfile({0.1, 0.2, 0.1, 0.3}), s).reason), std::string("outcome.noContact"));
        QCOMPARE(idOf(classifyInsertion(fzProfile({1, 10, 20, 30, 35, 30, 32}), s).reason), std::string("outcome.unclear"));
        QCOMPARE(idOf(classifyInsertion(snapid::Profile{}, s).reason), std::string("outcome.noInsertion"));
    }

    void jsonSyntaxErrorsAreInTheCatalogue() {
        try {
            snapid::parseJsonText("{\n  \"a\": x\n}", "f.json");
            QFAIL("parsed x");
        } catch (const snapid::DataError& e) {
            const auto m = snapid::parseMessage(e.what());
            QVERIFY2(m && m->id == "json.syntaxError", e.what());
            QCOMPARE(m->args[0], std::string("f.json"));
            QCOMPARE(m->args[1], std::string("2:8"));
            QVERIFY2(std::string(e.what()).starts_with("f.json:2:8: JSON syntax error while parsing value"), e.what());
        }
        for (const auto& [text, id] : {std::pair{"", "json.syntaxError"}, {"[1e999]", "json.invalid"}}) {
            try {
                snapid::parseJsonText(text, "f.json");
                QFAIL(text);
            } catch (const snapid::DataError& e) {
                QVERIFY2(idOf(e.what()) == id, e.what());
            }
        }
    }

    void fileSystemErrorsAreInTheCatalogue() {
        QTemporaryDir dir;
        std::ofstream(dir.filePath("plain").toStdString()) << "a file\n";
        const std::filesystem::path under = dir.filePath("plain/sub/data").toStdString();
        try {
            std::filesystem::create_directories(under);
            QFAIL("made a folder under a file");
        } catch (const std::filesystem::filesystem_error& e) {
            const std::string text = snapid::filesystemErrorText(e);
            const auto m = snapid::parseMessage(text);
            QVERIFY2(m && m->id == "file.systemErrorOn", text.c_str());
            QCOMPARE(m->args[0], under.string());
            QCOMPARE(idOf(m->args[1]), std::string("errno.ENOTDIR"));
        }
        // Saving a dataset there: the dataset, the folder it could not make and why.
        snapid::Dataset dataset;
        try {
            snapid::saveDataset(dataset, under);
            QFAIL("saved a dataset under a file");
        } catch (const std::exception& e) {
            QVERIFY2(idOf(e.what()) == "dataset.cannotSave", e.what());
            QCOMPARE(nestedId(e.what(), 1), std::string("file.cannotCreate"));
            QCOMPARE(nestedId(e.what(), 2), std::string("errno.ENOTDIR"));
        }
    }

    void aModelNotSavedIsInTheCatalogue() {
        QTemporaryDir dir;
        const std::string file = dir.filePath("model.json").toStdString();
        const auto saveError = [&](const snapid::Model& model) {
            try {
                snapid::saveModel(model, file);
            } catch (const snapid::DataError& e) {
                return std::string(e.what());
            }
            return std::string("saved");
        };
        // A check loadModel makes: its field error, under "FILE: not saved" (the CLI's English as before).
        const std::string refused = saveError(snapid::Model{});
        QVERIFY2(refused.starts_with(file + ": not saved: phases: "), refused.c_str());
        const auto field = snapid::parseMessage(refused);
        QVERIFY2(field && field->id == "json.field", refused.c_str());
        QCOMPARE(idOf(field->args[0]), std::string("model.notSaved"));
        // A note nlohmann cannot write: the file and the library's detail.
        snapid::Model model = snapid::trainModel(fewTrials(_campaign, {{1, 2}, {2, 1}}), {});
        model.metadata.note = "caf\xe9";
        const std::string notUtf8 = saveError(model);
        QCOMPARE(notUtf8, file + ": not saved: [json.exception.type_error.316] incomplete UTF-8 string; last byte: 0xE9");
        QCOMPARE(idOf(notUtf8), std::string("model.notSavedNotUtf8"));
        QVERIFY(!std::filesystem::exists(file));
    }

    void theChecksBeforeWritingADatasetAreInTheCatalogue() {
        QTemporaryDir dir;
        snapid::Dataset dataset = fewTrials(_campaign, {{1, 2}});
        QCOMPARE(dataset.trials.size(), size_t(2));
        const auto reasonOf = [&](const snapid::Dataset& d) {
            const std::string text = saveError(d, dir);
            if (idOf(text) != "dataset.cannotSave" || nestedId(text, 1) != "dataset.trialAt") return "not a trial's: " + text;
            return nestedId(text, 2);
        };
        snapid::Dataset bad = dataset;
        bad.trials[1].offset->dx_mm = std::nan("");
        QCOMPARE(reasonOf(bad), std::string("dataset.writeOffset"));
        bad = dataset;
        bad.trials[1].state = 12;
        QCOMPARE(reasonOf(bad), std::string("dataset.writeState"));
        bad = dataset;
        bad.trials[1].id = dataset.trials[0].id;
        QCOMPARE(reasonOf(bad), std::string("dataset.writeDuplicateId"));
        bad = dataset;
        bad.trials[1].phases.at(snapid::Phase::Assembly).channels[2][3] = std::nan("");
        QCOMPARE(reasonOf(bad), std::string("dataset.writeNotFinite"));
        bad = dataset;
        bad.trials[1].phases.erase(snapid::Phase::Assembly);
        QCOMPARE(reasonOf(bad), std::string("dataset.writeNoAssembly"));
        const std::string text = [&] {
            snapid::Dataset d = dataset;
            d.trials[1].state = 12;
            return saveError(d, dir);
        }();
        QVERIFY2(text.ends_with(": trials[1] (\"" + dataset.trials[1].id + "\"): state 12 is outside 1..9"), text.c_str());
        bad = dataset;
        bad.sampleRateHz = -1;
        QCOMPARE(nestedId(saveError(bad, dir), 1), std::string("dataset.writeRate"));
    }

    void trainingWarningsAreInTheCatalogue() {
        // Few trials per state: the nodes fall back to fewer folds and scores.
        const snapid::Model model = snapid::trainModel(fewTrials(_campaign, {{1, 2}, {2, 1}}), {});
        int warnings = 0;
        for (const snapid::PhaseModel& pm : model.phases)
            for (const std::string& w : pm.trainingWarnings) {
                ++warnings;
                const auto m = snapid::parseMessage(w);
                QVERIFY2(m && std::string(m->id).starts_with("training."), w.c_str());
                if (m->id != "training.noHeldOutEstimate")
                    QVERIFY2(idOf(m->args[0]) == "training.where", (w + " / " + m->args[0]).c_str());
            }
        QVERIFY(warnings > 0);
    }

    void everyPlanStepIsInTheCatalogue() {
        for (int state = 1; state <= 5; ++state)
            for (const snapid::MotionStep& step : snapid::planRecovery(state, 4.85, snapid::RecoverySettings{}).steps) {
                const std::string id = idOf(step.description);
                QVERIFY2(id.starts_with("plan."), step.description.c_str());
                if (id == "plan.correct") QVERIFY2(idOf(snapid::parseMessage(step.description)->args[0]).starts_with("plan.d"),
                                                   step.description.c_str());
            }
    }

    void identificationRulesAreInTheCatalogue() {
        snapid::IdentifySettings s;
        QCOMPARE(idOf(snapid::identifySettingsText(s)), std::string("rule.scores"));
        s.probabilityThreshold = 0.6;
        QCOMPARE(idOf(snapid::identifySettingsText(s)), std::string("rule.probability"));
        s.probabilityThreshold = 0.0;
        QCOMPARE(idOf(snapid::identifySettingsText(s)), std::string("rule.never"));
    }

    void aDatasetReadErrorParsesToTheFileLineAndWhat() {
        QTemporaryDir dir;
        const std::filesystem::path file = dir.filePath("assembly.csv").toStdString();
        std::ofstream(file) << "t,fx,fy,fz,tx,ty,tz\n0,1,2,3,4,5,6\n0.01,1,2\n";
        try {
            snapid::readPhaseCsv(file);
            QFAIL("read a row of three columns");
        } catch (const snapid::DataError& e) {
            const auto m = snapid::parseMessage(e.what());
            QVERIFY2(m && m->id == "data.fileLine", e.what());
            QCOMPARE(m->args[0], file.string());
            QCOMPARE(m->args[1], std::string("3"));
            QCOMPARE(idOf(m->args[2]), std::string("data.columns"));
        }
    }

    void theReasonsOfFieldErrorsAreInTheCatalogue() {
        // What a reader says is wrong with a field: its own id with its arguments, inside json.field.
        const auto reasonOf = [](const std::function<void()>& read) -> std::optional<snapid::Message> {
            try {
                read();
            } catch (const snapid::DataError& e) {
                const auto field = snapid::parseMessage(e.what());
                if (!field || field->id != "json.field") return std::nullopt;
                return snapid::parseMessage(field->args[2]);
            }
            return std::nullopt;
        };
        // A fixed-size array: the count, what the items are and why, all catalogue texts.
        const nlohmann::json two = nlohmann::json::array({1.0, 2.0});
        const auto size = reasonOf([&] {
            snapid::JsonField(two, "model.json", "mean").numbers(3, snapid::formatMessage("model.gridPoints", {"3"}));
        });
        QVERIFY(size && size->id == "json.sizeWhy");
        QCOMPARE(size->args[0], std::string("3"));
        QCOMPARE(idOf(size->args[1]), std::string("json.numbers"));
        QCOMPARE(idOf(size->args[2]), std::string("model.gridPoints"));
        QCOMPARE(size->args[3], std::string("2"));
        try {
            snapid::JsonField(two, "model.json", "mean").numbers(3);
            QFAIL("read 2 numbers for 3");
        } catch (const snapid::DataError& e) { // the CLI's English, as before the catalogue
            QCOMPARE(std::string(e.what()), std::string("model.json: mean: expected 3 numbers, got 2"));
        }
        // A procedure's choice and a part's number: the readers' own reasons.
        nlohmann::json procedure = snapid::cell::procedureSettingsJson(snapid::cell::TrialProcedureSettings{});
        procedure["completionStart"] = "elsewhere";
        const auto choice = reasonOf([&] {
            snapid::cell::procedureSettingsFromJson(snapid::JsonField(procedure, "campaign.json", "procedure"), {}, true);
        });
        QVERIFY(choice && choice->id == "procedure.completionStart");
        QCOMPARE(choice->args[0], std::string("elsewhere"));
        snapid::cell::PartDescription part = snapid::cell::PartDescription::fourHookBox();
        part.hook.undercut_mm = -1.0;
        const auto positive = reasonOf([&] { snapid::cell::validatePartDescription(part, "part.json"); });
        QVERIFY(positive && positive->id == "json.positiveGot");
        QCOMPARE(positive->args[0], std::string("-1"));
        // A described setting out of its range: the requirement is a catalogue text in turn.
        const snapid::SettingInfo share{"share", "", "", {0, 1, false, true}, false, 1, ""};
        const auto range = snapid::parseMessage(snapid::settingProblem(share, 2));
        QVERIFY(range && range->id == "json.expected");
        QCOMPARE(idOf(range->args[0]), std::string("json.numberIn"));
        QCOMPARE(snapid::settingProblem(share, 2), std::string("expected a number in [0, 1), got 2"));
        const snapid::SettingInfo folds{"folds", "", "", {2, 20}, true, 20, ""};
        QCOMPARE(snapid::settingProblem(folds, 30), std::string("expected an integer in 2..20, got 30"));
        QCOMPARE(idOf(snapid::settingProblem(folds, 30)), std::string("json.expectedIntegerIn")); // the same text
    }

    void everySafetyLimitsRangeReasonIsInTheCatalogue() {
        for (const snapid::cell::SafetyLimitSpec& spec : snapid::cell::safetyLimitSpecs()) {
            QVERIFY2(idOf(spec.rangeReason).starts_with("limit."), spec.rangeReason);
            const auto m = snapid::parseMessage(snapid::cell::safetyLimitProblem(spec, spec.max + 1.0));
            QVERIFY2(m && m->id == "json.limitRange", spec.key);
            QCOMPARE(m->args[1], std::string(spec.rangeReason));
        }
        // A value's kind in a field error ("got an object", "got array") is a catalogue text too.
        const nlohmann::json object = nlohmann::json::object();
        try {
            snapid::JsonField(object, "p.json", "name").text();
            QFAIL("read an object as text");
        } catch (const snapid::DataError& e) {
            QCOMPARE(std::string(e.what()), std::string("p.json: name: expected a string, got an object"));
            QCOMPARE(idOf(snapid::parseMessage(snapid::parseMessage(e.what())->args[2])->args[0]), std::string("json.anObject"));
        }
        try {
            snapid::JsonField(object, "p.json", "trials").arraySize();
            QFAIL("read an object as an array");
        } catch (const snapid::DataError& e) {
            QCOMPARE(std::string(e.what()), std::string("p.json: trials: expected an array, got object"));
        }
    }

    void systemErrorsKeepTheCLibraryText() {
        // The catalogue's texts for the common errors are the C library's: the CLI prints the same.
        for (int error : {ENOENT, EACCES, EPERM, ENOSPC, EDQUOT, EEXIST, ENOTDIR, EISDIR, EROFS, ENOTEMPTY,
                          ENAMETOOLONG, EIO, EBUSY}) {
            const std::string text = snapid::systemErrorText(error);
            QCOMPARE(text, std::error_code(error, std::generic_category()).message());
            QVERIFY2(idOf(text).starts_with("errno."), text.c_str());
        }
        QCOMPARE(snapid::systemErrorText(std::make_error_code(std::errc::no_such_file_or_directory)),
                 std::string("No such file or directory"));
        // Any other error keeps the system's text, which the catalogue does not know.
        QCOMPARE(snapid::systemErrorText(EXDEV), std::error_code(EXDEV, std::generic_category()).message());
        QCOMPARE(idOf(snapid::systemErrorText(EXDEV)), std::string());
        // A missing phase file: the file, then the system's text as a catalogue message.
        QTemporaryDir dir;
        const std::string file = dir.filePath("missing.csv").toStdString();
        try {
            snapid::readPhaseCsv(file);
            QFAIL("read a missing file");
        } catch (const snapid::DataError& e) {
            QCOMPARE(std::string(e.what()), file + ": cannot open: No such file or directory");
            const auto m = snapid::parseMessage(e.what());
            QVERIFY2(m && m->id == "data.cannotOpen", e.what());
            QCOMPARE(idOf(m->args[1]), std::string("errno.ENOENT"));
        }
        // A campaign into a folder that holds other files: the dataset, then why not.
        QVERIFY(QDir(dir.path()).mkpath("busy"));
        std::ofstream(dir.filePath("busy/notes.txt").toStdString()) << "mine\n";
        try {
            snapid::DatasetAppender(dir.filePath("busy").toStdString(), snapid::Dataset{});
            QFAIL("made a dataset in a folder of other files");
        } catch (const snapid::DataError& e) {
            const auto m = snapid::parseMessage(e.what());
            QVERIFY2(m && m->id == "dataset.cannotCreate", e.what());
            QCOMPARE(idOf(m->args[1]), std::string("dataset.notEmpty"));
        }
        // A missing model file: what the file is, a catalogue text too.
        try {
            snapid::loadModel(dir.filePath("model.json").toStdString());
            QFAIL("loaded a missing model file");
        } catch (const snapid::DataError& e) {
            const auto m = snapid::parseMessage(e.what());
            QVERIFY2(m && m->id == "json.cannotOpen", e.what());
            QCOMPARE(idOf(m->args[1]), std::string("file.modelFile"));
        }
    }

    void aDatasetWithoutCampaignToAppendToIsInTheCatalogue() {
        // A dataset written without a campaign (`snapid simulate`, an import): no campaign.json.
        QTemporaryDir dir;
        const std::string folder = dir.filePath("plain").toStdString();
        snapid::saveDataset(fewTrials(_campaign, {{1, 2}}), folder);
        try {
            (void)loadCampaignToAppend(folder);
            QFAIL("appended to a dataset without a campaign");
        } catch (const snapid::DataError& e) {
            QCOMPARE(std::string(e.what()), folder + ": holds no campaign.json to append to");
            const auto m = snapid::parseMessage(e.what());
            QVERIFY2(m && m->id == "campaign.noPlanToAppend", e.what());
            QCOMPARE(m->args, std::vector<std::string>{folder});
        }
    }
};

QTEST_GUILESS_MAIN(TestCellMessages)
#include "tst_cell_messages.moc"
