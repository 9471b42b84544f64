#!/bin/sh
# The linker of `tools/layouts.sh` (tools/bench_anchor.sh, tools/link_layouts.sh): links as rustc asks
# (`cc`, which takes rustc's lld), then, with LAYOUTS=K in the environment, links the timing binary K more
# times to OUT.layout1 … OUT.layoutK, each with the code's sections in another order (lld's
# --shuffle-sections, seeds 1 … K). rustc emits a section per function, so each layout puts every function
# at other addresses and next to other neighbours: the same machine code, another placement.
cc "$@" || exit $?
[ -n "$LAYOUTS" ] || exit 0
out=""
prev=""
for a in "$@"; do
  [ "$prev" = "-o" ] && out=$a
  prev=$a
done
# Only the timing binary: build scripts and proc-macros are linked once, as asked.
case "$out" in
  */anchor_timing-*) ;;
  *) exit 0 ;;
esac
k=1
while [ "$k" -le "$LAYOUTS" ]; do
  cc "$@" -o "$out.layout$k" -Wl,--shuffle-sections='.text*='"$k" || {
    echo "layout_linker: the link with --shuffle-sections failed; it needs lld (rustc's default linker on x86_64 Linux since 1.90)" >&2
    exit 1
  }
  k=$((k + 1))
done
