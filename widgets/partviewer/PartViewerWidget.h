// SPDX-License-Identifier: Apache-2.0
// The 3-D part viewer: robot, tool and parts with their overlays, or a message where OpenGL is not there.
#pragma once

#include "partviewer/OrbitCamera.h"
#include "partviewer/PartViewerScene.h"

#include "cell/PartDescription.h"
#include "cell/SnapFitContact.h"
#include "cell/TaskFrame.h"
#include "cell/VirtualCellWorld.h"

#include <QAction>
#include <QFutureWatcher>
#include <QList>
#include <QStringList>
#include <QWidget>

#include <array>
#include <memory>
#include <optional>
#include <vector>

class QLabel;
class QStackedLayout;

namespace snapid::widgets::partviewer {

class PartViewerGlView;

/// The part viewer. Everything it shows comes through the setters (the window calls them from a
/// GUI-thread timer with snapshots of the cell); it never calls into devices. Settings (overlay
/// toggles, force scale, MSAA samples) live in QSettings group "views/partviewer".
class PartViewerWidget : public QWidget {
    Q_OBJECT
public:
    enum class Overlay { Ghost, Path, Force, Hooks, Axes, Grid };

    /// Loads the shipped UR3 (defaultUrdfPath()) in the background; robotLoaded() follows.
    explicit PartViewerWidget(QWidget* parent = nullptr);
    ~PartViewerWidget() override;

    /// True when the 3-D view runs; false when it shows the "no OpenGL" message instead.
    bool hasGl() const;
    /// Why there is no 3-D view (empty when there is one).
    QString glUnavailableReason() const { return _glReason; }
    /// Can this process get an OpenGL 3.3 core context? (`why` gets the reason when not, `renderer`
    /// the GL_RENDERER string when it can.)
    static bool openGlAvailable(QString* why = nullptr, QString* renderer = nullptr);
    /// Mesa's llvmpipe/softpipe and the like: MSAA is left off there unless the settings ask for it.
    static bool isSoftwareRenderer(const QString& renderer);

    /// The shipped UR3: $SNAPID_RESOURCES_DIR, an installed share/snapid/resources, or the source tree.
    static QString defaultUrdfPath();
    /// Reads a URDF and its meshes off the GUI thread; robotLoaded() tells the outcome, every
    /// problem (a missing mesh, a bad file) also comes as loadMessage() and in loadWarnings().
    void loadRobot(const QString& urdfPath);
    bool robotLoaded() const { return _scene.robot() != nullptr; }
    QString robotPath() const { return _robotPath; }
    QStringList loadWarnings() const { return _warnings; }

    /// The part and cell layout (default: the four-hook box in the virtual cell's layout).
    void setCell(const snapid::cell::PartDescription& part, const snapid::cell::VirtualCellSettings& settings = {});

    // ---- live state ----
    /// Arm joints (rad), base .. wrist 3 -> the URDF's arm joints (UrdfRobotModel::armJoints()).
    void setJointAngles(const std::array<double, 6>& q);
    /// The male part at the start pose of `offset` (mm, deg).
    void setPartOffset(const snapid::cell::PoseOffset& offset);
    /// The male part (TCP) at any pose in the task frame (mm).
    void setPartPose(const snapid::cell::TaskPose& pose);
    /// A ghost of the male part at the start pose of `offset` (mm, deg), green where the nominal
    /// start's ghost is blue: the next trial's target in a guided collection. Shown while set
    /// (independent of the ghost toggle); nullopt removes it.
    void setTargetOffset(const std::optional<snapid::cell::PoseOffset>& offset);
    std::optional<snapid::cell::PoseOffset> targetOffset() const { return _targetOffset; }
    /// The planned recovery path, tool poses in the task frame.
    void setRecoveryPath(const std::vector<snapid::cell::TaskPose>& path);
    /// Fx Fy Fz (N), Tx Ty Tz (N m) at the sensor, sensor frame.
    void setMeasuredWrench(const std::array<double, 6>& wrench);
    void clearMeasuredWrench();
    /// Per-hook contact states as the virtual cell reports them (VirtualCellWorld::hookStates()).
    void setHookStates(const std::vector<snapid::cell::HookContactState>& states);
    void clearHookStates();

    // ---- selection ----
    /// The trial selected in the browser, plot or scatter: while no live trial runs, the male part
    /// stands at the start pose of the trial's `offset` (the ghost stays at the nominal start pose)
    /// and a caption names the trial. An empty id clears it; an absent offset shows the id only.
    void showSelectedTrial(const QString& trialId, const std::optional<snapid::cell::PoseOffset>& offset);
    QString selectedTrialId() const { return _selectedId; }
    /// A live trial takes precedence over the selection: its poses (setPartPose) are shown meanwhile.
    void setLiveTrialRunning(bool running);
    bool liveTrialRunning() const { return _liveRunning; }
    /// The caption over the view ("Trial t012: dx = ... ", or empty).
    QString caption() const;

    // ---- view ----
    bool overlay(Overlay which) const;
    void setOverlay(Overlay which, bool on);
    /// Force arrow length per newton (mm/N), saved in the settings.
    void setForceScale(double mm_per_N);
    double forceScale() const { return _scene.forceScale(); }
    OrbitCamera camera() const;
    void setCamera(const OrbitCamera& camera);
    /// Where a base-frame point (m) lands in the view's pixels (for tests and tooltips).
    QPointF projectToView(const Eigen::Vector3d& point_m) const;
    /// The close-up follows the parts as they move until the user pans or picks another view.
    bool followingParts() const { return _followParts; }

    const PartViewerScene& scene() const { return _scene; }
    /// The 3-D view (null without OpenGL).
    PartViewerGlView* glView() const { return _glView; }
    /// The rendered frame (the GL framebuffer, or the message widget without GL).
    QImage renderImage();
    /// Writes renderImage() to `path` (PNG, JPG: by suffix). False when it cannot.
    bool exportImage(const QString& path);
    /// Toggles, view presets and fit, with their shortcuts (for the window's View menu).
    QList<QAction*> viewActions() const { return _actions; }

    QSize sizeHint() const override { return {800, 600}; }

public slots:
    void fitAll();
    void viewFront();
    void viewSide();
    void viewTop();
    void viewIso();
    /// Frames the two parts closely (millimetre offsets become visible) and follows them.
    void viewPartsCloseUp();

signals:
    void robotLoadFinished(bool ok);
    /// A problem worth a line in the message log (missing mesh file, bad URDF, no OpenGL).
    void loadMessage(const QString& message);

protected:
    void changeEvent(QEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

private:
    struct LoadResult {
        std::shared_ptr<const UrdfRobotModel> robot;
        QStringList messages;
    };
    void buildActions();
    void retranslateUi();
    void applyPreset(ViewPreset preset);
    void sceneChanged();
    void readSettings();
    void saveOverlays() const;
    void onRobotLoaded();
    void applyPartPose();
    void updateCaption();

    PartViewerScene _scene;
    QStackedLayout* _stack = nullptr;
    PartViewerGlView* _glView = nullptr;
    QLabel* _message = nullptr;
    QLabel* _caption = nullptr; // floats over the view's top-left corner
    snapid::cell::TaskPose _livePose; // the last pose from the cell (setPartPose)
    QString _selectedId;
    std::optional<snapid::cell::PoseOffset> _selectedOffset;
    std::optional<snapid::cell::PoseOffset> _targetOffset;
    bool _liveRunning = false;
    QString _glReason;
    OrbitCamera _fallbackCamera; // the camera's state when there is no GL view
    bool _followParts = false;
    bool _cameraPlaced = false;
    QString _robotPath;
    QStringList _warnings;
    QFutureWatcher<LoadResult>* _loader = nullptr;
    QList<QAction*> _actions;
    QHash<int, QAction*> _overlayActions;
    QHash<QString, QAction*> _viewActions;
};

} // namespace snapid::widgets::partviewer
