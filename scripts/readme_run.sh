#!/usr/bin/env bash
# What the README and the docs show, run as they are written (a step of .ci/run):
#   - the README's first command (the first line of its first ```sh block) is started exactly as
#     written (the port swapped for a free one only when 8080 is taken), until /readyz answers;
#   - every other ```sh block of README.md, of each page under docs/ and of clients/README.md is
#     run in order, one bash session per file, with `set -e -o pipefail` and curl failing on an
#     error status (`--fail-with-body`), in a scratch directory that sees the repository's files;
#   - every ```python block likewise, with python3 from a venv holding the typed client
#     (clients/python), websocket-client and numpy; a block that reads BAXTER_AUTH_TOKEN is run
#     against a second server started with that token (BAXTER_URL says where).
# Other fences (```json, ```text, ...) are shown, not run. Installs jq (Debian) when missing.
#   scripts/readme_run.sh                 # run everything; "readme: N passed, 0 failed" at the end
#   scripts/readme_run.sh --test-command  # print the README's test command (its second line)
# Traffic goes to 127.0.0.1 only.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD

# The README's first block: the run command, then the test command (comments and blanks skipped).
setup_lines() {
  awk '/^```sh/ {inside = 1; next} inside && /^```/ {exit} inside' README.md | grep -v -E '^\s*(#|$)'
}
if [ "${1:-}" = "--test-command" ]; then
  setup_lines | sed -n 2p
  exit 0
fi
RUN_LINE=$(setup_lines | sed -n 1p)
[ -n "$RUN_LINE" ] || { echo "readme: README.md has no first sh block with a run command" >&2; exit 2; }

if ! command -v jq >/dev/null; then
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq jq >/dev/null
fi
VENV=${VENV:-target/readme-venv}
want=$(cat clients/python/pyproject.toml clients/python/setup.py 2>/dev/null | sha256sum | cut -d' ' -f1)
if [ "$(cat "$VENV/.installed" 2>/dev/null)" != "$want" ]; then
  rm -rf "$VENV"
  python3 -m venv "$VENV"
  "$VENV/bin/pip" install --quiet --disable-pip-version-check websocket-client==1.8.0 numpy==2.2.6 ./clients/python
  echo "$want" >"$VENV/.installed"
fi
VENV=$(cd "$VENV" && pwd)

WORK=$(mktemp -d)
SERVER_PID=
AUTH_PID=
cleanup() {
  if [ -n "$SERVER_PID" ]; then kill -TERM -- "-$SERVER_PID" 2>/dev/null || true; wait "$SERVER_PID" 2>/dev/null || true; fi
  if [ -n "$AUTH_PID" ]; then kill -TERM "$AUTH_PID" 2>/dev/null || true; wait "$AUTH_PID" 2>/dev/null || true; fi
  rm -rf "$WORK"
  rm -rf clients/python/build clients/python/*.egg-info
}
trap cleanup EXIT

port_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }
PORT=8080
if ! port_free 8080; then
  PORT=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
  echo "readme: port 8080 is taken here; the commands use $PORT instead"
fi
swap_port() { if [ "$PORT" = 8080 ]; then cat; else sed -e "s/localhost:8080/localhost:$PORT/g" -e "s/127\.0\.0\.1:8080/127.0.0.1:$PORT/g" -e "s/:8080\b/:$PORT/g"; fi; }

run_line=$(printf '%s\n' "$RUN_LINE" | swap_port)
echo "== the README's first command: $run_line"
setsid bash -c "$run_line" >"$WORK/server.log" 2>&1 &
SERVER_PID=$!
deadline=$((SECONDS + ${READY_TIMEOUT:-1800}))
until curl -sf "http://127.0.0.1:$PORT/readyz" >/dev/null 2>&1; do
  if ! kill -0 "$SERVER_PID" 2>/dev/null || [ $SECONDS -ge $deadline ]; then
    echo "readme: the first command did not serve /readyz on port $PORT" >&2
    tail -n 30 "$WORK/server.log" >&2
    exit 1
  fi
  sleep 0.5
done
echo "readme: /readyz answered on port $PORT"

BIN=${BIN:-target/release/baxter-kinematics}
APORT=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
TOKEN=readme-example-token
RUST_LOG=warn "$BIN" --listen "127.0.0.1:$APORT" --auth-token "$TOKEN" >"$WORK/auth.log" 2>&1 &
AUTH_PID=$!
for _ in $(seq 1 100); do "$BIN" healthcheck --listen "127.0.0.1:$APORT" --timeout-ms 200 >/dev/null 2>&1 && break; sleep 0.1; done

# The scratch directory sees the repository's files (./clients/python, examples/...); what the
# examples write (-o workspace.png) lands in it.
mkdir -p "$WORK/run" "$WORK/blocks"
for entry in "$ROOT"/* "$ROOT"/.[!.]*; do [ -e "$entry" ] && ln -s "$entry" "$WORK/run/$(basename "$entry")"; done

files=(README.md)
for f in docs/*.md; do [ -e "$f" ] && files+=("$f"); done
files+=(clients/README.md)
python3 scripts/lib/doc_blocks.py "$WORK/blocks" "${files[@]}" >"$WORK/blocks.txt"

first_skipped=no
declare -A sessions=()
order=()
while read -r block kind where; do
  file=${where%%:*}
  if [ "$file" = README.md ] && [ "$first_skipped" = no ] && [ "$kind" = sh ]; then
    first_skipped=yes # the set-up commands: run above (and the test command by .ci/run)
    continue
  fi
  swap_port <"$block" >"$block.run"
  # One bash session per file, its blocks in order: sh blocks inline, python blocks as a call.
  script=${sessions[$file]:-}
  if [ -z "$script" ]; then
    script="$WORK/session-$(echo "$file" | tr '/.' '__').sh"
    sessions[$file]=$script
    order+=("$file")
    # curl fails on an error status: --fail-with-body, unless the block already says -f/--fail.
    printf '%s\n' 'set -e -o pipefail' \
      'curl() { local a; for a in "$@"; do case $a in --fail*|-[!-]*f*) command curl "$@"; return; esac; done; command curl --fail-with-body "$@"; }' >"$script"
  fi
  printf 'echo "== %s (%s)"\n' "$where" "$kind" >>"$script"
  if [ "$kind" = sh ]; then
    cat "$block.run" >>"$script"
  elif grep -q BAXTER_AUTH_TOKEN "$block.run"; then
    printf 'BAXTER_URL=http://127.0.0.1:%s BAXTER_AUTH_TOKEN=%s python3 %q\n' "$APORT" "$TOKEN" "$block.run" >>"$script"
  else
    printf 'python3 %q\n' "$block.run" >>"$script"
  fi
  # A newline first: an answer printed without one would hide the mark.
  printf '\necho; echo "-- ok: %s"\n' "$where" >>"$script"
done <"$WORK/blocks.txt"

passed=0
for file in "${order[@]}"; do
  script=${sessions[$file]}
  echo "== $file: its blocks in one bash session"
  if ! (cd "$WORK/run" && PATH="$VENV/bin:$PATH" timeout 900 bash "$script" 2>&1 | tee "$script.log"); then
    passed=$((passed + $(grep -c '^-- ok: ' "$script.log" || true)))
    echo "readme: a block of $file failed (the last '== FILE:LINE' above is the one)" >&2
    echo "readme: $passed passed, 1 failed"
    exit 1
  fi
  passed=$((passed + $(grep -c '^-- ok: ' "$script.log" || true)))
done
echo "readme: $passed passed, 0 failed"
