// SPDX-License-Identifier: Apache-2.0
// The FT300 emulators on their own, at the byte level and without the driver: the exact frames
// of docs/protocols.md §6.3/6.4/6.9 (an independent check on what driver and emulator both rely
// on), and the frame pacing.
#include "protocol/ft300/Crc16Modbus.h"
#include "protocol/ft300/Ft300StreamParser.h"
#include "emulators/ft300/FramePacer.h"
#include "emulators/ft300/Ft300PtyEmulator.h"
#include "emulators/ft300/Ft300TcpEmulator.h"

#include <QSignalSpy>
#include <QTcpSocket>
#include <QTest>

#include <cerrno>
#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

using namespace snapid::emulators;
using Bytes = QByteArray;

namespace {
Bytes hex(const char* text) {
    return QByteArray::fromHex(QByteArray(text).replace(' ', ""));
}

/// The pty slave opened as a plain raw descriptor: no Qt serial class involved.
class RawTerminal {
public:
    explicit RawTerminal(const QString& path) {
        _fd = ::open(path.toLocal8Bit().constData(), O_RDWR | O_NOCTTY | O_NONBLOCK);
        if (_fd >= 0) {
            termios t{};
            ::tcgetattr(_fd, &t);
            ::cfmakeraw(&t);
            ::tcsetattr(_fd, TCSANOW, &t);
        }
    }
    ~RawTerminal() {
        if (_fd >= 0)
            ::close(_fd);
    }
    bool isOpen() const { return _fd >= 0; }
    void write(const Bytes& bytes) const {
        QVERIFY(::write(_fd, bytes.constData(), static_cast<size_t>(bytes.size())) == bytes.size());
    }
    /// Reads until `count` bytes arrived (running the event loop so the emulator answers).
    Bytes read(int count, int timeout_ms = 2000) const {
        Bytes out;
        QElapsedTimer clock;
        clock.start();
        while (out.size() < count && clock.elapsed() < timeout_ms) {
            char buffer[256];
            const ssize_t n =
                ::read(_fd, buffer, std::min<size_t>(sizeof buffer, count - out.size()));
            if (n > 0)
                out.append(buffer, n);
            else
                QTest::qWait(2);
        }
        return out;
    }

private:
    int _fd = -1;
};
} // namespace

class TestFt300Emulator : public QObject {
    Q_OBJECT

private slots:
    void pacerKeepsTheAverageRateAndCapsBursts() {
        FramePacer pacer(100.0, 5);
        pacer.restart(10.0);
        QCOMPARE(pacer.due(10.0), 1); // the first frame at once
        QCOMPARE(pacer.due(10.004), 0);
        QCOMPARE(pacer.due(10.0101), 1);
        QCOMPARE(pacer.due(10.0351), 2); // a late timer catches up
        QCOMPARE(pacer.due(11.0), 5);    // after a long pause: at most a burst ...
        QCOMPARE(pacer.due(11.0001), 0); // ... and the lost frames are not owed
        QCOMPARE(pacer.due(11.0101), 1);
    }

    void ptyAnswersTheManualsModbusFramesByteForByte() {
        Ft300PtyEmulatorSettings settings;
        settings.identity.serialNumber = 42;
        Ft300PtyEmulator emu(settings);
        QVERIFY2(emu.start(), qPrintable(emu.errorString()));
        QVERIFY(emu.slavePath().startsWith(QStringLiteral("/dev/pts/")));
        RawTerminal line(emu.slavePath());
        QVERIFY(line.isOpen());

        line.write(hex("09 03 01 F4 00 03 44 8D")); // firmware, 3 registers
        QCOMPARE(line.read(11).toHex(' '), hex("09 03 06 46 54 53 03 00 02 19 5A").toHex(' '));
        line.write(hex("09 03 02 02 00 01 25 3A")); // production year
        const Bytes year = line.read(7);
        QCOMPARE(year.left(5), hex("09 03 02 07 E8")); // 2024
        QVERIFY(snapid::protocol::hasValidCrc16Modbus(
            std::span(reinterpret_cast<const std::uint8_t*>(year.constData()), 7)));
        line.write(hex("09 03 00 B4 00 01 C5 64") + hex("07 03 00 B4 00 01 C4 4A"));
        QCOMPARE(line.read(7).left(3), hex("09 03 02")); // slave 7's request is not answered
        QCOMPARE(line.read(1, 100).size(), 0);

        QSignalSpy started(&emu, &Ft300PtyEmulator::streamStarted);
        line.write(hex("09 10 01 9A 00 01 02 02 00 CD CA")); // start the stream (FC16)
        QCOMPARE(line.read(8).toHex(' '), hex("09 10 01 9A 00 01 21 52").toHex(' '));
        QCOMPARE(started.count(), 1);
        emu.setSource(constantFt300Source({1.0, -2.5, 10.0, 0.1, -0.05, 0.0}));
        // The docs/protocols.md §6.4 example frame, somewhere in the next few frames.
        const Bytes stream = line.read(16 * 6);
        QVERIFY2(stream.contains(hex("20 4E 64 00 06 FF E8 03 64 00 CE FF 00 00 8C 19")),
                 stream.toHex(' ').constData());

        QSignalSpy stopped(&emu, &Ft300PtyEmulator::streamStopped);
        line.write(Bytes(50, char(0xFF))); // the jam
        QVERIFY(stopped.wait(2000));
        QVERIFY(!emu.isStreaming());
        line.read(16 * 20, 100); // the frames in flight
        line.write(hex("09 03 01 F4 00 03 44 8D"));
        QCOMPARE(line.read(11).left(3), hex("09 03 06")); // a Modbus slave again
    }

    void tcpSendsTuplesWithoutLineEnds() {
        Ft300TcpEmulatorSettings settings;
        settings.port = 0;
        Ft300TcpEmulator emu(settings);
        QVERIFY2(emu.start(), qPrintable(emu.errorString()));
        emu.setSource(constantFt300Source({1.0, -2.5, 10.0, 0.1, -0.05, 0.0}));
        QTcpSocket client;
        client.connectToHost(QHostAddress::LocalHost, emu.port());
        QVERIFY(client.waitForConnected(2000));
        Bytes text;
        QTRY_VERIFY(((text += client.readAll()), text.count('(') >= 3));
        QVERIFY(!text.contains('\n') && !text.contains('\r'));
        QVERIFY(text.startsWith("( 1.000000 , -2.500000 , 10.000000 , 0.100000 , -0.050000 , "
                                "0.000000 )( 1.000000 ,"));
        QCOMPARE(emu.clientCount(), 1);
        QSignalSpy gone(&emu, &Ft300TcpEmulator::clientDisconnected);
        client.disconnectFromHost();
        QVERIFY(gone.wait(2000));
        QCOMPARE(emu.clientCount(), 0);
    }

    void tcpRefusesABusyPortClearly() {
        Ft300TcpEmulatorSettings settings;
        settings.port = 0;
        Ft300TcpEmulator first(settings);
        QVERIFY(first.start());
        settings.port = first.port();
        Ft300TcpEmulator second(settings);
        QVERIFY(!second.start());
        QVERIFY2(second.errorString().startsWith(
                     QStringLiteral("cannot listen on 127.0.0.1:%1: ").arg(first.port())),
                 qPrintable(second.errorString()));
    }
};

QTEST_GUILESS_MAIN(TestFt300Emulator)
#include "tst_ft300_emulator.moc"
