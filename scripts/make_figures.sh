#!/usr/bin/env bash
# Regenerates the report's figures in docs/figures/ from our renders (docs/figures.md):
#   fig5_4_spectrogram.png, fig5_4_speed.png   additive, mass 25 thrown at t = 1 s
#   fig5_6_spectrogram.png                     granular, L0 / K / L0 gestures at 2, 4, 6 s
#   fig5_7_top.png, fig5_7_bottom.png          scale13 and plain sines, the same MIDI file
#   audio_string.png, audio_membrane.png       the audio-rate presets from their demo gestures
#   audio_delaunay.png, delaunay_mesh.png,     the delaunay preset, and its mesh as generated
#   delaunay_settled.png                       and settled under tension (--video frames)
#   series_link.png                            presets/examples/maxwell.msd, and with the
#                                              series link made plain and undamped
#   flock_spectrogram.png, flock_trajectories.png  the flock preset's render, and its birds'
#                                              paths over the same 8 s (perspective 6.2)
# Usage: scripts/make_figures.sh [path/to/msdsynth]   (default: $MSD_BIN, then build-inst/msdsynth)
# The speed plot needs python3-matplotlib (scripts/setup.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
bin="${1:-${MSD_BIN:-build-inst/msdsynth}}"
[ -x "$bin" ] || { echo "make_figures.sh: no msdsynth at $bin (build it first)" >&2; exit 1; }
out=docs/figures
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"

# Spectrograms: N = 4096 (11.7 Hz bins), hop 1024 (21 ms): one column per frame, 376 columns.
# SPEC HOP RANGE_DB: the granular texture is noise-like and compresses badly, so it gets a
# hop of 2048 and a 70 dB range to stay under 150 KB.
spec() { "$bin" spectrogram "$1" -o "$2" --fft 4096 --hop "${4:-1024}" --range-db "${5:-90}" --max-hz "$3"; }

"$bin" render additive --rate 48000 -o "$tmp/additive.wav" --trace "$tmp/trace.csv" --trace-mass 25
spec "$tmp/additive.wav" "$out/fig5_4_spectrogram.png" 2000
# The first tick after the throw where mass 25 rests on an x wall (|x| = 1, x speed 0).
hit=$(awk -F, 'NR > 1 && $2 > 1.2 && $5 == 0 && ($3 >= 1 || $3 <= -1) { print $2; exit }' "$tmp/trace.csv")
echo "fig 5.4: mass 25 rests on the x wall from ${hit:-never} s"
/usr/bin/python3 scripts/plot_trace.py "$tmp/trace.csv" "$out/fig5_4_speed.png" --columns v1,v2 \
  --labels "x speed,y speed" --title "mass 25" ${hit:+--mark "$hit"}

"$bin" render granular --rate 48000 -o "$tmp/granular.wav"
spec "$tmp/granular.wav" "$out/fig5_6_spectrogram.png" 4000 2048 70

"$bin" render scale13 --rate 48000 -o "$tmp/scale13.wav"
spec "$tmp/scale13.wav" "$out/fig5_7_top.png" 800
"$bin" render sine --rate 48000 -o "$tmp/sine.wav"
spec "$tmp/sine.wav" "$out/fig5_7_bottom.png" 800

# The audio-rate presets (tick_rate = "audio"), heard through their mics.
"$bin" render string --rate 48000 -o "$tmp/string.wav"
spec "$tmp/string.wav" "$out/audio_string.png" 4000 1024 80
"$bin" render membrane --rate 48000 -o "$tmp/membrane.wav"
spec "$tmp/membrane.wav" "$out/audio_membrane.png" 4000 1024 80

# The delaunay preset (issue 18): its spectrogram, and its mesh from the --video frames: as
# generated (frame 0) and settled under its tension just before the first strike (0.6 s).
"$bin" render delaunay --rate 48000 -o "$tmp/delaunay.wav"
spec "$tmp/delaunay.wav" "$out/audio_delaunay.png" 4000 1024 80
"$bin" render delaunay --rate 48000 -o "$tmp/delaunay_video.wav" --seconds 0.65 --fps 20 \
  --video "$tmp/frames"
cp "$tmp/frames/frame-00000.png" "$out/delaunay_mesh.png"
cp "$tmp/frames/frame-00012.png" "$out/delaunay_settled.png"

# The series link (perspective 6.2): maxwell.msd's mass m, and the same with `sLink` made an
# undamped plain link. The CSVs' tick column stands in for plot_trace.py's seconds.
sim() { "$bin" simulate "$1" --ticks 300 | awk -F, '$3 == "m" { print $1 "," $4 }'; }
sed 's/^sLink maxwell g m 0.04 0.28/link maxwell g m 0.04 0/' presets/examples/maxwell.msd \
  >"$tmp/plain.msd"
{
  echo "seconds,series,plain"
  paste -d, <(sim presets/examples/maxwell.msd) <(sim "$tmp/plain.msd" | cut -d, -f2)
} >"$tmp/maxwell.csv"
/usr/bin/python3 scripts/plot_trace.py "$tmp/maxwell.csv" "$out/series_link.png" \
  --columns series,plain --labels "sLink K 0.04 D 0.28 (tau 7 ticks),link K 0.04 D 0" \
  --title "mass m of maxwell.msd" --xlabel "tick" --ylabel "position"

# The flock (perspective 6.2): its render, and every bird's path from `simulate`.
"$bin" render flock --rate 48000 -o "$tmp/flock.wav"
spec "$tmp/flock.wav" "$out/flock_spectrogram.png" 4000 2048 70
"$bin" simulate presets/flock/flock.toml --ticks 800 --every 4 --what pos -o "$tmp/flock.csv"
/usr/bin/python3 scripts/plot_flock.py "$tmp/flock.csv" "$out/flock_trajectories.png" \
  --title "flock.toml: 80 birds, 8 s (800 ticks)"

ls -l "$out"/fig5_*.png "$out"/audio_*.png "$out"/delaunay_*.png "$out"/flock_*.png "$out"/series_link.png
