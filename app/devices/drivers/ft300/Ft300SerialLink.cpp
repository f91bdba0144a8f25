// SPDX-License-Identifier: Apache-2.0
// The FT300 serial session (docs/protocols.md §6.1-6.4). The connection sequence:
//
//  1. Listen.   Open the port raw with QSerialPort and listen `listenBeforeConnect_ms`: a sensor
//               left streaming by an earlier session answers no Modbus. If bytes arrive, jam
//               (step 5) first. Opening here also gives the precise port errors (missing, busy,
//               permission) before Modbus is involved.
//  2. Modbus.   Close that port and let QModbusRtuSerialClient open it: FC03 firmware (500, 3
//               registers; the high byte of 500 must be 'F'), serial number (510, 4), production
//               year (514, 1).
//  3. Start.    FC16 write 0x0200 to register 410; the sensor echoes, then streams 16-byte frames
//               at 100 Hz and stops answering Modbus. (Sent as a raw request: Qt's
//               sendWriteRequest() would use FC06 for a single register; Robotiq's driver uses
//               FC16.)
//  4. Stream.   The Modbus client releases the port (disconnectDevice() closes it synchronously)
//               and our QSerialPort opens it again, same 19200 8N1. Frames sent in the gap wait
//               in the driver's input queue; the parser resynchronises on any partial frame.
//  5. Stop.     Write 50 x 0xFF (the jam) and wait until the line has been silent for
//               `jamQuiet_ms`; if bytes still arrive after that long, jam again, at most
//               `jamAttempts` times. Then the port is closed and Modbus works again.
//
// Requests and replies are built and checked with core/cell's Ft300Modbus (the exact frames of
// docs/protocols.md §6.3); QModbusRtuSerialClient adds the RTU timing, CRC and retries.
#include "drivers/ft300/Ft300SerialLink.h"

#include "protocol/ft300/Crc16Modbus.h"
#include "drivers/ft300/StallWatch.h"
#include "drivers/ft300/SteadyClock.h"

#include <QModbusReply>
#include <QModbusRtuSerialClient>
#include <QTimer>
#include <QVariant>

#include <unistd.h>

namespace snapid::ft300 {

namespace {
constexpr double kFramePeriod_s = 0.01; // 100 Hz
constexpr double kMinStampStep_s = 1e-6;

QModbusRequest toQModbusRequest(const protocol::ModbusRequest& request) {
    const std::vector<std::uint8_t> frame = protocol::encodeModbusRequest(request);
    // The RTU frame is slave, function, data, CRC; QModbusRequest holds function and data.
    return QModbusRequest(static_cast<QModbusPdu::FunctionCode>(frame[1]),
                          QByteArray(reinterpret_cast<const char*>(frame.data() + 2),
                                     static_cast<qsizetype>(frame.size() - 4)));
}

// The reply as it was on the wire, so core/cell's decoder checks it (byte count, echo, slave).
std::vector<std::uint8_t> wireFrame(int serverAddress, const QModbusResponse& response) {
    std::vector<std::uint8_t> frame{
        static_cast<std::uint8_t>(serverAddress),
        static_cast<std::uint8_t>(response.functionCode() | (response.isException() ? 0x80 : 0))};
    const QByteArray data = response.data();
    frame.insert(frame.end(), data.begin(), data.end());
    protocol::appendCrc16Modbus(frame);
    return frame;
}

QString printable(const std::string& text) {
    QString out;
    for (const char c : text)
        out += (c >= 0x20 && c < 0x7F) ? QChar(c) : QChar('?');
    return out;
}
} // namespace

Ft300SerialLink::Ft300SerialLink(const Ft300SerialSettings& settings, SampleFanout& fanout)
    : _settings(settings), _fanout(fanout), _port(new QSerialPort(this)),
      _phaseTimer(new QTimer(this)),
      _stall(new StallWatch(settings.stallTimeout_ms / 1000.0, this)), _parser(settings.range) {
    _phaseTimer->setSingleShot(true);
    connect(_phaseTimer, &QTimer::timeout, this, [this] {
        if (_step == Step::Listening) {
            _port->readAll();
            if (_bytesWhileListening) {
                _jam([this] {
                    _port->close();
                    _beginModbus();
                });
            } else {
                _port->close();
                _beginModbus();
            }
        } else if (_step == Step::Jamming) {
            auto next = std::move(_afterJam);
            _afterJam = nullptr;
            if (next)
                next();
        }
    });
    connect(_port, &QSerialPort::readyRead, this, [this] {
        switch (_step) {
        case Step::Listening:
            _bytesWhileListening = _bytesWhileListening || _port->bytesAvailable() > 0;
            _port->readAll();
            break;
        case Step::Jamming:
            _onJamBytes();
            break;
        case Step::Streaming:
            _onStreamBytes();
            break;
        default:
            _port->readAll();
        }
    });
    connect(_port, &QSerialPort::errorOccurred, this, &Ft300SerialLink::_onPortError);
    connect(_stall, &StallWatch::stalled, this, &Ft300SerialLink::_onStalled);
}

// ---- status (any thread) ------------------------------------------------------------------------
SensorLinkState Ft300SerialLink::state() const {
    std::lock_guard lock(_statusMutex);
    return _state;
}

QString Ft300SerialLink::lastError() const {
    std::lock_guard lock(_statusMutex);
    return _lastError;
}

Ft300DeviceInfo Ft300SerialLink::deviceInfo() const {
    std::lock_guard lock(_statusMutex);
    return _info;
}

protocol::Ft300StreamCounters Ft300SerialLink::counters() const {
    std::lock_guard lock(_statusMutex);
    return _counters;
}

void Ft300SerialLink::_setState(SensorLinkState state) {
    {
        std::lock_guard lock(_statusMutex);
        if (_state == state)
            return;
        _state = state;
    }
    emit stateChanged(state);
}

QString Ft300SerialLink::_prefix() const {
    return tr("FT300 on %1: ").arg(_settings.portName);
}

void Ft300SerialLink::_fail(const QString& what) {
    _releaseAll();
    const QString text = _prefix() + what;
    {
        std::lock_guard lock(_statusMutex);
        _lastError = text;
    }
    _setState(SensorLinkState::Failed);
    emit errorOccurred(text);
}

void Ft300SerialLink::_releaseAll() {
    _phaseTimer->stop();
    _stall->stop();
    _afterJam = nullptr;
    if (_modbus) {
        // Replies still pending belong to the client; deleteLater keeps a reply's own finished
        // handler (which may have brought us here) alive until it returns.
        _modbus->disconnect(this);
        _modbus->disconnectDevice();
        _modbus->deleteLater();
        _modbus = nullptr;
    }
    if (_port->isOpen())
        _port->close();
    _step = Step::Idle;
}

// ---- control ----------------------------------------------------------------------------------
void Ft300SerialLink::start(bool stream) {
    if (_step != Step::Idle)
        return; // already connecting or streaming
    _streamWanted = stream;
    {
        std::lock_guard lock(_statusMutex);
        _lastError.clear();
    }
    _setState(SensorLinkState::Connecting);
    _listenForStream();
}

void Ft300SerialLink::stop() {
    if (_step == Step::Streaming) {
        _stall->stop();
        _setState(SensorLinkState::Stopping);
        _jam([this] {
            _releaseAll();
            _setState(SensorLinkState::Disconnected);
        });
        return;
    }
    if (_step == Step::Jamming && state() == SensorLinkState::Stopping)
        return; // already stopping
    _releaseAll();
    _setState(SensorLinkState::Disconnected);
}

void Ft300SerialLink::shutdown() {
    if (_port->isOpen() && (_step == Step::Streaming || _step == Step::Jamming)) {
        const auto jam = protocol::ft300StreamStopJam();
        _port->write(reinterpret_cast<const char*>(jam.data()), static_cast<qint64>(jam.size()));
        _port->waitForBytesWritten(100);
    }
    _releaseAll();
    _setState(SensorLinkState::Disconnected);
}

// ---- 1. listen ----------------------------------------------------------------------------------
bool Ft300SerialLink::_openRawPort() {
    _port->setPortName(_settings.portName);
    _port->setBaudRate(_settings.baudRate);
    _port->setDataBits(QSerialPort::Data8);
    _port->setParity(QSerialPort::NoParity);
    _port->setStopBits(QSerialPort::OneStop);
    _port->setFlowControl(QSerialPort::NoFlowControl);
    return _port->open(QIODevice::ReadWrite);
}

QString Ft300SerialLink::_portOpenError() const {
    switch (_port->error()) {
    case QSerialPort::DeviceNotFoundError:
        return tr("no such serial port (is the USB/RS-485 adapter plugged in?)");
    case QSerialPort::PermissionError:
        if (::access(_settings.portName.toLocal8Bit().constData(), R_OK | W_OK) != 0)
            return tr("permission denied (add your user to the dialout group and log in again)");
        return tr("port busy (another program has it open)");
    case QSerialPort::OpenError:
        return tr("port busy (already open in this program)");
    default:
        return tr("cannot open the port: %1").arg(_port->errorString());
    }
}

void Ft300SerialLink::_listenForStream() {
    if (!_openRawPort()) {
        _fail(_portOpenError());
        return;
    }
    _step = Step::Listening;
    _bytesWhileListening = false;
    _phaseTimer->start(_settings.listenBeforeConnect_ms);
}

// ---- 5. jam
// ---------------------------------------------------------------------------------------
void Ft300SerialLink::_jam(std::function<void()> whenQuiet) {
    _step = Step::Jamming;
    _afterJam = std::move(whenQuiet);
    _jamsSent = 0;
    const auto jam = protocol::ft300StreamStopJam();
    _port->write(reinterpret_cast<const char*>(jam.data()), static_cast<qint64>(jam.size()));
    _jamsSent = 1;
    _lastJam_s = steadyClockNow_s();
    _phaseTimer->start(_settings.jamQuiet_ms);
}

void Ft300SerialLink::_onJamBytes() {
    _port->readAll();                          // the stream's tail
    _phaseTimer->start(_settings.jamQuiet_ms); // quiet is measured from the last byte
    const double now = steadyClockNow_s();
    if (now - _lastJam_s < _settings.jamQuiet_ms / 1000.0)
        return; // frames already in flight when the jam went out
    if (_jamsSent >= _settings.jamAttempts) {
        _fail(tr("the stream did not stop after %1 jam sequences of %2 x 0xFF (another device "
                 "talking on the line?)")
                  .arg(_jamsSent)
                  .arg(protocol::ft300::kJamSignalLength_bytes));
        return;
    }
    const auto jam = protocol::ft300StreamStopJam();
    _port->write(reinterpret_cast<const char*>(jam.data()), static_cast<qint64>(jam.size()));
    ++_jamsSent;
    _lastJam_s = now;
}

// ---- 2./3. Modbus -------------------------------------------------------------------------------
void Ft300SerialLink::_beginModbus() {
    _step = Step::Modbus;
    _modbus = new QModbusRtuSerialClient(this);
    _modbus->setConnectionParameter(QModbusDevice::SerialPortNameParameter, _settings.portName);
    _modbus->setConnectionParameter(QModbusDevice::SerialBaudRateParameter, _settings.baudRate);
    _modbus->setConnectionParameter(QModbusDevice::SerialDataBitsParameter, QSerialPort::Data8);
    _modbus->setConnectionParameter(QModbusDevice::SerialParityParameter, QSerialPort::NoParity);
    _modbus->setConnectionParameter(QModbusDevice::SerialStopBitsParameter, QSerialPort::OneStop);
    _modbus->setTimeout(_settings.modbusTimeout_ms);
    _modbus->setNumberOfRetries(_settings.modbusRetries);
    if (!_modbus->connectDevice()) {
        _fail(tr("cannot open the port for Modbus: %1").arg(_modbus->errorString()));
        return;
    }
    _pendingInfo = {};
    const auto request = protocol::ft300ReadFirmwareRequest(_settings.slaveId);
    _modbusRequest(request, [this](const protocol::ModbusReply& reply) {
        if (!protocol::looksLikeFt300Firmware(reply.registers)) {
            QString hex;
            for (const std::uint16_t value : reply.registers)
                hex += QStringLiteral(" 0x%1").arg(value, 4, 16, QChar('0'));
            _fail(tr("not an FT300: firmware register reads '%1' (%2), expected 'F...'")
                      .arg(printable(protocol::decodeFt300Firmware(reply.registers)), hex.trimmed()));
            return;
        }
        _pendingInfo.firmware = printable(protocol::decodeFt300Firmware(reply.registers));
        _readSerialNumber();
    });
}

void Ft300SerialLink::_readSerialNumber() {
    _modbusRequest(protocol::ft300ReadSerialNumberRequest(_settings.slaveId),
                   [this](const protocol::ModbusReply& reply) {
                       _pendingInfo.serialNumber =
                           printable(protocol::decodeFt300SerialNumber(reply.registers));
                       _readProductionYear();
                   });
}

void Ft300SerialLink::_readProductionYear() {
    _modbusRequest(protocol::ft300ReadProductionYearRequest(_settings.slaveId),
                   [this](const protocol::ModbusReply& reply) {
                       _pendingInfo.productionYear = reply.registers.at(0);
                       {
                           std::lock_guard lock(_statusMutex);
                           _info = _pendingInfo;
                       }
                       emit deviceInfoRead(_pendingInfo);
                       if (_streamWanted) {
                           _startStream();
                       } else {
                           _releaseAll();
                           _setState(SensorLinkState::Disconnected);
                       }
                   });
}

void Ft300SerialLink::_modbusRequest(const protocol::ModbusRequest& request,
                                     std::function<void(const protocol::ModbusReply&)> onOk) {
    QModbusReply* reply = _modbus->sendRawRequest(toQModbusRequest(request), request.slave);
    if (!reply) {
        _fail(tr("Modbus request failed: %1").arg(_modbus->errorString()));
        return;
    }
    QModbusRtuSerialClient* client = _modbus;
    const auto handle = [this, client, reply, request, onOk = std::move(onOk)] {
        reply->deleteLater();
        if (_modbus != client)
            return; // the session ended meanwhile
        const auto error = reply->error();
        if (error == QModbusDevice::TimeoutError) {
            _fail(tr("no reply from slave %1 (check wiring, power and baud rate %2)")
                      .arg(request.slave)
                      .arg(_settings.baudRate));
            return;
        }
        if (error != QModbusDevice::NoError && error != QModbusDevice::ProtocolError) {
            _fail(tr("Modbus error on %1: %2")
                      .arg(QString::fromStdString(request.describe()), reply->errorString()));
            return;
        }
        const auto frame = wireFrame(reply->serverAddress(), reply->rawResult());
        const protocol::ModbusReply parsed = protocol::parseModbusReply(frame, request);
        if (parsed.status == protocol::ModbusDecodeStatus::Exception) {
            _fail(
                tr("slave %1 refused %2: %3 (not an FT300, or another device on slave %1?)")
                    .arg(request.slave)
                    .arg(QString::fromStdString(request.describe()),
                         QString::fromStdString(protocol::modbusExceptionName(parsed.exceptionCode))));
            return;
        }
        if (parsed.status == protocol::ModbusDecodeStatus::Incomplete) {
            // The decoder leaves `error` empty here (it waits for more bytes); the reply is final.
            _fail(tr("FT300 reply to %1: incomplete (%2 bytes, shorter than the function's reply; "
                     "check the baud rate and the wiring)")
                      .arg(QString::fromStdString(request.describe()))
                      .arg(frame.size()));
            return;
        }
        if (parsed.status != protocol::ModbusDecodeStatus::Ok) {
            _fail(QString::fromStdString(parsed.error));
            return;
        }
        onOk(parsed);
    };
    if (reply->isFinished())
        handle();
    else
        connect(reply, &QModbusReply::finished, this, handle);
}

void Ft300SerialLink::_startStream() {
    _modbusRequest(protocol::ft300StartStreamRequest(_settings.slaveId),
                   [this](const protocol::ModbusReply&) {
                       // The sensor streams now; hand the port from the Modbus client to ours.
                       _modbus->disconnect(this);
                       _modbus->disconnectDevice();
                       _modbus->deleteLater();
                       _modbus = nullptr;
                       _openStream();
                   });
}

// ---- 4. stream ----------------------------------------------------------------------------------
void Ft300SerialLink::_openStream() {
    if (!_openRawPort()) {
        _fail(tr("cannot reopen the port for the stream: %1").arg(_portOpenError()));
        return;
    }
    _parser.reset();
    {
        std::lock_guard lock(_statusMutex);
        _counters = {};
    }
    _lastSample_s = 0.0;
    _step = Step::Streaming;
    _badFrames.reset();
    _stall->start(steadyClockNow_s());
    if (_port->bytesAvailable() > 0)
        _onStreamBytes();
}

void Ft300SerialLink::_onStreamBytes() {
    const QByteArray bytes = _port->readAll();
    const double now = steadyClockNow_s();
    auto samples = _parser.feed(std::span(reinterpret_cast<const std::uint8_t*>(bytes.constData()),
                                          static_cast<std::size_t>(bytes.size())),
                                now);
    // Stamped at decode. When one read carries several frames, the earlier ones are back-dated
    // by the frame period (never to or before the previous sample): stamps stay increasing and
    // close to when the sensor sent them.
    const std::size_t n = samples.size();
    for (std::size_t i = 0; i < n; ++i) {
        double t = now - static_cast<double>(n - 1 - i) * kFramePeriod_s;
        t = std::max(t, _lastSample_s + kMinStampStep_s);
        samples[i].t_s = t;
        _lastSample_s = t;
        _fanout.publish(samples[i]);
    }
    quint64 crcBefore = 0;
    quint64 crcNow = 0;
    {
        std::lock_guard lock(_statusMutex);
        crcBefore = _counters.crcErrors;
        _counters = _parser.counters();
        crcNow = _counters.crcErrors;
    }
    if (crcNow != crcBefore)
        emit crcErrorsChanged(crcNow);
    if (crcNow != 0 && _badFrames.exceeded(crcNow, now))
        _fanout.reportFault(snapid::cell::SafetyStopCause::SensorBadFrames,
                            (_prefix() + tr("%1 frames with a wrong CRC in one second (at most %2 are tolerated)")
                                             .arg(_badFrames.lastSecond())
                                             .arg(BadFrameRate::kMaxPerSecond))
                                .toStdString());
    if (n == 0)
        return;
    _stall->frameReceived(now);
    const SensorLinkState was = state();
    if (was == SensorLinkState::Connecting || was == SensorLinkState::Stalled) {
        _setState(SensorLinkState::Streaming);
        if (was == SensorLinkState::Stalled)
            emit streamResumed();
    }
}

void Ft300SerialLink::_onStalled(double silence_s) {
    const QString text =
        _prefix() +
        tr("stream stalled: no frame for %1 ms (check the cable and the sensor's power)")
            .arg(qRound(silence_s * 1000.0));
    {
        std::lock_guard lock(_statusMutex);
        _lastError = text;
    }
    _setState(SensorLinkState::Stalled);
    _fanout.reportFault(snapid::cell::SafetyStopCause::SensorStalled, text.toStdString());
    emit streamStalled(silence_s);
    emit errorOccurred(text);
}

void Ft300SerialLink::_onPortError(QSerialPort::SerialPortError error) {
    if (error == QSerialPort::NoError || error == QSerialPort::TimeoutError || !_port->isOpen())
        return; // open failures are reported where open() is called
    if (_step != Step::Streaming && _step != Step::Jamming && _step != Step::Listening)
        return;
    // An unplugged adapter shows as ResourceError on a tty; a hung-up pseudo-terminal fails the
    // next ioctl or read instead (ENOTTY, EIO). Both mean the line is gone.
    if (error == QSerialPort::ResourceError || error == QSerialPort::ReadError ||
        error == QSerialPort::UnknownError)
        _fail(tr("the serial port went away (adapter unplugged?): %1").arg(_port->errorString()));
    else
        _fail(tr("serial port error: %1 (code %2)").arg(_port->errorString()).arg(int(error)));
    _fanout.reportFault(snapid::cell::SafetyStopCause::SensorDropped, lastError().toStdString());
}

} // namespace snapid::ft300
