// SPDX-License-Identifier: Apache-2.0
// snapid-studio's command line: --project, --cell, --urdf, --screenshot [--view] [--after],
// --language, --help, --version.
#pragma once

#include <QString>
#include <QStringList>

namespace snapid::studio {

struct StudioOptions {
    QString projectFolder;        ///< --project DIR (empty: the last project, if any)
    QString cell = QStringLiteral("virtual"); ///< --cell FILE|virtual
    QString urdfFile;             ///< --urdf FILE: another robot in the 3-D view
    QString screenshotFile;       ///< --screenshot FILE: render and exit
    QString screenshotView;       ///< --view NAME: one dock (its objectName) instead of the window
    int screenshotAfter_ms = 500; ///< --after MS: wait this long after the first frame
    bool exitWhenReady = false;   ///< --exit-when-ready (hidden): print the start-up time and exit
    QString language;             ///< --language system|en|ja: this run only (empty: the stored ui/language)
};

struct ParsedCommandLine {
    StudioOptions options;
    bool exitNow = false; ///< --help, --version or an error: print `output` and exit with `exitCode`
    int exitCode = 0;
    QString output;
};

/// Parses `arguments` (argv, the program name first). Never exits the process itself.
ParsedCommandLine parseStudioCommandLine(const QStringList& arguments);

} // namespace snapid::studio
