#!/usr/bin/env bash
# docs/figures/mpe-bend.png (docs/mpe.md): the keys preset in the MPE lower zone, G3 on member
# channel 2 bent a fifth up over 0.5 s and back, rendered by `msdsynth render --midi` and drawn
# by `msdsynth spectrogram`. Usage: scripts/make_mpe_figure.sh [build/msdsynth]
set -euo pipefail
msdsynth=${1:-build/msdsynth}
root=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# keys, as bundled, in the lower zone: a member's bend retunes its note (±48 semitones).
{ cat "$root/presets/keys/keys.toml"; printf '\n[mpe]\nzone = "lower"\nmembers = 15\n'; } \
  > "$tmp/keys-mpe.toml"
python3 - "$tmp/bend.mid" <<'PY'
import struct, sys
PPQ, SECOND = 480, 960  # 120 bpm
def vlq(n):
    out = [n & 0x7F]; n >>= 7
    while n: out.append(0x80 | (n & 0x7F)); n >>= 7
    return bytes(reversed(out))
def bend(t, semitones):
    v = max(0, min(16383, 8192 + round(semitones / 48 * 8192)))
    return (round(t * SECOND), bytes([0xE1, v & 0x7F, v >> 7]))
ev = [(0, b"\xff\x51\x03" + (500000).to_bytes(3, "big")), bend(0, 0),
      (round(0.01 * SECOND), bytes([0x91, 55, 110]))]
ev += [bend(0.3 + i / 1000, 7 * i / 500) for i in range(501)]
ev += [bend(1.0 + i / 1000, 7 * (1 - i / 500)) for i in range(501)]
ev.append((round(1.9 * SECOND), bytes([0x81, 55, 64])))
ev.sort(key=lambda e: e[0])
track, now = b"", 0
for t, d in ev:
    track += vlq(t - now) + d; now = t
track += vlq(PPQ) + b"\xff\x2f\x00"
with open(sys.argv[1], "wb") as f:
    f.write(b"MThd" + struct.pack(">IHHH", 6, 0, 1, PPQ))
    f.write(b"MTrk" + struct.pack(">I", len(track)) + track)
PY
"$msdsynth" render "$tmp/keys-mpe.toml" --midi "$tmp/bend.mid" --seconds 2.2 -o "$tmp/bend.wav" --quiet
"$msdsynth" spectrogram "$tmp/bend.wav" -o "$root/docs/figures/mpe-bend.png" --log-freq \
  --max-hz 4000 --min-hz 60 --fft 4096 --hop 256 --quiet
echo "wrote docs/figures/mpe-bend.png"
