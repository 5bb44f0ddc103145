#!/usr/bin/env bash
# The team folder as a tournament uses it: copied elsewhere, started by its start.sh against a
# real rcssserver with helios-base on the other side, and stopped mid-match by its kill.sh,
# with nothing of ours left running. Live: needs RCSSSERVER and HELIOS (tools/build-helios);
# without them it skips (exit 77), except under CI=true, where it fails.
#   tests/release/test_team_folder.sh BUILD_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
if [[ -z "${RCSSSERVER:-}" || -z "${HELIOS:-}" ]]; then
  [[ "${CI:-}" == true ]] && { echo "FAIL: CI=true but RCSSSERVER or HELIOS is not set: .ci/run builds both" >&2; exit 1; }
  echo "skipped: set RCSSSERVER and HELIOS (tools/build-rcssserver, tools/build-helios) to run this test"
  exit 77
fi
scratch=$(mktemp -d "${TMPDIR:-/tmp}/fs-team-folder.XXXXXX")
groups=()
cleanup() {
  for g in "${groups[@]}"; do kill -KILL -- "-$g" 2>/dev/null || true; done
  rm -rf "$scratch"
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; [[ -f "$scratch/team.log" ]] && tail -20 "$scratch/team.log" >&2; exit 1; }
wait_for() {  # wait_for SECONDS COMMAND...: until the command succeeds
  local until=$((SECONDS + $1)); shift
  until "$@"; do ((SECONDS < until)) || return 1; sleep 0.2; done
}

# the folder as a tournament gets it: copied, with nothing of the build beside it
cp -r "$build/team/fuzzy-soccer" "$scratch/team"
team=$scratch/team

port=$((20000 + RANDOM % 20000))
mkdir -p "$scratch/conf"
mapfile -t options < <(grep -v '^[[:space:]]*#' "$(dirname "$0")/../../server-configs/match.options" | grep -v '^[[:space:]]*$')
(cd "$scratch" && RCSS_CONF_DIR="$scratch/conf" exec setsid stdbuf -oL "$RCSSSERVER" "${options[@]}" "server::port=$port" \
   "server::coach_port=$((port + 1))" "server::olcoach_port=$((port + 2))" >"$scratch/server.log" 2>&1) &
groups+=("$!")
wait_for 10 grep -q "Waiting for players" "$scratch/server.log" || fail "rcssserver did not start: $(cat "$scratch/server.log")"

"$team/start.sh" -h 127.0.0.1 -p "$port" -t FuzzySoccer -l "$scratch" >"$scratch/start.out" || fail "start.sh: $(cat "$scratch/start.out")"
cat "$scratch/start.out"
pid=$(sed -n 's/.*(agent pid \([0-9]*\)).*/\1/p' "$scratch/start.out")
[[ -n "$pid" ]] && kill -0 "$pid" || fail "start.sh named no running agent"
ln -s "$scratch/FuzzySoccer-$port.log" "$scratch/team.log"
joined() { [[ $(grep -c "player (FuzzySoccer [0-9]*) connected" "$scratch/server.log") -eq 11 ]]; }
wait_for 20 joined || fail "our eleven did not all join"

(cd "$HELIOS" && exec setsid ./start.sh -h 127.0.0.1 -p "$port" >"$scratch/helios.log" 2>&1) &
groups+=("$!")
theirs() { [[ $(grep -c "player (HELIOS_base [0-9]*) connected" "$scratch/server.log") -eq 11 ]]; }
wait_for 30 theirs || fail "helios-base did not join"
sleep 3  # the match under way (synch mode: hundreds of cycles)
kill -0 "$pid" || fail "our team stopped before kill.sh"

"$team/kill.sh" >"$scratch/kill.out" || fail "kill.sh: $(cat "$scratch/kill.out")"
cat "$scratch/kill.out"
grep -q "stopped $pid" "$scratch/kill.out" || fail "kill.sh did not stop pid $pid"
wait_for 5 bash -c "! kill -0 $pid 2>/dev/null" || fail "agent $pid still runs after kill.sh"
left=$(pgrep -f "$team/agent" || true)
[[ -z "$left" ]] || fail "still running from the team folder: $left"
grep -q "interrupted: said bye" "$scratch/team.log" || fail "the agent did not say bye: $(tail -3 "$scratch/team.log")"
[[ ! -s "$team/.run/pids" ]] || fail "kill.sh left its record of processes"
"$team/kill.sh" | grep -q "nothing to stop" || fail "a second kill.sh found something to stop"
echo "ok: started by start.sh against helios-base on port $port, stopped by kill.sh, nothing of ours left"
