// SPDX-License-Identifier: Apache-2.0
// snapid plot: PNG figures of a dataset's profiles by state and of a node's fPCA scores with the
// SVM's decision regions (the paper's figures; the docs are made with it).
#include "CommandLine.h"
#include "Commands.h"
#include "PngPlot.h"
#include "ScoreRegions.h"

#include "method/Channel.h"
#include "method/Dataset.h"
#include "method/Error.h"
#include "method/ModelFormat.h"
#include "method/NodeScatter.h"
#include "method/Trainer.h"

#include <QGuiApplication>

#include <iostream>
#include <set>
#include <sstream>

namespace snapid::cli {

namespace {

std::vector<int> parseChannels(const std::string& text) {
    std::vector<int> out;
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ',')) {
        const int c = channelIndex(item);
        if (c < 0) throw UsageError("option --channels: '" + item + "' is not one of fx fy fz tx ty tz");
        out.push_back(c);
    }
    if (out.empty()) throw UsageError("option --channels: give at least one channel");
    return out;
}

Phase parsePhase(const CommandLine& cl) {
    const auto p = phaseFromKey(cl.value("phase", "assembly"));
    if (!p) throw UsageError("option --phase: '" + cl.value("phase") + "' is not assembly, probe_px or probe_nx");
    return *p;
}

void save(const QImage& image, const std::string& file) {
    if (!image.save(QString::fromStdString(file), "PNG")) throw std::runtime_error(file + ": cannot write the PNG file");
    std::cout << "wrote " << file << "\n";
}

int plotProfiles(const CommandLine& cl) {
    const Dataset d = loadDataset(cl.positional(1));
    const Phase phase = parsePhase(cl);
    const auto channels = parseChannels(cl.value("channels", "fz,fx,tz"));
    const auto tSpan = cl.optionalNumber("t-span");
    const int w = 520, h = 340;
    QImage image(w * static_cast<int>(channels.size()), h + 30, QImage::Format_ARGB32);
    image.fill(Qt::white);
    std::set<int> states;
    for (size_t k = 0; k < channels.size(); ++k) {
        const ChannelInfo& ci = channelInfo(channels[k]);
        PngPlot plot(image, QRectF(k * w, 0, w, h),
                     QString("%1, phase %2").arg(QString::fromUtf8(ci.label.data(), int(ci.label.size())))
                         .arg(QString::fromStdString(std::string(phaseKey(phase)))),
                     "t [s]", QString("%1 [%2]").arg(QString::fromUtf8(ci.label.data(), int(ci.label.size())))
                                   .arg(QString::fromUtf8(ci.unit.data(), int(ci.unit.size()))));
        std::vector<double> allT, allY;
        for (const auto& t : d.trials) {
            if (!t.hasPhase(phase)) continue;
            const Profile& p = t.phase(phase);
            allT.insert(allT.end(), p.t.begin(), p.t.end());
            allY.insert(allY.end(), p.channels[static_cast<size_t>(channels[k])].begin(),
                        p.channels[static_cast<size_t>(channels[k])].end());
        }
        plot.fitRange(allT, allY);
        plot.drawAxes();
        for (const auto& t : d.trials) {
            if (!t.hasPhase(phase)) continue;
            const int s = t.state.value_or(0);
            states.insert(s);
            QColor c = stateColor(s);
            c.setAlpha(150);
            plot.drawCurve(t.phase(phase).t, t.phase(phase).channels[static_cast<size_t>(channels[k])], c, 1.0);
        }
        if (tSpan) plot.drawVerticalMarker(*tSpan, QColor(80, 80, 80), QString("t_span %1 s").arg(*tSpan));
    }
    states.erase(0);
    // Legend along the bottom.
    std::vector<int> list(states.begin(), states.end());
    for (size_t i = 0; i < list.size(); ++i)
        drawStateLegend(image, {list[i]}, QPointF(10 + i * (image.width() - 20) / std::max<size_t>(1, list.size()), h + 6));
    save(image, cl.value("output"));
    return kExitOk;
}

int plotScores(const CommandLine& cl) {
    if (cl.positionalCount() < 3) throw UsageError("'snapid plot scores' takes MODEL DATASET");
    const Model model = loadModel(cl.positional(1));
    const Dataset d = loadDataset(cl.positional(2));
    const Phase phase = parsePhase(cl);
    const PhaseModel* pm = model.phase(phase);
    if (!pm) throw DataError(cl.positional(1) + ": the model has no " + std::string(phaseKey(phase)) + " tree");
    const int nodeId = cl.integer("node", 0);
    if (nodeId < 0 || nodeId >= static_cast<int>(pm->tree.nodes.size()))
        throw UsageError("option --node: the tree has nodes 0.." + std::to_string(pm->tree.nodes.size() - 1));
    const TreeNode& node = pm->tree.node(nodeId);
    if (node.isLeaf()) throw UsageError("option --node: node " + std::to_string(nodeId) + " is a leaf");
    const PhaseTrainingData data = phaseTrainingData(d, phase, pm->tSpanSeconds, pm->rateHz);
    const int w = 420, h = 360;
    QImage image(w * 3, h * 2 + 24 + 17 * 9, QImage::Format_ARGB32);
    image.fill(Qt::white);
    std::set<int> states;
    for (int c = 0; c < 6; ++c) {
        const NodeScatter s = nodeScatter(*pm, node, data, c, model.settings);
        const ChannelInfo& ci = channelInfo(c);
        const QString label = QString::fromUtf8(ci.label.data(), int(ci.label.size()));
        const double ev1 = s.explainedRatio.size() > 0 ? 100 * s.explainedRatio[0] : 0;
        const double ev2 = s.explainedRatio.size() > 1 ? 100 * s.explainedRatio[1] : 0;
        const bool regions = s.classifier && s.scores.cols() >= 2;
        const QString split = regions ? QString(" (split, %1)").arg(boundaryLabel(*pm, node))
                                      : s.isSplitComponent ? QString(" (split)") : QString();
        PngPlot plot(image, QRectF((c % 3) * w, (c / 3) * h, w, h), QString("node %1, %2%3").arg(nodeId).arg(label).arg(split),
                     QString("PC1 (%1 %)").arg(ev1, 0, 'f', 1), QString("PC2 (%1 %)").arg(ev2, 0, 'f', 1));
        std::vector<double> xs, ys;
        for (Eigen::Index i = 0; i < s.scores.rows(); ++i) {
            xs.push_back(s.scores(i, 0));
            ys.push_back(s.scores.cols() > 1 ? s.scores(i, 1) : 0.0);
        }
        plot.fitRange(xs, ys);
        if (regions) {
            // The regions from the core's evaluation on a grid: the sides the model's walk takes.
            const double x0 = *std::min_element(xs.begin(), xs.end()), x1 = *std::max_element(xs.begin(), xs.end());
            const double y0 = *std::min_element(ys.begin(), ys.end()), y1 = *std::max_element(ys.begin(), ys.end());
            const double mx = 0.05 * (x1 - x0 + 1e-12), my = 0.05 * (y1 - y0 + 1e-12);
            const ScoreRegions r = scoreRegions(*pm, node, {x0 - mx, y0 - my}, {x1 + mx, y1 + my}, 120, 100);
            plot.drawRegions(r.walk, r.decision, QColor(70, 130, 220), QColor(230, 150, 60));
        }
        plot.drawAxes();
        std::set<int> support;
        if (s.classifier)
            for (int idx : s.classifier->svm.supportIndices) support.insert(idx);
        for (size_t i = 0; i < xs.size(); ++i) {
            states.insert(s.states[i]);
            plot.drawPoint(xs[i], ys[i], stateColor(s.states[i]), 3.2, support.count(static_cast<int>(i)) != 0);
        }
    }
    drawStateLegend(image, std::vector<int>(states.begin(), states.end()), QPointF(16, 2 * h + 8));
    save(image, cl.value("output"));
    return kExitOk;
}

} // namespace

int plotCommand(int argc, char** argv) {
    CommandLine cl("plot", "profiles DATASET -o FILE.png | scores MODEL DATASET -o FILE.png",
                   "PNG figures. 'profiles': every trial's profile of the chosen channels, coloured by\n"
                   "state (the paper's figures of Fz, Fx, Tz). 'scores': the fPCA scores (PC1, PC2) of\n"
                   "all six components at a tree node, coloured by state; on the node's own component\n"
                   "the sides the model's walk sends a trial to are shaded (positive side blue,\n"
                   "stronger inside the SVM's margins |f| <= 1) with the boundary dotted: f = 0 where\n"
                   "the node is walked by the sign, P = 0.5 where by probability (train --walk; the\n"
                   "panel's title says which); support vectors are ringed.",
                   {"WHAT", "FILE", "[FILE]"},
                   {{"output", "FILE.png", "the PNG file to write (required)"},
                    {"phase", "PHASE", "assembly (default), probe_px or probe_nx"},
                    {"channels", "LIST", "profiles: channels to draw, e.g. fz,fx,tz (the default)"},
                    {"t-span", "S", "profiles: draw a marker at t_span"},
                    {"node", "N", "scores: the tree node (default 0, the root)"}});
    if (!cl.parse(argc, argv, 2)) {
        std::cout << cl.help();
        return kExitOk;
    }
    if (!cl.has("output")) throw UsageError("-o FILE.png is required");
    // Fonts need a GUI application; no display is needed to paint into an image.
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    int qtArgc = 1;
    QGuiApplication app(qtArgc, argv);
    keepCNumericLocale();
    const std::string what = cl.positional(0);
    if (what == "profiles") {
        if (cl.positionalCount() != 2) throw UsageError("'snapid plot profiles' takes DATASET");
        return plotProfiles(cl);
    }
    if (what == "scores") return plotScores(cl);
    throw UsageError("'" + what + "' is not profiles or scores");
}

} // namespace snapid::cli
