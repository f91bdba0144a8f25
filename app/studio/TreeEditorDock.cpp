// SPDX-License-Identifier: Apache-2.0
// The tree editor's dock (widgets/treeeditor when built).
#include "ViewDocks.h"

#ifdef SNAPID_HAVE_TREEEDITOR
#include "common/FocusUndoGroup.h"
#include "treeeditor/TreeEditorWidget.h"
#endif

#include <QCoreApplication>
#include <QLabel>

namespace snapid::studio {

namespace {
class TreeEditorDock final : public ViewDock {
    // tr() in this class's own context (the one lupdate gives it; without this, the base's tr()).
    Q_DECLARE_TR_FUNCTIONS(snapid::studio::TreeEditorDock)

public:
    TreeEditorDock(const ViewContext& context, QWidget* parent) : ViewDock(QStringLiteral("treeEditor"), parent) {
#ifdef SNAPID_HAVE_TREEEDITOR
        _editor = new snapid::widgets::TreeEditorWidget(this);
        _editor->setSelection(context.selection); // the selected trial's path in the trees
        if (context.undoGroup) context.undoGroup->addScopedStack(_editor->undoStack(), _editor);
        connect(_editor, &snapid::widgets::TreeEditorWidget::nodeSelected, this, &ViewDock::nodeSelected);
        connect(_editor, &snapid::widgets::TreeEditorWidget::modelEdited, this, &ViewDock::modelEdited);
        setView(_editor, true);
#else
        (void)context;
        setView(notBuiltLabel(tr("tree editor"), this), false);
#endif
        retranslateUi();
    }
#ifdef SNAPID_HAVE_TREEEDITOR
    void setDocuments(const snapid::Dataset* dataset, const snapid::Model* model) override {
        if (!model) {
            _editor->clearModel();
            _editor->clearDeployedModel();
            return;
        }
        _editor->setModel(*model, dataset, model->settings);
        _editor->setDeployedModel(*model); // the active model is the deployed one
    }
    bool exportImage(const QString& path) override { return _editor->exportImage(path); }
    void resetViewLayout() override { _editor->resetLayout(); }
#endif
    void retranslateUi() override { setWindowTitle(tr("Decision trees")); }

private:
#ifdef SNAPID_HAVE_TREEEDITOR
    snapid::widgets::TreeEditorWidget* _editor = nullptr;
#endif
};
} // namespace

ViewDock* createTreeEditorDock(const ViewContext& context, QWidget* parent) {
    return new TreeEditorDock(context, parent);
}

} // namespace snapid::studio
