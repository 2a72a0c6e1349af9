#!/usr/bin/env bash
# The main job on the built-in default: parse and print a few formulas.
set -euo pipefail
cottl=${1:-build/bin/cottl}
"$cottl" --help
