#!/usr/bin/env bash
# Every program of the build (BIN_DIR) and every script of tools/ answers
# --help with exit 0, a "usage:" line, and text only: no line of shell code
# (the scripts once printed fixed line ranges of themselves) and no
# benchmark or run started instead.
# usage: help_test.sh BIN_DIR SOURCE_DIR
set -uo pipefail
bin_dir=$1 src=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fail=0 count=0
# Lines that are code, not help: a shell option line, a variable set from a
# command, a case arm's end, a block's end, a shebang.
code_re='(^|[[:space:]])set -[a-z]*[eu]|pipefail|^[[:space:]]*[a-z_]+=\$\(|;;[[:space:]]*$|^[[:space:]]*(fi|esac|done|then)[[:space:]]*$|^#!'
check() {  # NAME CMD...
  local name=$1
  shift
  count=$((count + 1))
  local log="$out/$count.txt"
  timeout 60 "$@" --help >"$log" 2>&1
  local rc=$?
  local why=""
  [ "$rc" = 0 ] || why="exit $rc"
  grep -qiE '^usage:' "$log" || why="${why:+$why; }no line starting with 'usage:'"
  if grep -qE "$code_re" "$log"; then
    why="${why:+$why; }shell code: $(grep -E "$code_re" "$log" | head -1)"
  fi
  if [ -n "$why" ]; then
    echo "FAIL $name --help: $why"
    sed 's/^/    /' "$log" | head -20
    fail=$((fail + 1))
  fi
}
programs=0
for exe in "$bin_dir"/*; do
  [ -f "$exe" ] && [ -x "$exe" ] || continue
  name=$(basename "$exe")
  case "$name" in test_*|*.jar|*.sh) continue ;; esac
  programs=$((programs + 1))
  check "$name" "$exe"
done
scripts=0
for s in "$src"/tools/helmsman-* "$src"/tools/bootstrap; do
  scripts=$((scripts + 1))
  check "tools/$(basename "$s")" bash "$s"
done
# The parsers moved onto common/cli.h: a mistake is one line naming it, exit 2.
bad() {  # EXPECTED_TEXT CMD...
  local want=$1
  shift
  count=$((count + 1))
  local log="$out/$count.txt"
  timeout 60 "$@" >"$log" 2>&1
  local rc=$?
  if [ "$rc" != 2 ] || ! grep -qF -- "$want" "$log"; then
    echo "FAIL $*: exit $rc (want 2), output lacks '$want':"
    sed 's/^/    /' "$log" | head -5
    fail=$((fail + 1))
  fi
}
bad "--bogus: unknown option" "$bin_dir/helmsman_export_csv" LOG --bogus
bad "-x: unknown option" "$bin_dir/helmsman_export_csv" LOG -x
bad "more than one LOG" "$bin_dir/helmsman_export_csv" A B
bad "--output: missing value" "$bin_dir/helmsman_export_csv" LOG -o
bad "no LOG given" "$bin_dir/helmsman_plot" -o x.svg
bad "no output given" "$bin_dir/helmsman_plot" LOG
bad "--history needs a time > 0" "$bin_dir/helmsman_plot" LOG -o x.svg --history 0
bad "--at: not a time: 'x'" "$bin_dir/helmsman_plot" LOG -o x.svg --at 1 --at x
bad "--run-id: given more than once" "$bin_dir/sim_process" --scenario a.yaml --run-id a --run-id b
bad "--bogus: unknown option" "$bin_dir/sim_process" --bogus
[ -x "$bin_dir/helmsman_bench_sim_step" ] && bad "TICKS: expected a whole number" "$bin_dir/helmsman_bench_sim_step" 0

echo "$programs programs, $scripts scripts: $((count - fail)) passed, $fail failed"
[ "$programs" -ge 10 ] || { echo "FAIL: only $programs programs in $bin_dir"; exit 1; }
[ "$fail" = 0 ]
