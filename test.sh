#!/usr/bin/env bash
# Set up (install what is missing), build, and run every test; GUI tests run offscreen.
# Idempotent; runs as a user or as root (CI: root, CI=true, no stdin).
set -euo pipefail
cd "$(dirname "$0")"
bash scripts/setup.sh
export QT_QPA_PLATFORM=offscreen
# The storage tests run against SQLite and, through a private throw-away PostgreSQL server
# (scripts/postgres.sh exports HYBRIDCAL_TEST_PG), against PostgreSQL too. PostgreSQL is
# required: without a server the script fails, and a storage test without HYBRIDCAL_TEST_PG
# fails instead of skipping.
export HYBRIDCAL_REQUIRE_PG=1
bash scripts/postgres.sh ctest --test-dir build --output-on-failure --no-tests=error -j "$(nproc)"
