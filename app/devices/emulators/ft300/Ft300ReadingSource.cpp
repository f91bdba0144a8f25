// SPDX-License-Identifier: Apache-2.0
#include "emulators/ft300/Ft300ReadingSource.h"

#include <memory>

namespace snapid::emulators {

Ft300ReadingSource restingFt300Source(std::uint64_t seed,
                                      const snapid::cell::Ft300Settings& settings) {
    auto model = std::make_shared<snapid::cell::Ft300Model>(settings);
    model->newTrial(seed, 0.0);
    return [model](double t_s) { return model->read({}, t_s); };
}

Ft300ReadingSource constantFt300Source(const std::array<double, 6>& wrench_N_Nm) {
    return [wrench_N_Nm](double t_s) {
        snapid::protocol::SensorSample sample;
        sample.t_s = t_s;
        sample.wrench = wrench_N_Nm;
        return sample;
    };
}

} // namespace snapid::emulators
