// SPDX-License-Identifier: Apache-2.0
// A RobotArm that changes some motions and passes every one on to another arm (the Studio's taught
// start pose, for one). safetyEnvelopeOf() looks through it, so the runners check their recovery
// steps and retries against the envelope of the safe arm underneath.
#pragma once

#include "cell/RobotArm.h"

namespace snapid::cell {

class RobotArmDecorator : public RobotArm {
public:
    /// The arm every motion is passed on to.
    virtual const RobotArm& decorated() const = 0;
};

} // namespace snapid::cell
