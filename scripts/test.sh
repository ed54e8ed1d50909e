#!/usr/bin/env bash
# The whole test suite on a fresh machine: installs what is missing, lints, runs pytest.
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v chromium >/dev/null 2>&1; then
    # Debian's chromium for the browser tests (never `playwright install`: it downloads)
    if [ "$(id -u)" = 0 ]; then SUDO=""; else SUDO="sudo"; fi
    $SUDO apt-get update -q
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q chromium
fi
python -m pip install -q -e ".[test]"
python -m ruff check .
python -m pytest "$@"
