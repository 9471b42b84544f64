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
                    eprintln!("{}", CliError::Output(e));
                    ExitCode::FAILURE
                }
                _ => ExitCode::SUCCESS,
            }
        }
        Err(e) => {
            let message = e.to_string();
            eprintln!("{}", message.trim_end());
            ExitCode::from(e.status())
        }
    }
}
