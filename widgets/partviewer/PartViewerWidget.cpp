// SPDX-License-Identifier: Apache-2.0
#include "partviewer/PartViewerWidget.h"

#include "common/ViewExport.h"

#include "partviewer/PartViewerGlView.h"

#include <QCoreApplication>
#include <QDir>
#include <QEvent>
#include <QFileInfo>
#include <QGuiApplication>
#include <QImage>
#include <QLabel>
#include <QResizeEvent>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QSettings>
#include <QStackedLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <cmath>

namespace snapid::widgets::partviewer {

namespace {

constexpr const char* kSettingsGroup = "views/partviewer";
constexpr int kDefaultSamples = 4;

const char* overlayKey(PartViewerWidget::Overlay o) {
    switch (o) {
    case PartViewerWidget::Overlay::Ghost: return "overlays/ghost";
    case PartViewerWidget::Overlay::Path: return "overlays/path";
    case PartViewerWidget::Overlay::Force: return "overlays/force";
    case PartViewerWidget::Overlay::Hooks: return "overlays/hooks";
    case PartViewerWidget::Overlay::Axes: return "overlays/axes";
    case PartViewerWidget::Overlay::Grid: return "overlays/grid";
    }
    return "overlays/unknown";
}

bool& toggle(OverlayToggles& t, PartViewerWidget::Overlay o) {
    switch (o) {
    case PartViewerWidget::Overlay::Ghost: return t.ghost;
    case PartViewerWidget::Overlay::Path: return t.path;
    case PartViewerWidget::Overlay::Force: return t.force;
    case PartViewerWidget::Overlay::Hooks: return t.hooks;
    case PartViewerWidget::Overlay::Axes: return t.axes;
    case PartViewerWidget::Overlay::Grid: return t.grid;
    }
    return t.grid;
}

// A force change below this (every component, N) would move the arrow by hundredths of a
// millimetre and the label not at all: not worth a frame (each one costs the whole window's
// composition on a software renderer).
constexpr double kForceResolution_N = 0.02;

bool samePose(const snapid::cell::TaskPose& a, const snapid::cell::TaskPose& b) {
    return a.position_mm == b.position_mm && a.rotation == b.rotation;
}

bool sameHooks(const std::vector<snapid::cell::HookContactState>& a, const std::vector<snapid::cell::HookContactState>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].phase != b[i].phase || a[i].deflection_mm != b[i].deflection_mm) return false;
    return true;
}

constexpr PartViewerWidget::Overlay kOverlays[] = {PartViewerWidget::Overlay::Ghost, PartViewerWidget::Overlay::Path,
                                                   PartViewerWidget::Overlay::Force, PartViewerWidget::Overlay::Hooks,
                                                   PartViewerWidget::Overlay::Axes,  PartViewerWidget::Overlay::Grid};

} // namespace

PartViewerWidget::PartViewerWidget(QWidget* parent) : QWidget(parent), _livePose(_scene.partPose()) {
    readSettings();
    _stack = new QStackedLayout(this);
    _stack->setContentsMargins(0, 0, 0, 0);
    _message = new QLabel(this);
    _message->setAlignment(Qt::AlignCenter);
    _message->setWordWrap(true);
    _message->setMargin(24);
    _message->setObjectName("partViewerNoGlMessage");

    QSettings settings;
    settings.beginGroup(kSettingsGroup);
    const bool disabled = settings.value("disableOpenGl", false).toBool() || qEnvironmentVariableIsSet("SNAPID_NO_OPENGL");
    QString why, renderer;
    if (disabled)
        _glReason = tr("OpenGL is switched off (setting views/partviewer/disableOpenGl or SNAPID_NO_OPENGL).");
    else if (!openGlAvailable(&why, &renderer))
        _glReason = why;
    // MSAA costs a software renderer most of its frame rate: "auto" (-1) leaves it off there.
    int samples = settings.value("msaaSamples", -1).toInt();
    if (samples < 0) samples = isSoftwareRenderer(renderer) ? 0 : kDefaultSamples;
    if (_glReason.isEmpty()) {
        _glView = new PartViewerGlView(&_scene, PartViewerGlView::requestedFormat(samples), this);
        _stack->addWidget(_glView);
        connect(_glView, &PartViewerGlView::glFailed, this, [this](const QString& reason) {
            _glReason = reason;
            retranslateUi();
            _stack->setCurrentWidget(_message);
            emit loadMessage(reason);
        });
        connect(_glView, &PartViewerGlView::cameraMovedByUser, this, [this](bool panned) {
            _cameraPlaced = true;
            if (panned) _followParts = false;
        });
    }
    _stack->addWidget(_message);
    _stack->setCurrentWidget(_glView ? static_cast<QWidget*>(_glView) : _message);
    _caption = new QLabel(this);
    _caption->setObjectName("partViewerCaption");
    _caption->setStyleSheet("QLabel { background: rgba(255, 255, 255, 200); padding: 3px 6px; border-radius: 3px; }");
    _caption->setAttribute(Qt::WA_TransparentForMouseEvents);
    _caption->hide();

    buildActions();
    retranslateUi();
    applyPreset(ViewPreset::Iso);
    if (!_glReason.isEmpty()) {
        // Queued: a window connecting loadMessage right after construction still hears it.
        QMetaObject::invokeMethod(this, [this] { emit loadMessage(_glReason); }, Qt::QueuedConnection);
    }
    loadRobot(defaultUrdfPath());
}

PartViewerWidget::~PartViewerWidget() = default;

bool PartViewerWidget::hasGl() const { return _glView && _glReason.isEmpty(); }

bool PartViewerWidget::isSoftwareRenderer(const QString& renderer) {
    for (const char* name : {"llvmpipe", "softpipe", "swrast", "Software Rasterizer", "GDI Generic"})
        if (renderer.contains(QLatin1String(name), Qt::CaseInsensitive)) return true;
    return false;
}

bool PartViewerWidget::openGlAvailable(QString* why, QString* renderer) {
    auto fail = [why](const QString& reason) {
        if (why) *why = reason;
        return false;
    };
    const QString platform = QGuiApplication::platformName();
    QOpenGLContext context;
    context.setFormat(PartViewerGlView::requestedFormat(0));
    if (!context.create())
        return fail(tr("No OpenGL context can be had on this display (platform \"%1\"): a remote desktop, a "
                       "virtual display without OpenGL or the offscreen platform.")
                        .arg(platform));
    QOffscreenSurface surface;
    surface.setFormat(context.format());
    surface.create();
    if (!surface.isValid() || !context.makeCurrent(&surface))
        return fail(tr("An OpenGL context exists but cannot be used on this display (platform \"%1\").").arg(platform));
    const QSurfaceFormat f = context.format();
    if (renderer)
        if (const auto* name = context.functions()->glGetString(GL_RENDERER))
            *renderer = QString::fromLatin1(reinterpret_cast<const char*>(name));
    context.doneCurrent();
    if (context.isOpenGLES() || f.version() < qMakePair(3, 3))
        return fail(tr("This display offers OpenGL %1.%2; the 3-D view needs OpenGL 3.3 (core profile).")
                        .arg(f.majorVersion())
                        .arg(f.minorVersion()));
    return true;
}

// The installed copy (<prefix>/share/snapid/resources beside <prefix>/bin) comes first; the source
// tree only for a program run from the build tree, so an installed one never reads it.
QString PartViewerWidget::defaultUrdfPath() {
    const QString relative = QStringLiteral("robots/ur3/ur3.urdf");
    QStringList roots;
    if (qEnvironmentVariableIsSet("SNAPID_RESOURCES_DIR")) roots << qEnvironmentVariable("SNAPID_RESOURCES_DIR");
    const QString appDir = QCoreApplication::applicationDirPath();
    const QString installed = appDir + "/../share/snapid/resources";
    roots << installed << appDir + "/resources";
    // Canonical: a build tree reached through a symlink is still that build tree.
    const QString buildTree = QFileInfo(QStringLiteral(SNAPID_PARTVIEWER_BUILD_TREE)).canonicalFilePath();
    const QString programDir = QFileInfo(appDir).canonicalFilePath();
    const bool inBuildTree = !buildTree.isEmpty() && (programDir == buildTree || programDir.startsWith(buildTree + "/"));
    if (inBuildTree) roots << QStringLiteral(SNAPID_PARTVIEWER_SOURCE_RESOURCES);
    for (const auto& root : roots)
        if (QFileInfo::exists(root + "/" + relative)) return QDir::cleanPath(root + "/" + relative);
    // Not found: name the place this program expected it (its load error then says so).
    return QDir::cleanPath((inBuildTree ? QStringLiteral(SNAPID_PARTVIEWER_SOURCE_RESOURCES) : installed) + "/" + relative);
}

void PartViewerWidget::loadRobot(const QString& urdfPath) {
    _robotPath = urdfPath;
    auto* watcher = new QFutureWatcher<LoadResult>(this);
    connect(watcher, &QFutureWatcherBase::finished, this, [this, watcher, urdfPath] {
        const LoadResult result = watcher->result();
        watcher->deleteLater();
        if (urdfPath != _robotPath) return; // a later load superseded this one
        if (result.robot) _scene.setRobot(result.robot);
        _warnings = result.messages;
        for (const auto& m : result.messages) emit loadMessage(m);
        if (!_cameraPlaced) {
            if (_followParts)
                viewPartsCloseUp();
            else
                camera().fit(_scene.bounds(), width() > 0 && height() > 0 ? double(width()) / height() : 1.0);
            setCamera(camera()); // keep the choice, only re-framed
        }
        sceneChanged();
        emit robotLoadFinished(result.robot != nullptr);
    });
    watcher->setFuture(QtConcurrent::run([urdfPath] {
        LoadResult r;
        try {
            auto model = std::make_shared<UrdfRobotModel>(UrdfRobotModel::load(urdfPath.toStdString()));
            for (const auto& w : model->warnings()) r.messages << QString::fromStdString(w);
            r.robot = std::move(model);
        } catch (const std::exception& e) {
            r.messages << QString::fromStdString(e.what());
        }
        return r;
    }));
}

void PartViewerWidget::setCell(const snapid::cell::PartDescription& part, const snapid::cell::VirtualCellSettings& settings) {
    _scene.setPlacement(CellPlacement(part, settings));
    if (_targetOffset) _scene.setTargetPose(_scene.placement().startPose(*_targetOffset)); // placement-dependent
    if (_selectedOffset) applyPartPose(); // the selected trial's pose depends on the placement
    else sceneChanged();
}

// The live setters arrive ~30 times a second, also from a cell at rest: unchanged state, no frame.
void PartViewerWidget::setJointAngles(const std::array<double, 6>& q) {
    if (_scene.jointAnglesFromCell() && _scene.jointAngles() == q) return;
    _scene.setJointAngles(q);
    sceneChanged();
}

void PartViewerWidget::setPartOffset(const snapid::cell::PoseOffset& offset) {
    setPartPose(_scene.placement().startPose(offset));
}

void PartViewerWidget::setTargetOffset(const std::optional<snapid::cell::PoseOffset>& offset) {
    _targetOffset = offset;
    _scene.setTargetPose(offset ? std::optional(_scene.placement().startPose(*offset)) : std::nullopt);
    sceneChanged();
}

void PartViewerWidget::setPartPose(const snapid::cell::TaskPose& pose) {
    if (samePose(pose, _livePose) && samePose(_scene.partPose(), pose)) return;
    _livePose = pose;
    applyPartPose();
}

void PartViewerWidget::showSelectedTrial(const QString& trialId,
                                         const std::optional<snapid::cell::PoseOffset>& offset) {
    _selectedId = trialId;
    _selectedOffset = trialId.isEmpty() ? std::nullopt : offset;
    applyPartPose();
    updateCaption();
}

void PartViewerWidget::setLiveTrialRunning(bool running) {
    if (running == _liveRunning) return;
    _liveRunning = running;
    applyPartPose();
    updateCaption();
}

void PartViewerWidget::applyPartPose() {
    const bool showSelection = !_liveRunning && _selectedOffset.has_value();
    _scene.setPartPose(showSelection ? _scene.placement().startPose(*_selectedOffset) : _livePose);
    sceneChanged();
}

QString PartViewerWidget::caption() const { return _caption->isHidden() ? QString() : _caption->text(); }

void PartViewerWidget::updateCaption() {
    QString text;
    if (_liveRunning && !_selectedId.isEmpty())
        text = tr("Live trial (selected: %1)").arg(_selectedId);
    else if (!_selectedId.isEmpty() && _selectedOffset)
        text = tr("Trial %1: dx = %2 mm, d\u03b8z = %3\u00b0")
                   .arg(_selectedId)
                   .arg(_selectedOffset->dx_mm, 0, 'f', 2)
                   .arg(_selectedOffset->dtheta_z_deg, 0, 'f', 2);
    else if (!_selectedId.isEmpty())
        text = tr("Trial %1: offset unknown").arg(_selectedId);
    _caption->setText(text);
    _caption->setHidden(text.isEmpty());
    _caption->adjustSize();
    _caption->raise();
}

void PartViewerWidget::resizeEvent(QResizeEvent* event) {
    QWidget::resizeEvent(event);
    _caption->move(8, 8);
    _caption->raise();
}

void PartViewerWidget::setRecoveryPath(const std::vector<snapid::cell::TaskPose>& path) {
    _scene.setRecoveryPath(path);
    sceneChanged();
}

void PartViewerWidget::setMeasuredWrench(const std::array<double, 6>& wrench) {
    if (const auto& shown = _scene.measuredWrench()) {
        bool visible = false;
        for (int i = 0; i < 3; ++i) visible = visible || std::abs(wrench[i] - (*shown)[i]) >= kForceResolution_N;
        if (!visible) return;
    }
    _scene.setMeasuredWrench(wrench);
    sceneChanged();
}

void PartViewerWidget::clearMeasuredWrench() {
    _scene.setMeasuredWrench(std::nullopt);
    sceneChanged();
}

void PartViewerWidget::setHookStates(const std::vector<snapid::cell::HookContactState>& states) {
    if (sameHooks(states, _scene.hookStates())) return;
    _scene.setHookStates(states);
    sceneChanged();
}

void PartViewerWidget::clearHookStates() {
    _scene.setHookStates({});
    sceneChanged();
}

bool PartViewerWidget::overlay(Overlay which) const {
    OverlayToggles t = _scene.toggles();
    return toggle(t, which);
}

void PartViewerWidget::setOverlay(Overlay which, bool on) {
    OverlayToggles t = _scene.toggles();
    if (toggle(t, which) == on) return;
    toggle(t, which) = on;
    _scene.setToggles(t);
    if (auto* action = _overlayActions.value(int(which))) action->setChecked(on);
    saveOverlays();
    sceneChanged();
}

void PartViewerWidget::setForceScale(double mm_per_N) {
    _scene.setForceScale(mm_per_N);
    QSettings settings;
    settings.setValue(QString(kSettingsGroup) + "/forceScale_mm_per_N", mm_per_N);
    sceneChanged();
}

OrbitCamera PartViewerWidget::camera() const { return _glView ? _glView->camera() : _fallbackCamera; }

void PartViewerWidget::setCamera(const OrbitCamera& camera) {
    if (_glView)
        _glView->camera() = camera;
    else
        _fallbackCamera = camera;
    if (_glView) _glView->scheduleFrame();
}

QPointF PartViewerWidget::projectToView(const Eigen::Vector3d& point_m) const {
    return _glView ? _glView->project(point_m) : QPointF();
}

QImage PartViewerWidget::renderImage() {
    if (hasGl()) {
        QImage image = _glView->renderNow();
        if (!image.isNull()) return image;
    }
    return grab().toImage();
}

bool PartViewerWidget::exportImage(const QString& path) {
    const QImage image = renderImage();
    return !image.isNull() && exportImageFile(path, image);
}

void PartViewerWidget::sceneChanged() {
    if (_followParts) {
        OrbitCamera c = camera();
        c.target = _scene.partsBounds().centre();
        setCamera(c);
    }
    if (_glView) _glView->scheduleFrame(); // one repaint per event-loop pass, however many setters ran
}

void PartViewerWidget::applyPreset(ViewPreset preset) {
    OrbitCamera c = camera();
    c.setPreset(preset);
    c.fit(_scene.bounds(), width() > 0 && height() > 0 ? double(width()) / height() : 4.0 / 3.0);
    _followParts = false;
    setCamera(c);
}

void PartViewerWidget::fitAll() {
    OrbitCamera c = camera();
    c.fit(_scene.bounds(), width() > 0 && height() > 0 ? double(width()) / height() : 4.0 / 3.0);
    _followParts = false;
    _cameraPlaced = true;
    setCamera(c);
}

void PartViewerWidget::viewFront() { applyPreset(ViewPreset::Front), _cameraPlaced = true; }
void PartViewerWidget::viewSide() { applyPreset(ViewPreset::Side), _cameraPlaced = true; }
void PartViewerWidget::viewTop() { applyPreset(ViewPreset::Top), _cameraPlaced = true; }
void PartViewerWidget::viewIso() { applyPreset(ViewPreset::Iso), _cameraPlaced = true; }

void PartViewerWidget::viewPartsCloseUp() {
    OrbitCamera c = camera();
    // From the +x side, slanted: the gripper's fingers (on the part's y sides) leave the hooks on
    // the x faces and the gap to the rim in sight.
    c.azimuth_deg = -25.0;
    c.elevation_deg = 22.0;
    const Bounds parts = _scene.partsBounds();
    c.fit(parts.centre(), parts.radius(), width() > 0 && height() > 0 ? double(width()) / height() : 4.0 / 3.0);
    _followParts = true;
    setCamera(c);
}

void PartViewerWidget::readSettings() {
    QSettings settings;
    settings.beginGroup(kSettingsGroup);
    OverlayToggles t;
    for (const auto o : kOverlays) toggle(t, o) = settings.value(overlayKey(o), toggle(t, o)).toBool();
    _scene.setToggles(t);
    _scene.setForceScale(settings.value("forceScale_mm_per_N", _scene.forceScale()).toDouble());
}

void PartViewerWidget::saveOverlays() const {
    QSettings settings;
    settings.beginGroup(kSettingsGroup);
    for (const auto o : kOverlays) settings.setValue(overlayKey(o), overlay(o));
}

void PartViewerWidget::buildActions() {
    const std::pair<Overlay, QKeySequence> overlays[] = {
        {Overlay::Ghost, QKeySequence(Qt::Key_G)}, {Overlay::Path, QKeySequence(Qt::Key_P)},
        {Overlay::Force, QKeySequence(Qt::Key_W)}, {Overlay::Hooks, QKeySequence(Qt::Key_H)},
        {Overlay::Axes, QKeySequence(Qt::Key_A)},  {Overlay::Grid, QKeySequence(Qt::Key_R)}};
    for (const auto& [which, key] : overlays) {
        auto* a = new QAction(this);
        a->setCheckable(true);
        a->setChecked(overlay(which));
        a->setShortcut(key);
        a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
        connect(a, &QAction::toggled, this, [this, which = which](bool on) { setOverlay(which, on); });
        _overlayActions.insert(int(which), a);
        _actions << a;
    }
    auto* separator = new QAction(this);
    separator->setSeparator(true);
    _actions << separator;
    const std::tuple<QString, QKeySequence, void (PartViewerWidget::*)()> views[] = {
        {"fit", QKeySequence(Qt::Key_F), &PartViewerWidget::fitAll},
        {"front", QKeySequence(Qt::Key_1), &PartViewerWidget::viewFront},
        {"side", QKeySequence(Qt::Key_2), &PartViewerWidget::viewSide},
        {"top", QKeySequence(Qt::Key_3), &PartViewerWidget::viewTop},
        {"iso", QKeySequence(Qt::Key_4), &PartViewerWidget::viewIso},
        {"closeUp", QKeySequence(Qt::Key_C), &PartViewerWidget::viewPartsCloseUp}};
    for (const auto& [name, key, slot] : views) {
        auto* a = new QAction(this);
        a->setShortcut(key);
        a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
        a->setObjectName("partViewer_" + name);
        connect(a, &QAction::triggered, this, slot);
        _viewActions.insert(name, a);
        _actions << a;
    }
    addActions(_actions);
    setContextMenuPolicy(Qt::ActionsContextMenu);
}

void PartViewerWidget::retranslateUi() {
    const std::pair<Overlay, QString> overlays[] = {
        {Overlay::Ghost, tr("Ghost of the nominal start pose")}, {Overlay::Path, tr("Recovery path")},
        {Overlay::Force, tr("Measured force")},                   {Overlay::Hooks, tr("Hook contact states")},
        {Overlay::Axes, tr("Axes")},                              {Overlay::Grid, tr("Floor grid")}};
    for (const auto& [which, text] : overlays)
        if (auto* a = _overlayActions.value(int(which))) a->setText(text);
    const std::pair<QString, QString> views[] = {{"fit", tr("Fit all")},       {"front", tr("Front view")},
                                                 {"side", tr("Side view")},    {"top", tr("Top view")},
                                                 {"iso", tr("Isometric view")}, {"closeUp", tr("Parts close-up")}};
    for (const auto& [name, text] : views)
        if (auto* a = _viewActions.value(name)) a->setText(text);
    _message->setText(tr("<b>3-D view unavailable</b><br><br>%1<br><br>The rest of SnapID Studio works as usual; "
                         "run the Studio on a display with OpenGL 3.3 to see the robot and the parts.")
                          .arg(_glReason.toHtmlEscaped()));
}

void PartViewerWidget::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslateUi();
    QWidget::changeEvent(event);
}

} // namespace snapid::widgets::partviewer
