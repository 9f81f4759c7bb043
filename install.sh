#!/usr/bin/env bash
# Installs carry's Debian 12 packages (apt-get, as root or through sudo) and
# builds carry into build/. Safe to run again: it installs only what is missing
# and rebuilds only what changed.
set -euo pipefail
cd "$(dirname "$0")"

packages=(
  cmake g++ make python3
  libbox2d-dev libeigen3-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev catch2
  libopencv-dev ffmpeg   # drawing, H.264 MP4 through FFmpeg; ffprobe for the tests
  libcairo2-dev pkg-config  # the sweep plots in PNG and SVG
  libompl-dev            # planning
  libimgui-dev libstb-dev libglfw3-dev libgl-dev libopengl-dev libgl1-mesa-dri  # the window: Dear ImGui on GLFW, OpenGL (Mesa)
  chromium               # the test that plays an MP4 in a browser
  xvfb xdotool imagemagick  # the test that drives carry view with real X input
  slurm-wlm munge        # the test that runs a sweep as a real Slurm job array
  valgrind               # tests/bench/instructions.sh counts instructions with callgrind
  pybind11-dev python3-dev python3-numpy python3-pandas python3-pytest python3-matplotlib  # the Python package
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "install.sh: run as root or install sudo" >&2; exit 1; }
    sudo="sudo"
  fi
  echo "install.sh: installing ${missing[*]}" >&2
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" >&2
