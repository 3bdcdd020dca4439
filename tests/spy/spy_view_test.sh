#!/usr/bin/env bash
# tests/spy/spy_view_test.sh BIN_DIR
#
# lcm-spy, as tools/helmsman-spy starts it, opens a message view of a real
# run's world_state_t and a chart of one of its fields without any exception:
# makes a short lock-step run (tools/helmsman-run), then runs SpyViewCheck.java
# under Xvfb, which replays that log to lcm-spy and drives the window with
# java.awt.Robot. Fails on any line of output naming an exception or error.
# Exits 77 (ctest: skipped) only when java or javac is missing.
set -uo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
bin=${1:?usage: spy_view_test.sh BIN_DIR}
bin=$(cd "$bin" && pwd)
SKIP=77
fail() { echo "spy_view_test: FAILED: $*" >&2; exit 1; }

for t in java javac; do
  command -v "$t" >/dev/null || { echo "spy_view_test: SKIPPED: $t missing (apt-get install default-jdk-headless)"; exit $SKIP; }
done
command -v xvfb-run >/dev/null || fail "xvfb-run missing: apt-get install xvfb (tools/bootstrap does)"
cp=$("$root/tools/helmsman-spy" --build-dir "$bin/.." --classpath) || fail "tools/helmsman-spy --classpath"

work=$(mktemp -d "${TMPDIR:-/tmp}/helmsman-spy-test-XXXXXX")
trap 'rc=$?; [ "$rc" = 0 ] && rm -rf "$work" || echo "spy_view_test: files kept in $work" >&2; exit $rc' EXIT

run=$("$root/tools/helmsman-run" "$root/scenarios/default.yaml" --build-dir "$bin/.." --runs-dir "$work" \
  --duration-s 5 --quiet | tail -n 1) || fail "the run that makes the log failed ($run)"
[ -s "$run/run.lcmlog" ] || fail "no log in $run"

. "$root/tools/lcm-port.bash"
port=$(lcm_free_port)
url="udpm://239.255.76.67:$port?ttl=0"
timeout 300 xvfb-run -a -s "-screen 0 1280x1024x24" \
  java -cp "$cp" "$here/SpyViewCheck.java" --lcm-url "$url" --log "$run/run.lcmlog" >"$work/spy.log" 2>&1
rc=$?
cat "$work/spy.log"
[ "$rc" = 0 ] || fail "SpyViewCheck exited with $rc"
if grep -v '^spy_view_check: ' "$work/spy.log" | grep -E 'Exception|Error' >/dev/null; then
  fail "lcm-spy printed an exception or error (above)"
fi
echo "spy_view_test: PASSED"
