// SPDX-License-Identifier: Apache-2.0
// The part supply of an emulated cell: the `snapid emulate ur3` dashboard's own commands
// ("snapid reset-part SEED", "snapid part-seated"), so a campaign over the wire gets a new virtual
// part between trials as the in-process virtual cell does.
#pragma once

#include "cell/CellFixture.h"

#include <QString>

namespace snapid::cell {

/// Blocking calls on the caller's thread (a worker, as every CellFixture). Throws ArmError with one
/// line when the emulator cannot be reached or refuses (a real controller refuses: "not an emulator").
class EmulatedPartSupply final : public CellFixture {
public:
    EmulatedPartSupply(QString host, int dashboardPort, double timeout_ms = 2000.0);

    void resetPart(std::uint64_t trialSeed) override;
    bool partSeated() const override;

private:
    QString command(const QString& line) const;

    QString _host;
    int _port;
    double _timeout_ms;
};

} // namespace snapid::cell
