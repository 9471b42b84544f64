//! The expansion of `#[derive(tvdyn::Model)]`, as an ordinary function of token streams so that it can be
//! tested without a compiler in the loop. The proc-macro crate only forwards to [`expand`].
//!
//! ```ignore
//! #[derive(tvdyn::Model)]
//! #[tvdyn(urdf = "robots/nsk_two_link.urdf", gravity = [0.0, 0.0, -9.81])]
//! pub struct NskTwoLink;
//! ```

use std::path::Path;

use proc_macro2::TokenStream;
use quote::quote;
use syn::spanned::Spanned;

use crate::Options;

/// Expands the derive on `input`; `manifest_dir` is the deriving crate's `CARGO_MANIFEST_DIR`, against
/// which the URDF path is resolved. Every error becomes a `compile_error!` at the attribute.
pub fn expand(input: TokenStream, manifest_dir: &Path) -> TokenStream {
    match try_expand(input, manifest_dir) {
        Ok(tokens) => tokens,
        Err(e) => e.to_compile_error(),
    }
}

fn try_expand(input: TokenStream, manifest_dir: &Path) -> syn::Result<TokenStream> {
    let item: syn::DeriveInput = syn::parse2(input)?;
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
    let attr = item
        .attrs
        .iter()
        .find(|a| a.path().is_ident("tvdyn"))
        .ok_or_else(|| {
            syn::Error::new(
                item.ident.span(),
                "missing #[tvdyn(urdf = \"path/to/robot.urdf\")]",
            )
        })?;
    let mut urdf: Option<syn::LitStr> = None;
    let mut options = Options::default();
    attr.parse_nested_meta(|meta| {
        if meta.path.is_ident("urdf") {
            urdf = Some(meta.value()?.parse()?);
            Ok(())
        } else if meta.path.is_ident("gravity") {
            let array: syn::ExprArray = meta.value()?.parse()?;
            let values: Vec<f64> = array.elems.iter().map(number).collect::<syn::Result<_>>()?;
            match values.as_slice() {
                [x, y, z] => options.gravity = [*x, *y, *z],
                _ => {
                    return Err(syn::Error::new(
                        array.span(),
                        "gravity = [gx, gy, gz] takes three numbers",
                    ))
                }
            }
            Ok(())
        } else {
            Err(meta.error("unknown key: expected `urdf = \"...\"` or `gravity = [gx, gy, gz]`"))
        }
    })?;
    let urdf = urdf
        .ok_or_else(|| syn::Error::new(attr.span(), "missing `urdf = \"path/to/robot.urdf\"`"))?;
    let path = urdf.value();
    let (full, text) = crate::read_urdf(manifest_dir, &path)
        .map_err(|e| syn::Error::new(urdf.span(), e.to_string()))?;
    let model = crate::load(&path, &text, &options)
        .map_err(|e| syn::Error::new(urdf.span(), e.to_string()))?;
    let code = crate::emit_code(&path, &model, &item.ident.to_string())
        .map_err(|e| syn::Error::new(urdf.span(), e.to_string()))?;
    let implementation: TokenStream = code.parse().map_err(|e| {
        syn::Error::new(
            urdf.span(),
            format!("{path}:1:1: internal error: generated code does not lex ({e})"),
        )
    })?;
    let full = full.to_string_lossy().into_owned();
    Ok(quote! {
        // Makes rustc rebuild when the URDF changes.
        const _: &[u8] = include_bytes!(#full);
        #implementation
    })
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

    fn robots() -> std::path::PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots")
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
        ];
        for (input, want) in cases {
            let out = expand(input, &robots()).to_string();
            assert!(out.starts_with(":: core :: compile_error !"), "{out}");
            assert!(out.contains(want), "{want:?} not in {out}");
        }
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
