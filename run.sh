#!/usr/bin/env bash
# Set up (install what is missing), build, and start the HybridCal workstation on its embedded
# SQLite database. Extra arguments go to the executable (e.g. ./run.sh fk --joints 0,0,0,0,0).
set -euo pipefail
cd "$(dirname "$0")"
bash scripts/setup.sh
if [ $# -eq 0 ] && [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ]; then
  echo "run.sh: no display found; starting the workstation under xvfb-run" >&2
  exec xvfb-run -a build/bin/hybridcal
fi
exec build/bin/hybridcal "$@"
