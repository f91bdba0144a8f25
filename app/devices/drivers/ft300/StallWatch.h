// SPDX-License-Identifier: Apache-2.0
// Reports a stalled stream on time: protocol::StreamStallDetector driven by a precise timer.
#pragma once

#include "protocol/StreamStallDetector.h"

#include <QObject>

class QTimer;

namespace snapid::ft300 {

/// Lives on the driver's I/O thread. No polling: every frame re-arms one single-shot timer just
/// past the timeout, so a stall is signalled about 1 ms after the bound, once per silence.
class StallWatch : public QObject {
    Q_OBJECT
public:
    explicit StallWatch(double timeout_s, QObject* parent = nullptr);

    /// Arms at `t_s` (stream opened): a stall is reported when no frame follows in time.
    void start(double t_s);
    void stop();
    /// A frame was decoded at `t_s`.
    void frameReceived(double t_s);
    bool isStalled() const { return _reported; }
    double timeout_s() const { return _detector.timeout_s(); }

signals:
    void stalled(double silence_s);

private:
    void _check();
    void _armFor(double remaining_s);

    snapid::protocol::StreamStallDetector _detector;
    QTimer* _timer;
    bool _reported = false;
};

} // namespace snapid::ft300
