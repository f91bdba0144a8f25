// SPDX-License-Identifier: Apache-2.0
// The emulated controller's general-purpose RTDE registers (input and output, int/double/bool),
// with the world time of each last change so tests can check the watchdog's bound.
#pragma once

#include <array>
#include <cstdint>
#include <mutex>

namespace snapid::emulators {

/// Registers 0..47 (int32, double) and bits 0..127. Thread-safe (the RTDE server and the
/// interpreter run on the emulator's thread, tests read from theirs).
class UrRegisterBank {
public:
    static constexpr int kRegisters = 48;
    static constexpr int kBits = 128;

    std::int32_t inputInt(int r) const;
    double inputDouble(int r) const;
    bool inputBit(int r) const;
    std::int32_t outputInt(int r) const;
    double outputDouble(int r) const;
    bool outputBit(int r) const;

    /// Writes record `t_s` as the time of the change when the value differs.
    void setInputInt(int r, std::int32_t v, double t_s);
    void setInputDouble(int r, double v);
    void setInputBit(int r, bool v);
    void setOutputInt(int r, std::int32_t v, double t_s);
    void setOutputDouble(int r, double v);
    void setOutputBit(int r, bool v);

    /// World time of the last change of an input / output int register (-1: never changed).
    double inputIntChanged_s(int r) const;
    double outputIntChanged_s(int r) const;

    /// True for a valid register / bit index.
    static bool validRegister(int r) { return r >= 0 && r < kRegisters; }
    static bool validBit(int r) { return r >= 0 && r < kBits; }

private:
    mutable std::mutex _mutex;
    std::array<std::int32_t, kRegisters> _inInt{}, _outInt{};
    std::array<double, kRegisters> _inDouble{}, _outDouble{};
    std::array<bool, kBits> _inBit{}, _outBit{};
    std::array<double, kRegisters> _inIntChanged_s = filled(-1.0), _outIntChanged_s = filled(-1.0);

    static std::array<double, kRegisters> filled(double v) {
        std::array<double, kRegisters> a{};
        a.fill(v);
        return a;
    }
};

} // namespace snapid::emulators
