//! The `tvdyn` command as a library: [`run`] takes the arguments and returns what the command prints, so
//! that tests can call exactly what the binary does.
//!
//! ```text
//! tvdyn generate <urdf> [--type <Name>] [--gravity gx,gy,gz]
//! tvdyn eval <urdf> <states.json>
//! ```
//! Errors go to stderr as `file:line:col: message`, with exit status 1.

pub mod eval_json;

use tvdyn_codegen::Options;

const USAGE: &str = "usage: tvdyn generate <urdf> [--type <Name>] [--gravity gx,gy,gz]\n       tvdyn eval <urdf> <states.json>";

/// Runs `tvdyn <args>`: Ok(stdout) or Err(the message for stderr, exit status 1).
pub fn run(args: &[String]) -> Result<String, String> {
    match args.first().map(String::as_str) {
        Some("generate") => {
            let path = args.get(1).ok_or(USAGE)?;
            let mut type_name = None;
            let mut options = Options::default();
            let mut rest = args[2..].iter();
            while let Some(flag) = rest.next() {
                match flag.as_str() {
                    "--type" => type_name = Some(rest.next().ok_or("--type needs a name")?.clone()),
                    "--gravity" => {
                        options.gravity =
                            parse_gravity(rest.next().ok_or("--gravity needs gx,gy,gz")?)?
                    }
                    other => return Err(format!("unknown option {other}\n{USAGE}")),
                }
            }
            let text = read_urdf(path)?;
            let name = match type_name {
                Some(n) => n,
                None => {
                    let urdf =
                        tvdyn_codegen::urdf::parse(path, &text).map_err(|e| e.to_string())?;
                    tvdyn_codegen::type_name(&urdf.robot)
                }
            };
            tvdyn_codegen::generate(path, &text, &name, &options).map_err(|e| e.to_string())
        }
        Some("eval") => {
            let (path, states) = match (args.get(1), args.get(2)) {
                (Some(p), Some(s)) if args.len() == 3 => (p, s),
                _ => return Err(USAGE.to_string()),
            };
            let text = read_urdf(path)?;
            let input = std::fs::read_to_string(states)
                .map_err(|e| format!("{states}: cannot read: {e}"))?;
            eval_json::run(path, &text, states, &input)
        }
        Some("--help" | "-h" | "help") => Ok(format!("{USAGE}\n")),
        _ => Err(USAGE.to_string()),
    }
}

fn parse_gravity(s: &str) -> Result<[f64; 3], String> {
    let parts: Vec<f64> = s
        .split(',')
        .map(|p| p.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|e| format!("--gravity {s}: {e}"))?;
    match parts.as_slice() {
        [x, y, z] if parts.iter().all(|v| v.is_finite()) => Ok([*x, *y, *z]),
        _ => Err(format!(
            "--gravity {s}: expected three finite numbers gx,gy,gz"
        )),
    }
}

/// Reads a URDF, with the same messages as the derive for a path that cannot be used.
fn read_urdf(path: &str) -> Result<String, String> {
    tvdyn_codegen::read_urdf(std::path::Path::new("."), path)
        .map(|(_, text)| text)
        .map_err(|e| e.to_string())
}
