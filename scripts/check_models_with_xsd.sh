#!/usr/bin/env bash
# Validates XML models against models/rotordrop-model.xsd with xmllint.
#   bash scripts/check_models_with_xsd.sh [MODEL.xml...]
# Without arguments: every shipped model (models/**/*.xml). Exits non-zero
# when a model is invalid. The reader checks more than the XSD can (ranges
# in SI, references, includes); this is what an editor or a CI can check
# without building rotordrop. The ctest ModelXsd.EveryShippedModelIsValid
# does the same.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
command -v xmllint >/dev/null || bash "$root/scripts/install_dependencies.sh"
if (($# == 0)); then
  mapfile -d '' models < <(find "$root/models" -name '*.xml' -type f -print0 | sort -z)
  set -- "${models[@]}"
fi
xmllint --noout --schema "$root/models/rotordrop-model.xsd" "$@"
