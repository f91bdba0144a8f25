// SPDX-License-Identifier: Apache-2.0
// The factories of the Studio's docks: one per view, each in its own file (<View>Dock.cpp).
#pragma once

#include "ViewDock.h"

namespace snapid::studio {

class MessageLog;

ViewDock* createTrialBrowserDock(const ViewContext& context, QWidget* parent);
ViewDock* createPartViewerDock(const ViewContext& context, QWidget* parent);
ViewDock* createFtPlotDock(const ViewContext& context, QWidget* parent);
ViewDock* createScoreScatterDock(const ViewContext& context, QWidget* parent);
ViewDock* createTreeEditorDock(const ViewContext& context, QWidget* parent);
ViewDock* createMessageLogDock(MessageLog& log, QWidget* parent);

} // namespace snapid::studio
