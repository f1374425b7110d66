#!/usr/bin/env bash
# The main job: install, build, render a bundled instrument to WAV with its spectrogram
# as PNG, and play it live where an audio device exists.
#   bash scripts/demo.sh [PRESET]      (default: additive, the report's §5.1.2)
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-additive}"
if [ "${MSD_SKIP_SETUP:-0}" != "1" ]; then bash scripts/setup.sh; fi
bash scripts/build.sh
mkdir -p out
./build/msdsynth render "$preset" -o "out/$preset.wav"
./build/msdsynth spectrogram "out/$preset.wav" -o "out/$preset.png" --max-hz 4000
echo "wrote out/$preset.wav and out/$preset.png"
# Live: only where a sound card or a sound server answers; otherwise say so and stop.
if ./build/msdsynth play "$preset" --seconds 8 2>out/play.log; then
  echo "played $preset live"
else
  echo "no audio device here, so not played live ($(head -n 1 out/play.log))"
fi
