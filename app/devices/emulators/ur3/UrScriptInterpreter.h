// SPDX-License-Identifier: Apache-2.0
// Runs the URScript subset SnapID sends (UrScriptSubset.h) on the emulated robot: one controller
// cycle per call, cooperatively on the emulator's event loop, never blocking.
#pragma once

#include "protocol/ur/UrScriptSubset.h"

#include <QObject>
#include <QString>

#include <Eigen/Geometry>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace snapid::emulators {

class EmulatedWorld;
class UrRegisterBank;

/// Executes one program at a time: def/end, assignments, while/if/elif/else, movel, movej (the end
/// pose is exact; the path is linear in tool space, an emulator simplification), speedl, stopl,
/// sleep and the RTDE register functions. Time-consuming statements (motions, sleep, speedl for
/// its t) block the program for whole controller cycles; everything else runs within the cycle.
/// Poses are those of the controller's TCP in the base frame, which for the emulator is the
/// flange (no TCP configured on the "pendant"); the world's tool offset is applied here.
class UrScriptInterpreter : public QObject {
    Q_OBJECT
public:
    UrScriptInterpreter(EmulatedWorld& world, UrRegisterBank& registers, QObject* parent = nullptr);
    ~UrScriptInterpreter() override;

    /// Parses `text` and starts it in place of a running program (as the controller does for a
    /// `def` program). Returns "" when started, else the syntax error ("line N: ...").
    std::string start(const std::string& text);
    /// Ends the running program and decelerates the arm (stop, protective stop).
    void abort(const QString& reason);
    bool isRunning() const { return _program != nullptr; }
    std::string programName() const;
    /// World time of the first speedl of the running program (the streaming loop started).
    std::optional<double> streamingSince_s() const { return _streamingSince_s; }

    /// Runs one controller cycle at world time `t_s` (after the world's physics for it).
    void cycle(double t_s);

    /// Pose conversions between the controller TCP (flange) in the base frame and the world's TCP
    /// in the task frame.
    Eigen::Isometry3d flangeInBase() const;

signals:
    void programStarted(const QString& name);
    /// `reason` is empty when the program ran to its end.
    void programEnded(const QString& name, const QString& reason);
    void runtimeError(const QString& message);

private:
    struct Value;
    struct Frame;
    enum class Wait { None, Until, MotionDone };
    struct Twist { Eigen::Vector3d v_m_s, w_rad_s; };

    void run(double t_s);
    bool execute(const snapid::protocol::UrScriptStatement& s, double t_s); // true: blocks
    Value evaluate(const snapid::protocol::UrScriptExpression& e, double t_s);
    Value call(const snapid::protocol::UrScriptExpression& e, double t_s, bool asStatement);
    struct Arguments;
    void writeRegister(const Arguments& args);
    void move(const Arguments& args);
    void streamSpeed(const Arguments& args);
    void finish(const QString& reason);
    void requestLinearMove(const Eigen::Isometry3d& flangeTarget, double accel_m_s2, double speed_m_s, double time_s);
    void requestSpeed(const Twist& twist, double accel_m_s2, double t_s, double duration_s);
    void startPendingMotion();
    void stopWorldMotion();

    EmulatedWorld& _world;
    UrRegisterBank& _registers;
    std::unique_ptr<snapid::protocol::UrScriptParsedProgram> _program;
    std::vector<Frame> _stack;
    std::map<std::string, std::shared_ptr<Value>> _variables;
    Wait _wait = Wait::None;
    double _waitUntil_s = 0.0;
    std::optional<double> _streamingSince_s;
    int _line = 0; // of the statement executed last (named by errors raised outside evaluate)
    int _stepsLeft = 0; // of this cycle's budget (statements and expression terms)

    // motion
    struct PendingMove { Eigen::Isometry3d flangeTarget; double accel_m_s2, speed_m_s, time_s; };
    std::optional<PendingMove> _pendingMove;  // waits for the arm to be at rest
    std::optional<Twist> _activeTwist;        // speedl in force
    std::optional<Twist> _pendingTwist;       // speedl waiting for the arm to be at rest
    double _twistAccel_m_s2 = 0.5;
    double _twistDeadline_s = 0.0;
};

} // namespace snapid::emulators
