# tools/lcm-port.bash: sourced by the scripts that start a bus of their own
# (tools/helmsman-run, tools/helmsman-replay, tests/spy/spy_view_test.sh).
#
# lcm_free_port: prints a UDP port for a run's own LCM multicast bus. It lies
# below the kernel's ephemeral range (/proc/sys/net/ipv4/ip_local_port_range,
# 32768-60999 on Debian), from 20000 up: every LCM process's sending socket
# binds an ephemeral port, and a bus port inside that range can be taken by
# one of them (the logger then fails with "bind: Address already in use";
# seen with several sweeps and test suites at once). A port some socket is
# bound to already (ss) is skipped. Should the range start at or below
# 21000, the ports above it are used instead.
lcm_free_port() {
  local lo=32768 hi=60999 first=20000 count port
  if read -r lo hi < /proc/sys/net/ipv4/ip_local_port_range 2>/dev/null; then :; else lo=32768 hi=60999; fi
  if [ "$lo" -gt 21000 ]; then count=$((lo - first)); else first=$((hi + 1)); count=$((65536 - first)); fi
  [ "$count" -gt 0 ] || { first=20000 count=10000; }
  for _ in $(seq 50); do
    port=$((first + (RANDOM * 32768 + RANDOM + $$) % count))
    # awk reads all of ss's output: no early exit, no SIGPIPE under pipefail.
    ss -Hauln 2>/dev/null | awk -v p=":$port" 'substr($4, length($4) - length(p) + 1) == p { f = 1 } END { exit !f }' ||
      break
  done
  echo "$port"
}
