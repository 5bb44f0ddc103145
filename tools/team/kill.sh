#!/usr/bin/env bash
# Stops what this folder's start.sh started, by the process ids it recorded: SIGTERM first (the
# agent says bye to the server), then SIGKILL for any still running after 2 s.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
states=("$here/.run" "${TMPDIR:-/tmp}/fuzzy-soccer-team-$(id -u)/$(printf '%s' "$here" | md5sum | cut -c1-12)")
ours() {  # still the agent we started, not a process that reused its id
  [[ -r /proc/$1/cmdline ]] && tr '\0' ' ' </proc/"$1"/cmdline | grep -q -- '--players 11'
}
pids=()
for state in "${states[@]}"; do
  [[ -f "$state/pids" ]] || continue
  while read -r pid; do
    [[ "$pid" =~ ^[0-9]+$ ]] && ours "$pid" && pids+=("$pid")
  done <"$state/pids"
  rm -f "$state/pids"
done
[[ ${#pids[@]} -gt 0 ]] || { echo "nothing to stop"; exit 0; }
kill -TERM "${pids[@]}" 2>/dev/null
for _ in $(seq 20); do
  alive=()
  for pid in "${pids[@]}"; do kill -0 "$pid" 2>/dev/null && alive+=("$pid"); done
  [[ ${#alive[@]} -eq 0 ]] && { echo "stopped ${pids[*]}"; exit 0; }
  sleep 0.1
done
kill -KILL "${alive[@]}" 2>/dev/null
echo "stopped ${pids[*]} (killed ${alive[*]})"
