#!/usr/bin/env bash
# Run a command with a private, throw-away PostgreSQL server:
#   scripts/postgres.sh COMMAND [ARGS...]
# Starts a server on 127.0.0.1 on a free port with a temporary data directory, exports
# HYBRIDCAL_TEST_PG=postgresql://hybridcal@127.0.0.1:PORT/postgres for COMMAND, and stops the
# server and deletes the directory on exit. Without PostgreSQL binaries the command runs alone
# (the PostgreSQL variants of the storage tests then skip). As root, the server runs as the
# unprivileged 'postgres' user (PostgreSQL refuses to run as root).
set -euo pipefail

bindir="${HYBRIDCAL_PG_BINDIR:-}"
if [ -z "$bindir" ]; then
  for d in /usr/lib/postgresql/*/bin; do
    [ -x "$d/pg_ctl" ] && bindir="$d"
  done
fi
if [ -z "$bindir" ] || [ ! -x "$bindir/initdb" ]; then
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

cleanup() {
  if [ -f "$data/postmaster.pid" ]; then
    "${as_server[@]}" "$bindir/pg_ctl" -D "$data" -m immediate -w stop >/dev/null 2>&1 || true
  fi
  rm -rf "$dir"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

"${as_server[@]}" "$bindir/initdb" -D "$data" -U hybridcal --auth=trust -E UTF8 --no-locale >"$dir/initdb.log" 2>&1 || {
  cat "$dir/initdb.log" >&2
  echo "postgres.sh: initdb failed" >&2
  exit 1
}

port_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }

started=""
for attempt in 1 2 3 4 5 6 7 8; do
  port=$(( 20000 + (RANDOM * 32768 + RANDOM) % 40000 ))
  port_free "$port" || continue
  if "${as_server[@]}" "$bindir/pg_ctl" -D "$data" -l "$dir/server.log" -w -t 30 \
      -o "-c listen_addresses=127.0.0.1 -p $port -k $dir -c fsync=off -c max_connections=200" start >/dev/null 2>&1; then
    started="$port"
    break
  fi
done
if [ -z "$started" ]; then
  cat "$dir/server.log" >&2 2>/dev/null || true
  echo "postgres.sh: could not start PostgreSQL" >&2
  exit 1
fi

export HYBRIDCAL_TEST_PG="postgresql://hybridcal@127.0.0.1:$started/postgres"
echo "postgres.sh: private PostgreSQL at $HYBRIDCAL_TEST_PG" >&2
status=0
"$@" || status=$?
exit $status
