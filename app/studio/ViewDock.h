// SPDX-License-Identifier: Apache-2.0
// One view of the Studio in a dock: what the main window tells every view, in one interface, so
// the window wires views without knowing them. Each view's dock is made by one factory
// (ViewDocks.h).
#pragma once

#include "method/Dataset.h"
#include "method/Model.h"
#include "method/Phase.h"

#include <QDockWidget>
#include <QImage>
#include <QSet>
#include <QString>
#include <QStringList>

class QUndoStack;

namespace snapid::widgets {
class FocusUndoGroup;
class TrialSelection;
}

namespace snapid::cell {
struct RecordedTrial;
}

namespace snapid::studio {

struct CellSnapshot;

/// What a dock's factory gets from the window.
struct ViewContext {
    snapid::widgets::TrialSelection* selection = nullptr; ///< the one shared selection
    QUndoStack* undoStack = nullptr;                      ///< the window's undo stack
    snapid::widgets::FocusUndoGroup* undoGroup = nullptr; ///< where views add their own stacks
    QString urdfPath;                                     ///< --urdf: another robot for the viewer
};

class ViewDock : public QDockWidget {
    Q_OBJECT
public:
    /// `objectName` names the dock in the saved layout and for --view.
    ViewDock(const QString& objectName, QWidget* parent);

    /// The open dataset and the active model (either may be null); views copy what they need.
    virtual void setDocuments(const snapid::Dataset* dataset, const snapid::Model* model);
    /// The open dataset grew by its trials from `first` on (a running campaign's new trial): the
    /// view adds them without rebuilding what it shows. The default hands it the documents again.
    virtual void appendTrials(const snapid::Dataset& dataset, std::size_t first, const snapid::Model* model);
    virtual void setExcludedTrials(const QSet<QString>& ids);
    /// The tree node the user selected (from the tree editor).
    virtual void setNode(snapid::Phase phase, int node);
    /// Live cell data from the window's snapshot timer (GUI thread).
    virtual void showSnapshot(const CellSnapshot& snapshot);
    /// A live trial starts on the cell (e.g. the plot clears its buffer).
    virtual void liveTrialStarted();
    /// A live trial ended with its recording (e.g. the plot marks where its phases started).
    virtual void liveTrialRecorded(const snapid::cell::RecordedTrial& trial);
    /// Writes the view to an image (PNG, or SVG where the view supports it).
    virtual bool exportImage(const QString& path);
    /// The view as an image (the 3-D viewer's render; the widget grabbed otherwise); null when
    /// the view cannot draw (no GL context).
    virtual QImage renderImage();
    /// The view's inner layout (splitters) back to its default (View > Reset Layout).
    virtual void resetViewLayout();
    /// The dock's title and texts in the current language.
    virtual void retranslateUi() = 0;

signals:
    void excludeRequested(const QStringList& ids);
    void includeRequested(const QStringList& ids);
    void nodeSelected(snapid::Phase phase, int node);
    void modelEdited(const snapid::Model& model);

protected:
    /// Puts `view` into the dock.
    void setView(QWidget* view);
    void changeEvent(QEvent* event) override;
};

} // namespace snapid::studio
