#!/usr/bin/env bash
# The main job: the seed paper's rig dropped with the journal bearing lost,
# Kb = 1e7 N/m, Cb = 1000 N s/m (case C), results and figures in
# results/paper_rig_C/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_dependencies.sh
scripts/build.sh
out=results/paper_rig_C
build/apps/rotordrop run models/cases/C_journal_lost_Kb1e7_Cb1000.xml --out "$out" --plot
echo "main job done: results in $out/"
