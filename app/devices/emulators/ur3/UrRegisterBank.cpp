// SPDX-License-Identifier: Apache-2.0
#include "emulators/ur3/UrRegisterBank.h"

#include <stdexcept>
#include <string>

namespace snapid::emulators {
namespace {
int checked(int r, int size, const char* what) {
    if (r < 0 || r >= size)
        throw std::out_of_range(std::string(what) + " " + std::to_string(r) + " is outside 0.." + std::to_string(size - 1));
    return r;
}
} // namespace

#define SNAPID_REG_GET(type, name, array, size, what)                       \
    type UrRegisterBank::name(int r) const {                                \
        std::lock_guard<std::mutex> lock(_mutex);                           \
        return array[static_cast<std::size_t>(checked(r, size, what))];     \
    }
SNAPID_REG_GET(std::int32_t, inputInt, _inInt, kRegisters, "input int register")
SNAPID_REG_GET(double, inputDouble, _inDouble, kRegisters, "input double register")
SNAPID_REG_GET(bool, inputBit, _inBit, kBits, "input bit register")
SNAPID_REG_GET(std::int32_t, outputInt, _outInt, kRegisters, "output int register")
SNAPID_REG_GET(double, outputDouble, _outDouble, kRegisters, "output double register")
SNAPID_REG_GET(bool, outputBit, _outBit, kBits, "output bit register")
SNAPID_REG_GET(double, inputIntChanged_s, _inIntChanged_s, kRegisters, "input int register")
SNAPID_REG_GET(double, outputIntChanged_s, _outIntChanged_s, kRegisters, "output int register")
#undef SNAPID_REG_GET

void UrRegisterBank::setInputInt(int r, std::int32_t v, double t_s) {
    std::lock_guard<std::mutex> lock(_mutex);
    const auto i = static_cast<std::size_t>(checked(r, kRegisters, "input int register"));
    if (_inInt[i] != v) _inIntChanged_s[i] = t_s;
    _inInt[i] = v;
}
void UrRegisterBank::setInputDouble(int r, double v) {
    std::lock_guard<std::mutex> lock(_mutex);
    _inDouble[static_cast<std::size_t>(checked(r, kRegisters, "input double register"))] = v;
}
void UrRegisterBank::setInputBit(int r, bool v) {
    std::lock_guard<std::mutex> lock(_mutex);
    _inBit[static_cast<std::size_t>(checked(r, kBits, "input bit register"))] = v;
}
void UrRegisterBank::setOutputInt(int r, std::int32_t v, double t_s) {
    std::lock_guard<std::mutex> lock(_mutex);
    const auto i = static_cast<std::size_t>(checked(r, kRegisters, "output int register"));
    if (_outInt[i] != v) _outIntChanged_s[i] = t_s;
    _outInt[i] = v;
}
void UrRegisterBank::setOutputDouble(int r, double v) {
    std::lock_guard<std::mutex> lock(_mutex);
    _outDouble[static_cast<std::size_t>(checked(r, kRegisters, "output double register"))] = v;
}
void UrRegisterBank::setOutputBit(int r, bool v) {
    std::lock_guard<std::mutex> lock(_mutex);
    _outBit[static_cast<std::size_t>(checked(r, kBits, "output bit register"))] = v;
}

} // namespace snapid::emulators
