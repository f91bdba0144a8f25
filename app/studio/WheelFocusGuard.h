// SPDX-License-Identifier: Apache-2.0
// Spin boxes take the mouse wheel only when they have the focus: scrolling a settings dock over
// a spin box scrolls the dock and changes no value. Installed once on the application.
#pragma once

#include <QObject>

namespace snapid::studio {

class WheelFocusGuard : public QObject {
public:
    using QObject::QObject;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;
};

} // namespace snapid::studio
