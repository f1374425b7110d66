#!/usr/bin/env bash
# Installs the Debian packages msdsynth needs to build, test and play.
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends \
  build-essential cmake ninja-build lld pkg-config git \
  librtaudio-dev librtmidi-dev libeigen3-dev libsndfile1-dev \
  libsamplerate0-dev libsmf-dev libtomlplusplus-dev libcli11-dev libpng-dev \
  libgtest-dev libgmock-dev libbenchmark-dev libcgal-dev libboost-dev \
  jackd2 libjack-jackd2-dev sox \
  liblo-dev liblo-tools python3-liblo puredata-core puredata-dev \
  lv2-dev liblilv-dev lilv-utils jalv sordi \
  libsdl2-dev libimgui-dev libgl-dev xvfb xdotool \
  python3-matplotlib faust \
  clang-14
