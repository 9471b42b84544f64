//! `tvdyn`: print the Rust generated from an annotated URDF, or evaluate its model without compiling.
//!
//! ```text
//! tvdyn generate <urdf> [--type <Name>] [--gravity gx,gy,gz]
//! tvdyn eval <urdf> <states.json>
//! ```
//! Errors go to stderr as `file:line:col: message`, with exit status 1.

use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match tvdyn_cli::run(&args) {
        Ok(out) => {
            print!("{out}");
            ExitCode::SUCCESS
        }
        Err(message) => {
            eprintln!("{message}");
            ExitCode::from(1)
        }
    }
}
