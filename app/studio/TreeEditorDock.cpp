// SPDX-License-Identifier: Apache-2.0
// The tree editor's dock (widgets/treeeditor).
#include "ViewDocks.h"

#include "common/FocusUndoGroup.h"
#include "treeeditor/TreeEditorWidget.h"

#include <QCoreApplication>
#include <QLabel>

namespace snapid::studio {

namespace {
class TreeEditorDock final : public ViewDock {
    // tr() in this class's own context (the one lupdate gives it; without this, the base's tr()).
    Q_DECLARE_TR_FUNCTIONS(snapid::studio::TreeEditorDock)

public:
    TreeEditorDock(const ViewContext& context, QWidget* parent) : ViewDock(QStringLiteral("treeEditor"), parent) {
        _editor = new snapid::widgets::TreeEditorWidget(this);
        _editor->setSelection(context.selection); // the selected trial's path in the trees
        if (context.undoGroup) context.undoGroup->addScopedStack(_editor->undoStack(), _editor);
        connect(_editor, &snapid::widgets::TreeEditorWidget::nodeSelected, this, &ViewDock::nodeSelected);
        connect(_editor, &snapid::widgets::TreeEditorWidget::modelEdited, this, &ViewDock::modelEdited);
        setView(_editor);
        retranslateUi();
    }
    void setDocuments(const snapid::Dataset* dataset, const snapid::Model* model) override {
        if (!model) {
            _editor->clearModel();
            _editor->clearDeployedModel();
            return;
        }
        _editor->setModel(*model, dataset, model->settings);
        _editor->setDeployedModel(*model); // the active model is the deployed one
    }
    void appendTrials(const snapid::Dataset& dataset, std::size_t first, const snapid::Model* model) override {
        // Without a model there is nothing to draw; with one only the new trials are read (its
        // training data checked against them, the selected trial's path), its edits kept.
        if (!model) return;
        if (_editor->hasModel()) _editor->appendTrials(dataset, first);
        else setDocuments(&dataset, model);
    }
    bool exportImage(const QString& path) override { return _editor->exportImage(path); }
    void resetViewLayout() override { _editor->resetLayout(); }
    void retranslateUi() override { setWindowTitle(tr("Decision trees")); }

private:
    snapid::widgets::TreeEditorWidget* _editor = nullptr;
};
} // namespace

ViewDock* createTreeEditorDock(const ViewContext& context, QWidget* parent) {
    return new TreeEditorDock(context, parent);
}

} // namespace snapid::studio
