# SPDX-License-Identifier: Apache-2.0
# Sourced by the resume tests. kill_and_resume SHATTER DECK DIR THREADS WAIT: runs DECK into DIR
# on THREADS threads, kills it with SIGKILL WAIT seconds after its first checkpoint appears,
# checks that it was killed before the end, and resumes it to the end on 2 threads (exits the
# test on a failure).
kill_and_resume() {
  local shatter=$1 deck=$2 dir=$3 threads=$4 wait=$5
  "$shatter" run "$deck" --out "$dir" --threads "$threads" --no-plots 2> "$dir.log" &
  local pid=$!
  for _ in $(seq 1 600); do
    [ -f "$dir/checkpoint/state.h5" ] && { sleep "$wait"; break; }
    sleep 0.02
  done
  kill -KILL $pid 2>/dev/null
  wait $pid 2>/dev/null
  if [ -f "$dir/final_state.h5" ]; then
    echo "FAIL: the run finished before it could be killed; lengthen the deck"; exit 1
  fi
  [ -f "$dir/checkpoint/state.h5" ] || { echo "FAIL: no checkpoint was written"; cat "$dir.log"; exit 1; }
  "$shatter" run "$deck" --resume "$dir" --threads 2 --no-plots 2> "$dir.resume.log" || { cat "$dir.resume.log"; exit 1; }
  grep "resumed at" "$dir.resume.log"
}

# expect_same DIR1 DIR2 WHAT FILE...: each FILE is byte for byte the same in DIR1 and DIR2 (exits
# the test naming the file and WHAT otherwise).
expect_same() {
  local one=$1 two=$2 what=$3
  shift 3
  for f in "$@"; do
    cmp "$one/$f" "$two/$f" || { echo "FAIL: $f differs $what"; exit 1; }
  done
}
