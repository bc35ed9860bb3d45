#!/usr/bin/env bash
# Set up (install what is missing), build, and run every test; GUI tests run offscreen.
set -euo pipefail
cd "$(dirname "$0")"
bash scripts/setup.sh
export QT_QPA_PLATFORM=offscreen
# The storage tests run against SQLite and, through a private throw-away PostgreSQL server
# (scripts/postgres.sh exports HYBRIDCAL_TEST_PG), against PostgreSQL too.
bash scripts/postgres.sh ctest --test-dir build --output-on-failure -j "$(nproc)"
