// SPDX-License-Identifier: Apache-2.0
// The score scatter's dock (widgets/scorescatter).
#include "ViewDocks.h"

#include "scorescatter/ScoreScatterWidget.h"

#include <QCoreApplication>
#include <QLabel>

namespace snapid::studio {

namespace {
class ScoreScatterDock final : public ViewDock {
    // tr() in this class's own context (the one lupdate gives it; without this, the base's tr()).
    Q_DECLARE_TR_FUNCTIONS(snapid::studio::ScoreScatterDock)

public:
    ScoreScatterDock(const ViewContext& context, QWidget* parent) : ViewDock(QStringLiteral("scoreScatter"), parent) {
        _scatter = new snapid::widgets::ScoreScatterWidget(this);
        _scatter->setSelection(context.selection);
        connect(_scatter, &snapid::widgets::ScoreScatterWidget::excludeRequested, this, &ViewDock::excludeRequested);
        setView(_scatter);
        retranslateUi();
    }
    void setDocuments(const snapid::Dataset* dataset, const snapid::Model* model) override {
        _scatter->setModel(model, dataset);
    }
    void appendTrials(const snapid::Dataset& dataset, std::size_t first, const snapid::Model*) override {
        _scatter->appendTrials(dataset, first); // the model is the one it has
    }
    void setExcludedTrials(const QSet<QString>& ids) override { _scatter->setExcludedTrials(ids); }
    void setNode(snapid::Phase phase, int node) override { _scatter->setNode(phase, node); }
    bool exportImage(const QString& path) override { return _scatter->exportImage(path); }
    void retranslateUi() override { setWindowTitle(tr("Scores")); }

private:
    snapid::widgets::ScoreScatterWidget* _scatter = nullptr;
};
} // namespace

ViewDock* createScoreScatterDock(const ViewContext& context, QWidget* parent) {
    return new ScoreScatterDock(context, parent);
}

} // namespace snapid::studio
