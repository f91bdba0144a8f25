// SPDX-License-Identifier: Apache-2.0
// Test support: a Ur3Emulator running on its own thread, so a test thread may block in Ur3Arm calls.
#pragma once

#include "emulators/ur3/Ur3Emulator.h"

#include <QThread>

#include <stdexcept>
#include <string>

class EmulatorThread {
public:
    explicit EmulatorThread(const snapid::emulators::Ur3EmulatorSettings& settings) {
        _thread.start();
        _context = new QObject;
        _context->moveToThread(&_thread);
        std::string error;
        QMetaObject::invokeMethod(_context, [&] {
            try {
                _emulator = new snapid::emulators::Ur3Emulator(settings);
                _emulator->start();
            } catch (const std::exception& e) {
                error = e.what();
            }
        }, Qt::BlockingQueuedConnection);
        if (!error.empty()) throw std::runtime_error(error);
    }
    ~EmulatorThread() {
        QMetaObject::invokeMethod(_context, [this] {
            delete _emulator;
            delete _context;
        }, Qt::BlockingQueuedConnection);
        _thread.quit();
        _thread.wait();
    }
    EmulatorThread(const EmulatorThread&) = delete;
    EmulatorThread& operator=(const EmulatorThread&) = delete;

    snapid::emulators::Ur3Emulator& emulator() { return *_emulator; }
    /// Runs f() on the emulator's thread and waits for it.
    template <class F>
    void run(F&& f) {
        QMetaObject::invokeMethod(_context, std::forward<F>(f), Qt::BlockingQueuedConnection);
    }

private:
    QThread _thread;
    QObject* _context = nullptr;
    snapid::emulators::Ur3Emulator* _emulator = nullptr;
};
