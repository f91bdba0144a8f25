// SPDX-License-Identifier: Apache-2.0
// A replica's motion replayed at the wall clock's pace (~30 Hz): the frames one after another as
// their times come, then finished().
#pragma once

#include "workflows/run/ReplicaSimulation.h"

#include <QObject>
#include <QTimer>

#include <vector>

namespace snapid::studio::run {

class PlanReplay : public QObject {
    Q_OBJECT
public:
    explicit PlanReplay(QObject* parent = nullptr);

    /// Starts replaying `frames` (none: nothing happens); a replay under way is replaced.
    void start(std::vector<ReplayFrame> frames);

signals:
    void frame(const snapid::studio::run::ReplayFrame& frame);
    void finished();

private:
    void onTick();

    std::vector<ReplayFrame> _frames;
    std::size_t _index = 0;
    qint64 _start_ms = 0;
    QTimer _timer;
};

} // namespace snapid::studio::run
