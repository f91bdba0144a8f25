// SPDX-License-Identifier: Apache-2.0
// Modbus RTU (docs/protocols.md §6.3): the emulator's request decoder and the driver's reply
// decoder, on the same bytes. A request that decodes gets an answer from the emulated register map
// that the driver decodes (a reply or an exception, e.g. IllegalDataValue for 59483 registers), and
// re-encodes to the same frame when the encoder accepts it; the bytes are also decoded as a reply
// to each request of the FT300's connection sequence. Lengths never pass the buffer.
#include "FuzzSupport.h"

#include "protocol/ft300/Ft300Emulation.h"
#include "protocol/ft300/Ft300Modbus.h"

#include <cstdlib>
#include <stdexcept>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace snapid::protocol;
    const auto frame = snapid::fuzz::bytes(data, size);

    const ModbusRequestFrame request = parseModbusRequest(frame);
    if (request.length_bytes > frame.size()) std::abort();
    if (request.status == ModbusDecodeStatus::Ok) {
        // The emulator answers every decoded request with a reply or an exception the driver reads.
        Ft300RegisterMap registers;
        const std::vector<std::uint8_t> answer = registers.answer(request.request);
        if (!answer.empty()) {
            const ModbusReply reply = parseModbusReply(answer, request.request);
            if (reply.status != ModbusDecodeStatus::Ok && reply.status != ModbusDecodeStatus::Exception) std::abort();
        }
        // What the encoder accepts (the spec's counts) it writes back byte for byte.
        try {
            const std::vector<std::uint8_t> encoded = encodeModbusRequest(request.request);
            if (encoded.size() != request.length_bytes || !std::equal(encoded.begin(), encoded.end(), frame.begin()))
                std::abort();
        } catch (const std::invalid_argument&) {
        }
    }
    for (const ModbusRequest& asked : {ft300ReadFirmwareRequest(), ft300ReadSerialNumberRequest(),
                                       ft300ReadProductionYearRequest(), ft300StartStreamRequest()}) {
        const ModbusReply reply = parseModbusReply(frame, asked);
        if (reply.length_bytes > frame.size()) std::abort();
        if (reply.status == ModbusDecodeStatus::Ok && asked.function == 0x03 &&
            reply.registers.size() != asked.count)
            std::abort();
        if (reply.status != ModbusDecodeStatus::Ok && reply.status != ModbusDecodeStatus::Incomplete &&
            reply.error.empty())
            std::abort(); // every refusal says why
    }
    return 0;
}
