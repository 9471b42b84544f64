//! Formatting the generated code with prettyplease, one method at a time and on every core (issue 14,
//! point 4): a 24-joint chain's 12 MB of methods parsed as one `syn::File` took 6.5 s and most of the
//! generator's memory, while each method formats alone exactly as it does inside its impl.
//!
//! The emitter marks every method it prints with [`BEGIN`] and [`END`] comment lines (which the derive's
//! tokenizer, like every Rust tokenizer, drops). Here the marked methods are cut out and replaced by
//! placeholders, the small skeleton that remains (impl headers, constants, doc comments, selectors) is
//! formatted as a whole, and each method is formatted alone inside a stand-in impl, in parallel; the
//! placeholders' lines are then replaced by the methods' lines. The result is the text prettyplease prints
//! for the whole file (the snapshot tests pin it), since it formats an impl's items independently of each
//! other at the impl's indentation.

use std::sync::atomic::{AtomicUsize, Ordering};

/// The line the emitter writes before a method.
pub const BEGIN: &str = "//@tvdyn-method\n";
/// The line the emitter writes after it.
pub const END: &str = "//@tvdyn-method-end\n";

/// The placeholder of method `k` in the skeleton.
fn placeholder(k: usize) -> String {
    format!("fn __tvdyn_method_{k}() {{}}")
}

/// Formats `code`, an emitted file whose methods are marked by [`BEGIN`] / [`END`].
pub fn format(code: &str) -> Result<String, syn::Error> {
    let (skeleton, methods) = split(code);
    let skeleton = unparse(&skeleton)?;
    let methods = format_methods(&methods)?;
    let mut out =
        String::with_capacity(skeleton.len() + methods.iter().map(String::len).sum::<usize>());
    let mut next = 0;
    for line in skeleton.lines() {
        if next < methods.len() && line.trim() == placeholder(next) {
            out += &methods[next];
            next += 1;
        } else {
            out += line;
            out.push('\n');
        }
    }
    if next != methods.len() {
        return Err(syn::Error::new(
            proc_macro2::Span::call_site(),
            format!("placeholder of method {next} not found in the formatted skeleton"),
        ));
    }
    Ok(out)
}

/// The skeleton with a placeholder for each marked method, and the methods.
fn split(code: &str) -> (String, Vec<&str>) {
    let mut skeleton = String::new();
    let mut methods = Vec::new();
    let mut rest = code;
    while let Some(start) = rest.find(BEGIN) {
        let after = &rest[start + BEGIN.len()..];
        let Some(len) = after.find(END) else { break };
        skeleton += &rest[..start];
        skeleton += &placeholder(methods.len());
        skeleton.push('\n');
        methods.push(&after[..len]);
        rest = &after[len + END.len()..];
    }
    skeleton += rest;
    (skeleton, methods)
}

/// Each method formatted alone, as the lines it has inside an impl (indented by four spaces), in the order
/// given; on as many threads as the machine has cores.
///
/// A method's syntax tree takes tens of times its text: the largest goes first, then the others from the
/// smallest up, so that the two largest (a 24-joint chain's Coriolis matrix and forward dynamics, half of
/// its lines) are not held at the same time.
fn format_methods(methods: &[&str]) -> Result<Vec<String>, syn::Error> {
    let threads = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .min(methods.len().max(1));
    let mut order: Vec<usize> = (0..methods.len()).collect();
    order.sort_by_key(|&k| methods[k].len());
    if let Some(largest) = order.pop() {
        order.insert(0, largest);
    }
    let next = AtomicUsize::new(0);
    let work = || -> Vec<(usize, Result<String, String>)> {
        let mut done = Vec::new();
        loop {
            let Some(&k) = order.get(next.fetch_add(1, Ordering::Relaxed)) else {
                break done;
            };
            let method = methods[k];
            // syn's errors hold spans that cannot leave the thread: keep the message.
            done.push((k, format_method(method).map_err(|e| e.to_string())));
        }
    };
    let mut results: Vec<(usize, Result<String, String>)> = std::thread::scope(|s| {
        let handles: Vec<_> = (1..threads).map(|_| s.spawn(work)).collect();
        let mut all = work();
        for h in handles {
            all.extend(h.join().unwrap_or_default());
        }
        all
    });
    if results.len() != methods.len() {
        return Err(error("a formatting thread stopped".into()));
    }
    results.sort_by_key(|(k, _)| *k);
    results.into_iter().map(|(_, r)| r.map_err(error)).collect()
}

/// One method as formatted inside an impl: prettyplease's text of `impl __TvdynFormat { method }` without
/// its first and last lines.
fn format_method(method: &str) -> Result<String, syn::Error> {
    let text = unparse(&format!("impl __TvdynFormat {{\n{method}}}\n"))?;
    let body = text
        .strip_prefix("impl __TvdynFormat {\n")
        .and_then(|t| t.strip_suffix("}\n"))
        .ok_or_else(|| error(format!("unexpected formatting of a method: {text:.80}")))?;
    Ok(body.to_string())
}

fn unparse(code: &str) -> Result<String, syn::Error> {
    Ok(prettyplease::unparse(&syn::parse_file(code)?))
}

fn error(message: String) -> syn::Error {
    syn::Error::new(proc_macro2::Span::call_site(), message)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn marked(method: &str) -> String {
        format!("{BEGIN}{method}{END}")
    }

    #[test]
    fn methods_formatted_alone_equal_the_whole_file_formatted() {
        let methods = [
            "/// doc\n#[inline] fn a(&self, x: &f64) -> f64 { let t0 = x * x; t0 + 1.0 }\n",
            "fn b<T: ::tvdyn::Real>(&self) -> [T; 2] { [T::from_f64(0.5), T::from_f64(0.25)] }\n",
        ];
        let code = format!(
            "impl X {{ const N: usize = 2;\n{}\n/// docs outside\n{}}}\nimpl Y for X {{ {}}}\n",
            marked(methods[0]),
            marked(methods[1]),
            marked(methods[0])
        );
        let plain = code.replace(BEGIN, "").replace(END, "");
        assert_eq!(format(&code).unwrap(), unparse(&plain).unwrap());
    }

    #[test]
    fn a_method_that_does_not_parse_is_an_error() {
        let code = format!(
            "impl X {{\n{}}}\n",
            marked("fn a(&self) -> f64 { 1.0 +  }\n")
        );
        assert!(format(&code).is_err());
    }
}
