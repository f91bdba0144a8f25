// SPDX-License-Identifier: Apache-2.0
// The tree editor (issue 5): the decision tree of each phase in a tidy drawing, a node inspector
// with the ranked candidate splits, the current trial's path, undoable edits that regrow
// subtrees off the GUI thread, a dirty marker, a diff against the deployed model, and export.
#pragma once

#include "method/Dataset.h"
#include "method/Identifier.h"
#include "method/Model.h"
#include "method/TreeBuilder.h"

#include <QPointer>
#include <QStringList>
#include <QWidget>

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <vector>

class QAction;
class QComboBox;
class QLabel;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;
class QScrollArea;
class QSplitter;
class QTabWidget;
class QToolBar;
class QUndoStack;

namespace snapid::widgets {

class SubtreeRetrainer;
class TreeCanvas;
class TreeNodeInspector;
class TrialSelection;
struct RetrainResult;

class TreeEditorWidget : public QWidget {
    Q_OBJECT
public:
    explicit TreeEditorWidget(QWidget* parent = nullptr);
    ~TreeEditorWidget() override;

    /// Shows `model` (copied) and selects its root. `training`: the dataset it was trained on
    /// (the labelled trials it used, copied per phase); without it, or when it does not match the
    /// trees, only lock and collapse are possible. `settings`: what retraining uses (this
    /// overload: model.settings). Clears the undo stack and the dirty marker, except when `model`
    /// is the model being edited (a window mirroring modelEdited): then only the training data
    /// and settings are taken, and the undo history stays.
    void setModel(const Model& model, const Dataset* training = nullptr);
    void setModel(const Model& model, const Dataset* training, const TrainingSettings& settings);
    void clearModel();
    /// The trials of `dataset` from `first` on are new: `dataset` is the one given to setModel()
    /// grown (a live collection). Only those trials are read; the editor then stands as setModel()
    /// with the whole grown dataset would leave it, and keeps the model being edited, its undo
    /// history and a retraining in flight. Another dataset is taken whole.
    void appendTrials(const Dataset& dataset, std::size_t first);
    bool hasModel() const { return _hasModel; }
    const Model& model() const { return _model; }
    /// Why retraining is off for the current phase (empty when it is available).
    QString retrainUnavailableReason() const;

    /// The model in service, for the diff. When it equals the edited model, the dirty marker
    /// clears (the edits were deployed).
    void setDeployedModel(const Model& deployed);
    void clearDeployedModel();
    /// The changed nodes against the deployed model, one line each (empty without one).
    QStringList deployedDiff() const;
    /// Edited since setModel(), since the model was deployed or since markClean().
    bool isDirty() const;
    void markClean();

    /// Follows the shared selection: its current trial (one of the dataset given to setModel) is
    /// identified with the model and its path drawn, as setDecision() would.
    void setSelection(TrialSelection* selection);
    /// The decision for the selected trial or a run: its path is highlighted in each phase's tree.
    void setDecision(const Decision& decision, const IdentifySettings& settings = {});
    void clearDecision();

    Phase currentPhase() const { return _phase; }
    void setCurrentPhase(Phase phase);
    int selectedNode() const { return _selected; }
    /// Selects a node (switching phase when needed) and emits nodeSelected.
    void selectNode(Phase phase, int nodeId);

    /// The tree edits' stack. The editor binds no Ctrl+Z of its own: a window adds this stack to
    /// its FocusUndoGroup, whose Edit > Undo reaches it while the editor has the focus.
    QUndoStack* undoStack() const { return _undo; }
    QAction* undoAction() const { return _undoAction; }
    QAction* redoAction() const { return _redoAction; }

    // Edits. Those that regrow a subtree start a retraining off the GUI thread and return true
    // when it started; the undo command is pushed when it finishes (retrainingFinished).
    /// Rebuilds the node's subtree with its candidate `candidateIndex` as split (ForcedSplit).
    bool chooseCandidate(Phase phase, int nodeId, int candidateIndex);
    /// Moves `state` to the node's other side (same component) and rebuilds below.
    bool moveStateToOtherSide(Phase phase, int nodeId, int state);
    /// Grows the node's subtree again; locked nodes keep their splits.
    bool retrainSubtree(Phase phase, int nodeId);
    /// Locks or unlocks a node (immediate, undoable). False when nothing changes.
    bool setNodeLocked(Phase phase, int nodeId, bool locked);
    /// Collapse: hides the subtree under the node in the drawing (undoable; the model stays as
    /// it is, because every leaf of a SnapID tree names exactly one state).
    bool setSubtreeCollapsed(Phase phase, int nodeId, bool collapsed);
    bool isSubtreeCollapsed(Phase phase, int nodeId) const;
    bool isRetraining() const;
    void cancelRetraining();

    /// PNG or SVG of the current phase's tree, or DOT of all trees, by the suffix (.png, .svg,
    /// .dot/.gv). False (and `error`) when the file cannot be written.
    bool exportImage(const QString& path, QString* error = nullptr);
    /// Graphviz DOT of all trees (core TreeDot).
    bool exportDot(const QString& path, QString* error = nullptr);

    TreeCanvas* canvas() const { return _canvas; }
    TreeNodeInspector* inspector() const { return _inspector; }

    void retranslateUi();
    /// The canvas and the inspector side by side at 3:1 again (View > Reset Layout); forgets the
    /// saved splitter.
    void resetLayout();
    QSize sizeHint() const override;

signals:
    void nodeSelected(snapid::Phase phase, int nodeId);
    void modelEdited(const snapid::Model& model);
    void dirtyChanged(bool dirty);
    void retrainingStarted(const QString& what);
    void retrainingFinished(bool applied, const QString& message);

protected:
    void changeEvent(QEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    static constexpr const char* kSettingsGroup = "views/treeeditor";
    friend class ModelEditCommand;
    friend class FoldCommand;

    void _restoreModel(const Model& model, quint64 revision, Phase phase, const std::vector<int>& focusStates);
    void _setFolded(Phase phase, const std::vector<int>& nodeStates, bool folded);

    void _createActions();
    void _createLayout();
    void _connectSignals();
    const TreeNode* _node(Phase phase, int nodeId) const;
    bool _startRetrain(Phase phase, int nodeId, const ForcedSplit& forced, const QString& text);
    void _retrainDone(const RetrainResult& result);
    void _select(int nodeId, bool announce);
    /// Scrolls the selected node wholly into the view, with a margin; a fresh tree shows its top
    /// with the selected root centred. Does nothing while the view is hidden.
    void _revealSelected();
    /// The inspector's scroll area keeps the inspector's whole width (it scrolls up and down only).
    void _keepInspectorWhole();
    void _revealSelectedLater(); ///< once the scroll area has laid out the new sizes
    void _refreshPhaseBox();
    void _refreshTree();
    void _refreshInspector();
    void _refreshDiff();
    void _refreshStatus();
    void _updateDirty();
    void _updateActions();
    void _exportWithDialog();
    void _saveSettings() const;
    void _setTrainingData(const Dataset* training);
    void _readTrainingData(const PhaseModel& pm, const Dataset& training);
    void _appendTrainingData(const PhaseModel& pm, const Dataset& added);
    void _updateUndoTips();
    void _restoreSplitter(const QByteArray& state);
    void _followCurrentTrial();

    Model _model;
    bool _hasModel = false;
    std::optional<Model> _deployed;
    TrainingSettings _settings;
    std::map<Phase, std::shared_ptr<const PhaseTrainingData>> _training;
    std::map<Phase, QString> _trainingProblem;
    /// Per phase whose trials could all be read: the labelled trial ids of the data, in order.
    std::map<Phase, std::vector<std::string>> _labelledIds;
    quint64 _revision = 0;
    quint64 _cleanRevision = 0;
    quint64 _lastRevision = 0;
    bool _wasDirty = false;
    std::map<Phase, std::set<std::vector<int>>> _folded; ///< by state set: stable across renumbering
    Phase _phase = Phase::Assembly;
    int _selected = -1;
    /// A tree just opened (model or phase) and not yet scrolled or left by the user: its view
    /// starts at the top.
    bool _freshTree = false;
    bool _revealPending = false;
    std::optional<Decision> _decision;
    IdentifySettings _identifySettings;
    QString _decisionTrial; ///< the selected trial the decision is of (empty: a run's, or none)
    /// The trials the selection may name (a copy; a retraining in flight shares it, read-only).
    std::shared_ptr<Dataset> _trials;
    QPointer<TrialSelection> _selection;

    // The retraining in flight.
    quint64 _jobRevision = 0;
    QString _jobText;
    Phase _jobPhase = Phase::Assembly;
    std::vector<int> _jobFocus;

    QUndoStack* _undo = nullptr;
    SubtreeRetrainer* _retrainer = nullptr;
    QToolBar* _toolbar = nullptr;
    QLabel* _phaseLabel = nullptr;
    QComboBox* _phaseBox = nullptr;
    QLabel* _dirtyLabel = nullptr;
    QAction* _undoAction = nullptr;
    QAction* _redoAction = nullptr;
    QAction* _retrainAction = nullptr;
    QAction* _lockAction = nullptr;
    QAction* _collapseAction = nullptr;
    QAction* _fitAction = nullptr;
    QAction* _zoomInAction = nullptr;
    QAction* _zoomOutAction = nullptr;
    QAction* _exportAction = nullptr;
    QSplitter* _splitter = nullptr;
    QScrollArea* _scroll = nullptr;
    QLabel* _treeTitle = nullptr; ///< above the scroll area: scrolling the tree never cuts it
    QScrollArea* _inspectorScroll = nullptr; ///< a short row scrolls the inspector, never the window
    TreeCanvas* _canvas = nullptr;
    QTabWidget* _sideTabs = nullptr;
    TreeNodeInspector* _inspector = nullptr;
    QPlainTextEdit* _diffView = nullptr;
    QLabel* _status = nullptr;
    QProgressBar* _progress = nullptr;
    QPushButton* _cancel = nullptr;
};

} // namespace snapid::widgets
