#!/usr/bin/env bash
# tests/multihost/two_namespace_run.sh BIN_DIR [SCENARIO] [DURATION_S]
#
# A run whose autonomy processes live on another host, on LCM's own UDP
# multicast. Two Linux network namespaces stand in for two machines, joined
# by a veth pair that carries a multicast route:
#   "sim host":      helmsman_logger and sim_process
#   "autonomy host": one autonomy_process per autonomous ship
# The URL's ttl=1 lets the packets cross that one link (ttl=0, the default,
# keeps them on the machine; checked first). The run must complete, its log
# must hold the COMMAND_<ship> messages that came over the link, and its
# trajectories.csv must be byte-identical to a one-host lock-step run of the
# same scenario (tools/helmsman-run).
#
# Needs root (ip netns); exits 77 (ctest: skipped) with a reason otherwise.
# Namespace, interface and port names are unique per run; the namespaces and
# every started process are removed on any exit.
set -uo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
bin=${1:?usage: two_namespace_run.sh BIN_DIR [SCENARIO] [DURATION_S]}
bin=$(cd "$bin" && pwd)
scenario=${2:-$root/scenarios/default.yaml}
duration_s=${3:-30}
SKIP=77

say() { echo "two_namespace_run: $*"; }
fail() { echo "two_namespace_run: FAILED: $*" >&2; exit 1; }

if [ "$(id -u)" != 0 ]; then
  say "SKIPPED: needs root to create network namespaces (ip netns add); CI runs as root"
  exit $SKIP
fi
command -v ip >/dev/null || fail "ip (iproute2) missing: tools/bootstrap installs it"
command -v python3 >/dev/null || fail "python3 missing (reads the log's channel names)"
for b in sim_process helmsman_logger autonomy_process helmsman_scenario helmsman_export_csv helmsman_lcm_check; do
  [ -x "$bin/$b" ] || fail "$bin/$b missing"
done

# Unique names: pid and a random number, in hex (interface names hold 15 chars).
id=$(printf '%x%04x' $$ $((RANDOM)))
ns_sim="helmsman-sim-$id"
ns_aut="helmsman-aut-$id"
veth_sim="hms$id"
veth_aut="hma$id"
port=$((20000 + (RANDOM * 32768 + RANDOM + $$) % 40000))
work=$(mktemp -d "${TMPDIR:-/tmp}/helmsman-twohost-XXXXXX")

# Namespaces left by a run that was killed (ctest's timeout sends SIGKILL):
# their names end in the hex pid of a test that no longer runs.
for ns in $(ip netns list 2>/dev/null | awk '{print $1}' | grep -E '^helmsman-(sim|aut)-[0-9a-f]{5,}$'); do
  hex=${ns##*-}
  kill -0 "$((16#${hex:0:${#hex}-4}))" 2>/dev/null || ip netns del "$ns" 2>/dev/null
done

pids=()
cleanup() {
  local rc=$?
  for p in "${pids[@]}"; do [ -n "$p" ] && kill -TERM "$p" 2>/dev/null; done
  for p in "${pids[@]}"; do [ -n "$p" ] && wait "$p" 2>/dev/null; done
  ip netns del "$ns_sim" 2>/dev/null
  ip netns del "$ns_aut" 2>/dev/null
  if [ "$rc" = 0 ]; then rm -rf "$work"; else echo "two_namespace_run: files kept in $work" >&2; fi
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# 1. Two "hosts": namespaces with loopback up, a veth pair between them, an
#    address each and a multicast route over the link.
ip netns add "$ns_sim" || fail "ip netns add $ns_sim"
ip netns add "$ns_aut" || fail "ip netns add $ns_aut"
ip link add "$veth_sim" netns "$ns_sim" type veth peer name "$veth_aut" netns "$ns_aut" \
  || fail "ip link add veth pair $veth_sim/$veth_aut"
setup_host() {  # NS IFACE ADDRESS
  ip -n "$1" link set lo up &&
    ip -n "$1" link set "$2" multicast on &&
    ip -n "$1" link set "$2" up &&
    ip -n "$1" addr add "$3/24" dev "$2" &&
    ip -n "$1" route add 224.0.0.0/4 dev "$2"
}
setup_host "$ns_sim" "$veth_sim" 10.76.67.1 || fail "setting up $ns_sim"
setup_host "$ns_aut" "$veth_aut" 10.76.67.2 || fail "setting up $ns_aut"
say "namespaces $ns_sim ($veth_sim 10.76.67.1) and $ns_aut ($veth_aut 10.76.67.2), port $port"

# Channel name -> number of events, of an LCM log (sync word, event number,
# timestamp, channel length, data length, channel, data).
log_channels() {
  python3 - "$1" <<'PY'
import collections, struct, sys
counts = collections.Counter()
with open(sys.argv[1], "rb") as f:
    data = f.read()
i = 0
while i + 28 <= len(data):
    sync, _, _, clen, dlen = struct.unpack(">IqqII", data[i:i + 28])
    if sync != 0xEDA1DA01:
        sys.exit("bad sync word at byte %d" % i)
    counts[data[i + 28:i + 28 + clen].decode()] += 1
    i += 28 + clen + dlen
for name, n in sorted(counts.items()):
    print(name, n)
PY
}

# 2. The default ttl=0 keeps every packet on its machine: a logger on the
#    autonomy host records nothing of what the sim host publishes; with ttl=1
#    (the control) it does.
probe() {  # TTL: sets probe_n, the number of events the autonomy host recorded
  local u="udpm://239.255.76.67:$port?ttl=$1" out="$work/probe_ttl$1"
  ip netns exec "$ns_aut" "$bin/helmsman_logger" --output "$out.lcmlog" --lcm-url "$u" \
    --exit-with-parent --ready-file "$out.ready" --quiet 2>"$out.log" &
  local p=$!
  pids+=("$p")
  for _ in $(seq 100); do [ -e "$out.ready" ] && break; sleep 0.05; done
  [ -e "$out.ready" ] || fail "the probe logger did not start: $(cat "$out.log")"
  ip netns exec "$ns_sim" "$bin/helmsman_lcm_check" --lcm-url "$u" >/dev/null \
    || fail "LCM with ttl=$1 does not work inside $ns_sim"
  sleep 0.5
  kill -TERM "$p"; wait "$p" 2>/dev/null
  pids=("${pids[@]/$p}")
  probe_n=$(log_channels "$out.lcmlog" | awk '{n += $2} END {print n + 0}')
}
probe 0; n0=$probe_n
probe 1; n1=$probe_n
[ "$n0" = 0 ] || fail "with ttl=0, $n0 messages left the sim host"
[ "$n1" -gt 0 ] || fail "with ttl=1, no message crossed the link (the multicast route over $veth_sim?)"
say "ttl=0: nothing reached the other namespace; ttl=1: $n1 message(s) did"

# 3. The two-host run, ttl=1: the same commands as tools/helmsman-run, split
#    over the two namespaces.
url="udpm://239.255.76.67:$port?ttl=1&recv_buf_size=8388608"
run_id="twohost-$id"
dir="$work/twohost"
mkdir -p "$dir"
mapfile -t autonomous < <("$bin/helmsman_scenario" ships "$scenario" --control autonomous)
[ ${#autonomous[@]} -gt 0 ] || fail "$scenario has no autonomous ship"

ip netns exec "$ns_sim" "$bin/helmsman_logger" --output "$dir/run.lcmlog" --lcm-url "$url" --exit-with-parent \
  --ack-run-id "$run_id" --stop-on-run-end --ready-file "$dir/.logger_ready" --quiet 2>"$dir/logger.log" &
logger_pid=$!
pids+=("$logger_pid")
for _ in $(seq 100); do [ -e "$dir/.logger_ready" ] && break; sleep 0.05; done
[ -e "$dir/.logger_ready" ] || fail "the logger did not start: $(cat "$dir/logger.log")"
aut_pids=()
for ship in "${autonomous[@]}"; do
  ip netns exec "$ns_aut" "$bin/autonomy_process" --ship "$ship" --lcm-url "$url" --run-id "$run_id" \
    --exit-with-parent >"$dir/autonomy_$ship.log" 2>&1 &
  pids+=($!)
  aut_pids+=($!)
done
say "run $run_id: sim_process and logger in $ns_sim, autonomy (${autonomous[*]}) in $ns_aut, $url"
ip netns exec "$ns_sim" "$bin/sim_process" --scenario "$scenario" --lcm-url "$url" --run-id "$run_id" \
  --exit-with-parent --wait-for-logger --duration-s "$duration_s" >"$dir/sim.log" 2>&1 &
sim_pid=$!
pids+=("$sim_pid")
wait "$sim_pid"  # in the background, so that a signal ends the test at once
sim_rc=$?
[ "$sim_rc" = 0 ] || fail "sim_process exited with $sim_rc: $(tail -n 5 "$dir/sim.log")"
# The logger and the autonomy processes end by themselves on RUN_END.
for p in "$logger_pid" "${aut_pids[@]}"; do
  for _ in $(seq 200); do kill -0 "$p" 2>/dev/null || break; sleep 0.05; done
  kill -0 "$p" 2>/dev/null && fail "process $p did not stop after RUN_END"
  wait "$p" || fail "process $p exited with $? (see $dir/*.log)"
done
pids=()
tx=$(ip -n "$ns_aut" -s -j link show "$veth_aut" | python3 -c 'import json,sys; print(json.load(sys.stdin)[0]["stats64"]["tx"]["packets"])')
say "the autonomy namespace sent $tx packets over $veth_aut"

# 4. The log holds every autonomous ship's commands, which only the other
#    namespace can have sent.
log_channels "$dir/run.lcmlog" >"$dir/channels.txt" || fail "cannot read $dir/run.lcmlog"
ticks=$(awk '$1 == "WORLD_STATE" {print $2}' "$dir/channels.txt")
for ship in "${autonomous[@]}"; do
  n=$(awk -v c="COMMAND_$ship" '$1 == c {print $2}' "$dir/channels.txt")
  [ "${n:-0}" -gt 0 ] || fail "no COMMAND_$ship in the log: the other namespace was not heard ($(tr '\n' ' ' <"$dir/channels.txt"))"
  say "log: $n COMMAND_$ship from $ns_aut, ${ticks:-0} WORLD_STATE"
done
[ "$tx" -gt 0 ] || fail "no packet left $ns_aut"

# 5. Byte-identical to the one-host run (ttl=0, all processes on this machine).
"$bin/helmsman_export_csv" "$dir/run.lcmlog" -o "$dir/trajectories.csv" || fail "export of the two-host run"
one=$("$root/tools/helmsman-run" "$scenario" --build-dir "$bin/.." --runs-dir "$work/onehost" \
  --duration-s "$duration_s" --quiet | tail -n 1) || fail "the one-host run failed ($one)"
[ -f "$one/trajectories.csv" ] || fail "the one-host run wrote no trajectories.csv ($one)"
if ! cmp "$one/trajectories.csv" "$dir/trajectories.csv"; then
  diff "$one/trajectories.csv" "$dir/trajectories.csv" | head -n 10 >&2
  grep -h -i warn "$dir/sim.log" "$one/sim.log" | head -n 10 >&2
  fail "trajectories.csv differs between the one-host and the two-host run"
fi
say "trajectories.csv byte-identical to the one-host run ($(wc -l <"$dir/trajectories.csv") lines, $(sha256sum <"$dir/trajectories.csv" | cut -c1-16))"
say "PASSED"
