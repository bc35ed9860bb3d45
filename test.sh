#!/usr/bin/env bash
# Set up (install what is missing), build, and run every test; GUI tests run offscreen.
set -euo pipefail
cd "$(dirname "$0")"
bash scripts/setup.sh
export QT_QPA_PLATFORM=offscreen
ctest --test-dir build --output-on-failure -j "$(nproc)"
