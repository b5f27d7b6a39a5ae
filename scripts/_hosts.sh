# Simulated hosts for `scripts/bench hosts` (sourced, not run): one network namespace per MPI
# rank, each with a veth pair whose other end sits on a bridge in a separate "switch" namespace,
# so the ranks' addresses (10.77.0.1 ... 10.77.0.N) exist only inside the namespaces this file
# creates. Each veth end is shaped with tbf to the link rate under test. Open MPI reaches the
# namespaces through psl_hosts_agent, an rsh agent that enters the host's namespace instead of
# using ssh; mpirun itself runs inside the first host's namespace.
#
#   psl_hosts_up N        create psl_sw and psl_h0 ... psl_h<N-1>, write $PSL_HOSTS_DIR/hostfile
#   psl_hosts_shape GBIT  shape every link (both ends) to GBIT Gbit/s with tbf; 0 removes it
#   psl_hosts_run NP PROGRAM ARGS...
#                         PROGRAM on NP ranks across the first NP namespaces (mpirun, DISPLAY
#                         and LP_NUM_THREADS passed on), killed after $PSL_HOSTS_TIMEOUT seconds
#                         (default 900); a launch that hangs is tried again
#   psl_hosts_down        remove everything (also called on exit once psl_hosts_up ran)
PSL_HOSTS_NET=10.77.0
export PSL_HOSTS_DIR=${PSL_HOSTS_DIR:-/tmp/psl-hosts.$$}
PSL_HOSTS_N=0

psl_hosts_down() {
  local ns
  for ns in $(ip netns list 2>/dev/null | awk '/^psl_(h[0-9]+|sw)( |$)/ {print $1}'); do
    ip netns pids "$ns" 2>/dev/null | xargs -r kill -9 2>/dev/null || true
    ip netns del "$ns" 2>/dev/null || true
  done
  rm -rf "$PSL_HOSTS_DIR"
}

psl_hosts_up() {
  local n=$1 i
  [ "$(id -u)" = 0 ] || psl_fail "simulated hosts need root (ip netns)"
  psl_hosts_down
  trap psl_hosts_down EXIT
  trap 'exit 130' INT TERM
  mkdir -p "$PSL_HOSTS_DIR"
  ip netns add psl_sw
  ip -n psl_sw link add pslbr0 type bridge
  ip -n psl_sw link set pslbr0 up
  ip -n psl_sw link set lo up
  : >"$PSL_HOSTS_DIR/hostfile"
  for i in $(seq 0 $((n - 1))); do
    ip netns add "psl_h$i"
    ip link add "psl_v$i" netns "psl_h$i" type veth peer "psl_p$i" netns psl_sw
    ip -n psl_sw link set "psl_p$i" master pslbr0 up
    ip -n "psl_h$i" link set lo up
    ip -n "psl_h$i" addr add "$PSL_HOSTS_NET.$((i + 1))/24" dev "psl_v$i"
    ip -n "psl_h$i" link set "psl_v$i" up
    echo "$PSL_HOSTS_NET.$((i + 1)) slots=1" >>"$PSL_HOSTS_DIR/hostfile"
  done
  # the rsh agent: "agent [ssh options] HOST COMMAND...": runs COMMAND in HOST's namespace
  cat >"$PSL_HOSTS_DIR/agent" <<AGENT
#!/bin/sh
while [ \$# -gt 0 ]; do case "\$1" in -*) shift ;; *) break ;; esac; done
host=\$1; shift
exec ip netns exec "psl_h\$((\${host##*.} - 1))" /bin/sh -c "\$*"
AGENT
  chmod +x "$PSL_HOSTS_DIR/agent"
  # every rank says it started (psl_hosts_run's check of the launch)
  cat >"$PSL_HOSTS_DIR/rank" <<'RANK'
#!/bin/sh
: >"$PSL_HOSTS_DIR/started.$OMPI_COMM_WORLD_RANK"
exec "$@"
RANK
  chmod +x "$PSL_HOSTS_DIR/rank"
  PSL_HOSTS_N=$n
}

psl_hosts_shape() {
  local gbit=$1 i dev ns burst
  # burst: what the link may send back to back, 100 us at the link rate but at least one 64 KiB
  # GSO segment (veth passes segments of up to 64 KiB; tbf splits larger ones)
  burst=$(awk -v g="$gbit" 'BEGIN { b = g * 1e9 / 8 * 100e-6; if (b < 65536) b = 65536; printf "%d", b }')
  for i in $(seq 0 $((PSL_HOSTS_N - 1))); do
    for dev in "psl_h$i:psl_v$i" "psl_sw:psl_p$i"; do
      ns=${dev%%:*}
      if [ "$gbit" = 0 ]; then
        tc -n "$ns" qdisc del dev "${dev#*:}" root 2>/dev/null || true
      else
        tc -n "$ns" qdisc replace dev "${dev#*:}" root tbf rate "${gbit}gbit" burst "$burst" \
          latency 50ms
      fi
    done
  done
}

# Kills whatever runs inside the namespaces (a failed launch's daemons).
psl_hosts_kill() {
  local ns
  for ns in $(ip netns list 2>/dev/null | awk '/^psl_h[0-9]+( |$)/ {print $1}'); do
    ip netns pids "$ns" 2>/dev/null | xargs -r kill -9 2>/dev/null || true
  done
}

psl_hosts_run() {
  local np=$1 try pid started rc
  shift
  head -n "$np" "$PSL_HOSTS_DIR/hostfile" >"$PSL_HOSTS_DIR/hostfile.$np"
  for try in 1 2 3; do
    rm -f "$PSL_HOSTS_DIR"/started.*
    # (in a session of its own: mpirun signals its launch agents' process groups)
    ip netns exec psl_h0 setsid -w timeout "${PSL_HOSTS_TIMEOUT:-900}" mpirun --allow-run-as-root \
      --hostfile "$PSL_HOSTS_DIR/hostfile.$np" -np "$np" \
      --mca plm_rsh_agent "$PSL_HOSTS_DIR/agent" --mca plm_rsh_no_tree_spawn 1 \
      --mca oob_tcp_if_include "$PSL_HOSTS_NET.0/24" --mca btl tcp,self \
      --mca btl_tcp_if_include "$PSL_HOSTS_NET.0/24" \
      -x DISPLAY -x LP_NUM_THREADS -x PSL_HOSTS_DIR "$PSL_HOSTS_DIR/rank" "$@" </dev/null &
    pid=$!
    # Open MPI's rsh launch now and then never hears back from one daemon (seen about once in a
    # dozen launches here, at any link rate): a launch whose ranks have not all started within
    # 30 s is killed and tried again
    for _ in $(seq 300); do
      started=$(find "$PSL_HOSTS_DIR" -name 'started.*' | wc -l)
      [ "$started" -ge "$np" ] && break
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.1
    done
    if [ "$started" -lt "$np" ] && kill -0 "$pid" 2>/dev/null; then
      echo "simulated hosts: launch $try of $np ranks hung ($started started), retrying" >&2
      kill "$pid" 2>/dev/null || true
      wait "$pid" 2>/dev/null || true
      psl_hosts_kill
      continue
    fi
    rc=0
    wait "$pid" || rc=$?
    return $rc
  done
  return 1
}
