//! The `tvdyn` command as a library: [`run`] takes the arguments and writes what the command prints, so that
//! tests can call exactly what the binary does.
//!
//! ```text
//! tvdyn generate <URDF> [--type <NAME>] [--gravity <GX,GY,GZ>] [--snap-angles <RAD>] [--lock <JOINT[=Q]>]... [--tip <LINK>] [--root <LINK>] [--accept-inertia <LINK>]...
//! tvdyn eval <URDF> <STATES> [--snap-angles <RAD>] [--lock <JOINT[=Q]>]... [--tip <LINK>] [--root <LINK>] [--accept-inertia <LINK>]...
//! ```
//! Input errors go to stderr as `file:line:col: message` (URDF) or `file: states[i]…: message` (states), with
//! exit status 1; usage errors name the bad argument, with status 2.

pub mod eval_json;

use std::io::{Read, Write};
use std::path::PathBuf;

use clap::{value_parser, Arg, ArgMatches, Command};
use tvdyn_codegen::lock::Lock;
use tvdyn_codegen::Options;

/// The command line, on clap's builder (its derive would compile a second `syn` for a dozen lines).
pub fn command() -> Command {
    let urdf = || {
        Arg::new("urdf")
            .value_name("URDF")
            .required(true)
            .value_parser(value_parser!(PathBuf))
            .help("The annotated URDF: relative to the working directory, or absolute; - reads it from standard input")
    };
    Command::new("tvdyn")
        .version(env!("CARGO_PKG_VERSION"))
        .about(env!("CARGO_PKG_DESCRIPTION"))
        .subcommand_required(true)
        .arg_required_else_help(true)
        .subcommand(
            Command::new("generate")
                .about("Print the generated `impl tvdyn::Model` (formatted Rust) for an annotated URDF")
                .arg(urdf())
                .arg(
                    Arg::new("type")
                        .long("type")
                        .value_name("NAME")
                        .value_parser(parse_type_name)
                        .help("The type the impls are for (default: the robot's name in CamelCase)"),
                )
                .arg(
                    Arg::new("gravity")
                        .long("gravity")
                        .value_name("GX,GY,GZ")
                        .allow_hyphen_values(true)
                        .value_parser(parse_gravity)
                        .help("Gravity in the root frame, m/s² (default 0,0,-9.81)"),
                )
                .arg(snap_angles())
                .arg(lock())
                .arg(tip())
                .arg(root())
                .arg(accept_inertia()),
        )
        .subcommand(
            Command::new("eval")
                .about("Evaluate every term of the model at the states of a JSON file and print them as JSON")
                .arg(urdf())
                .arg(
                    Arg::new("states")
                        .value_name("STATES")
                        .required(true)
                        .value_parser(value_parser!(PathBuf))
                        .help("The states: `{\"gravity\": [..], \"states\": [{\"q\": [..], \"qd\": [..], …}]}` (see the README); - reads them from standard input"),
                )
                .arg(snap_angles())
                .arg(lock())
                .arg(tip())
                .arg(root())
                .arg(accept_inertia()),
        )
}

/// `--lock JOINT[=Q]`, repeatable, both commands: the derive's `lock`, a name alone held at 0.
fn lock() -> Arg {
    Arg::new("lock")
        .long("lock")
        .value_name("JOINT[=Q]")
        .action(clap::ArgAction::Append)
        .value_parser(parse_lock)
        .help("Hold JOINT still at q = Q (rad or m, default 0), as a fixed joint at its <origin> moved by Q (a gripper's fingers, a branch off the chain, a torso at its height; opt-in, repeatable, listed in generate's header)")
}

/// `JOINT` or `JOINT=Q`: split at the last `=` where what follows is a number, so that a name with an `=`
/// in it can still be held at 0.
fn parse_lock(s: &str) -> Result<Lock, String> {
    // `elbow = 0.3` is `elbow=0.3`: the spaces around the name are the shell's quoting, not the name.
    match s.rsplit_once('=') {
        Some((joint, at)) => match at.trim().parse::<f64>() {
            Ok(at) if at.is_finite() => Ok(Lock {
                joint: joint.trim().to_string(),
                at,
            }),
            Ok(_) => Err(format!(
                "expected a finite coordinate after `=`, found {at:?}"
            )),
            Err(_) => Ok(Lock::at_zero(s.trim())),
        },
        None => Ok(Lock::at_zero(s.trim())),
    }
}

/// `--tip LINK`, both commands: the derive's `tip`.
fn tip() -> Arg {
    Arg::new("tip")
        .long("tip")
        .value_name("LINK")
        .help("End the chain at LINK: every joint off the path from the file's root to it held still at q = 0, as --lock holds one (an arm of a tree: a humanoid's, a mobile manipulator's; opt-in, listed in generate's header)")
}

/// `--root LINK`, both commands: the derive's `root`.
fn root() -> Arg {
    Arg::new("root")
        .long("root")
        .value_name("LINK")
        .help("Start the chain at LINK: every joint on the path from the file's root to it held still at q = 0 or where --lock puts it (and, without --tip, every joint outside its subtree), as --lock holds one (a torso-mounted arm without its waist, MoveIt's chain base_link; gravity and frames stay in the file's root frame; opt-in, listed in generate's header)")
}

/// `--accept-inertia LINK`, repeatable, both commands: the derive's `accept_inertia`.
fn accept_inertia() -> Arg {
    Arg::new("accept_inertia")
        .long("accept-inertia")
        .value_name("LINK")
        .action(clap::ArgAction::Append)
        .help("Take LINK's inertial data as written although no real body has them: a tensor past the triangle inequality, or an inertia on a massless link (data that cannot make M indefinite; a negative moment is always refused). Repeatable; each LINK must have such data; listed in generate's header")
}

/// `--snap-angles RAD`, both commands: the derive's `snap_angles`.
fn snap_angles() -> Arg {
    Arg::new("snap_angles")
        .long("snap-angles")
        .value_name("RAD")
        .allow_hyphen_values(true)
        .value_parser(parse_snap_angles)
        .help("Take <origin rpy> angles within RAD of a multiple of π/2 as that multiple, listed in generate's header (opt-in; 1e-11 to 0.01)")
}

fn parse_snap_angles(s: &str) -> Result<f64, String> {
    let tolerance: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("expected a number of radians, found `{s}`"))?;
    match tvdyn_codegen::snap::check_tolerance(tolerance) {
        Some(message) => Err(message),
        None => Ok(tolerance),
    }
}

/// Why the command failed: an input error (status 1) or a usage error (status 2).
#[derive(Debug)]
pub enum CliError {
    /// A URDF or states file that cannot be used; the message names the file and the place.
    Input(String),
    /// The arguments; clap's message names the bad one (or it is `--help` / `--version`, printed as
    /// asked, with status 0).
    Usage(clap::Error),
    /// Writing the output failed.
    Output(std::io::Error),
}

impl CliError {
    /// The exit status.
    pub fn status(&self) -> u8 {
        match self {
            CliError::Input(_) | CliError::Output(_) => 1,
            CliError::Usage(e) if e.use_stderr() => 2,
            CliError::Usage(_) => 0,
        }
    }
}

impl std::fmt::Display for CliError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            CliError::Input(m) => f.write_str(m),
            CliError::Usage(e) => write!(f, "{}", e.render()),
            CliError::Output(e) => write!(f, "cannot write to stdout: {}", io_reason(e)),
        }
    }
}

impl From<std::io::Error> for CliError {
    fn from(e: std::io::Error) -> Self {
        CliError::Output(e)
    }
}

/// Runs `tvdyn <args>` (without the program name), writing its output to `out`. The arguments are
/// `OsString`s or anything that becomes one: a path need not be UTF-8 (a name, a number or a type must).
pub fn run<A: Into<std::ffi::OsString> + Clone>(
    args: &[A],
    out: &mut dyn Write,
) -> Result<(), CliError> {
    let program = std::ffi::OsString::from("tvdyn");
    let matches = command()
        .try_get_matches_from(std::iter::once(program).chain(args.iter().cloned().map(Into::into)))
        .map_err(CliError::Usage)?;
    match matches.subcommand() {
        Some(("generate", m)) => generate(m, out),
        Some(("eval", m)) => eval(m, out),
        _ => unreachable!("clap requires one of the subcommands"),
    }
}

/// `tvdyn generate`.
fn generate(m: &ArgMatches, out: &mut dyn Write) -> Result<(), CliError> {
    let options = shared_options(m).with_gravity(
        m.get_one::<[f64; 3]>("gravity")
            .copied()
            .unwrap_or(Options::default().gravity),
    );
    let type_name = m.get_one::<String>("type");
    let (label, text) = read_urdf(path(m, "urdf"))?;
    let model =
        tvdyn_codegen::load(&label, &text, &options).map_err(|e| CliError::Input(e.to_string()))?;
    let name = type_name
        .cloned()
        .unwrap_or_else(|| tvdyn_codegen::type_name(&model.robot));
    let code = tvdyn_codegen::generate_for(&label, model, &name)
        .map_err(|e| CliError::Input(e.to_string()))?;
    out.write_all(code.as_bytes())?;
    Ok(())
}

/// `tvdyn eval`.
fn eval(m: &ArgMatches, out: &mut dyn Write) -> Result<(), CliError> {
    let states = path(m, "states");
    if is_stdin(states) && is_stdin(path(m, "urdf")) {
        return Err(CliError::Input(
            "`-` (standard input) is given for both the URDF and the states; it can be one of them: give the other as a file".into(),
        ));
    }
    let (label, text) = read_urdf(path(m, "urdf"))?;
    let (states_label, input) = read_states(states)?;
    eval_json::run(&label, &text, &states_label, &input, shared_options(m), out)
}

/// The options both commands take: `--snap-angles` (or the default), `--lock`'s joints, in the order
/// given, `--tip`, `--root` and `--accept-inertia`'s links.
fn shared_options(m: &ArgMatches) -> Options {
    let snap_angles = m
        .get_one::<f64>("snap_angles")
        .copied()
        .unwrap_or(Options::default().snap_angles);
    let locks = m
        .get_many::<Lock>("lock")
        .map(|locks| locks.cloned().collect())
        .unwrap_or_default();
    Options::default()
        .with_snap_angles(snap_angles)
        .with_locks(locks)
        .with_tip(m.get_one::<String>("tip").cloned())
        .with_root(m.get_one::<String>("root").cloned())
        .with_accept_inertia(
            m.get_many::<String>("accept_inertia")
                .map(|links| links.cloned().collect())
                .unwrap_or_default(),
        )
}

/// A required path argument.
fn path<'m>(m: &'m ArgMatches, id: &str) -> &'m PathBuf {
    m.get_one::<PathBuf>(id).expect("clap requires it")
}

/// [`run`] with the output collected: `Ok(stdout)`, or `Err` with the message (for stderr, or for `--help`
/// and `--version` the text the command prints on stdout).
pub fn run_to_string(args: &[String]) -> Result<String, String> {
    let mut out = Vec::new();
    run(args, &mut out).map_err(|e| e.to_string())?;
    String::from_utf8(out).map_err(|e| e.to_string())
}

/// `--type` must name a type: a Rust identifier that is not a keyword (a bad argument, status 2, as clap's
/// own are: no file is involved).
fn parse_type_name(name: &str) -> Result<String, String> {
    if tvdyn_codegen::is_type_name(name) {
        Ok(name.to_string())
    } else if identifier_shaped(name) {
        Err("it is a Rust keyword; expected a type name such as Arm".into())
    } else {
        Err("it is not a Rust identifier; expected a type name such as Arm".into())
    }
}

/// Whether `name` is spelled like an identifier (so that, refused as one, it is a keyword).
fn identifier_shaped(name: &str) -> bool {
    let mut chars = name.chars();
    chars.next().is_some_and(|c| c.is_alphabetic() || c == '_')
        && chars.all(|c| c.is_alphanumeric() || c == '_')
}

fn parse_gravity(s: &str) -> Result<[f64; 3], String> {
    let parts: Vec<f64> = s
        .split(',')
        .map(|p| p.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|e| format!("{s}: {e}; expected three numbers gx,gy,gz"))?;
    match parts.as_slice() {
        &[x, y, z] if tvdyn_codegen::dynamics::check_gravity([x, y, z]).is_ok() => Ok([x, y, z]),
        _ => Err(format!(
            "{s}: expected three finite numbers gx,gy,gz of at most {:e} m/s²",
            tvdyn_codegen::dynamics::MAX_GRAVITY
        )),
    }
}

/// How messages name standard input, the file `-` reads.
const STDIN: &str = "<stdin>";

/// Whether a path argument is `-`, standard input (a file named `-` is `./-`).
fn is_stdin(path: &std::path::Path) -> bool {
    path.as_os_str() == "-"
}

/// Reads the states file's bytes from its path, or from standard input for `-`: `(label, bytes)`, as
/// [`read_urdf`] reads a URDF (the states are read whole: `eval_json` walks them three times).
fn read_states(path: &std::path::Path) -> Result<(String, Vec<u8>), CliError> {
    let label = if is_stdin(path) {
        STDIN.to_string()
    } else {
        path.display().to_string()
    };
    let read = if is_stdin(path) {
        let mut input = Vec::new();
        std::io::stdin()
            .lock()
            .read_to_end(&mut input)
            .map(|_| input)
    } else {
        std::fs::read(path)
    };
    read.map(|input| (label.clone(), input))
        .map_err(|e| CliError::Input(format!("{label}: cannot read: {}", io_reason(&e))))
}

/// Reads a URDF from any path, relative to the working directory or absolute, or from standard input for
/// `-`: `(label, text)`, the label being the path as given (`<stdin>`), for messages.
fn read_urdf(path: &std::path::Path) -> Result<(String, String), CliError> {
    if is_stdin(path) {
        let limit = tvdyn_codegen::urdf::MAX_BYTES as u64 + 1;
        let mut bytes = Vec::new();
        std::io::stdin()
            .lock()
            .take(limit)
            .read_to_end(&mut bytes)
            .map_err(|e| CliError::Input(format!("{STDIN}: cannot read: {}", io_reason(&e))))?;
        return tvdyn_codegen::urdf_text(bytes, STDIN, None)
            .map(|text| (STDIN.to_string(), text))
            .map_err(|e| CliError::Input(e.to_string()));
    }
    let label = path.display().to_string();
    tvdyn_codegen::read_urdf_file(path, &label)
        .map(|text| (label, text))
        .map_err(|e| CliError::Input(e.to_string()))
}

fn io_reason(e: &std::io::Error) -> String {
    match e.kind() {
        std::io::ErrorKind::NotFound => "no such file".into(),
        std::io::ErrorKind::PermissionDenied => "permission denied".into(),
        std::io::ErrorKind::IsADirectory => "it is a directory".into(),
        _ => e.to_string().to_lowercase(),
    }
}
