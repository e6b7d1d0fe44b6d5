#!/usr/bin/env bash
# Runs a deck on RANKS ranks with the shard executable, then restarts it from its latest
# checkpoint on the same ranks to the end: both must exit 0 and the restart must write the
# run's last dump again. In the sanitizer build every path of a run (set-up, decomposition,
# halos, contact, damage, fragments, HDF5 dumps and checkpoints, the restart) runs under
# AddressSanitizer and UndefinedBehaviorSanitizer, which stop at the first fault.
# Usage: run_and_restart.sh MPIEXEC SHARD DECK RANKS
set -uo pipefail
mpiexec=$1 shard=$2 deck=$3 ranks=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*"; exit 1; }
name=$(basename "$deck" .toml)
"$mpiexec" -n "$ranks" --oversubscribe "$shard" --force "$deck" >run.log 2>&1 ||
  fail "the run exited $?: $(tail -n 20 run.log)"
cat run.log
last=$(ls out/"$name"_[0-9]*.h5 | sort | tail -n 1)
[ -n "$last" ] || fail "no dump written"
mv "$last" reference_last.h5
checkpoint="out/checkpoints/$(cat out/checkpoints/latest)"
[ -f "$checkpoint" ] || fail "no checkpoint at $checkpoint"
"$mpiexec" -n "$ranks" --oversubscribe "$shard" --restart "$checkpoint" >restart.log 2>&1 ||
  fail "the restart from $checkpoint exited $?: $(tail -n 20 restart.log)"
cat restart.log
[ -f "$last" ] || fail "the restart did not write $last"
echo "run and restart from $checkpoint on $ranks ranks: both exited 0"
