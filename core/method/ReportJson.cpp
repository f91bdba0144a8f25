// SPDX-License-Identifier: Apache-2.0
#include "method/ReportJson.h"

#include "method/Channel.h"
#include "method/State.h"

namespace snapid {

using nlohmann::json;

json phasePathJson(const PhasePath& path) {
    json visits = json::array();
    for (const auto& v : path.visits) {
        visits.push_back({{"node", v.nodeId},
                          {"component", std::string(channelInfo(v.component).label)},
                          {"score", v.score},
                          {"probability", v.probability},
                          {"accuracy", v.accuracy},
                          {"side", v.positiveSide ? "positive" : "negative"}});
    }
    json probabilities = json::object();
    for (size_t s = 0; s < path.probabilities.size(); ++s)
        if (path.probabilities[s] > 0.0) probabilities[std::to_string(s + 1)] = path.probabilities[s];
    return {{"phase", std::string(phaseKey(path.phase))},
            {"state", path.state},
            {"probabilities", std::move(probabilities)},
            {"calibrated", path.calibrated},
            {"weakest_accuracy", path.weakestAccuracy()},
            {"weakest_abs_score", path.visits.empty() ? 0.0 : path.weakestAbsScore()},
            {"visits", visits}};
}

json decisionJson(const Decision& d) {
    json j = {{"state", d.state},
              {"state_label", stateLabel(d.state)},
              {"assembly_state", d.assemblyState},
              {"uncertain", d.uncertain},
              {"probed", d.probed},
              {"probability", d.probability},
              {"policy", std::string(probePolicyKey(d.policy))},
              {"assembly", phasePathJson(d.assembly)}};
    j["chosen_probe"] = d.chosenProbe ? json(std::string(phaseKey(*d.chosenProbe))) : json(nullptr);
    j["probing_state"] = d.probingState ? json(*d.probingState) : json(nullptr);
    if (d.probePx) j["probe_px"] = phasePathJson(*d.probePx);
    if (d.probeNx) j["probe_nx"] = phasePathJson(*d.probeNx);
    return j;
}

json successRatesJson(const SuccessRates& r) {
    return {{"trials", r.trials},
            {"assembly_only", {{"correct", r.assemblyCorrect}, {"rate", r.assemblyRate()}}},
            {"probing_only", {{"trials", r.probingTrials}, {"correct", r.probingOnlyCorrect}, {"rate", r.probingOnlyRate()}}},
            {"probing_after_uncertain",
             {{"correct", r.combinedCorrect}, {"rate", r.combinedRate()}, {"probed", r.probed},
              {"improved", r.improved}, {"deteriorated", r.deteriorated}}}};
}

json confusionJson(const ConfusionMatrix& c) {
    json rows = json::array();
    for (const auto& row : c.counts) rows.push_back(row);
    return {{"rows", "true state 1..9"}, {"columns", "identified state 1..9"}, {"counts", rows}};
}

json evaluationJson(const EvaluationReport& report) {
    json trials = json::array();
    for (const auto& t : report.trials) {
        json j = decisionJson(t.decision);
        j["id"] = t.id;
        j["true_state"] = t.trueState ? json(*t.trueState) : json(nullptr);
        if (t.offset) j["offset"] = {{"dx_mm", t.offset->dx_mm}, {"dtheta_z_deg", t.offset->dtheta_z_deg}};
        trials.push_back(std::move(j));
    }
    json perOffset = json::array();
    for (const auto& r : report.perOffset) {
        json o = {{"state", r.state}, {"trials", r.trials}, {"assembly_correct", r.assemblyCorrect},
                  {"probing_trials", r.probingTrials}, {"probing_only_correct", r.probingOnlyCorrect},
                  {"combined_correct", r.combinedCorrect}};
        if (r.offset) o["offset"] = {{"dx_mm", r.offset->dx_mm}, {"dtheta_z_deg", r.offset->dtheta_z_deg}};
        perOffset.push_back(std::move(o));
    }
    json out = {{"trials", trials}};
    if (report.rates.trials > 0) {
        out["rates"] = successRatesJson(report.rates);
        out["confusion_assembly"] = confusionJson(report.assemblyConfusion);
        out["confusion_final"] = confusionJson(report.combinedConfusion);
        out["per_offset"] = perOffset;
    }
    return out;
}

json treeSummaryJson(const Model& model) {
    json phases = json::array();
    for (const auto& pm : model.phases) {
        json nodes = json::array();
        for (const auto& n : pm.tree.nodes) {
            json j = {{"id", n.id}, {"states", n.states}, {"samples", n.sampleCount()}};
            if (n.isLeaf()) {
                j["leaf"] = stateLabel(n.leafState());
            } else {
                j["component"] = std::string(channelInfo(n.component).label);
                j["positive_states"] = n.positiveStates;
                j["negative_states"] = n.negativeStates;
                j["children"] = {n.positiveChild, n.negativeChild};
                j["loo_accuracy"] = n.looAccuracy;
                j["loo_balanced_accuracy"] = n.looBalancedAccuracy;
                j["selection_accuracy"] = n.selectionAccuracy;
            }
            nodes.push_back(std::move(j));
        }
        phases.push_back({{"phase", std::string(phaseKey(pm.phase))},
                          {"t_span_s", pm.tSpanSeconds},
                          {"nodes", nodes}});
    }
    return phases;
}

} // namespace snapid
