#!/usr/bin/env bash
# Starts our team of eleven (one agent process, which also joins as the team's online coach)
# against an rcssserver, as RoboCup 2D tournaments start a team from its folder:
#   ./start.sh [-h HOST] [-p PORT] [-P COACH_PORT] [-t TEAM] [-r RULES] [-l LOGDIR]
#   ./start.sh HOST [FOLDER [TEAM]]          (the positional form of older tournament scripts)
# It returns once the agent runs; ./kill.sh stops what it started. The agent's log goes to
# LOGDIR (default: this folder, or the temporary folder when this one is read-only).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
host=localhost port=6000 coach_port="" team=FuzzySoccer rules=$here/team.rules logdir=""
usage() {
  echo "usage: $0 [-h HOST] [-p PORT] [-P COACH_PORT] [-t TEAM] [-r RULES] [-l LOGDIR] | $0 HOST [FOLDER [TEAM]]" >&2
  exit 2
}
if [[ $# -gt 0 && "$1" != -* ]]; then  # positional: host, team folder, team name
  host=$1
  [[ $# -ge 2 ]] && here=$(cd "$2" && pwd) && rules=$here/team.rules
  [[ $# -ge 3 ]] && team=$3
  [[ $# -le 3 ]] || usage
else
  while [[ $# -gt 0 ]]; do
    [[ $# -ge 2 ]] || usage
    case $1 in
      -h | --host) host=$2 ;;
      -p | --port) port=$2 ;;
      -P | --coach-port) coach_port=$2 ;;
      -t | --teamname) team=$2 ;;
      -r | --ruleset) rules=$2 ;;
      -l | --log-dir) logdir=$2 ;;
      *) usage ;;
    esac
    shift 2
  done
fi

# the folder's own agent (a team folder), else the installed one beside share/, else PATH's
agent=$here/agent
[[ -x "$agent" ]] || agent=$here/../../../bin/agent
[[ -x "$agent" ]] || agent=$(command -v agent || true)
[[ -n "$agent" && -x "$agent" ]] || { echo "$0: no agent binary in $here or on PATH" >&2; exit 1; }

# where the started processes are recorded for kill.sh: this folder, or the temporary folder
state=$here/.run
if ! mkdir -p "$state" 2>/dev/null || [[ ! -w "$state" ]]; then
  state=${TMPDIR:-/tmp}/fuzzy-soccer-team-$(id -u)/$(printf '%s' "$here" | md5sum | cut -c1-12)
  mkdir -p "$state"
fi
[[ -n "$logdir" ]] || logdir=$state
mkdir -p "$logdir"

options=(--team "$team" --players 11 --host "$host" --port "$port" --ruleset "$rules")
[[ -f "$here/formation.yaml" ]] && options+=(--formation "$here/formation.yaml")
[[ -n "$coach_port" ]] && options+=(--coach-port "$coach_port")
log=$logdir/$team-$port.log
"$agent" "${options[@]}" >"$log" 2>&1 </dev/null &
pid=$!
echo "$pid" >>"$state/pids"
sleep 0.2
if ! kill -0 "$pid" 2>/dev/null; then
  wait "$pid" || true
  echo "$0: the agent stopped at once:" >&2
  cat "$log" >&2
  exit 1
fi
echo "started team $team (agent pid $pid) on $host:$port; log $log"
