#!/usr/bin/env bash
# Box2D's calls to b2Timer bind to carry's (sandbox/simulation/box2d_timer.h) in the carry
# executable and in the Python module, as the dynamic linker reports its bindings.
#   box2d_timer_binding.sh CARRY_EXE PYTHON_MODULE_DIR PYTHON
set -euo pipefail
carry=$1 pydir=$2 python=$3
check() {  # what: the bindings printed by one program
  local what=$1 log=$2 sym
  for sym in _ZN7b2TimerC1Ev _ZN7b2Timer5ResetEv _ZNK7b2Timer15GetMillisecondsEv; do
    grep -q "binding file [^ ]*libbox2d[^ ]* \[0\] to $3 \[0\]: normal symbol \`$sym'" "$log" ||
      { echo "$what: libbox2d's $sym does not bind to $3:" >&2; grep "$sym" "$log" >&2 || true; exit 1; }
  done
  echo "$what: Box2D's timer binds to $3"
}
log=$(mktemp)
trap 'rm -f "$log"' EXIT
LD_DEBUG=bindings LD_BIND_NOW=1 "$carry" --help > /dev/null 2> "$log"
check "carry" "$log" "$carry"
module=$(ls "$pydir"/carry/_carry*.so)
LD_DEBUG=bindings LD_BIND_NOW=1 PYTHONPATH=$pydir "$python" -c "import carry" 2> "$log"
check "the Python module" "$log" "$module"
