# runwaydem: keep what a run wrote up to a step, for a run resumed from a
# checkpoint at that step (decks/common/resume.in).
#   awk -v step=S -v mode=table -f cut_after.awk deceleration.txt   # fix ave/time file: comments, then 'step values...'
#   awk -v step=S -v mode=dump  -f cut_after.awk broken_bonds.dump  # dump local: blocks from 'ITEM: TIMESTEP'
# table: the lines before step S (the resumed run writes step S again);
# dump: the blocks up to step S (the resumed run skips its first block)
mode == "table" { if ($0 ~ /^#/ || $1 + 0 < step + 0) print; next }
mode == "dump" {
  if ($0 == "ITEM: TIMESTEP") { getline ts; keep = (ts + 0 <= step + 0); if (keep) { print; print ts }; next }
  if (keep) print
  next
}
{ print "cut_after.awk: mode must be table or dump, not '" mode "'" > "/dev/stderr"; exit 1 }
