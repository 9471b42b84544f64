//! `tvdyn`: print the Rust generated from an annotated URDF, or evaluate its model without compiling.
//!
//! ```text
//! tvdyn generate <URDF> [--type <NAME>] [--gravity <GX,GY,GZ>] [--snap-angles <RAD>] [--lock <JOINT[=Q]>]...
//!                [--tip <LINK>] [--root <LINK>] [--accept-inertia <LINK>]...
//! tvdyn eval <URDF> <STATES> [--snap-angles <RAD>] [--lock <JOINT[=Q]>]... [--tip <LINK>] [--root <LINK>]
//!                [--accept-inertia <LINK>]...
//! tvdyn --help | --version
//! ```
//! Input errors go to stderr with exit status 1, usage errors with status 2.

use std::io::Write;
use std::process::ExitCode;

use tvdyn_cli::CliError;

fn main() -> ExitCode {
    // As the OS gives them: a path that is not UTF-8 is still a path (`std::env::args` would panic).
    let args: Vec<std::ffi::OsString> = std::env::args_os().skip(1).collect();
    let stdout = std::io::stdout();
    let mut out = stdout.lock();
    let result = tvdyn_cli::run(&args, &mut out).and_then(|()| out.flush().map_err(CliError::from));
    match result {
        Ok(()) => ExitCode::SUCCESS,
        // A reader that stopped reading (`tvdyn generate … | head`) is not an error of ours.
        Err(CliError::Output(e)) if e.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
        Err(CliError::Usage(e)) if !e.use_stderr() => {
            // --help, --version: what was asked for, on stdout, which may be full or closed.
            match write!(out, "{}", e.render()).and_then(|()| out.flush()) {
                Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
                    report(&CliError::Output(e).to_string());
                    ExitCode::FAILURE
                }
                _ => ExitCode::SUCCESS,
            }
        }
        Err(e) => {
            report(&e.to_string());
            ExitCode::from(e.status())
        }
    }
}

/// The message on stderr, if it is still open: `eprintln!` would panic (status 101) where the reader of
/// `tvdyn … 2>&1 | head -1` has gone, and the status says what happened anyway.
fn report(message: &str) {
    let _ = writeln!(std::io::stderr(), "{}", message.trim_end());
}
