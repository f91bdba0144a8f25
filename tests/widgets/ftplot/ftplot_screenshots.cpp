// SPDX-License-Identifier: Apache-2.0
// Not a test: renders the F/T plot's screenshots for the user guide from virtual-cell data.
//   ftplot_screenshots OUTPUT_DIR [WxH]   writes studio-ftplot-live.png and studio-ftplot-overlay.png
//   (with WxH, both at that size, named studio-ftplot-{live,overlay}-WxH.png: to look at the plot
//   at the size a dock gives it)
#include "ftplot/FtPlotWidget.h"

#include "common/TrialSelection.h"

#include "cell/BatchSimulation.h"
#include "cell/CellTrial.h"
#include "cell/VirtualCell.h"

#include <QApplication>
#include <QDir>
#include <QSettings>
#include <QStandardPaths>

#include <cstdio>
#include <utility>
#include <vector>

using namespace snapid;
using namespace snapid::widgets;

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QStandardPaths::setTestModeEnabled(true); // leave the user's settings alone
    QSettings().clear();                      // and start from the defaults
    if (argc < 2) {
        std::fprintf(stderr, "usage: ftplot_screenshots OUTPUT_DIR [WxH]\n");
        return 2;
    }
    const QDir out(QString::fromLocal8Bit(argv[1]));
    QSize liveSize(1000, 560), overlaySize(1000, 620);
    QString suffix;
    if (argc > 2) {
        const QStringList wh = QString::fromLocal8Bit(argv[2]).split(QLatin1Char('x'));
        const QSize size = wh.size() == 2 ? QSize(wh[0].toInt(), wh[1].toInt()) : QSize();
        if (size.isEmpty()) {
            std::fprintf(stderr, "ftplot_screenshots: %s is not WxH\n", argv[2]);
            return 2;
        }
        liveSize = overlaySize = size;
        suffix = QLatin1Char('-') + QString::fromLocal8Bit(argv[2]);
    }

    // Live: two trials streamed from the virtual cell, with their phase markers.
    cell::VirtualCell virtualCell;
    std::vector<protocol::SensorSample> stream;
    const auto subscription = virtualCell.sensor().subscribe([&](const protocol::SensorSample& s) { stream.push_back(s); });
    FtPlotWidget live;
    live.resize(liveSize);
    live.setBufferSeconds(120);
    live.setTimeWindowSeconds(12);
    live.setTSpan(2.0);
    cell::PoseOffset offset;
    offset.dx_mm = 1.5;
    offset.dtheta_z_deg = -1.0;
    // The phase starts as the cell announces them (what the Studio's plot marks while streaming).
    std::vector<std::pair<snapid::Phase, double>> starts;
    cell::CellDevices devices = virtualCell.devices();
    devices.phaseStarted = [&](snapid::Phase phase, double t) { starts.push_back({phase, t}); };
    cell::runTrial(devices, "live", offset, 21);
    virtualCell.sensor().unsubscribe(subscription);
    live.appendSamples(stream);
    for (const auto& [phase, t] : starts) live.markPhaseStart(phase, t);
    live.show();
    app.processEvents();
    live.grab().save(out.filePath(QStringLiteral("studio-ftplot-live%1.png").arg(suffix)));

    // Overlay: a reduced paper grid (every third pattern), trials of four states, Fz Fx Tx.
    std::vector<cell::PlannedTrial> plan;
    const auto full = cell::paperTrainingPlan(0);
    for (size_t i = 0; i < full.size(); i += 3) plan.push_back(full[i]);
    const Dataset dataset = cell::simulatePlan(plan, "screenshot");
    QStringList ids;
    for (const Trial& t : dataset.trials)
        if (t.state && (*t.state == 1 || *t.state == 2 || *t.state == 3 || *t.state == 6)) ids << QString::fromStdString(t.id);
    TrialSelection selection;
    FtPlotWidget overlay;
    overlay.resize(overlaySize);
    overlay.setDataset(&dataset);
    overlay.setSelection(&selection);
    overlay.setMode(FtPlotWidget::Mode::Overlay);
    overlay.setTSpan(2.0);
    for (int c = 0; c < 6; ++c) overlay.setChannelVisible(c, c == 2 || c == 0 || c == 3);
    selection.select(ids);
    overlay.show();
    app.processEvents();
    overlay.grab().save(out.filePath(QStringLiteral("studio-ftplot-overlay%1.png").arg(suffix)));
    std::printf("wrote %s/studio-ftplot-{live,overlay}%s.png (%lld overlaid trials)\n", argv[1], qPrintable(suffix),
                static_cast<long long>(ids.size()));
    return 0;
}
