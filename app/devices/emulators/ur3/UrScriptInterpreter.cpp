// SPDX-License-Identifier: Apache-2.0
#include "emulators/ur3/UrScriptInterpreter.h"

#include "emulators/FaultClock.h"

#include <QDebug>

#include "cell/Ur3Kinematics.h"
#include "emulators/ur3/EmulatedWorld.h"
#include "emulators/ur3/UrRegisterBank.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace snapid::emulators {

using snapid::cell::MotionError;
using snapid::cell::MoveOptions;
using snapid::cell::TaskPose;
using snapid::protocol::UrScriptExpression;
using snapid::protocol::UrScriptStatement;
using snapid::cell::VirtualCellSettings;
using snapid::cell::VirtualCellWorld;
using Kind = UrScriptExpression::Kind;

namespace {

/// A runtime error of the program; the message names the line.
struct ScriptRuntimeError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// A number as a message shows it: shortest round-trip form, locale-independent (1e+300, not 300 digits).
std::string shortNumber(double v) {
    char buffer[32];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
    return ec == std::errc() ? std::string(buffer, end) : std::string("?");
}

[[noreturn]] void fail(int line, const std::string& what) {
    throw ScriptRuntimeError("line " + std::to_string(line) + ": " + what);
}

// Steps (statements and evaluated expression terms) run in one cycle before the program is deemed
// stuck in a loop without a time-consuming statement (the real controller raises a runtime error
// then, too). Counting terms bounds the cycle's work: a loop assigning a 2000-element list ran 20000
// statements of 2000 terms each (seconds of a blocked emulator; found by fuzzing).
constexpr int kStepBudgetPerCycle = 200000;

[[noreturn]] void failBudget(int line) {
    fail(line, "the program ran " + std::to_string(kStepBudgetPerCycle) +
                   " steps in one cycle without a motion or sleep (a loop without a time-consuming statement)");
}

constexpr double kDeg = 180.0 / std::numbers::pi;

Eigen::Isometry3d poseFromVector(const std::vector<double>& p) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
    const Eigen::Vector3d r(p[3], p[4], p[5]);
    const double angle = r.norm();
    if (angle > 1e-12) t.linear() = Eigen::AngleAxisd(angle, r / angle).toRotationMatrix();
    return t;
}

Eigen::Isometry3d toolTransform(const VirtualCellWorld& w) {
    Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
    tool.translation() = w.settings().layout.toolOffset_m;
    return tool;
}

TaskPose taskPoseOfFlange(const VirtualCellWorld& w, const Eigen::Isometry3d& flangeInBase) {
    const Eigen::Isometry3d tcpInTask = w.taskInBase().inverse() * flangeInBase * toolTransform(w);
    TaskPose p;
    p.rotation = tcpInTask.linear();
    p.position_mm = tcpInTask.translation() * 1000.0;
    return p;
}

bool sameTwist(const Eigen::Vector3d& v1, const Eigen::Vector3d& w1, const Eigen::Vector3d& v2, const Eigen::Vector3d& w2) {
    return (v1 - v2).norm() < 1e-9 && (w1 - w2).norm() < 1e-9;
}

} // namespace

struct UrScriptInterpreter::Value {
    enum class Type { Number, Bool, List, Pose };
    Type type = Type::Number;
    double number = 0.0;
    bool boolean = false;
    std::vector<double> list;

    static Value ofNumber(double v) { Value x; x.number = v; return x; }
    static Value ofBool(bool b) { Value x; x.type = Type::Bool; x.boolean = b; return x; }
};

struct UrScriptInterpreter::Frame {
    const std::vector<UrScriptStatement>* body = nullptr;
    std::size_t next = 0;
    const UrScriptStatement* loop = nullptr; // a while loop: re-test its condition at the end
};

UrScriptInterpreter::UrScriptInterpreter(EmulatedWorld& world, UrRegisterBank& registers, QObject* parent)
    : QObject(parent), _world(world), _registers(registers) {}

UrScriptInterpreter::~UrScriptInterpreter() = default;

std::string UrScriptInterpreter::programName() const { return _program ? _program->name : std::string(); }

Eigen::Isometry3d UrScriptInterpreter::flangeInBase() const {
    return _world.inspect([](const VirtualCellWorld& w) { return w.tcpInBase() * toolTransform(w).inverse(); });
}

std::string UrScriptInterpreter::start(const std::string& text) {
    snapid::protocol::UrScriptParsedProgram parsed;
    try {
        parsed = snapid::protocol::parseUrScriptSubset(text);
    } catch (const std::exception& e) {
        return e.what();
    }
    if (_program) finish(QStringLiteral("replaced by program %1").arg(QString::fromStdString(parsed.name)));
    _program = std::make_unique<snapid::protocol::UrScriptParsedProgram>(std::move(parsed));
    _stack.clear();
    _stack.push_back(Frame{&_program->body, 0, nullptr});
    _variables.clear();
    _wait = Wait::None;
    _streamingSince_s.reset();
    emit programStarted(QString::fromStdString(_program->name));
    return {};
}

void UrScriptInterpreter::abort(const QString& reason) {
    if (_program) finish(reason);
    else stopWorldMotion();
}

void UrScriptInterpreter::finish(const QString& reason) {
    stopWorldMotion();
    const QString name = QString::fromStdString(programName());
    _program.reset();
    _stack.clear();
    _variables.clear();
    _wait = Wait::None;
    _streamingSince_s.reset();
    emit programEnded(name, reason);
}

void UrScriptInterpreter::stopWorldMotion() {
    _activeTwist.reset();
    _pendingTwist.reset();
    _pendingMove.reset();
    _world.modify([](VirtualCellWorld& w) { w.stopMotion(); });
}

void UrScriptInterpreter::cycle(double t_s) {
    if (!_program) return;
    try {
        run(t_s);
    } catch (const std::exception& e) {
        // Errors of a motion started later (the arm at rest) name the statement that asked for it.
        std::string what = e.what();
        if (what.rfind("line ", 0) != 0) what = "line " + std::to_string(_line) + ": " + what;
        const QString message = QStringLiteral("URScript runtime error in %1, %2")
                                    .arg(QString::fromStdString(programName()), QString::fromStdString(what));
        emit runtimeError(message);
        finish(message);
    }
}

void UrScriptInterpreter::run(double t_s) {
    // speedl holds its speed only until its time has passed and one more cycle (no refresh: stop).
    if (_activeTwist && t_s > _twistDeadline_s + 1e-9) stopWorldMotion();
    startPendingMotion();
    const bool moving = _world.inspect([](const VirtualCellWorld& w) { return w.isMoving(); });
    if (_wait == Wait::Until && t_s + 1e-9 < _waitUntil_s) return;
    if (_wait == Wait::MotionDone && (_pendingMove || _pendingTwist || moving)) return;
    _wait = Wait::None;

    _stepsLeft = kStepBudgetPerCycle;
    while (_program) {
        if (--_stepsLeft <= 0) failBudget(_stack.empty() ? 0 : _stack.back().loop ? _stack.back().loop->line : 0);
        if (_stack.empty()) {
            finish(QString());
            return;
        }
        Frame& frame = _stack.back();
        if (frame.next >= frame.body->size()) {
            if (frame.loop) {
                const Value c = evaluate(frame.loop->expression, t_s);
                if (c.type != Value::Type::Bool) fail(frame.loop->line, "the while condition is not a boolean");
                if (c.boolean) frame.next = 0;
                else _stack.pop_back();
            } else {
                _stack.pop_back();
            }
            continue;
        }
        const UrScriptStatement& statement = (*frame.body)[frame.next++];
        if (execute(statement, t_s)) return;
    }
}

bool UrScriptInterpreter::execute(const UrScriptStatement& s, double t_s) {
    auto truth = [&](const UrScriptExpression& e, const char* what) {
        const Value v = evaluate(e, t_s);
        if (v.type != Value::Type::Bool) fail(s.line, std::string("the ") + what + " condition is not a boolean");
        return v.boolean;
    };
    _line = s.line;
    switch (s.kind) {
    case UrScriptStatement::Kind::Assignment:
        _variables[s.target] = std::make_shared<Value>(evaluate(s.expression, t_s));
        return false;
    case UrScriptStatement::Kind::Call:
        call(s.expression, t_s, true);
        return _wait != Wait::None;
    case UrScriptStatement::Kind::While:
        if (truth(s.expression, "while")) _stack.push_back(Frame{&s.body, 0, &s});
        return false;
    case UrScriptStatement::Kind::If:
        for (const auto& branch : s.branches)
            if (truth(branch.condition, "if")) {
                _stack.push_back(Frame{&branch.body, 0, nullptr});
                return false;
            }
        if (!s.elseBody.empty()) _stack.push_back(Frame{&s.elseBody, 0, nullptr});
        return false;
    }
    return false;
}

UrScriptInterpreter::Value UrScriptInterpreter::evaluate(const UrScriptExpression& e, double t_s) {
    if (--_stepsLeft <= 0) failBudget(e.line);
    switch (e.kind) {
    case Kind::Number: return Value::ofNumber(e.number);
    case Kind::Boolean: return Value::ofBool(e.boolean);
    case Kind::Variable: {
        const auto it = _variables.find(e.name);
        if (it == _variables.end()) fail(e.line, "variable '" + e.name + "' is used before it is assigned");
        return *it->second;
    }
    case Kind::Call: return call(e, t_s, false);
    case Kind::List:
    case Kind::Pose: {
        Value v;
        v.type = e.kind == Kind::List ? Value::Type::List : Value::Type::Pose;
        for (const auto& o : e.operands) {
            const Value x = evaluate(o, t_s);
            if (x.type != Value::Type::Number) fail(e.line, "list and pose elements must be numbers");
            v.list.push_back(x.number);
        }
        if (e.kind == Kind::Pose && v.list.size() != 6) fail(e.line, "a pose needs 6 numbers");
        return v;
    }
    case Kind::Unary: {
        const Value x = evaluate(e.operands.at(0), t_s);
        if (e.name == "not") {
            if (x.type != Value::Type::Bool) fail(e.line, "'not' needs a boolean");
            return Value::ofBool(!x.boolean);
        }
        if (x.type != Value::Type::Number) fail(e.line, "unary '-' needs a number");
        return Value::ofNumber(-x.number);
    }
    case Kind::Binary: {
        const std::string& op = e.name;
        if (op == "and" || op == "or") {
            const Value a = evaluate(e.operands.at(0), t_s);
            if (a.type != Value::Type::Bool) fail(e.line, "'" + op + "' needs booleans");
            if (op == "and" && !a.boolean) return Value::ofBool(false);
            if (op == "or" && a.boolean) return Value::ofBool(true);
            const Value b = evaluate(e.operands.at(1), t_s);
            if (b.type != Value::Type::Bool) fail(e.line, "'" + op + "' needs booleans");
            return Value::ofBool(b.boolean);
        }
        const Value a = evaluate(e.operands.at(0), t_s);
        const Value b = evaluate(e.operands.at(1), t_s);
        if (op == "==" || op == "!=") {
            bool equal = false;
            if (a.type == Value::Type::Number && b.type == Value::Type::Number) equal = a.number == b.number;
            else if (a.type == Value::Type::Bool && b.type == Value::Type::Bool) equal = a.boolean == b.boolean;
            else fail(e.line, "'" + op + "' compares two numbers or two booleans");
            return Value::ofBool(op == "==" ? equal : !equal);
        }
        if (a.type != Value::Type::Number || b.type != Value::Type::Number)
            fail(e.line, "'" + op + "' needs numbers");
        if (op == "+") return Value::ofNumber(a.number + b.number);
        if (op == "-") return Value::ofNumber(a.number - b.number);
        if (op == "*") return Value::ofNumber(a.number * b.number);
        if (op == "/") {
            if (b.number == 0.0) fail(e.line, "division by zero");
            return Value::ofNumber(a.number / b.number);
        }
        if (op == "<") return Value::ofBool(a.number < b.number);
        if (op == "<=") return Value::ofBool(a.number <= b.number);
        if (op == ">") return Value::ofBool(a.number > b.number);
        if (op == ">=") return Value::ofBool(a.number >= b.number);
        fail(e.line, "unknown operator '" + op + "'");
    }
    }
    fail(e.line, "unknown expression");
}

// A call's arguments, by position or keyword (movel(p, a=1.2, v=0.25, t=0, r=0) and the like).
struct UrScriptInterpreter::Arguments {
    UrScriptInterpreter& interpreter;
    const UrScriptExpression& e;
    double t_s;

    const std::string& function() const { return e.name; }
    const UrScriptExpression* find(std::size_t position, const char* keyword) const {
        for (std::size_t i = 0; i < e.operands.size(); ++i)
            if (e.argumentNames[i] == keyword) return &e.operands[i];
        if (position < e.operands.size() && e.argumentNames[position].empty()) return &e.operands[position];
        return nullptr;
    }
    Value value(const UrScriptExpression& a) const { return interpreter.evaluate(a, t_s); }
    double number(std::size_t position, const char* keyword, std::optional<double> fallback) const {
        const UrScriptExpression* a = find(position, keyword);
        if (!a) {
            if (!fallback) fail(e.line, "'" + function() + "' needs argument '" + keyword + "'");
            return *fallback;
        }
        const Value v = value(*a);
        if (v.type != Value::Type::Number)
            fail(e.line, "argument '" + std::string(keyword) + "' of '" + function() + "' must be a number");
        return v.number;
    }
    int registerIndex(bool bit) const {
        const double r = number(0, "n", std::nullopt);
        const int i = r >= 0.0 && r < 1e6 ? static_cast<int>(r) : -1; // a cast out of range is UB (seen writing the fuzz target)
        if (i != r || !(bit ? UrRegisterBank::validBit(i) : UrRegisterBank::validRegister(i)))
            fail(e.line, "'" + function() + "': register " + shortNumber(r) + " does not exist");
        return i;
    }
};

UrScriptInterpreter::Value UrScriptInterpreter::call(const UrScriptExpression& e, double t_s, bool asStatement) {
    const std::string& f = e.name;
    const Arguments args{*this, e, t_s};
    const bool motion = f == "movel" || f == "movej" || f == "speedl" || f == "stopl" || f == "sleep" ||
                        f.rfind("write_", 0) == 0;
    if (motion && !asStatement) fail(e.line, "'" + f + "' has no value");

    if (f == "read_input_integer_register") return Value::ofNumber(_registers.inputInt(args.registerIndex(false)));
    if (f == "read_input_float_register") return Value::ofNumber(_registers.inputDouble(args.registerIndex(false)));
    if (f == "read_input_boolean_register") return Value::ofBool(_registers.inputBit(args.registerIndex(true)));
    if (f == "write_output_integer_register" || f == "write_output_float_register" ||
        f == "write_output_boolean_register") {
        writeRegister(args);
        return {};
    }
    if (f == "sleep") {
        const double d = args.number(0, "t", std::nullopt);
        if (d < 0) fail(e.line, "sleep needs t >= 0");
        _wait = Wait::Until;
        _waitUntil_s = t_s + d;
        return {};
    }
    if (f == "stopl") {
        args.number(0, "a", std::nullopt);
        qInfo().noquote() << "stopl" << monotonicStamp();
        stopWorldMotion();
        _wait = Wait::MotionDone;
        return {};
    }
    if (f == "movel" || f == "movej") {
        move(args);
        return {};
    }
    if (f == "speedl") {
        streamSpeed(args);
        return {};
    }
    fail(e.line, "'" + f + "' is not supported by the emulator");
}

void UrScriptInterpreter::writeRegister(const Arguments& args) {
    const std::string& f = args.function();
    const int line = args.e.line;
    const int r = args.registerIndex(f == "write_output_boolean_register");
    const Value v = args.value(args.e.operands.at(1));
    if (f == "write_output_boolean_register") {
        if (v.type != Value::Type::Bool) fail(line, "'" + f + "' writes a boolean");
        _registers.setOutputBit(r, v.boolean);
        return;
    }
    if (v.type != Value::Type::Number) fail(line, "'" + f + "' writes a number");
    if (f == "write_output_integer_register") {
        if (!(v.number > -2147483649.0 && v.number < 2147483648.0))
            fail(line, "'" + f + "' writes a 32-bit integer, not " + shortNumber(v.number));
        _registers.setOutputInt(r, static_cast<std::int32_t>(v.number), args.t_s);
    } else {
        _registers.setOutputDouble(r, v.number);
    }
}

void UrScriptInterpreter::move(const Arguments& args) {
    const std::string& f = args.function();
    const UrScriptExpression* targetExpr = args.find(0, "pose");
    if (!targetExpr) targetExpr = args.find(0, "q");
    if (!targetExpr) fail(args.e.line, "'" + f + "' needs a target");
    const Value target = args.value(*targetExpr);
    if ((target.type != Value::Type::List && target.type != Value::Type::Pose) || target.list.size() != 6)
        fail(args.e.line, "'" + f + "' needs a pose p[...] or 6 joint angles");
    const VirtualCellSettings& cs = _world.settings().cell;
    const snapid::cell::Ur3Kinematics kinematics(cs.dh, cs.jointLimits);
    Eigen::Isometry3d flange = Eigen::Isometry3d::Identity();
    if (target.type == Value::Type::Pose) {
        flange = poseFromVector(target.list);
    } else {
        snapid::cell::JointAngles q{};
        std::copy(target.list.begin(), target.list.end(), q.begin());
        flange = kinematics.forward(q);
    }
    const double time = args.number(3, "t", 0.0);
    if (f == "movel") {
        requestLinearMove(flange, args.number(1, "a", 1.2), args.number(2, "v", 0.25), time);
    } else {
        // movej: the leading joint's travel at v sets the duration; the tool path is linear.
        const double v = args.number(2, "v", 1.05);
        double duration = time;
        if (!(duration > 0.0) && target.type == Value::Type::List) {
            const auto q0 = _world.inspect([](const VirtualCellWorld& w) { return w.jointAngles(); });
            double travel = 0.0;
            for (std::size_t i = 0; i < 6; ++i) travel = std::max(travel, std::abs(target.list[i] - q0[i]));
            duration = travel / std::max(v, 1e-6);
        }
        requestLinearMove(flange, 1.2, 0.25, duration);
    }
    _wait = Wait::MotionDone;
}

void UrScriptInterpreter::streamSpeed(const Arguments& args) {
    const UrScriptExpression* xdExpr = args.find(0, "xd");
    if (!xdExpr) fail(args.e.line, "'speedl' needs xd");
    const Value xd = args.value(*xdExpr);
    if (xd.type != Value::Type::List || xd.list.size() != 6) fail(args.e.line, "'speedl' needs a list of 6 speeds");
    const double a = args.number(1, "a", std::nullopt);
    const double duration = args.number(2, "t", _world.controllerPeriod_s());
    if (!(a > 0.0)) fail(args.e.line, "'speedl' needs a > 0");
    if (!_streamingSince_s) _streamingSince_s = args.t_s;
    requestSpeed(Twist{Eigen::Vector3d(xd.list[0], xd.list[1], xd.list[2]), Eigen::Vector3d(xd.list[3], xd.list[4], xd.list[5])},
                 a, args.t_s, duration);
    _wait = Wait::Until;
    _waitUntil_s = args.t_s + duration;
}

void UrScriptInterpreter::requestLinearMove(const Eigen::Isometry3d& flangeTarget, double accel_m_s2,
                                            double speed_m_s, double time_s) {
    if (!(accel_m_s2 > 0.0) || !(speed_m_s > 0.0)) throw ScriptRuntimeError("move speed and acceleration must be > 0");
    stopWorldMotion();
    _pendingMove = PendingMove{flangeTarget, accel_m_s2, speed_m_s, time_s};
    startPendingMotion();
}

void UrScriptInterpreter::requestSpeed(const Twist& twist, double accel_m_s2, double t_s, double duration_s) {
    _twistDeadline_s = t_s + duration_s + _world.controllerPeriod_s();
    const bool moving = _world.inspect([](const VirtualCellWorld& w) { return w.isMoving(); });
    const bool zero = twist.v_m_s.norm() < 1e-12 && twist.w_rad_s.norm() < 1e-12;
    if (_activeTwist && sameTwist(twist.v_m_s, twist.w_rad_s, _activeTwist->v_m_s, _activeTwist->w_rad_s) &&
        (moving || zero || _pendingTwist))
        return; // the same speed: the running move continues
    stopWorldMotion();
    _activeTwist = twist;
    _twistAccel_m_s2 = accel_m_s2;
    if (!zero) _pendingTwist = twist;
    startPendingMotion();
}

void UrScriptInterpreter::startPendingMotion() {
    if (!_pendingMove && !_pendingTwist) return;
    _world.modify([&](VirtualCellWorld& w) {
        if (w.isMoving()) return;
        const double maxAngular_deg_s = w.settings().motion.maxToolAngularSpeed_deg_s;
        const double maxAngularAccel_deg_s2 = w.settings().motion.maxToolAngularAccel_deg_s2;
        if (_pendingMove) {
            const PendingMove m = *_pendingMove;
            _pendingMove.reset();
            const TaskPose target = taskPoseOfFlange(w, m.flangeTarget);
            MoveOptions o;
            o.speed_mm_s = m.speed_m_s * 1000.0;
            o.accel_mm_s2 = m.accel_m_s2 * 1000.0;
            o.angularSpeed_deg_s = maxAngular_deg_s;
            o.angularAccel_deg_s2 = maxAngularAccel_deg_s2;
            if (m.time_s > 0.0) {
                // A triangular profile that takes `time_s` (movel/movej with t).
                const double d_mm = (target.position_mm - w.tcpPose().position_mm).norm();
                const double angle_deg = Eigen::AngleAxisd(target.rotation * w.tcpPose().rotation.transpose()).angle() * kDeg;
                o.speed_mm_s = std::max(2.0 * d_mm / m.time_s, 1e-3);
                o.accel_mm_s2 = std::max(4.0 * d_mm / (m.time_s * m.time_s), 1e-3);
                o.angularSpeed_deg_s = std::max(2.0 * angle_deg / m.time_s, 1e-3);
                o.angularAccel_deg_s2 = std::max(4.0 * angle_deg / (m.time_s * m.time_s), 1e-3);
            }
            try {
                w.startMove(target, o);
            } catch (const MotionError& e) {
                throw ScriptRuntimeError(std::string("move refused: ") + e.what());
            }
            return;
        }
        // speedl: one long straight move along the twist, continued while the same twist is
        // commanded; a change of twist stops it and starts the next from rest.
        const Twist t = *_pendingTwist;
        _pendingTwist.reset();
        const Eigen::Isometry3d tcpInBase = w.tcpInBase();
        const Eigen::Isometry3d flange = tcpInBase * toolTransform(w).inverse();
        const Eigen::Vector3d vTcpBase = t.v_m_s + t.w_rad_s.cross(tcpInBase.translation() - flange.translation());
        const Eigen::Matrix3d rTask = w.taskInBase().linear();
        const Eigen::Vector3d v_mm_s = rTask.transpose() * vTcpBase * 1000.0;
        const Eigen::Vector3d w_rad_s = rTask.transpose() * t.w_rad_s;
        MoveOptions o;
        o.speed_mm_s = std::max(v_mm_s.norm(), 1e-4);
        o.angularSpeed_deg_s = std::max(w_rad_s.norm() * kDeg, 1e-4);
        o.accel_mm_s2 = _twistAccel_m_s2 * 1000.0;
        o.angularAccel_deg_s2 = v_mm_s.norm() > 1e-9 ? o.accel_mm_s2 * o.angularSpeed_deg_s / o.speed_mm_s
                                                     : _twistAccel_m_s2 * kDeg;
        for (double horizon_s : {2.0, 1.0, 0.5, 0.25, 0.1, 0.05}) {
            if (w_rad_s.norm() * horizon_s > 3.0) continue;
            TaskPose target = w.tcpPose();
            target.position_mm += v_mm_s * horizon_s;
            if (w_rad_s.norm() > 1e-12)
                target.rotation = Eigen::AngleAxisd(w_rad_s.norm() * horizon_s, w_rad_s.normalized()).toRotationMatrix() *
                                  target.rotation;
            try {
                w.startMove(target, o);
                return;
            } catch (const MotionError&) {
                // out of reach at this horizon: try a shorter one
            }
        }
        throw ScriptRuntimeError("speedl: the tool would leave the UR3's reach");
    });
}

} // namespace snapid::emulators
