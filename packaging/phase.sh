# Sourced by packaging/run-tests.sh and packaging/run-reliability.sh: runs one CI phase, times it
# and prints one summary line for it; the first failing phase ends the script with its exit code
# after printing the summary of every phase so far.
#   run_phase "NAME" COMMAND [ARGS...]
# Summary lines: "phase NAME: ok|FAILED (exit N)  wall W s  CPU C s" where CPU is the user+sys
# time of the phase's processes (bash's `time`), so a loaded machine shows as wall >> CPU.
# Nested scripts share one summary through SINS_PHASE_LOG.
if [[ -z "${SINS_PHASE_LOG:-}" ]]; then
  SINS_PHASE_LOG=$(mktemp -t sins-phases.XXXXXX)
  export SINS_PHASE_LOG
fi

print_phase_summary() {
  echo "== summary (load average now: $(cut -d' ' -f1-3 /proc/loadavg))"
  cat "$SINS_PHASE_LOG"
}

run_phase() {
  local name=$1
  shift
  local times rc=0 wall user sys line
  times=$(mktemp -t sins-phase-time.XXXXXX)
  echo "== ${name}"
  local TIMEFORMAT='%R %U %S'
  # The command's stderr goes to ours (fd 4); only the `time` report goes to $times.
  { time "$@" 2>&4 4>&-; } 4>&2 2>"$times" || rc=$?
  read -r wall user sys <"$times" || true
  rm -f "$times"
  line=$(awk -v n="$name" -v rc="$rc" -v w="${wall:-0}" -v u="${user:-0}" -v s="${sys:-0}" \
    'BEGIN { printf "phase %-24s %-16s wall %6.0f s  CPU %6.0f s", n ":", \
             (rc == 0 ? "ok" : "FAILED (exit " rc ")"), w, u + s }')
  echo "$line" | tee -a "$SINS_PHASE_LOG"
  if ((rc != 0)); then
    print_phase_summary
    exit "$rc"
  fi
}
