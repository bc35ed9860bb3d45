#!/usr/bin/env bash
# Run a command with a private, throw-away PostgreSQL server:
#   scripts/postgres.sh COMMAND [ARGS...]
# Starts a server on 127.0.0.1 (TCP only, no Unix socket) on a free port in 20000-32767 with a
# temporary data directory, exports HYBRIDCAL_TEST_PG=postgresql://hybridcal@127.0.0.1:PORT/postgres
# for COMMAND, and stops the server and deletes the directory on exit. As root, the server runs
# as the unprivileged 'postgres' user (PostgreSQL refuses to run as root).
#
# Without PostgreSQL server binaries the command runs alone (the PostgreSQL variants of the
# storage tests then skip) -- unless PostgreSQL is required: CI=true or HYBRIDCAL_REQUIRE_PG=1.
# Then this script fails, and it exports HYBRIDCAL_REQUIRE_PG=1 so that a storage test without
# HYBRIDCAL_TEST_PG fails instead of skipping.
set -euo pipefail

require=0
if [ "${CI:-}" = "true" ] || [ "${HYBRIDCAL_REQUIRE_PG:-}" = "1" ]; then
  require=1
  export HYBRIDCAL_REQUIRE_PG=1
fi

bindir="${HYBRIDCAL_PG_BINDIR:-}"
if [ -z "$bindir" ]; then
  # The newest installed major version (sort -V: 9.6 < 10 < 15).
  newest="$(ls -d /usr/lib/postgresql/*/bin 2>/dev/null | sort -V | tail -n 1 || true)"
  [ -n "$newest" ] && [ -x "$newest/pg_ctl" ] && bindir="$newest"
fi
if [ -z "$bindir" ] || [ ! -x "$bindir/initdb" ] || [ ! -x "$bindir/pg_ctl" ]; then
  if [ "$require" = 1 ]; then
    echo "postgres.sh: no PostgreSQL server binaries found (install the Debian package 'postgresql'," \
         "or set HYBRIDCAL_PG_BINDIR); PostgreSQL is required here (CI=true or HYBRIDCAL_REQUIRE_PG=1)" >&2
    exit 1
  fi
  echo "postgres.sh: no PostgreSQL server binaries found; running without HYBRIDCAL_TEST_PG" >&2
  exec "$@"
fi

as_server=()
if [ "$(id -u)" -eq 0 ]; then
  id -u postgres >/dev/null 2>&1 || useradd --system --no-create-home --shell /usr/sbin/nologin postgres
  as_server=(runuser -u postgres --)
fi

dir="$(mktemp -d "${TMPDIR:-/tmp}/hybridcal-pg.XXXXXX")"
chmod 755 "$dir"
[ ${#as_server[@]} -eq 0 ] || chown postgres "$dir"
data="$dir/data"
log="$dir/server.log"

cleanup() {
  if [ -f "$data/postmaster.pid" ]; then
    "${as_server[@]}" "$bindir/pg_ctl" -D "$data" -m immediate -w stop >/dev/null 2>&1 || true
  fi
  rm -rf "$dir"
}
trap cleanup EXIT
# On HUP/INT/TERM: stop the command, clean up (EXIT trap), and exit 128 + the signal's number,
# as a shell reports a command killed by that signal.
child=""
on_signal() {
  if [ -n "$child" ]; then
    kill -TERM "$child" 2>/dev/null || true
    wait "$child" 2>/dev/null || true
  fi
  exit "$1"
}
trap 'on_signal 129' HUP
trap 'on_signal 130' INT
trap 'on_signal 143' TERM

"${as_server[@]}" "$bindir/initdb" -D "$data" -U hybridcal --auth=trust -E UTF8 --no-locale >"$dir/initdb.log" 2>&1 || {
  tail -n 30 "$dir/initdb.log" >&2
  echo "postgres.sh: initdb failed" >&2
  exit 1
}

port_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }

started=""
for attempt in 1 2 3 4 5 6 7 8; do
  port=$(( 20000 + RANDOM % 12768 )) # 20000-32767
  port_free "$port" || continue
  rm -f "$log" # the server (maybe another user) creates it afresh
  # unix_socket_directories='' : TCP only, so no socket path (with spaces or not) is involved.
  if "${as_server[@]}" "$bindir/pg_ctl" -D "$data" -l "$log" -w -t 30 \
      -o "-c listen_addresses=127.0.0.1 -p $port -c unix_socket_directories='' -c fsync=off -c max_connections=200" \
      start >"$dir/pg_ctl.out" 2>&1; then
    started="$port"
    break
  fi
  # Another process took the port between the check and the start: try another one. Any other
  # failure would only repeat.
  grep -q "could not bind" "$log" "$dir/pg_ctl.out" 2>/dev/null || break
  "${as_server[@]}" "$bindir/pg_ctl" -D "$data" -m immediate -w stop >/dev/null 2>&1 || true
done
if [ -z "$started" ]; then
  echo "postgres.sh: could not start PostgreSQL ($bindir); the end of its log:" >&2
  tail -n 30 "$log" >&2 2>/dev/null || tail -n 30 "$dir/pg_ctl.out" >&2 2>/dev/null || true
  exit 1
fi

export HYBRIDCAL_TEST_PG="postgresql://hybridcal@127.0.0.1:$started/postgres"
echo "postgres.sh: private PostgreSQL $("$bindir/pg_ctl" --version | awk '{print $3}') at $HYBRIDCAL_TEST_PG" >&2
# In the background (stdin kept) so that a signal to this script is handled at once.
"$@" <&0 &
child=$!
status=0
wait "$child" || status=$?
child=""
exit $status
