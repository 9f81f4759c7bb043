#!/usr/bin/python3
"""Fails when the project's own #include graph has a cycle between files, or when a
library includes a header of a library above it. The layers, lowest first (a file may
include its own layer and the layers below):

  agents < obstacles < planning < video < sandbox/model < sandbox/simulation
  < sandbox/recording < sandbox/run < sandbox/experiments < sandbox/drawing < sandbox/app
  < sandbox/python

video/ may include neither obstacles/ nor planning/ (it draws plain views), and agents/
only itself (the controllers see only their own Measurement). The core component (every
layer but video, sandbox/drawing and sandbox/app) includes of video/ only the plain data
that it fills for the drawing (figure_data.h, plot_data.h, scene.h): no OpenCV, no cairo.
   check_include_graph.py SOURCE_DIR"""
import re
import sys
from pathlib import Path

root = Path(sys.argv[1])
layers = ["agents", "obstacles", "planning", "video", "sandbox/model", "sandbox/simulation",
          "sandbox/recording", "sandbox/run", "sandbox/experiments", "sandbox/drawing", "sandbox/app",
          "sandbox/python"]
forbidden = {"video": {"obstacles", "planning"}}
video_component = {"video", "sandbox/drawing", "sandbox/app"}
video_data = {"video/figure_data.h", "video/plot_data.h", "video/scene.h"}


def layer_of(rel):
    for name in sorted(layers, key=len, reverse=True):
        if rel.startswith(name + "/"):
            return name
    return None


files = {}
for folder in ["agents", "obstacles", "planning", "video", "sandbox"]:
    for p in (root / folder).rglob("*"):
        if p.suffix in (".h", ".cpp"):
            rel = p.relative_to(root).as_posix()
            files[rel] = [m.group(1) for m in re.finditer(r'^\s*#\s*include\s+"([^"]+)"', p.read_text(), re.M)]

problems = []
for f, includes in files.items():
    lf = layer_of(f)
    for inc in includes:
        li = layer_of(inc)
        if li is None:
            continue  # generated (version.h) or the tests' own
        if layers.index(li) > layers.index(lf) or li in forbidden.get(lf, set()):
            problems.append(f"{f} ({lf}) includes {inc} ({li}), a layer above it")
        elif li == "video" and lf not in video_component and inc not in video_data:
            problems.append(f"{f} ({lf}, core) includes {inc}, which draws: only the video component may")

# Cycles between files: depth-first search over the include graph.
state = {}
def visit(f, path):
    state[f] = "open"
    for inc in files.get(f, []):
        if inc not in files:
            continue
        if state.get(inc) == "open":
            problems.append("include cycle: " + " -> ".join(path[path.index(inc):] + [inc]) if inc in path else inc)
        elif inc not in state:
            visit(inc, path + [inc])
    state[f] = "done"
for f in files:
    if f not in state:
        visit(f, [f])

if problems:
    print("\n".join(problems))
    sys.exit(1)
print(f"{len(files)} files in {len(layers)} layers: no cycle, every include one way")
