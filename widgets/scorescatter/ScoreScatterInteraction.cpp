// SPDX-License-Identifier: Apache-2.0
// The score scatter's hover tooltips, click and rubber-band selection, and context menu.
#include "scorescatter/ScoreScatterWidget.h"

#include "common/ChannelText.h"
#include "common/StateText.h"
#include "common/TrialSelection.h"

#include <QContextMenuEvent>
#include <QFontMetricsF>
#include <QHelpEvent>
#include <QMenu>
#include <QMouseEvent>
#include <QRubberBand>
#include <QToolTip>

namespace snapid::widgets {

// --- interaction ---------------------------------------------------------------------------

bool ScoreScatterWidget::event(QEvent* event) {
    if (event->type() == QEvent::ToolTip) {
        auto* help = static_cast<QHelpEvent*>(event);
        const Hit hit = hitTest(help->pos());
        if (hit.point < 0 && help->pos().y() < titleHeight(size())) {
            QToolTip::showText(help->globalPos(), nodeTitle(), this); // the title row: the whole title
            return true;
        }
        if (hit.point < 0) {
            QToolTip::hideText();
            event->ignore();
            return true;
        }
        const ComponentScatter* s = scatter(shownComponents()[hit.panel]);
        const QString id = s->trialIds[hit.point];
        const TrialInfo info = _trialInfo.value(id);
        QString offset = tr("offset unknown");
        if (info.offset)
            offset = tr("offset dx %1 mm, dθz %2°").arg(info.offset->dx_mm, 0, 'f', 2).arg(info.offset->dtheta_z_deg, 0, 'f', 2);
        const QString state = stateLabelText(s->states[static_cast<size_t>(hit.point)]);
        QString text = tr("<b>%1</b><br>%2<br>state %3<br>PC1 %4, PC2 %5")
                           .arg(id.toHtmlEscaped(), offset, state.toHtmlEscaped())
                           .arg(s->pc1(hit.point), 0, 'g', 4).arg(s->pc2(hit.point), 0, 'g', 4);
        if (s->isSupportVector[static_cast<size_t>(hit.point)]) text += tr("<br>support vector");
        if (_excluded.contains(id)) text += tr("<br>excluded");
        QToolTip::showText(help->globalPos(), text, this);
        return true;
    }
    return QWidget::event(event);
}

void ScoreScatterWidget::mousePressEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton) return QWidget::mousePressEvent(event);
    _pressPos = event->position().toPoint();
    _pressPanel = panelAt(event->position());
    _dragging = false;
    event->accept();
}

void ScoreScatterWidget::mouseMoveEvent(QMouseEvent* event) {
    if (!(event->buttons() & Qt::LeftButton) || _pressPanel < 0) return;
    const QPoint pos = event->position().toPoint();
    if (!_dragging && (pos - _pressPos).manhattanLength() > 4) {
        _dragging = true;
        if (!_rubberBand) _rubberBand = new QRubberBand(QRubberBand::Rectangle, this);
        _rubberBand->show();
    }
    if (_dragging) _rubberBand->setGeometry(QRect(_pressPos, pos).normalized());
}

void ScoreScatterWidget::mouseReleaseEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton) return QWidget::mouseReleaseEvent(event);
    if (_dragging) {
        _dragging = false;
        _rubberBand->hide();
        const QRectF band = QRectF(QRect(_pressPos, event->position().toPoint()).normalized());
        const ComponentScatter* s = _pressPanel >= 0 ? scatter(shownComponents()[_pressPanel]) : nullptr;
        if (s) {
            const PlotMapping m = panelMapping(_pressPanel);
            QStringList ids;
            for (int i = 0; i < s->pointCount(); ++i)
                if (band.contains(m.toPixel(s->pc1(i), s->pc2(i))) && !_excluded.contains(s->trialIds[i])) ids << s->trialIds[i];
            if (!ids.isEmpty()) emit excludeRequested(ids);
        }
    } else {
        const Hit hit = hitTest(event->position());
        if (hit.point >= 0) {
            const QString id = scatter(shownComponents()[hit.panel])->trialIds[hit.point];
            if (_selection) _selection->selectOne(id);
            emit trialClicked(id);
        }
    }
    _pressPanel = -1;
    event->accept();
}

void ScoreScatterWidget::mouseDoubleClickEvent(QMouseEvent* event) {
    const int panel = panelAt(event->position());
    if (_smallMultiples && panel >= 0 && hitTest(event->position()).point < 0) {
        const int component = shownComponents()[panel];
        setSmallMultiples(false);
        setComponent(component);
    }
    event->accept();
}

void ScoreScatterWidget::contextMenuEvent(QContextMenuEvent* event) {
    QMenu menu(this);
    QAction* multiples = menu.addAction(tr("All six &components"), this, [this](bool on) { setSmallMultiples(on); });
    multiples->setCheckable(true);
    multiples->setChecked(_smallMultiples);
    QAction* regions = menu.addAction(tr("Decision &regions"), this, [this](bool on) { setShowRegions(on); });
    regions->setCheckable(true);
    regions->setChecked(_showRegions);
    QMenu* components = menu.addMenu(tr("C&omponent"));
    const QVector<int> shown = shownComponents();
    for (int c = 0; c < 6; ++c) {
        QAction* a = components->addAction(channelLabelText(c), this, [this, c] {
            setSmallMultiples(false);
            setComponent(c);
        });
        a->setCheckable(true);
        a->setChecked(!_smallMultiples && shown.value(0) == c);
    }
    menu.addSeparator();
    menu.addAction(tr("Export &PNG…"), this, [this] { exportWithDialog(QStringLiteral("png")); });
    menu.addAction(tr("Export S&VG…"), this, [this] { exportWithDialog(QStringLiteral("svg")); });
    menu.exec(event->globalPos());
}

void ScoreScatterWidget::retranslateUi() {
    setToolTip(QString()); // tooltips are per point (event())
    setWhatsThis(tr("fPCA scores of the selected tree node. Click a point to select its trial, drag a "
                    "rectangle to exclude the trials inside, double-click a small panel to open it, "
                    "right-click for options and export."));
    update();
}

void ScoreScatterWidget::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslateUi();
    QWidget::changeEvent(event);
}

} // namespace snapid::widgets
