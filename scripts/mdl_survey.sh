#!/bin/bash
# Plays every .mdl under DIR as it is (docs/mdl.md, "The bundled models of mi-gen~ and MIMS"):
# `msdsynth simulate` for 4,800 ticks, then `msdsynth render` (2 s), one line a model: OK and the
# render's summary, or FAIL and the refusal. Then the counts. It fetches nothing: give it a
# directory of models you have (mi-creative/mi-gen, mi-creative/MIMS).
#   scripts/mdl_survey.sh DIR [MSDSYNTH]
set -u
dir=${1:?usage: mdl_survey.sh DIR [MSDSYNTH]}
bin=${2:-build/msdsynth}
out=$(mktemp --suffix=.wav)
trap 'rm -f "$out"' EXIT
ok=0
bad=0
while IFS= read -r -d '' f; do
  if err=$("$bin" simulate "$f" --ticks 4800 2>&1 >/dev/null) &&
    sum=$("$bin" render "$f" -o "$out" 2>&1 >/dev/null); then
    ok=$((ok + 1))
    echo "OK   $f | $(echo "$sum" | grep wrote | tail -1)"
  else
    bad=$((bad + 1))
    echo "FAIL $f | $(echo "$err$sum" | head -1)"
  fi
done < <(find "$dir" -name '*.mdl' -print0 | sort -z)
echo "loaded $ok, refused $bad"
