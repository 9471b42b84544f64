# Sourced by tools/bench_anchor.sh and tools/link_layouts.sh: builds `anchor_timing` and links it in
# several layouts (tools/layout_linker.sh).
#
# build_layouts TARGET_DIR RUSTFLAGS LAYOUTS: builds tvdyn-benches' anchor_timing into TARGET_DIR with
# RUSTFLAGS and tools/layout_linker.sh as the linker, linked afresh 1 + LAYOUTS times; sets the array
# LAYOUT_BINS to the binary and its LAYOUTS relinks (in TARGET_DIR/release/deps, beside the link cargo
# makes), the same machine code with the functions in other orders.
build_layouts() {
  local dir=$1 flags=$2 layouts=$3 repo
  repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
  local deps=$dir/release/deps
  # Linked afresh every time, so that no layout of an earlier build is taken for this one's.
  rm -f "$deps"/anchor_timing-*.layout*
  touch "$repo/benches/src/bin/anchor_timing.rs"
  (cd "$repo" && CARGO_TARGET_DIR=$dir RUSTFLAGS="$flags -C linker=$repo/tools/layout_linker.sh" \
    LAYOUTS=$layouts cargo build --release -p tvdyn-benches --bin anchor_timing)
  LAYOUT_BINS=("$dir/release/anchor_timing")
  local k layout
  for k in $(seq 1 "$layouts"); do
    layout=$(ls "$deps"/anchor_timing-*.layout"$k" 2>/dev/null | head -1)
    [ -n "$layout" ] || { echo "layouts: layout $k of $dir was not linked" >&2; return 1; }
    LAYOUT_BINS+=("$layout")
  done
}
