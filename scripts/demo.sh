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
: > out/play.log
./build/msdsynth render "$preset" -o "out/$preset.wav"
./build/msdsynth spectrogram "out/$preset.wav" -o "out/$preset.png" --max-hz 4000
echo "wrote out/$preset.wav and out/$preset.png"
# Live: only where a sound server or card answers (JACK, then PulseAudio, then ALSA);
# otherwise say so and stop.
for api in jack pulse alsa; do
  if ./build/msdsynth play "$preset" --audio-api "$api" --seconds 8 2>>out/play.log; then
    echo "played $preset live on $api"
    exit 0
  fi
done
echo "no audio device here, so not played live (see out/play.log)"
