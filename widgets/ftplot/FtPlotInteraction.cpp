// SPDX-License-Identifier: Apache-2.0
// The F/T plot's mouse, keys, actions and context menu.
#include "ftplot/FtPlotWidget.h"

#include "common/ChannelText.h"
#include "common/PhaseText.h"

#include "method/Channel.h"

#include <QAction>
#include <QContextMenuEvent>
#include <QMenu>
#include <QMouseEvent>
#include <QRubberBand>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace snapid::widgets {

// --- interaction ---------------------------------------------------------------------------

void FtPlotWidget::wheelEvent(QWheelEvent* event) {
    const int panel = panelAt(event->position());
    if (panel < 0) return;
    const PlotMapping m = panelMapping(panel);
    const double steps = event->angleDelta().y() / 120.0;
    const double factor = std::pow(0.85, steps);
    if (event->modifiers() & Qt::ControlModifier) {
        const double anchor = m.toDataY(event->position().y());
        setValueRange(panel, anchor - (anchor - m.yMin()) * factor, anchor + (m.yMax() - anchor) * factor);
    } else {
        zoomTime(factor, m.toDataX(event->position().x()));
    }
    event->accept();
}

void FtPlotWidget::mousePressEvent(QMouseEvent* event) {
    _pressPos = event->position().toPoint();
    _pressPanel = panelAt(event->position());
    const bool pan = event->button() == Qt::MiddleButton ||
                     (event->button() == Qt::LeftButton && (event->modifiers() & Qt::ShiftModifier));
    if (pan && _pressPanel >= 0) {
        _panning = true;
        _panStartRange = visibleTimeRange();
        setCursor(Qt::ClosedHandCursor);
    } else if (event->button() == Qt::LeftButton && _pressPanel >= 0) {
        if (!_rubberBand) _rubberBand = new QRubberBand(QRubberBand::Rectangle, this);
        _rubberBand->setGeometry(QRect(_pressPos, QSize()));
        _rubberBand->show();
    }
    event->accept();
}

void FtPlotWidget::mouseMoveEvent(QMouseEvent* event) {
    if (_panning) {
        const PlotMapping m = panelMapping(std::max(0, _pressPanel));
        const double dt = -(event->position().x() - _pressPos.x()) * (_panStartRange.second - _panStartRange.first) /
                          std::max(1.0, m.pixels().width());
        setTimeRange(_panStartRange.first + dt, _panStartRange.second + dt);
    } else if (_rubberBand && _rubberBand->isVisible()) {
        _rubberBand->setGeometry(QRect(_pressPos, event->position().toPoint()).normalized());
    }
}

void FtPlotWidget::mouseReleaseEvent(QMouseEvent* event) {
    if (_panning) {
        _panning = false;
        unsetCursor();
    } else if (_rubberBand && _rubberBand->isVisible()) {
        _rubberBand->hide();
        const QRect r = QRect(_pressPos, event->position().toPoint()).normalized();
        if (r.width() > 4 && _pressPanel >= 0) {
            const PlotMapping m = panelMapping(_pressPanel);
            if (r.height() > 4) setValueRange(_pressPanel, m.toDataY(r.bottom()), m.toDataY(r.top()));
            setTimeRange(m.toDataX(r.left()), m.toDataX(r.right()));
        }
    }
    event->accept();
}

void FtPlotWidget::mouseDoubleClickEvent(QMouseEvent* event) {
    autoscale();
    event->accept();
}

void FtPlotWidget::keyPressEvent(QKeyEvent* event) {
    const int key = event->key();
    if (key == Qt::Key_Space) {
        setPaused(!_paused);
    } else if (key == Qt::Key_A) {
        autoscale();
    } else if (key >= Qt::Key_1 && key <= Qt::Key_6) {
        const int c = key - Qt::Key_1;
        setChannelVisible(c, !isChannelVisible(c));
    } else if (key == Qt::Key_O) {
        setMode(_mode == Mode::Live ? Mode::Overlay : Mode::Live);
    } else if (key == Qt::Key_S) {
        setPanelLayout(_layout == PanelLayout::SixStrips ? PanelLayout::ForcesAndTorques : PanelLayout::SixStrips);
    } else {
        QWidget::keyPressEvent(event);
        return;
    }
    event->accept();
}

void FtPlotWidget::createActions() {
    _pauseAction = new QAction(this);
    _pauseAction->setCheckable(true);
    connect(_pauseAction, &QAction::toggled, this, &FtPlotWidget::setPaused);
    _autoscaleAction = new QAction(this);
    connect(_autoscaleAction, &QAction::triggered, this, &FtPlotWidget::autoscale);
    _overlayAction = new QAction(this);
    _overlayAction->setCheckable(true);
    connect(_overlayAction, &QAction::toggled, this, [this](bool on) { setMode(on ? Mode::Overlay : Mode::Live); });
    _stripsAction = new QAction(this);
    _stripsAction->setCheckable(true);
    _stripsAction->setChecked(_layout == PanelLayout::SixStrips);
    connect(_stripsAction, &QAction::toggled, this,
            [this](bool on) { setPanelLayout(on ? PanelLayout::SixStrips : PanelLayout::ForcesAndTorques); });
    for (int c = 0; c < kChannelCount; ++c) {
        QAction* a = new QAction(this);
        a->setCheckable(true);
        a->setChecked(_visible[static_cast<size_t>(c)]);
        connect(a, &QAction::toggled, this, [this, c](bool on) { setChannelVisible(c, on); });
        _channelActions[static_cast<size_t>(c)] = a;
    }
    _exportPngAction = new QAction(this);
    connect(_exportPngAction, &QAction::triggered, this, [this] { exportWithDialog(QStringLiteral("png")); });
    _exportSvgAction = new QAction(this);
    connect(_exportSvgAction, &QAction::triggered, this, [this] { exportWithDialog(QStringLiteral("svg")); });
    _exportCsvAction = new QAction(this);
    connect(_exportCsvAction, &QAction::triggered, this, [this] { exportWithDialog(QStringLiteral("csv")); });
}

void FtPlotWidget::retranslateUi() {
    setToolTip(tr("Wheel: zoom time · Ctrl+wheel: zoom values · drag: zoom to a rectangle · "
                  "Shift+drag: pan · double-click: autoscale · right-click: options"));
    _pauseAction->setText(tr("&Pause\tSpace"));
    _autoscaleAction->setText(tr("&Autoscale\tA"));
    _overlayAction->setText(tr("&Overlay selected trials\tO"));
    _stripsAction->setText(tr("Six &strips\tS"));
    for (int c = 0; c < kChannelCount; ++c)
        _channelActions[static_cast<size_t>(c)]->setText(
            tr("%1 [%2]\t%3").arg(channelLabelText(c), channelUnitText(c)).arg(c + 1));
    _exportPngAction->setText(tr("Export &PNG…"));
    _exportSvgAction->setText(tr("Export S&VG…"));
    _exportCsvAction->setText(tr("Export &CSV…"));
    update();
}

void FtPlotWidget::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslateUi();
    QWidget::changeEvent(event);
}

void FtPlotWidget::contextMenuEvent(QContextMenuEvent* event) {
    QMenu menu(this);
    menu.addAction(_pauseAction);
    menu.addAction(_autoscaleAction);
    menu.addSeparator();
    menu.addAction(_overlayAction);
    QMenu* phases = menu.addMenu(tr("Overlay &phase"));
    for (Phase p : kAllPhases) {
        QAction* a = phases->addAction(phaseLabelText(p), this, [this, p] { setOverlayPhase(p); });
        a->setCheckable(true);
        a->setChecked(p == _overlayPhase);
    }
    menu.addAction(_stripsAction);
    QMenu* channels = menu.addMenu(tr("&Channels"));
    for (QAction* a : _channelActions) channels->addAction(a);
    QMenu* window = menu.addMenu(tr("Time &window"));
    for (double s : {2.0, 5.0, 10.0, 30.0, 60.0}) {
        QAction* a = window->addAction(tr("%1 s").arg(s), this, [this, s] { setTimeWindowSeconds(s); });
        a->setCheckable(true);
        a->setChecked(std::abs(s - _window_s) < 1e-9);
    }
    menu.addSeparator();
    menu.addAction(_exportPngAction);
    menu.addAction(_exportSvgAction);
    menu.addAction(_exportCsvAction);
    menu.exec(event->globalPos());
}

} // namespace snapid::widgets
