//! The expansion of `#[derive(tvdyn::Model)]`, as an ordinary function of token streams so that it can be
//! tested without a compiler in the loop. The proc-macro crate only forwards to [`expand`].
//!
//! ```ignore
//! #[derive(tvdyn::Model)]
//! #[tvdyn(urdf = "robots/nsk_two_link.urdf", gravity = [0.0, 0.0, -9.81])]
//! pub struct NskTwoLink;
//! ```
//!
//! `snap_angles = 1e-4` (opt-in, rad) takes the `<origin rpy>` angles within it of a quarter turn as that
//! turn ([`crate::snap`]); `lock = ["finger_joint1", ("torso_lift", 0.2)]` (opt-in) holds those joints
//! still, a name alone at q = 0, a pair at its coordinate (rad or m) ([`crate::lock`]); `tip = "left_gripper"` (opt-in) holds every joint off the path from the root to
//! that link still, the chain ending there (a tree's arm); `root = "torso"` (opt-in) holds every joint
//! above that link still, the chain starting there; `accept_inertia = ["right_hand"]` (opt-in) takes
//! those links' inertial data as written where no body has them though they cannot make M indefinite
//! ([`crate::check::check_accepting`]). What they changed is listed in the doc of the type's inherent impl.

use std::path::Path;

use proc_macro2::TokenStream;
use quote::quote;
use syn::spanned::Spanned;

use crate::lock::Lock;
use crate::Options;

/// Expands the derive on `input`; `manifest_dir` is the deriving crate's `CARGO_MANIFEST_DIR`, against
/// which the URDF path is resolved. Every error becomes a `compile_error!` at the attribute; an error in the
/// URDF comes with a stand-in implementation of the traits, so that it is the only error the user sees
/// (the code that uses the model type-checks against the stand-in instead of failing once per use).
pub fn expand(input: TokenStream, manifest_dir: &Path) -> TokenStream {
    let item: syn::DeriveInput = match syn::parse2(input) {
        Ok(item) => item,
        Err(e) => return e.to_compile_error(),
    };
    if let Err(e) = check_item(&item) {
        // Without generic parameters the stand-in implements the traits for whatever the item is, so
        // that the uses of the model add no errors of their own to this one.
        return match item.generics.params.is_empty() {
            true => attribute_stand_in(&item.ident, e),
            false => e.to_compile_error(),
        };
    }
    let request = match Request::parse(&item) {
        Ok(r) => r,
        Err(e) => return attribute_stand_in(&item.ident, e),
    };
    match request.expand(manifest_dir) {
        Ok(tokens) => tokens,
        Err(failure) => request.stand_in(failure),
    }
}

/// An error of the attribute as the URDF's is reported ([`Request::stand_in`]): the first error is the
/// value of the stand-in's sizes, the others beside it, so that the uses of the model add none.
fn attribute_stand_in(ty: &syn::Ident, e: syn::Error) -> TokenStream {
    let mut errors = e.into_iter();
    let first = errors.next().map(|e| e.to_compile_error());
    let rest: TokenStream = errors.map(|e| e.to_compile_error()).collect();
    let sizes = stand_in_items(ty, first.unwrap_or_default());
    quote! { #rest #sizes }
}

/// What the attribute asks for.
struct Request {
    ident: syn::Ident,
    urdf: syn::LitStr,
    options: Options,
    /// Where each key was written, so that an error of an option (`tip: …`, `lock: …`) points at it.
    keys: Vec<(String, proc_macro2::Span)>,
}

/// Why the URDF gave no model: the message, and the file if it could be read (so that rustc rebuilds
/// when it is fixed).
struct Failure {
    message: String,
    read: Option<std::path::PathBuf>,
}

impl Request {
    fn parse(item: &syn::DeriveInput) -> syn::Result<Request> {
        // Every `#[tvdyn(...)]` is read, as serde reads every `#[serde(...)]`: keys split over two
        // attributes are one request (the second was ignored, its gravity or lock silently dropped).
        let attrs: Vec<&syn::Attribute> = item
            .attrs
            .iter()
            .filter(|a| a.path().is_ident("tvdyn"))
            .collect();
        let first = attrs.first().ok_or_else(|| {
            syn::Error::new(
                item.ident.span(),
                "missing #[tvdyn(urdf = \"path/to/robot.urdf\")]",
            )
        })?;
        let mut urdf: Option<syn::LitStr> = None;
        let mut options = Options::default();
        let mut seen: Vec<(String, proc_macro2::Span)> = Vec::new();
        for attr in &attrs {
            attr.parse_nested_meta(|meta| {
                // A key given twice, in one attribute or two, would silently replace the first: refused.
                if let Some(key) = meta.path.get_ident().map(|i| i.to_string()) {
                    if seen.iter().any(|(k, _)| *k == key) {
                        return Err(meta.error(format!("`{key}` is given twice; give it once")));
                    }
                    seen.push((key, meta.path.span()));
                }
                key(&meta, &mut urdf, &mut options)
            })?;
        }
        let urdf = urdf.ok_or_else(|| {
            syn::Error::new(first.span(), "missing `urdf = \"path/to/robot.urdf\"`")
        })?;
        Ok(Request {
            ident: item.ident.clone(),
            urdf,
            options,
            keys: seen,
        })
    }

    /// The implementation generated from the URDF.
    fn expand(&self, manifest_dir: &Path) -> Result<TokenStream, Failure> {
        let path = self.urdf.value();
        let base = absolute_base(manifest_dir);
        let (full, text) = crate::read_urdf(&base, &path).map_err(|e| Failure {
            message: with_where_it_looked(e.to_string(), &base, &path),
            read: None,
        })?;
        // `include_bytes!` takes a string: a crate directory whose path is not UTF-8 cannot be named there,
        // and a lossy copy would name another file.
        let Some(tracked) = full.to_str().map(str::to_owned) else {
            return Err(Failure {
                message: format!(
                    "{path}:1:1: the URDF's full path {} is not UTF-8, which include_bytes! (the rebuild when the file changes) cannot name; move the crate to a UTF-8 path",
                    full.display()
                ),
                read: None,
            });
        };
        let failed = |message: String| Failure {
            message,
            read: Some(full.clone()),
        };
        let model = crate::load(&path, &text, &self.options).map_err(|e| failed(e.to_string()))?;
        let code = crate::emit_code(&path, &model, &self.ident.to_string())
            .map_err(|e| failed(e.to_string()))?;
        let implementation: TokenStream = code.parse().map_err(|e| {
            failed(format!(
                "{path}:1:1: internal error: generated code does not lex ({e})"
            ))
        })?;
        Ok(quote! {
            // Makes rustc rebuild when the URDF changes.
            const _: &[u8] = include_bytes!(#tracked);
            #implementation
        })
    }

    /// Where an error points: at the key whose option it is about (`file:1:1: tip: …` at `tip`), else at the
    /// attribute's `urdf`, the file the error is in.
    fn span_of(&self, message: &str) -> proc_macro2::Span {
        let option = message
            .split_once(":1:1: ")
            .and_then(|(_, rest)| rest.split_once(": "));
        option
            .and_then(|(key, _)| self.keys.iter().find(|(k, _)| k == key))
            .map_or_else(|| self.urdf.span(), |&(_, span)| span)
    }

    /// The error as a `compile_error!` at the attribute's `urdf`, and the traits implemented for sizes
    /// whose value is that error ([`stand_in_items`]).
    fn stand_in(&self, failure: Failure) -> TokenStream {
        let span = self.span_of(&failure.message);
        let message = failure.message;
        let tracked = failure
            .read
            .and_then(|full| full.to_str().map(str::to_owned))
            .map(|full| quote! { const _: &[u8] = include_bytes!(#full); });
        let error = quote::quote_spanned! {span=> ::core::compile_error!(#message) };
        let items = stand_in_items(&self.ident, error);
        quote! { #tracked #items }
    }
}

/// A URDF not found says, on a line of its own after the message, where it was looked for: the path is the
/// crate directory's, which the message's `file:1:1` (the path as written) does not show.
fn with_where_it_looked(message: String, base: &Path, path: &str) -> String {
    let full = base.join(path);
    if path.is_empty() || Path::new(path).is_absolute() || full.exists() {
        return message;
    }
    format!(
        "{message}\nlooked for {} (the path is relative to the crate directory, CARGO_MANIFEST_DIR)",
        full.display()
    )
}

/// `manifest_dir` made absolute against the working directory. Cargo sets `CARGO_MANIFEST_DIR` absolute;
/// rustc run without cargo leaves it unset (empty here), and the URDF is read from the working directory,
/// where a relative path in `include_bytes!` would be resolved from the source file's directory instead:
/// the build would track another file, or fail to find one.
fn absolute_base(manifest_dir: &Path) -> std::path::PathBuf {
    let absolute = if manifest_dir.as_os_str().is_empty() {
        std::env::current_dir()
    } else {
        std::path::absolute(manifest_dir)
    };
    absolute.unwrap_or_else(|_| manifest_dir.to_path_buf())
}

/// The inherent items and the traits of the generated type, implemented for sizes whose value is `error`
/// (a `compile_error!`): rustc reports the error once and takes every use of the model as checked.
fn stand_in_items(ty: &syn::Ident, error: TokenStream) -> TokenStream {
    let size = quote::format_ident!("__TVDYN_SIZES_OF_{}", ty);
    let e = quote! { #size };
    let kinematics = kinematics_stand_in(ty, &e);
    quote! {
        #[allow(non_upper_case_globals)]
        #[doc(hidden)]
        const #size: usize = #error;
        #[allow(dead_code)]
        impl #ty {
            pub const N: usize = #e;
            pub const P0: usize = #e;
            pub const P1: usize = #e;
            pub const PB: usize = #e;
            pub const ROBOT: &'static str = "";
            pub const JOINT_NAMES: [&'static str; #e] = [""; #e];
            pub const JOINT_LIMITS: [::tvdyn::JointLimit; #e] = [::tvdyn::JointLimit::NONE; #e];
            pub const PHI0_NAMES: [&'static str; #e] = [""; #e];
            pub const PHI1_NAMES: [&'static str; #e] = [""; #e];
            pub const PHI2_NAMES: [&'static str; #e] = [""; #e];
        }
        #[automatically_derived]
        #[allow(unused_variables, clippy::all)]
        impl ::tvdyn::Model<#e, #e, #e> for #ty {
            const ROBOT: &'static str = "";
            const JOINT_NAMES: [&'static str; #e] = [""; #e];
            const PHI0_NAMES: [&'static str; #e] = [""; #e];
            const PHI1_NAMES: [&'static str; #e] = [""; #e];
            const PHI2_NAMES: [&'static str; #e] = [""; #e];
            const PHI0: [f64; #e] = [0.0; #e];
            const PHI1_NOMINAL: [f64; #e] = [0.0; #e];
            const GRAVITY: [f64; 3] = [0.0; 3];
            fn mass_matrix<T: ::tvdyn::Real>(&self, q: &::tvdyn::Vector<#e, T>, phi1: &::tvdyn::Vector<#e, T>) -> ::tvdyn::Matrix<#e, #e, T> {
                loop {}
            }
            fn coriolis<T: ::tvdyn::Real>(&self, q: &::tvdyn::Vector<#e, T>, qd: &::tvdyn::Vector<#e, T>, phi1: &::tvdyn::Vector<#e, T>) -> ::tvdyn::Matrix<#e, #e, T> {
                loop {}
            }
            fn mass_rate_term<T: ::tvdyn::Real>(&self, q: &::tvdyn::Vector<#e, T>, phi2: &::tvdyn::Vector<#e, T>) -> ::tvdyn::Matrix<#e, #e, T> {
                loop {}
            }
            fn gravity<T: ::tvdyn::Real>(&self, q: &::tvdyn::Vector<#e, T>, phi1: &::tvdyn::Vector<#e, T>) -> ::tvdyn::Vector<#e, T> {
                loop {}
            }
            fn regressor<T: ::tvdyn::Real>(&self, q: &::tvdyn::Vector<#e, T>, qd: &::tvdyn::Vector<#e, T>, v: &::tvdyn::Vector<#e, T>, a: &::tvdyn::Vector<#e, T>) -> ::tvdyn::Regressor<#e, #e, #e, T> {
                loop {}
            }
        }
        #kinematics
        #[automatically_derived]
        #[allow(unused_variables, clippy::all)]
        impl ::tvdyn::BaseParameters<#e, #e, #e> for #ty {
            const BASE_NAMES: [&'static str; #e] = [""; #e];
            const BASE_COLUMNS: [usize; #e] = [0; #e];
            const BASE_MAP: [[f64; #e]; #e] = [[0.0; #e]; #e];
            const PHI0_BASE: [f64; #e] = [0.0; #e];
            fn base_regressor(&self, q: &::tvdyn::Vector<#e>, qd: &::tvdyn::Vector<#e>, v: &::tvdyn::Vector<#e>, a: &::tvdyn::Vector<#e>) -> ::tvdyn::Matrix<#e, #e> {
                loop {}
            }
        }
    }
}

/// The kinematics' part of [`stand_in_items`]: the frames' constants and `frame`, and `Kinematics`.
fn kinematics_stand_in(ty: &syn::Ident, e: &TokenStream) -> TokenStream {
    quote! {
        #[allow(dead_code)]
        impl #ty {
            pub const NF: usize = #e;
            pub const FRAME_NAMES: [&'static str; #e] = [""; #e];
            pub const fn frame(name: &str) -> usize {
                #e
            }
        }
        #[automatically_derived]
        #[allow(unused_variables, clippy::all)]
        impl ::tvdyn::Kinematics<#e, #e, #e> for #ty {
            const FRAME_NAMES: [&'static str; #e] = [""; #e];
            fn frame_pose<const K: usize>(&self, q: &::tvdyn::Vector<#e>) -> ::tvdyn::Pose {
                loop {}
            }
            fn frame_jacobian<const K: usize>(&self, q: &::tvdyn::Vector<#e>) -> ::tvdyn::Matrix<6, #e> {
                loop {}
            }
            fn frame_bias<const K: usize>(&self, q: &::tvdyn::Vector<#e>, qd: &::tvdyn::Vector<#e>) -> ::tvdyn::Vector<6> {
                loop {}
            }
            fn frame_pose_at(&self, q: &::tvdyn::Vector<#e>, frame: usize) -> Option<::tvdyn::Pose> {
                loop {}
            }
            fn frame_jacobian_at(&self, q: &::tvdyn::Vector<#e>, frame: usize) -> Option<::tvdyn::Matrix<6, #e>> {
                loop {}
            }
            fn frame_bias_at(&self, q: &::tvdyn::Vector<#e>, qd: &::tvdyn::Vector<#e>, frame: usize) -> Option<::tvdyn::Vector<6>> {
                loop {}
            }
            fn frame_poses(&self, q: &::tvdyn::Vector<#e>) -> [::tvdyn::Pose; #e] {
                loop {}
            }
            fn frame_jacobians(&self, q: &::tvdyn::Vector<#e>) -> [::tvdyn::Matrix<6, #e>; #e] {
                loop {}
            }
            fn frame_biases(&self, q: &::tvdyn::Vector<#e>, qd: &::tvdyn::Vector<#e>) -> [::tvdyn::Vector<6>; #e] {
                loop {}
            }
            fn potential_energy(&self, q: &::tvdyn::Vector<#e>, phi1: &::tvdyn::Vector<#e>) -> f64 {
                loop {}
            }
            fn center_of_mass(&self, q: &::tvdyn::Vector<#e>, phi1: &::tvdyn::Vector<#e>) -> ::tvdyn::CenterOfMass<#e> {
                loop {}
            }
        }
    }
}

/// `["a", ("b", 0.25)]`: the joints of `lock`, each a name (held at 0) or a name and its coordinate.
fn locks(array: &syn::ExprArray) -> syn::Result<Vec<Lock>> {
    const TAKES: &str =
        "lock = [\"joint\", (\"joint\", coordinate), ...] takes joint names as strings, each alone or with its coordinate";
    let name = |e: &syn::Expr| match e {
        syn::Expr::Lit(syn::ExprLit {
            lit: syn::Lit::Str(s),
            ..
        }) => Ok(s.value()),
        other => Err(syn::Error::new(other.span(), TAKES)),
    };
    array
        .elems
        .iter()
        .map(|e| match e {
            syn::Expr::Tuple(t) if t.elems.len() == 2 => Ok(Lock {
                joint: name(&t.elems[0])?,
                at: number(&t.elems[1])?,
            }),
            other => name(other).map(Lock::at_zero),
        })
        .collect()
}

/// `accept_inertia = ["link", ...]`: link names as strings.
fn links(array: &syn::ExprArray) -> syn::Result<Vec<String>> {
    array
        .elems
        .iter()
        .map(|e| match e {
            syn::Expr::Lit(syn::ExprLit {
                lit: syn::Lit::Str(s),
                ..
            }) => Ok(s.value()),
            other => Err(syn::Error::new(
                other.span(),
                "accept_inertia = [\"link\", ...] takes link names as strings",
            )),
        })
        .collect()
}

/// The derive is for a unit struct without generic parameters: the model is its type, and its data are
/// the URDF's, not the struct's.
fn check_item(item: &syn::DeriveInput) -> syn::Result<()> {
    match &item.data {
        syn::Data::Struct(s) if matches!(s.fields, syn::Fields::Unit) => {}
        _ => {
            return Err(syn::Error::new(
                item.ident.span(),
                "#[derive(tvdyn::Model)] expects a unit struct: `struct Arm;`",
            ))
        }
    }
    if !item.generics.params.is_empty() {
        return Err(syn::Error::new(
            item.generics.span(),
            "#[derive(tvdyn::Model)] does not take generic parameters",
        ));
    }
    Ok(())
}

/// One `key = value` of `#[tvdyn(...)]`, into the URDF's path or the options.
fn key(
    meta: &syn::meta::ParseNestedMeta<'_>,
    urdf: &mut Option<syn::LitStr>,
    options: &mut Options,
) -> syn::Result<()> {
    let name = meta
        .path
        .get_ident()
        .map(|i| i.to_string())
        .unwrap_or_default();
    match name.as_str() {
        "urdf" => {
            let path: syn::LitStr = meta.value()?.parse()?;
            if path.value().is_empty() {
                return Err(syn::Error::new(
                    path.span(),
                    "urdf = \"\" names no file; expected the URDF's path relative to the crate directory",
                ));
            }
            *urdf = Some(path);
        }
        "gravity" => options.gravity = gravity(&meta.value()?.parse()?)?,
        "snap_angles" => {
            let value: syn::Expr = meta.value()?.parse()?;
            let tolerance = number(&value)?;
            if let Some(message) = crate::snap::check_tolerance(tolerance) {
                return Err(syn::Error::new(value.span(), format!("snap_angles: {message}")));
            }
            options.snap_angles = tolerance;
        }
        "lock" => options.lock = locks(&meta.value()?.parse()?)?,
        "tip" => options.tip = Some(meta.value()?.parse::<syn::LitStr>()?.value()),
        "root" => options.root = Some(meta.value()?.parse::<syn::LitStr>()?.value()),
        "accept_inertia" => options.accept_inertia = links(&meta.value()?.parse()?)?,
        _ => {
            return Err(meta.error(
                "unknown key: expected `urdf = \"...\"`, `gravity = [gx, gy, gz]`, `snap_angles = rad`, `lock = [\"joint\", (\"joint\", coordinate), ...]`, `tip = \"link\"`, `root = \"link\"` or `accept_inertia = [\"link\", ...]`",
            ))
        }
    }
    Ok(())
}

/// `gravity = [gx, gy, gz]`.
fn gravity(array: &syn::ExprArray) -> syn::Result<[f64; 3]> {
    let values: Vec<f64> = array.elems.iter().map(number).collect::<syn::Result<_>>()?;
    match values.as_slice() {
        &[x, y, z] => crate::dynamics::check_gravity([x, y, z])
            .map(|()| [x, y, z])
            .map_err(|message| syn::Error::new(array.span(), message)),
        _ => Err(syn::Error::new(
            array.span(),
            "gravity = [gx, gy, gz] takes three numbers",
        )),
    }
}

fn number(e: &syn::Expr) -> syn::Result<f64> {
    match e {
        syn::Expr::Lit(syn::ExprLit {
            lit: syn::Lit::Float(f),
            ..
        }) => f.base10_parse(),
        syn::Expr::Lit(syn::ExprLit {
            lit: syn::Lit::Int(i),
            ..
        }) => i.base10_parse::<i64>().map(|x| x as f64),
        syn::Expr::Unary(syn::ExprUnary {
            op: syn::UnOp::Neg(_),
            expr,
            ..
        }) => number(expr).map(|x| -x),
        other => Err(syn::Error::new(other.span(), "expected a number")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// What [`Request::parse`] makes of a derive's input.
    fn request(input: TokenStream) -> syn::Result<Request> {
        Request::parse(&syn::parse2(input)?)
    }

    fn robots() -> std::path::PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots")
    }

    /// A crate directory that is not UTF-8 is read, but `include_bytes!` cannot name the file: an error
    /// that says so, not a lossy path naming another file.
    #[cfg(unix)]
    #[test]
    fn a_crate_directory_that_is_not_utf8_is_an_error_that_says_so() {
        use std::os::unix::ffi::OsStrExt;
        let mut name = format!("tvdyn-derive-{}-", std::process::id()).into_bytes();
        name.push(0xff);
        let dir = std::env::temp_dir().join(std::ffi::OsStr::from_bytes(&name));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::copy(robots().join("nsk_two_link.urdf"), dir.join("nsk.urdf")).unwrap();
        let input = quote! { #[tvdyn(urdf = "nsk.urdf")] struct Arm; };
        let out = expand(input, &dir).to_string();
        assert!(out.contains("is not UTF-8, which include_bytes!"), "{out}");
        assert!(!out.contains("include_bytes !"), "{out}");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    /// An item that is not a unit struct is one error, with the stand-in beside it (the uses of
    /// `Arm::N` and of the traits then type-check); a generic one cannot have the stand-in.
    #[test]
    fn an_item_that_is_not_a_unit_struct_comes_with_the_stand_in() {
        let input = quote! { #[tvdyn(urdf = "nsk_two_link.urdf")] struct Arm { scale: f64 } };
        let out = expand(input, &robots()).to_string();
        assert_eq!(out.matches("compile_error").count(), 1, "{out}");
        assert!(out.contains("expects a unit struct"), "{out}");
        assert!(out.contains("pub const N : usize"), "{out}");
        let input = quote! { #[tvdyn(urdf = "nsk_two_link.urdf")] struct Arm<T>(T); };
        let out = expand(input, &robots()).to_string();
        assert!(!out.contains("pub const N"), "{out}");
    }

    /// Where the `compile_error!` of `source`'s expansion points, as (line, column).
    fn error_position(source: &str) -> (usize, usize) {
        let input: TokenStream = source.parse().unwrap();
        let out = expand(input, &robots());
        let ident = out
            .into_iter()
            .flat_map(|t| match t {
                proc_macro2::TokenTree::Group(g) => g.stream().into_iter().collect::<Vec<_>>(),
                other => vec![other],
            })
            .find(|t| matches!(t, proc_macro2::TokenTree::Ident(i) if i == "compile_error"))
            .expect("a compile_error!");
        let at = ident.span().start();
        (at.line, at.column)
    }

    /// An error of an option points at its key, one of the URDF at the path: `tip = "vesel"` is the
    /// key's mistake, not the file's.
    #[test]
    fn an_option_s_error_points_at_its_key() {
        let source = "#[tvdyn(urdf = \"nsk_two_link.urdf\",\n  tip = \"vesel\")] struct Arm;";
        assert_eq!(error_position(source), (2, 2));
        let source = "#[tvdyn(urdf = \"nsk_two_link.urdf\",\n  lock = [\"elbw\"])] struct Arm;";
        assert_eq!(error_position(source), (2, 2));
        let source = "#[tvdyn(urdf = \"missing.urdf\",\n  tip = \"vessel\")] struct Arm;";
        assert_eq!(error_position(source), (1, 15));
    }

    /// A missing file's message says where it was looked for, on its second line (the first is the
    /// library's, which the tests of the corpus pin).
    #[test]
    fn a_missing_urdf_says_where_it_was_looked_for() {
        let input = quote! { #[tvdyn(urdf = "urdf/nsk_two_link.urdf")] struct Arm; };
        let out = expand(input, &robots()).to_string();
        let looked = format!(
            "looked for {}",
            robots().join("urdf/nsk_two_link.urdf").display()
        );
        assert!(
            out.contains("cannot read the URDF: no such file\\n"),
            "{out}"
        );
        assert!(out.contains(&looked), "{out}");
    }

    /// Without cargo `CARGO_MANIFEST_DIR` is unset: the URDF is read from the working directory (a test's
    /// is its crate's), and `include_bytes!` names that file by its absolute path, not a path rustc would
    /// resolve from the source file.
    #[test]
    fn without_a_manifest_directory_the_tracked_path_is_the_file_read() {
        let input = quote! { #[tvdyn(urdf = "../robots/nsk_two_link.urdf")] struct Arm; };
        let out = expand(input, Path::new("")).to_string();
        let tracked = out
            .split("include_bytes ! (\"")
            .nth(1)
            .and_then(|rest| rest.split('"').next())
            .unwrap_or_else(|| panic!("no include_bytes!: {}", &out[..300.min(out.len())]));
        assert!(Path::new(tracked).is_absolute(), "{tracked}");
        let read = std::fs::read(tracked).unwrap();
        assert_eq!(
            read,
            std::fs::read(robots().join("nsk_two_link.urdf")).unwrap()
        );
    }

    #[test]
    fn expands_to_include_bytes_and_the_impl() {
        let input = quote! { #[tvdyn(urdf = "nsk_two_link.urdf")] struct Arm; };
        let out = expand(input, &robots()).to_string();
        assert!(out.contains("include_bytes !"), "{out}");
        assert!(
            out.contains("impl :: tvdyn :: Model < 2 , 5 , 2 > for Arm"),
            "{}",
            &out[..300]
        );
    }

    #[test]
    fn errors_become_compile_error_naming_file_line_col() {
        let cases = [
            (
                quote! { #[tvdyn(urdf = "missing.urdf")] struct Arm; },
                "missing.urdf:1:1: cannot read the URDF: no such file",
            ),
            (
                quote! { #[tvdyn(urdf = "/abs.urdf")] struct Arm; },
                "/abs.urdf:1:1: the URDF path is absolute",
            ),
            (
                quote! { #[tvdyn(urdf = ".")] struct Arm; },
                ".:1:1: the URDF path is a directory",
            ),
            (
                quote! { #[tvdyn(urdf = "nsk_two_link.urdf")] struct Arm(u8); },
                "expects a unit struct",
            ),
            (
                quote! { #[tvdyn(urdf = "nsk_two_link.urdf", speed = 3)] struct Arm; },
                "unknown key",
            ),
            (quote! { struct Arm; }, "missing #[tvdyn(urdf"),
            (
                quote! { #[tvdyn(urdf = "")] struct Arm; },
                "urdf = \\\"\\\" names no file",
            ),
            (
                quote! { #[tvdyn(urdf = "nsk_two_link.urdf", lock = ["a"], lock = ["b"])] struct Arm; },
                "`lock` is given twice; give it once",
            ),
            (
                quote! { #[tvdyn(urdf = "nsk_two_link.urdf", snap_angles = 0.5)] struct Arm; },
                "snap_angles: expected a tolerance in radians from 1e-11",
            ),
            (
                quote! { #[tvdyn(urdf = "nsk_two_link.urdf", snap_angles = "1e-4")] struct Arm; },
                "expected a number",
            ),
            (
                quote! { #[tvdyn(urdf = "nsk_two_link.urdf", lock = [elbow])] struct Arm; },
                "lock = [\\\"joint\\\", (\\\"joint\\\", coordinate), ...] takes joint names as strings",
            ),
            (
                quote! { #[tvdyn(urdf = "nsk_two_link.urdf", lock = [("elbow", "0.3")])] struct Arm; },
                "expected a number",
            ),
            (
                quote! { #[tvdyn(urdf = "nsk_two_link.urdf", lock = [("elbow", 0.3), ("elbow", 0.4)])] struct Arm; },
                "nsk_two_link.urdf:1:1: lock: joint \\\"elbow\\\" is held at 0.3 and at 0.4: expected one coordinate",
            ),
            (
                quote! { #[tvdyn(urdf = "nsk_two_link.urdf", lock = ["elbw"])] struct Arm; },
                "nsk_two_link.urdf:1:1: lock: robot \\\"nsk_two_link\\\" has no joint \\\"elbw\\\"; did you mean \\\"elbow\\\"?",
            ),
            // Gravity that would reach the derivation as infinities or NaNs (1e400 reads as infinity).
            (
                quote! { #[tvdyn(urdf = "nsk_two_link.urdf", gravity = [1e400, 0.0, -9.81])] struct Arm; },
                "gravity [inf, 0.0, -9.81]: expected three finite components of at most 1e4 m/s²",
            ),
            (
                quote! { #[tvdyn(urdf = "nsk_two_link.urdf", gravity = [0.0, 1e300, 0.0])] struct Arm; },
                "gravity [0.0, 1e300, 0.0]: expected three finite components of at most 1e4 m/s²",
            ),
            // Keys split over two attributes are one request, and a key in both is given twice.
            (
                quote! { #[tvdyn(gravity = [0.0, 0.0, -1.62])] #[tvdyn(urdf = "nsk_two_link.urdf", gravity = [0.0, 0.0, -9.81])] struct Arm; },
                "`gravity` is given twice; give it once",
            ),
            (
                quote! { #[tvdyn(gravity = [0.0, 0.0, -1.62])] struct Arm; },
                "missing `urdf = \\\"path/to/robot.urdf\\\"`",
            ),
        ];
        for (input, want) in cases {
            let out = expand(input, &robots()).to_string();
            assert!(out.contains(":: core :: compile_error !"), "{out}");
            assert!(out.contains(want), "{want:?} not in {out}");
            // Every error comes with the stand-in impls, so that it is the only one (a generic item,
            // which cannot have them, is `an_item_that_is_not_a_unit_struct_comes_with_the_stand_in`'s).
            assert!(out.contains("impl :: tvdyn :: Model"), "{out}");
            assert!(out.contains("impl :: tvdyn :: Kinematics"), "{out}");
        }
    }

    /// The angles `snap_angles` took are the doc of the type's inherent impl, where rustdoc shows them to the
    /// derive's user (its expansion keeps no comments); without the option the doc says which angles are
    /// kept near quarter turns and the tolerance that would take them.
    #[test]
    fn snapped_angles_are_documented_on_the_type() {
        let dir = std::env::temp_dir().join(format!("tvdyn-derive-snap-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let urdf = r#"<robot name="r">
  <link name="base"/>
  <link name="arm"><inertial><origin xyz="0.1 0.02 0"/><mass value="1"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="2" iyz="0" izz="3"/></inertial></link>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/>
    <origin xyz="0 0 0.1" rpy="1.5708 0 0"/><axis xyz="0 0 1"/><limit effort="1" velocity="1"/></joint>
</robot>"#;
        std::fs::write(dir.join("arm.urdf"), urdf).unwrap();
        let snapped = quote! { #[tvdyn(urdf = "arm.urdf", snap_angles = 1e-4)] struct Arm; };
        let out = expand(snapped, &dir).to_string();
        let doc = "# [doc = \" - joint \\\"j\\\" (line 6) rpy roll 1.5708 as π/2, moved 3.7e-6 rad\"] \
                   # [allow (dead_code , clippy :: all , clippy :: pedantic , clippy :: nursery)] impl Arm";
        assert!(out.contains(doc), "{doc} not in {out}");
        assert!(
            out.contains("within 0.0001 rad of (`snap_angles`)"),
            "{out}"
        );
        assert!(!out.contains("kept as written"), "{out}");
        let plain = expand(quote! { #[tvdyn(urdf = "arm.urdf")] struct Arm; }, &dir).to_string();
        assert!(!plain.contains("moved 3.7e-6"), "{plain}");
        let hint = "# [doc = \" 1 angle near a quarter turn is kept as written (as Pinocchio reads them), \
                    joint \\\"j\\\" (line 6) rpy roll 1.5708, 3.7e-6 rad from π/2: if they mean quarter \
                    turns, `snap_angles = 1e-5`";
        assert!(plain.contains(hint), "{hint} not in {plain}");
        assert!(plain.contains("impl Arm"), "{plain}");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    /// The opt-in snap reaches the options; without it they are the default (nothing snapped).
    #[test]
    fn snap_angles_is_configurable() {
        let input = quote! { #[tvdyn(urdf = "a.urdf", snap_angles = 1e-4)] struct Arm; };
        assert_eq!(request(input).unwrap().options.snap_angles, 1e-4);
        let input = quote! { #[tvdyn(urdf = "a.urdf")] struct Arm; };
        let default = request(input).unwrap().options.snap_angles;
        assert_eq!(default, crate::snap::DEFAULT);
    }

    /// `lock` reaches the options, a name alone held at 0, a name with its coordinate at that, and the
    /// joints it held are the doc of the type, the robot a joint shorter.
    #[test]
    fn locked_joints_are_documented_on_the_type() {
        let input = quote! { #[tvdyn(urdf = "a.urdf", lock = ["j1", ("j2", -0.5), ("j3", 2)])] struct Arm; };
        let locks = request(input).unwrap().options.lock;
        let want = [("j1", 0.0), ("j2", -0.5), ("j3", 2.0)].map(|(j, at)| Lock {
            joint: j.to_string(),
            at,
        });
        assert_eq!(locks, want);
        let input = quote! { #[tvdyn(urdf = "nsk_two_link.urdf", lock = ["elbow"])] struct Arm; };
        let out = expand(input, &robots()).to_string();
        let doc = "# [doc = \" - joint \\\"elbow\\\" (line";
        assert!(out.contains(doc), "{doc} not in {out}");
        assert!(out.contains("impl :: tvdyn :: Model < 1 ,"), "{out}");
    }

    /// `tip` reaches the options, and the joints off the chain to it are the doc of the type: on the NSK arm
    /// with its tip at the upper arm, the elbow is held still, the robot a joint shorter. A tip that is not
    /// a string is refused at the value.
    #[test]
    fn the_tip_and_the_root_reach_the_options_and_the_doc_of_the_type() {
        let input = quote! { #[tvdyn(urdf = "a.urdf", tip = "tool")] struct Arm; };
        let tip = request(input).unwrap().options.tip;
        assert_eq!(tip.as_deref(), Some("tool"));
        let input = quote! { #[tvdyn(urdf = "nsk_two_link.urdf", tip = "link1")] struct Arm; };
        let out = expand(input, &robots()).to_string();
        let doc = "off the chain to link \\\"link1\\\" (`tip`)";
        assert!(out.contains(doc), "{doc} not in {out}");
        assert!(out.contains("impl :: tvdyn :: Model < 1 ,"), "{out}");
        let input = quote! { #[tvdyn(urdf = "a.urdf", tip = "tool", root = "chest")] struct Arm; };
        let options = request(input).unwrap().options;
        assert_eq!(options.root.as_deref(), Some("chest"));
        let input = quote! { #[tvdyn(urdf = "nsk_two_link.urdf", root = "link1")] struct Arm; };
        let out = expand(input, &robots()).to_string();
        let doc = "above the chain's root link \\\"link1\\\" (`root`)";
        assert!(out.contains(doc), "{doc} not in {out}");
        assert!(out.contains("impl :: tvdyn :: Model < 1 ,"), "{out}");
        let input = quote! { #[tvdyn(urdf = "a.urdf", tip = link1)] struct Arm; };
        let e = request(input).err().expect("refused").to_string();
        assert!(e.contains("expected string literal"), "{e}");
    }

    /// `accept_inertia` reaches the options, and what it took is listed in the doc of the type; without it
    /// the file is refused, its message naming the statement.
    #[test]
    fn accepted_inertias_reach_the_options_and_the_doc_of_the_type() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/urdf_cases");
        let input = quote! { #[tvdyn(urdf = "no_body_inertia.urdf", accept_inertia = ["upper", "hand"])] struct Arm; };
        let accept = request(input.clone()).unwrap().options.accept_inertia;
        assert_eq!(accept, ["upper", "hand"]);
        let out = expand(input, &dir).to_string();
        for doc in [
            "Inertial data no body has, taken as written (`accept_inertia`",
            "- link \\\"upper\\\" (line 11): principal moments 1.000000e-2 + 2.000000e-2 < 5.000000e-2, past the triangle inequality by 66.7 %",
            "- link \\\"hand\\\" (line 18): zero mass with principal moments",
        ] {
            assert!(out.contains(doc), "{doc} not in {out}");
        }
        assert!(out.contains("impl :: tvdyn :: Model < 2 ,"), "{out}");
        let input = quote! { #[tvdyn(urdf = "no_body_inertia.urdf", accept_inertia = ["upper"])] struct Arm; };
        let out = expand(input, &dir).to_string();
        assert!(out.contains("compile_error"), "{out}");
        assert!(out.contains("accept_inertia = [\\\"hand\\\"]"), "{out}");
        let input = quote! { #[tvdyn(urdf = "a.urdf", accept_inertia = [upper])] struct Arm; };
        let e = request(input).err().expect("refused").to_string();
        assert!(
            e.contains("accept_inertia = [\"link\", ...] takes link names as strings"),
            "{e}"
        );
    }

    /// Every `#[tvdyn(...)]` is read: gravity in a second attribute is the model's.
    #[test]
    fn keys_in_two_attributes_are_one_request() {
        let input = quote! { #[tvdyn(urdf = "nsk_two_link.urdf")] #[tvdyn(gravity = [0.0, 0.0, -1.62])] struct Arm; };
        let out = expand(input, &robots()).to_string();
        assert!(!out.contains("compile_error"), "{out}");
        assert!(
            out.contains("const GRAVITY : [f64 ; 3] = [0.0 , 0.0 , - 1.62]"),
            "{out}"
        );
    }

    #[test]
    fn gravity_is_configurable() {
        let input =
            quote! { #[tvdyn(urdf = "nsk_two_link.urdf", gravity = [0.0, -9.81, 0])] struct Arm; };
        let out = expand(input, &robots()).to_string();
        assert!(
            out.contains("const GRAVITY : [f64 ; 3] = [0.0 , - 9.81 , 0.0]"),
            "{out}"
        );
    }
}
