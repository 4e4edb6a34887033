#!/usr/bin/env bash
# Atom migration with many bonds per atom (tests/decks/exchange.in,
# extra/bond/per/atom 256): on 1, 2 and 3 ranks the run ends normally, keeps
# every bond and atom, and ends in the same state (kinetic and bond energy,
# lowest z) to 1e-8 relative. Before bond/mohr declared the size of a
# migrating atom, the 2- and 3-rank runs aborted ("realloc(): invalid next
# size": the exchange overran its send buffer).
#   test_exchange.sh <lmp> <deck>
lmp=$1 deck=$2
source "$(dirname "${BASH_SOURCE[0]}")/scratch.sh" || exit 1
status=0
for np in 1 2 3; do
  if ! mpirun -np "$np" "$lmp" -in "$deck" -log "log_$np" -screen none > "out_$np" 2>&1; then
    echo "FAIL: $np ranks: the run did not end normally:"; head -5 "out_$np"; tail -5 "log_$np"; status=1; continue
  fi
  grep '^RESULT' "log_$np" | tail -n 1 > "res_$np"
  echo "$np ranks: $(cat "res_$np")"
  created=$(sed -n 's/^create_bonds\/gap: added \([0-9]*\) bonds.*/\1/p' "log_$np")
  [ -n "$created" ] && [ "$created" -gt 10000 ] || { echo "FAIL: $np ranks: bonds created: '$created'"; status=1; }
  grep -q "RESULT bonds $created atoms 5760 " "res_$np" || { echo "FAIL: $np ranks: bonds or atoms lost (created $created, 5760 atoms)"; status=1; }
done
[ $status -eq 0 ] || exit 1
for np in 2 3; do
  awk -v np="$np" 'FNR==NR { for (k=1;k<=NF;k++) ref[k]=$k; next }
       { for (k=7;k<=NF;k+=2) { a=ref[k]; b=$k; d=(a>b?a-b:b-a); s=(a<0?-a:a);
           if (d > 1e-8*s) { printf "FAIL: %d ranks: %s = %s, 1 rank %s\n", np, $(k-1), b, a; bad=1 } } }
       END { exit bad }' res_1 "res_$np" || status=1
done
[ $status -eq 0 ] && echo "PASS: 1, 2 and 3 ranks agree"
exit $status
