//! tvdyn-codegen: annotated URDF → time-varying Lagrangian model → specialised Rust.
//!
//! The data flow is one way, one module a stage:
//! [`urdf`] (parse, with positions) → [`lock`] and [`snap`] (opt-in) → [`check`] (every rule, all errors collected) →
//! [`chain`] (bodies, lumping) → [`slide`] (weighed) → [`dynamics`] (the symbolic model, on the expression
//! graph of [`sym`], with its [`base`] parameters) → [`emit`] (Rust) or [`eval`] (numbers). What the model
//! delivers — its terms, their inputs and shapes — is the table of [`terms`]. The derive macro, `build.rs`
//! scripts and the `tvdyn` CLI all call [`load`] and [`generate`].

pub mod base;
pub mod chain;
pub mod check;
pub mod derive;
pub mod diag;
pub mod dynamics;
pub mod emit;
pub mod eval;
pub mod format;
pub mod lock;
pub mod slide;
pub mod snap;
pub mod sym;
pub mod terms;
pub mod urdf;

pub use diag::{Diagnostic, Diagnostics, Pos};
pub use dynamics::{Formulation, Options, SymbolicModel};

/// Parses, checks and derives the model of URDF `text`; `file` names it in messages.
pub fn load(file: &str, text: &str, options: &Options) -> Result<SymbolicModel, Diagnostics> {
    dynamics::check_gravity(options.gravity).map_err(|message| {
        Diagnostics(vec![Diagnostic {
            file: file.into(),
            pos: Pos { line: 1, col: 1 },
            message,
        }])
    })?;
    let mut urdf = urdf::parse(file, text)?;
    let locked = lock::lock_joints(
        file,
        &mut urdf,
        &options.lock,
        options.tip.as_deref(),
        options.root.as_deref(),
    )?;
    let snapped = snap_checked(file, &mut urdf, options)?;
    let checked = check::check_accepting(&urdf, &options.accept_inertia)?;
    let mut chain = chain::build(&checked);
    chain.locked = locked;
    chain.snapped = snapped;
    chain.near_turns = snap::near_quarter_turns(&urdf);
    chain.snap_tolerance = options.snap_angles;
    Ok(derive_weighing_slides(&chain, options))
}

/// The model of `chain` with its frames as written, or with its dynamics in frames slid along the joints'
/// axes ([`slide`]) where the generated code then has fewer operations in all and at most 2 % more in
/// `control_step` (which shares less when the regressor is in other frames than the dynamics: the synthetic
/// chains' grows 2–3 %; the Gen3's, slid, 0.4 % against M 10 % and C 3 % fewer operations), and the same
/// parameters (a column is kept where it is not identically zero, which rounding in either derivation
/// could tip). The Gen3's one pass, slid, ran 1.11–1.20 × its time in the file's frames, where its M and C
/// ran 0.93 and 0.88 × (BENCHMARKS.md §1, twenty-eighth session); slid it has 2,132 temporaries and was
/// printed in segments, which since the twenty-ninth session leaves `control_step` to the separate calls
/// (`emit`'s `would_be_segmented`), so the count weighed here is of a function it no longer generates.
/// Without the 2 % the Kinova's M would take 342 operations instead of 330.
fn derive_weighing_slides(chain: &chain::Chain, options: &Options) -> SymbolicModel {
    let written = dynamics::derive(chain, options);
    let Some(slid) = slide::slid(chain) else {
        return written;
    };
    let mut other = dynamics::derive_in(chain, Some(&slid), options);
    let ops = (other.code_ops(), written.code_ops());
    let names = |ps: &[dynamics::Parameter]| ps.iter().map(|p| p.name.clone()).collect::<Vec<_>>();
    let same = names(&other.phi0) == names(&written.phi0)
        && names(&other.phi1) == names(&written.phi1)
        && other.base.columns.len() == written.base.columns.len();
    let one_pass = |m: &SymbolicModel| {
        let bundles = m.bundle_ops();
        bundles
            .iter()
            .find(|(method, _)| *method == "control_step")
            .map(|(_, c)| *c)
    };
    let one_pass_within = match (one_pass(&other), one_pass(&written)) {
        // 2 %: within the spread of the one pass's time (BENCHMARKS.md §1).
        (Some(slid), Some(written)) => slid * 50 <= written * 51,
        (slid, written) => slid <= written,
    };
    if same && ops.0 < ops.1 && one_pass_within {
        other.chain.slide_weighed = Some(ops);
        other
    } else {
        written
    }
}

/// The opt-in snap ([`snap`]) of a parsed URDF: the tolerance held to its range, and the file checked as
/// written first, so that an error quotes the angles it writes. Nothing to do at the default.
fn snap_checked(
    file: &str,
    urdf: &mut urdf::Urdf,
    options: &Options,
) -> Result<Vec<snap::Snapped>, Diagnostics> {
    let tolerance = options.snap_angles;
    if tolerance <= snap::DEFAULT {
        return Ok(Vec::new());
    }
    if let Some(message) = snap::check_tolerance(tolerance) {
        return Err(Diagnostics(vec![Diagnostic {
            file: file.into(),
            pos: Pos { line: 1, col: 1 },
            message: format!("snap_angles: {message}"),
        }]));
    }
    check::check_accepting(urdf, &options.accept_inertia)?;
    Ok(snap::snap_angles(urdf, tolerance))
}

/// The generated Rust for URDF `text`: `impl tvdyn::Model for <type_name>`, formatted, with an
/// `@generated` header naming `file`.
pub fn generate(
    file: &str,
    text: &str,
    type_name: &str,
    options: &Options,
) -> Result<String, Diagnostics> {
    let model = load(file, text, options)?;
    generate_for(file, model, type_name)
}

/// The generated Rust of a model already derived (see [`generate`]): a command that needs the model too
/// parses the URDF once. Takes the model to free it before formatting: its expression graph is the larger
/// part of the memory (333 MB of a 24-joint chain's 790 MB peak, BENCHMARKS.md §4), the formatter's syntax
/// trees the other.
pub fn generate_for(
    file: &str,
    model: SymbolicModel,
    type_name: &str,
) -> Result<String, Diagnostics> {
    let code = emit_code(file, &model, type_name)?;
    let header = header(file, &model, type_name);
    drop(model);
    let body = format(&code)
        .map_err(|e| internal_error(file, format!("the generated code does not parse ({e})")))?;
    Ok(format!("{header}{body}"))
}

/// The unformatted impls of `model`; an inconsistency of the emitter is an internal error naming `file`.
pub fn emit_code(
    file: &str,
    model: &SymbolicModel,
    type_name: &str,
) -> Result<String, Diagnostics> {
    emit::emit_impl(model, type_name).map_err(|e| internal_error(file, e.to_string()))
}

/// An error of the generator itself, not of the input: reported against the file, at its start.
fn internal_error(file: &str, what: String) -> Diagnostics {
    Diagnostics(vec![Diagnostic {
        file: file.to_string(),
        pos: Pos { line: 1, col: 1 },
        message: format!("internal error: {what}; please report it"),
    }])
}

/// The `@generated` header: where the code comes from, the sizes, the operations of each term and the form
/// each was derived in.
pub fn header(file: &str, model: &SymbolicModel, type_name: &str) -> String {
    let locked = locked_lines(model);
    let forms: String = model.forms.iter().map(|c| format!("//   {c}\n")).collect();
    let no_mass: String = model
        .no_mass_lines()
        .iter()
        .map(|l| format!("// The {l}.\n"))
        .collect();
    format!(
        "// @generated by tvdyn-codegen {} from `{}`: do not edit.\n\
         // Robot \"{}\": {} joints, φ0 {} constant parameters, φ1 {} time-varying; the type is `{type_name}`.\n\
         // Operations: {}.\n\
         // Frames ({} links), each set together: {}.{}\n\
         {locked}{}{}{}{}{no_mass}{}\
         // Each term in the exact form with the fewest operations (the other forms' counts in parentheses):\n\
         {forms}\n",
        env!("CARGO_PKG_VERSION"),
        comment_text(file),
        comment_text(&model.robot),
        model.dof(),
        model.phi0.len(),
        model.phi1.len(),
        op_counts(&model.op_counts()),
        model.chain.frames.len(),
        op_counts(&model.frame_op_counts()),
        frames_slid_note(model),
        snapped_lines(model),
        near_turns_line(model),
        accepted_lines(model),
        slid_line(model),
        no_avx512_line(model),
    )
}

/// The header's line saying that the dispatched functions have no AVX-512 copy, for a model past
/// [`emit::plan::AVX512_MAX_OPERATIONS`] ([`emit::plan::leaves_out_avx512`]); nothing for the others, which have it.
fn no_avx512_line(model: &SymbolicModel) -> String {
    let Some(ops) = emit::plan::leaves_out_avx512(model) else {
        return String::new();
    };
    format!(
        "// Its dispatched functions have no AVX-512 copy (`tvdyn::dispatch`): {ops} operations in all, past {}.\n",
        emit::plan::AVX512_MAX_OPERATIONS
    )
}

/// The header's lines of the joints `lock` held still, if any.
fn locked_lines(model: &SymbolicModel) -> String {
    statement_lines(
        "Joints held still (`lock`, `tip`, `root`), each taken as a fixed joint at its <origin> moved to the coordinate it is held at: the robot as its user stated it, not as written",
        &model.chain.locked,
    )
}

/// `// title:` and a line for each item of an opt-in's statement, or nothing where it changed nothing.
fn statement_lines<T: std::fmt::Display>(title: &str, items: &[T]) -> String {
    if items.is_empty() {
        return String::new();
    }
    let lines: String = items.iter().map(|i| format!("//   {i}\n")).collect();
    format!("// {title}:\n{lines}")
}

/// `M 94+ 119* 10trig, …`: each term's additions, multiplications, divisions (where any) and sines and
/// cosines.
fn op_counts(counts: &[(&str, sym::OpCount)]) -> String {
    counts
        .iter()
        .map(|(term, c)| {
            let divs = if c.divs > 0 {
                format!(" {}/", c.divs)
            } else {
                String::new()
            };
            format!("{term} {}+ {}*{divs} {}trig", c.adds, c.muls, c.trig)
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// The header's lines of the angles `snap_angles` took as quarter turns, if any.
fn snapped_lines(model: &SymbolicModel) -> String {
    let title = format!(
        "Angles taken as the quarter turns they are within {} rad of (`snap_angles`): the robot as its user stated it, not as written",
        model.chain.snap_tolerance
    );
    statement_lines(&title, &model.chain.snapped)
}

/// The header's line of the angles kept as written near quarter turns, if any: the hint of
/// [`snap::NearTurns`].
fn near_turns_line(model: &SymbolicModel) -> String {
    match &model.chain.near_turns {
        None => String::new(),
        Some(near) => format!("// {}.\n", near_turns_text(near)),
    }
}

/// What the header and the type's rustdoc say of the angles kept near quarter turns.
pub(crate) fn near_turns_text(near: &snap::NearTurns) -> String {
    let tolerance = near.tolerance();
    format!(
        "{near}: if they mean quarter turns, `snap_angles = {tolerance}` (`--snap-angles {tolerance}`) takes \
         them so, with fewer operations (a rotation through quarter turns permutes axes)"
    )
}

/// The header's lines of the inertial data `accept_inertia` took as written, if any.
fn accepted_lines(model: &SymbolicModel) -> String {
    statement_lines(
        "Inertial data no body has, taken as written (`accept_inertia`; none makes M indefinite): the robot as its user stated it",
        &model.chain.accepted_inertia,
    )
}

/// The header's line of the body frames slid along their joints' axes, if they were.
fn slid_line(model: &SymbolicModel) -> String {
    match model.chain.slide_weighed {
        None => String::new(),
        Some((slid, written)) => format!(
            "// Body frames slid along their joints' axes (the same motion; φ0 and the links' frames as the file states them), {slid} operations against {written} as written: {}.\n",
            model.chain.slid.iter().map(|s| s.to_string()).collect::<Vec<_>>().join(", ")
        ),
    }
}

/// The frames' sets taken through the slid body frames, if any, after the frames' operations.
fn frames_slid_note(model: &SymbolicModel) -> String {
    if model.frames_slid.is_empty() {
        return String::new();
    }
    let sets: Vec<String> = model
        .frames_slid
        .iter()
        .map(|(set, slid, written)| format!("{set} {slid} operations against {written}"))
        .collect();
    format!(
        " Through the slid body frames, where that is a tenth shorter or more: {}.",
        sets.join(", ")
    )
}

/// Formats emitted Rust code with prettyplease, method by method on every core ([`format::format`]).
pub fn format(code: &str) -> Result<String, syn::Error> {
    format::format(code)
}

/// A type name for a robot: `nsk_two_link` → `NskTwoLink`.
pub fn type_name(robot: &str) -> String {
    let mut out = String::new();
    let mut upper = true;
    for c in robot.chars() {
        if c.is_ascii_alphanumeric() {
            if upper {
                out.extend(c.to_uppercase());
            } else {
                out.push(c);
            }
            upper = false;
        } else {
            upper = true;
        }
    }
    if out.is_empty() || out.starts_with(|c: char| c.is_ascii_digit()) {
        out.insert(0, 'R');
    }
    // `self` becomes `Self`, a keyword: the one CamelCase word a robot's name can turn into that is not a
    // valid type name.
    if !is_type_name(&out) {
        out += "Robot";
    }
    out
}

/// Whether `name` can name the type the generated impls are for: a Rust identifier, not a keyword (a raw
/// identifier `r#…` is an identifier too).
pub fn is_type_name(name: &str) -> bool {
    syn::parse_str::<syn::Ident>(name).is_ok()
}

/// `s` for a line comment of the generated code: on one line ([`diag::one_line`]).
pub fn comment_text(s: &str) -> String {
    diag::one_line(s)
}

/// A small deterministic generator (SplitMix64) for the numeric checks the generator makes.
#[derive(Clone, Debug)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// Seeded.
    pub fn new(seed: u64) -> Self {
        SplitMix64(seed)
    }

    /// Next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        let u = (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        lo + (hi - lo) * u
    }
}

/// Reads the URDF at `path` (as the user wrote it) relative to `base`, refusing paths that would make a
/// build depend on the machine: absolute paths, and anything that is not a readable file. This is the
/// derive's rule, whose paths are relative to the deriving crate; the CLI reads any path
/// ([`read_urdf_anywhere`]).
pub fn read_urdf(
    base: &std::path::Path,
    path: &str,
) -> Result<(std::path::PathBuf, String), Diagnostics> {
    if std::path::Path::new(path).is_absolute() {
        return Err(path_error(path, "the URDF path is absolute; give it relative to the crate directory (CARGO_MANIFEST_DIR) so that the build works on every machine".into()));
    }
    read_urdf_anywhere(base, path)
}

/// Reads the URDF at `path`, relative to `base` unless it is absolute. The text is UTF-8 (a byte-order
/// mark is accepted); a file that is not says where its first bad byte is.
pub fn read_urdf_anywhere(
    base: &std::path::Path,
    path: &str,
) -> Result<(std::path::PathBuf, String), Diagnostics> {
    if path.is_empty() {
        return Err(path_error(path, "the URDF path is empty".into()));
    }
    let full = base.join(path);
    let text = read_urdf_file(&full, path)?;
    Ok((full, text))
}

/// Reads the URDF file at `full`, named `label` in messages (a path that is not UTF-8 is read as it is,
/// shown lossily): a file, not a directory, of at most [`urdf::MAX_BYTES`] — no more is read, so that a
/// device without end (`/dev/zero`) is refused rather than read until memory runs out — in UTF-8 (a
/// byte-order mark is accepted); a file that is not says where its first bad byte is.
pub fn read_urdf_file(full: &std::path::Path, label: &str) -> Result<String, Diagnostics> {
    use std::io::Read as _;
    let cannot =
        |e: std::io::Error| path_error(label, format!("cannot read the URDF: {}", io_reason(&e)));
    let meta = std::fs::metadata(full).map_err(cannot)?;
    if meta.is_dir() {
        return Err(path_error(
            label,
            "the URDF path is a directory, expected a .urdf file".into(),
        ));
    }
    let mut bytes = Vec::new();
    std::fs::File::open(full)
        .and_then(|f| f.take(urdf::MAX_BYTES as u64 + 1).read_to_end(&mut bytes))
        .map_err(cannot)?;
    urdf_text(bytes, label, meta.is_file().then_some(meta.len()))
}

/// The text of a URDF read as `bytes`, at most [`urdf::MAX_BYTES`] + 1 of them (one more than the limit
/// says there is more: `size` is the whole file's, where it is a regular file), named `label` in messages:
/// UTF-8, a file that is not saying where its first bad byte is. For a URDF read from a stream (the CLI's
/// `-`, standard input).
pub fn urdf_text(bytes: Vec<u8>, label: &str, size: Option<u64>) -> Result<String, Diagnostics> {
    if bytes.len() > urdf::MAX_BYTES {
        let size = match size {
            Some(len) => format!("{len} bytes"),
            None => format!(
                "more than {} bytes (not a regular file; read no further)",
                urdf::MAX_BYTES
            ),
        };
        return Err(path_error(
            label,
            format!(
                "the file is {size}; the limit is {} MiB ({} bytes)",
                urdf::MAX_BYTES >> 20,
                urdf::MAX_BYTES
            ),
        ));
    }
    String::from_utf8(bytes).map_err(|e| {
        // Point at the first bad byte: the text before it is valid.
        let valid = e.utf8_error().valid_up_to();
        let bytes = e.as_bytes();
        let before = std::str::from_utf8(&bytes[..valid]).unwrap_or_default();
        let pos = urdf::pos_of_offset(before, valid);
        Diagnostics(vec![Diagnostic {
            file: label.to_string(),
            pos,
            message: format!(
                "the URDF is not valid UTF-8: byte 0x{:02X} at offset {valid}; save the file as UTF-8",
                bytes[valid]
            ),
        }])
    })
}

/// An error about a path itself, at 1:1.
fn path_error(path: &str, message: String) -> Diagnostics {
    Diagnostics(vec![Diagnostic {
        file: path.to_string(),
        pos: Pos { line: 1, col: 1 },
        message,
    }])
}

fn io_reason(e: &std::io::Error) -> String {
    match e.kind() {
        std::io::ErrorKind::NotFound => "no such file".into(),
        std::io::ErrorKind::PermissionDenied => "permission denied".into(),
        _ => e.to_string().to_lowercase(),
    }
}
