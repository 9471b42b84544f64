#!/usr/bin/env bash
# Build cost of one `#[derive(tvdyn::Model)]` (issue 6 point 4, issue 4 point 4's compile-time column).
#
# For each URDF given, makes a crate under $WORK (default /tmp/tvdyn-buildcost) that holds only that derive
# (and depends on the runtime crate of this checkout by path), builds its dependencies once, then times
# `cargo build` of the crate alone after `cargo clean -p <crate>` with /usr/bin/time -f "%e %M" (wall s, peak
# KB). Nothing in the repository changes: every crate has its own [workspace] and the target dir is $WORK/target.
#
# usage: tools/build_cost.sh [--profiles "release dev"] [--derive-only] NAME=path/to/robot.urdf ...
#   --derive-only: the crate holds the derive and calls nothing (what deriving costs before any method is
#   used: the front end over the whole expansion, and whatever is compiled uncalled); its crate is bc_NAME_none.
#   TVDYN_FEATURES (env) the runtime's features as a Cargo.toml fragment; default: its defaults (std and
#   dispatch, what a user gets); e.g. TVDYN_FEATURES='default-features = false, features = ["std"]' builds
#   the large functions once, without tvdyn::dispatch's AVX2+FMA copy.
#   prints: BUILD name=.. profile=.. wall_s=.. peak_kb=..
# The crates mirror the repository's profile settings for proc-macros (`build-override opt-level = 2`: the
# derive runs the symbolic engine inside rustc, and at opt-level 0 it is several times slower).
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
WORK=${WORK:-/tmp/tvdyn-buildcost}
PROFILES="release"
if [ "${1:-}" = "--profiles" ]; then PROFILES=$2; shift 2; fi
DERIVE_ONLY=""
if [ "${1:-}" = "--derive-only" ]; then DERIVE_ONLY=1; shift; fi
. "$REPO/tools/require.sh"
require_cmd cargo "to build the crates"
[ -x /usr/bin/time ] || { echo "$(basename "$0"): needs /usr/bin/time (GNU time, Debian package \`time\`) for wall time and peak memory" >&2; exit 2; }
export CARGO_TARGET_DIR=$WORK/target
mkdir -p "$WORK"
for spec in "$@"; do
  name=${spec%%=*}; urdf=${spec#*=}
  crate=bc_$name
  dir=$WORK/$crate
  # a separate crate per feature set, so that the two never share a target's fingerprints
  [ -n "${TVDYN_FEATURES:-}" ] && { crate=${crate}_$(echo "$TVDYN_FEATURES" | md5sum | cut -c1-6); dir=$WORK/$crate; }
  [ -n "$DERIVE_ONLY" ] && { crate=${crate}_none; dir=$WORK/$crate; }
  mkdir -p "$dir/src"
  cp "$REPO/$urdf" "$dir/robot.urdf"
  cat > "$dir/Cargo.toml" <<TOML
[package]
name = "$crate"
version = "0.0.0"
edition = "2021"
publish = false

[dependencies]
tvdyn = { path = "$REPO/runtime"${TVDYN_FEATURES:+, $TVDYN_FEATURES} }

[workspace]

[profile.dev.build-override]
opt-level = 2

[profile.release.build-override]
opt-level = 2
TOML
  cat > "$dir/src/lib.rs" <<RS
//! Only one derive, and every method of \`Model\` called once in f64 (they are generic over the scalar, so
//! a derive alone would compile none of them): its expansion and compile time is what is measured.
use tvdyn::{Model, Vector};
#[derive(Debug, Clone, Copy, Default, tvdyn::Model)]
#[tvdyn(urdf = "robot.urdf")]
pub struct Robot;
type Q = Vector<{ Robot::N }>;
type P = Vector<{ Robot::P1 }>;
/// What a user's control loop calls.
#[allow(clippy::too_many_arguments, clippy::type_complexity)]
pub fn every_term(r: &Robot, q: &Q, qd: &Q, v: &Q, a: &Q, tau: &Q, p1: &P, p2: &P) -> (impl Sized, impl Sized, impl Sized, impl Sized, impl Sized, impl Sized, impl Sized, impl Sized, impl Sized) {
    (
        (r.mass_matrix(q, p1), r.coriolis(q, qd, p1), r.mass_rate_term(q, p2), r.gravity(q, p1)),
        r.flux_force(q, p2),
        r.regressor(q, qd, v, a),
        r.torque_regressor(q, qd, a),
        r.terms(q, qd, p1, p2),
        r.kinetic_energy(q, qd, p1),
        r.forward_dynamics(q, qd, tau, p1, p2),
        r.control_step(q, qd, v, a, tau, p1, p2),
        r.inverse_dynamics(q, qd, v, a, p1, p2),
    )
}
RS
  if [ -n "$DERIVE_ONLY" ]; then
    cat > "$dir/src/lib.rs" <<RS
//! Only one derive, and nothing called: what deriving costs before any method is used.
#[derive(Debug, Clone, Copy, Default, tvdyn::Model)]
#[tvdyn(urdf = "robot.urdf")]
pub struct Robot;
RS
  fi
  for profile in $PROFILES; do
    flag=""; [ "$profile" = release ] && flag="--release"
    (cd "$dir" && cargo build $flag -q -p tvdyn)   # the dependencies, once
    (cd "$dir" && cargo clean $flag -p "$crate" -q)
    out=$( { cd "$dir" && /usr/bin/time -f "%e %M" cargo build $flag -q; } 2>&1 | tail -1)
    echo "BUILD name=$name${DERIVE_ONLY:+ derive_only=1} profile=$profile wall_s=${out% *} peak_kb=${out#* }"
  done
done
