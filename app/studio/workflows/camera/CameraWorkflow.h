// SPDX-License-Identifier: Apache-2.0
// The camera workflow: a "Camera" dock (device, stream or video file); while a camera is open,
// its frame is what the window stores as a trial's snapshot (trials/<id>.jpg).
#pragma once

namespace snapid::studio {

class WorkflowContext;
class WorkflowHost;
class WorkflowViews;

/// Adds the Camera dock (objectName "camera", hidden until shown from the View or Cell menu) to
/// `host` and makes the open camera the trial snapshot source of `views`.
void installCameraWorkflow(WorkflowHost& host, WorkflowContext& context, WorkflowViews& views);

} // namespace snapid::studio
