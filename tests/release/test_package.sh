#!/usr/bin/env bash
# The .deb as a user gets it: CPack builds it from this build folder, it is unpacked into a
# scratch root, and from an empty folder there the installed binaries answer --version, find
# their shipped data and run the main job (thesis Table 5), whose run folder then resumes alone.
#   tests/release/test_package.sh BUILD_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
scratch=$(mktemp -d "${TMPDIR:-/tmp}/fs-package.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

(cd "$build" && cpack -G DEB -B "$scratch/out" >"$scratch/cpack.log" 2>&1) || { cat "$scratch/cpack.log" >&2; fail "cpack"; }
deb=$(find "$scratch" -path '*out/fuzzy-soccer_*.deb' | head -1)
[[ -n "$deb" ]] || fail "cpack made no .deb: $(cat "$scratch/cpack.log")"
echo "package: $(basename "$deb") ($(du -k "$deb" | cut -f1) kB)"
dpkg-deb --field "$deb" Package Version Depends
depends=$(dpkg-deb --field "$deb" Depends)
[[ "$depends" == *libyaml-cpp* ]] || fail "Depends does not name yaml-cpp: $depends"

root=$scratch/root
dpkg-deb -x "$deb" "$root"
for f in usr/bin/agent usr/bin/trainer usr/bin/simplesoccer usr/share/fuzzy-soccer/team/start.sh \
         usr/share/fuzzy-soccer/team/kill.sh; do
  [[ -x "$root/$f" ]] || fail "$f is not an executable in the package"
done
for f in usr/share/fuzzy-soccer/rulesets/table5-champion.rules usr/share/fuzzy-soccer/rulesets/membership/robocup.yaml \
         usr/share/fuzzy-soccer/server-configs/formation-442.yaml usr/share/fuzzy-soccer/server-configs/match.options \
         usr/share/fuzzy-soccer/trainer/configs/chapter4/table5.yaml usr/share/fuzzy-soccer/simplesoccer/config/calibrated.yaml \
         usr/share/fuzzy-soccer/team/team.rules usr/share/doc/fuzzy-soccer/README.md usr/share/doc/fuzzy-soccer/copyright; do
  [[ -f "$root/$f" ]] || fail "$f is missing from the package"
done

version=$(sed -n 's/^project(fuzzy-soccer VERSION \([0-9.]*\).*/\1/p' "$(dirname "$0")/../../CMakeLists.txt")
for b in agent trainer simplesoccer; do
  line=$("$root/usr/bin/$b" --version)
  echo "$line"
  [[ "$line" == "$b $version (git "* ]] || fail "$b --version says '$line'"
done

# From an empty folder, with no source tree in sight: data paths resolve to the installed data.
mkdir "$scratch/work"
cd "$scratch/work"
unset FUZZY_SOCCER_DATA
"$root/usr/bin/trainer" evolve --config trainer/configs/chapter4/table5.yaml --out table5 >log 2>&1 ||
  { cat log >&2; fail "the main job failed from the package"; }
tail -1 log
[[ -f table5/best.rules && -f table5/trials.csv && -f table5/average.svg ]] || fail "the run folder is incomplete"
[[ $(wc -l <table5/trials.csv) -eq 21 ]] || fail "trials.csv does not hold 20 trials"
"$root/usr/bin/trainer" play --ruleset rulesets/table5-champion.rules --games 20 >play.log 2>&1 ||
  { cat play.log >&2; fail "trainer play of a shipped rule set"; }
grep -q "^20 games: " play.log || fail "play printed no summary: $(cat play.log)"
"$root/usr/bin/trainer" play --ruleset table5/best.rules --games 5 >/dev/null 2>&1 || fail "the run's best.rules does not play"
"$root/usr/bin/simplesoccer" demo --config simplesoccer/config/default.yaml --replay demo.replay >/dev/null ||
  fail "simplesoccer demo with the installed config"
echo "ok: the package installs, answers --version and runs the main job from $root"
