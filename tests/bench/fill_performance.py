#!/usr/bin/python3
"""Puts the benchmarks' outputs (tests/bench/all.sh keeps them in BUILD/bench_outputs/NAME.txt,
first line: date, commit, machine) into a page of docs/ (performance.md, window.md), between <!-- bench:NAME --> and
<!-- /bench:NAME -->. A block without an output is left as it is.
   fill_performance.py OUTPUT_DIR docs/PAGE.md"""
import pathlib
import re
import sys

outputs, page = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
text = page.read_text()


def fill(m):
    name = m.group(1)
    f = outputs / f"{name}.txt"
    if not f.exists():
        return m.group(0)
    first, _, rest = f.read_text().partition("\n")
    return (f"<!-- bench:{name} -->\nMeasured {first} (`tests/bench/all.sh`):\n\n```text\n{rest.rstrip()}\n```\n"
            f"<!-- /bench:{name} -->")


new, n = re.subn(r"<!-- bench:(\w+) -->.*?<!-- /bench:\1 -->", fill, text, flags=re.S)
page.write_text(new)
print(f"{page}: {n} blocks, filled from {outputs}")
