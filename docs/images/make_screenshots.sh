#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# Regenerates the README's screenshot, docs/images/studio.png, and the user guide's window and
# trial-browser screenshots (studio-window.png, studio-trialbrowser.png): the Studio on a project
# with an 81-trial virtual-cell campaign and a deployed model, under Xvfb.
# Usage (from the repository root, after the build): sh docs/images/make_screenshots.sh [BUILD_DIR]
# The other images of docs/ are made by the views' screenshot tools and the GUI tests
# (docs/user-guide.md says which) and by `snapid plot` (docs/virtual-cell.md, "Plots").
set -eu
build=${1:-build/release}
snapid=$build/app/cli/snapid
studio=$build/app/studio/snapid-studio
images=$(dirname "$0")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

project=$work/four-hook-box
"$snapid" simulate -o "$project/datasets/grid" --name "paper grid" 2>/dev/null
"$snapid" simulate -o "$project/datasets/valid" --plan random --count 20 --seed 7 --name validation 2>/dev/null
echo '{"format": "snapid-project", "version": 1, "name": "Four-hook box, virtual cell", "active_dataset": "grid"}' \
    > "$project/project.json"
"$snapid" train "$project/datasets/grid" -o "$work/grid.model.json" >/dev/null 2>&1
"$snapid" models --project "$project" deploy "$work/grid.model.json" --validate valid \
    --note "81-trial grid" --force >/dev/null 2>&1

# A fresh settings folder, so the saved layout of whoever runs this does not show.
export XDG_CONFIG_HOME="$work/config"
shoot() {
    xvfb-run -a -s "-screen 0 1600x1000x24" "$studio" --project "$project" --screenshot "$@"
}
shoot "$images/studio.png" --after 2500
shoot "$images/studio-window.png" --after 2500
shoot "$images/studio-trialbrowser.png" --view trialBrowser --after 500
ls -l "$images/studio.png" "$images/studio-window.png" "$images/studio-trialbrowser.png"
