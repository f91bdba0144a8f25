// SPDX-License-Identifier: Apache-2.0
// "Suggest more": the ranking of candidate offsets by the model's uncertainty and the coverage
// of the success boundary, and the whole path from a model and a dataset.
#include "SyntheticData.h"

#include "method/Error.h"
#include "method/MessageCatalogue.h"
#include "method/OffsetSuggestion.h"
#include "method/State.h"
#include "method/Trainer.h"

#include <QtTest>

#include <QRegularExpression>

#include <algorithm>
#include <cmath>

using namespace snapid;

namespace {

TrialUncertainty trial(const std::string& id, double dx, double dth, double margin, bool wrong = false) {
    TrialUncertainty t;
    t.id = id;
    t.offset = {dx, dth};
    t.margin = margin;
    t.wrong = wrong;
    return t;
}

double distance(const Offset& a, const Offset& b) {
    return std::hypot((a.dx_mm - b.dx_mm) / 0.5, (a.dtheta_z_deg - b.dtheta_z_deg) / 0.5);
}

// The paper's 9 x 9 grid, labelled by the sign rule, every trial sure of itself.
std::vector<TrialUncertainty> sureGrid(std::vector<std::pair<Offset, int>>& labelled) {
    std::vector<TrialUncertainty> trials;
    for (int i = -4; i <= 4; ++i)
        for (int j = -4; j <= 4; ++j) {
            const Offset o{0.5 * i, 0.5 * j};
            trials.push_back(trial("g" + std::to_string(trials.size()), o.dx_mm, o.dtheta_z_deg, 0.0));
            labelled.emplace_back(o, stateFromSigns((i > 0) - (i < 0), (j > 0) - (j < 0)));
        }
    return trials;
}

} // namespace

class TestOffsetSuggestion : public QObject {
    Q_OBJECT
private slots:
    void anUnsureTrialDrawsTheFirstSuggestion() {
        std::vector<std::pair<Offset, int>> labelled;
        std::vector<TrialUncertainty> trials = sureGrid(labelled);
        // The trial at (1.5 mm, -1.0 deg) was decided wrongly with a coin-toss margin.
        for (TrialUncertainty& t : trials)
            if (t.offset.dx_mm == 1.5 && t.offset.dtheta_z_deg == -1.0) {
                t.margin = 1.0;
                t.wrong = true;
            }
        OffsetSuggestionSettings settings;
        settings.boundaryWeight = 0.0;
        const auto suggestions = rankOffsets(trials, labelled, settings);
        QVERIFY(!suggestions.empty());
        QVERIFY2(distance(suggestions.front().offset, {1.5, -1.0}) < 1.0, suggestions.front().reason.c_str());
        QVERIFY(suggestions.front().reason.find("wrong") != std::string::npos);
        // Best first.
        for (std::size_t i = 1; i < suggestions.size(); ++i)
            QVERIFY(suggestions[i - 1].score >= suggestions[i].score);
    }

    void aSparseBoundaryIsProposedWhenAllTrialsAreSure() {
        // Success at the centre, errors two steps out: the gap between them is the boundary.
        std::vector<std::pair<Offset, int>> labelled{{{0.0, 0.0}, 1}, {{1.0, 0.0}, 2}, {{-1.0, 0.0}, 3}};
        std::vector<TrialUncertainty> trials;
        for (const auto& [o, s] : labelled) trials.push_back(trial("t" + std::to_string(s), o.dx_mm, o.dtheta_z_deg, 0.0));
        OffsetSuggestionSettings settings;
        settings.count = 2;
        const auto suggestions = rankOffsets(trials, labelled, settings);
        QCOMPARE(suggestions.size(), std::size_t(2));
        for (const SuggestedOffset& s : suggestions) {
            QVERIFY(s.boundary > 0.0);
            QVERIFY(s.reason.find("boundary") != std::string::npos);
            // Between the success and an error trial, not on top of one.
            QVERIFY(std::abs(s.offset.dx_mm) > 0.0 && std::abs(s.offset.dx_mm) < 1.0);
        }
        // Away from every trial: where the plane is still empty.
        for (const SuggestedOffset& s : suggestions)
            for (const auto& [o, state] : labelled) QVERIFY(distance(s.offset, o) > 0.9);
    }

    void theReasonsAreCatalogueMessages() {
        // Two unsure trials side by side: one decided wrongly, one whose phases disagree.
        std::vector<std::pair<Offset, int>> labelled;
        std::vector<TrialUncertainty> trials = sureGrid(labelled);
        for (TrialUncertainty& t : trials) {
            if (t.offset.dx_mm == 1.5 && t.offset.dtheta_z_deg == -1.0) t = trial(t.id, 1.5, -1.0, 1.0, true);
            if (t.offset.dx_mm == 1.5 && t.offset.dtheta_z_deg == -0.5) {
                t.margin = 0.9;
                t.disagree = true;
            }
        }
        OffsetSuggestionSettings settings;
        settings.boundaryWeight = 0.0;
        const auto ranked = rankOffsets(trials, labelled, settings);
        QVERIFY(!ranked.empty());
        const SuggestedOffset& first = ranked.front();
        // "unsure near ID (margin M, wrong), ID (margin M, phases disagree)": the CLI's English.
        QVERIFY2(QRegularExpression(QStringLiteral(R"(^unsure near g\d+ \(margin \d\.\d\d(, wrong)?(, phases disagree)?\), )"
                                                   R"(g\d+ \(margin \d\.\d\d(, wrong)?(, phases disagree)?\)$)"))
                     .match(QString::fromStdString(first.reason)).hasMatch(), first.reason.c_str());
        const auto outer = parseMessage(first.reason);
        QVERIFY2(outer && outer->id == "suggest.unsureNear", first.reason.c_str());
        // The list parses trial by trial, each flag in its id.
        std::vector<std::string> ids;
        for (auto piece = parseMessage(outer->args[0]); piece; piece = piece->args.size() == 3 ? parseMessage(piece->args[2]) : std::nullopt) {
            QVERIFY2(std::string(piece->id).starts_with("suggest.trial"), outer->args[0].c_str());
            const auto t = std::find_if(trials.begin(), trials.end(), [&](const TrialUncertainty& u) { return u.id == piece->args[0]; });
            QVERIFY2(t != trials.end(), piece->args[0].c_str());
            QCOMPARE(piece->args[1], std::string(t->wrong ? "1.00" : "0.90"));
            QCOMPARE(piece->id.find("Wrong") != std::string_view::npos, t->wrong);
            QCOMPARE(piece->id.find("Disagree") != std::string_view::npos, t->disagree);
            ids.push_back(piece->args[0]);
        }
        QCOMPARE(ids.size(), std::size_t(2));
        // Every trial nearly sure and no boundary weight: sparse coverage; the boundary alone: its steps.
        for (TrialUncertainty& t : trials) t = trial(t.id, t.offset.dx_mm, t.offset.dtheta_z_deg, 0.04); // below the 0.05 worth naming
        const auto sparse = rankOffsets(trials, labelled, settings);
        QVERIFY(!sparse.empty());
        QCOMPARE(sparse.front().reason, std::string("sparse coverage"));
        QCOMPARE(parseMessage("sparse coverage").value_or(Message{}).id, std::string_view("suggest.sparse"));
        std::vector<std::pair<Offset, int>> line{{{0.0, 0.0}, 1}, {{1.0, 0.0}, 2}};
        const auto boundaries = rankOffsets({trial("a", 0, 0, 0), trial("b", 1, 0, 0)}, line, {});
        QVERIFY(!boundaries.empty());
        const std::string boundary = boundaries.front().reason;
        const auto b = parseMessage(boundary);
        QVERIFY2(b && b->id == "suggest.boundary", boundary.c_str());
        QVERIFY2(boundary == "success boundary, nearest trial " + b->args[0] + " steps away" && b->args[0].find('.') == b->args[0].size() - 2,
                 boundary.c_str());
        // An unsure trial by the boundary: both, the trial's text nested whole.
        OffsetSuggestionSettings several;
        several.count = 8;
        int unsureByTheBoundary = 0;
        for (const SuggestedOffset& s : rankOffsets({trial("a", 0, 0, 0.2), trial("b", 1, 0, 0)}, line, several)) {
            if (s.reason.find("; success boundary") == std::string::npos) continue;
            const auto u = parseMessage(s.reason);
            QVERIFY2(u && u->id == "suggest.unsureNearBoundary", s.reason.c_str());
            QCOMPARE(u->args[0], std::string("a (margin 0.20)"));
            QCOMPARE(parseMessage(u->args[0]).value_or(Message{}).id, std::string_view("suggest.trial"));
            ++unsureByTheBoundary;
        }
        QVERIFY(unsureByTheBoundary > 0);
    }

    void proposalsSpreadAndStayInRange() {
        std::vector<std::pair<Offset, int>> labelled;
        std::vector<TrialUncertainty> trials = sureGrid(labelled);
        for (TrialUncertainty& t : trials) t.margin = 0.3;
        OffsetSuggestionSettings settings;
        settings.count = 10;
        settings.rangeX_mm = 1.0;
        settings.rangeTheta_deg = 1.5;
        const auto suggestions = rankOffsets(trials, labelled, settings);
        QCOMPARE(suggestions.size(), std::size_t(10));
        for (std::size_t i = 0; i < suggestions.size(); ++i) {
            QVERIFY(std::abs(suggestions[i].offset.dx_mm) <= 1.0 + 1e-9);
            QVERIFY(std::abs(suggestions[i].offset.dtheta_z_deg) <= 1.5 + 1e-9);
            for (std::size_t j = 0; j < i; ++j)
                QVERIFY(distance(suggestions[i].offset, suggestions[j].offset) >= settings.minSeparation - 1e-9);
        }
    }

    void nothingToLearnFromGivesAClearError() {
        QVERIFY_THROWS_EXCEPTION(DataError, rankOffsets({}, {}, {}));
        OffsetSuggestionSettings bad;
        bad.candidateStepX_mm = 0.0;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, rankOffsets({}, {{{0, 0}, 1}}, bad));
    }

    void fromAModelAndADataset() {
        // A synthetic dataset with offsets that follow each state's signs, and a model of it.
        testing::SyntheticSpec spec;
        spec.trialsPerState = 6;
        spec.probing = false;
        Dataset dataset = testing::syntheticDataset(spec);
        int k = 0;
        for (Trial& t : dataset.trials) {
            const double step = 0.5 * (1 + k++ % 3);
            t.offset = Offset{stateDxSign(*t.state) * step, stateDthetaSign(*t.state) * step};
        }
        TrainingSettings settings;
        settings.tSpanSeconds = 2.0;
        const Model model = trainModel(dataset, settings);
        const auto uncertainties = trialUncertainties(model, dataset);
        QCOMPARE(uncertainties.size(), dataset.trials.size());
        for (const TrialUncertainty& u : uncertainties) {
            QVERIFY(u.margin >= 0.0 && u.margin <= 1.0);
            QVERIFY(!u.disagree); // no probing phases: nothing can disagree
        }
        OffsetSuggestionSettings suggest;
        suggest.count = 8;
        const auto suggestions = suggestOffsets(model, dataset, suggest);
        QVERIFY(!suggestions.empty());
        QVERIFY(suggestions.size() <= 8u);
        // Deterministic: the same model and data give the same plan.
        const auto again = suggestOffsets(model, dataset, suggest);
        QCOMPARE(again.size(), suggestions.size());
        for (std::size_t i = 0; i < again.size(); ++i) {
            QCOMPARE(again[i].offset.dx_mm, suggestions[i].offset.dx_mm);
            QCOMPARE(again[i].offset.dtheta_z_deg, suggestions[i].offset.dtheta_z_deg);
        }
    }
};

QTEST_APPLESS_MAIN(TestOffsetSuggestion)
#include "tst_offset_suggestion.moc"
