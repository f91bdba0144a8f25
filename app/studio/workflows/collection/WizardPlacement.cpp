// SPDX-License-Identifier: Apache-2.0
#include "workflows/collection/WizardPlacement.h"

#include "workflows/WorkflowContext.h"

#include <QScreen>
#include <QWidget>

#include <algorithm>
#include <array>

namespace snapid::studio {

namespace {
constexpr int kGap = 4; // px between the live views and the wizard's frame
}

std::optional<QRect> placementBeside(const QRect& live, const QRect& window, const QRect& screen, QSize minimum,
                                     QSize preferred) {
    if (!live.isValid()) return std::nullopt;
    const std::array<QRect, 4> regions = {
        QRect(QPoint(window.left(), live.bottom() + 1 + kGap), QPoint(window.right(), screen.bottom())),
        QRect(QPoint(screen.left(), window.top()), QPoint(live.left() - 1 - kGap, screen.bottom())),
        QRect(QPoint(live.right() + 1 + kGap, window.top()), QPoint(screen.right(), screen.bottom())),
        QRect(QPoint(window.left(), screen.top()), QPoint(window.right(), live.top() - 1 - kGap)),
    };
    std::optional<QRect> best;
    for (std::size_t i = 0; i < regions.size(); ++i) {
        const QRect region = regions[i].intersected(screen);
        if (region.width() < minimum.width() || region.height() < minimum.height()) continue;
        const QSize size = preferred.boundedTo(region.size()).expandedTo(minimum);
        QRect frame(region.topLeft(), size);
        if (i == 0 || i == 3) { // centred under (or over) the live views, kept in the region
            const int left = live.center().x() - size.width() / 2;
            frame.moveLeft(std::clamp(left, region.left(), region.right() + 1 - size.width()));
        }
        if (i == 3) frame.moveBottom(region.bottom());
        const auto area = [](const QRect& r) { return qint64(r.width()) * r.height(); };
        if (!best || area(frame) > area(*best)) best = frame;
    }
    return best;
}

int placeBesideLiveViews(QWidget& wizard, WorkflowViews& views, const QWidget& mainWindow) {
    const QScreen* screen = mainWindow.screen();
    if (!screen) return 0;
    wizard.ensurePolished(); // its style's sizes, before it is shown
    // Shown, the wizard's own frame is measured; before, the main window's decorations stand for its.
    const QWidget& framed = wizard.isVisible() ? wizard : mainWindow;
    const QRect outer = framed.frameGeometry(), inner = framed.geometry();
    const QMargins decorations(inner.left() - outer.left(), inner.top() - outer.top(), outer.right() - inner.right(),
                               outer.bottom() - inner.bottom());
    const QRect frame = mainWindow.frameGeometry();
    const QSize extra(decorations.left() + decorations.right(), decorations.top() + decorations.bottom());
    const QSize minimum = wizard.minimumSizeHint().expandedTo(wizard.minimumSize()) + extra;
    const QSize preferred = wizard.size().expandedTo(wizard.sizeHint()) + extra;
    const QRect available = screen->availableGeometry();
    const QRect live = views.liveViewsGeometry();
    std::optional<QRect> placed = placementBeside(live, frame, available, minimum, preferred);
    int given = 0;
    if (!placed && live.isValid()) {
        // Shorter live views, still in sight, with the wizard under them.
        const int missing = minimum.height() - (available.bottom() - live.bottom() - kGap);
        if (missing > 0 && missing <= live.height() / 2 && views.changeLiveViewsHeight(-missing)) {
            const QRect shorter = views.liveViewsGeometry(); // their minimum heights may hold them
            given = live.height() - shorter.height();
            placed = placementBeside(shorter, frame, available, minimum, preferred);
            if (!placed && given > 0) views.changeLiveViewsHeight(given); // of no use: given back now
            if (!placed) given = 0;
        }
    }
    if (placed) wizard.setGeometry(placed->marginsRemoved(decorations));
    return given;
}

} // namespace snapid::studio
