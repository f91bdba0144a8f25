// SPDX-License-Identifier: Apache-2.0
#include "method/TreeDot.h"

#include "method/Channel.h"
#include "method/NumberText.h"
#include "method/State.h"

#include <cstdio>
#include <sstream>

namespace snapid {

namespace {

std::string setText(const std::vector<int>& states) {
    std::string s = "{";
    for (size_t i = 0; i < states.size(); ++i) s += (i ? "," : "") + std::to_string(states[i]);
    return s + "}";
}

std::string escape(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out;
}

} // namespace

std::string modelToDot(const Model& model) {
    std::ostringstream out;
    out << "digraph snapid_model {\n  node [shape=box, fontname=\"Helvetica\"];\n";
    for (const auto& pm : model.phases) {
        const std::string prefix = std::string(phaseKey(pm.phase));
        const std::string title = prefix + " (t_span " + fixedNumberText(pm.tSpanSeconds, 2) + " s)";
        out << "  subgraph cluster_" << prefix << " {\n    label=\"" << title << "\";\n";
        for (const auto& n : pm.tree.nodes) {
            out << "    " << prefix << "_" << n.id << " [label=\"";
            if (n.isLeaf()) {
                out << "node " << n.id << "\\n" << escape(stateLabel(n.leafState())) << "\\nn=" << n.sampleCount()
                    << "\", style=rounded";
            } else {
                const std::string acc = fixedNumberText(100.0 * n.looAccuracy, 1) + " %";
                out << "node " << n.id << ": " << channelInfo(n.component).label << "\\n"
                    << setText(n.positiveStates) << " | " << setText(n.negativeStates) << "\\nLOO eq.(1) "
                    << acc << ", n=" << n.sampleCount() << "\"";
            }
            out << "];\n";
        }
        for (const auto& n : pm.tree.nodes) {
            if (n.isLeaf()) continue;
            out << "    " << prefix << "_" << n.id << " -> " << prefix << "_" << n.positiveChild
                << " [label=\"+\"];\n";
            out << "    " << prefix << "_" << n.id << " -> " << prefix << "_" << n.negativeChild
                << " [label=\"-\"];\n";
        }
        out << "  }\n";
    }
    out << "}\n";
    return out.str();
}

} // namespace snapid
