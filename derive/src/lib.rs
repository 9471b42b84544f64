//! `#[derive(tvdyn::Model)]`: a thin shim over [`tvdyn_codegen::derive::expand`], where all the logic lives.

use proc_macro::TokenStream;

/// Derives `tvdyn::Model` for a unit struct from the URDF named by `#[tvdyn(urdf = "...")]` (relative to
/// the crate's `CARGO_MANIFEST_DIR`, or the working directory where rustc runs without cargo); optional `gravity = [gx, gy, gz]` (default `[0.0, 0.0, -9.81]`) and
/// `snap_angles = rad` (opt-in, 1e-11 to 0.01: `<origin rpy>` angles within it of a quarter turn are taken as
/// that turn; `tvdyn generate --snap-angles` lists them in its header; see `tvdyn_codegen::snap`) and
/// `lock = ["joint", ("joint", q), ...]` (opt-in: those joints held still, as fixed joints, a name alone
/// at q = 0, a pair at q, rad or m; see `tvdyn_codegen::lock`) and `tip = "link"` (opt-in: the chain ends at that link, every joint off the path
/// from the root to it held still, as `lock` holds one) and `root = "link"` (opt-in: the chain starts at that
/// link, every joint above it held still) and `accept_inertia = ["link", ...]` (opt-in: those
/// links' inertial data taken as written where no body has them though they cannot make M indefinite: a tensor past
/// the triangle inequality, a massless body's inertia; see `tvdyn_codegen::check::check_accepting`).
#[proc_macro_derive(Model, attributes(tvdyn))]
pub fn derive_model(input: TokenStream) -> TokenStream {
    let manifest_dir = std::env::var_os("CARGO_MANIFEST_DIR").unwrap_or_default();
    tvdyn_codegen::derive::expand(input.into(), std::path::Path::new(&manifest_dir)).into()
}
