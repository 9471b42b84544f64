//! Generation cost and size of the generated code (issue 4 point 4, issue 6 point 4).
//!
//! `cargo run --release -p tvdyn-benches --bin scale_report [-- path/to/robot.urdf ...]` (paths relative to the workspace root)
//! `cargo run --release -p tvdyn-benches --bin scale_report -- --write-chains DIR 16 20 24` writes the synthetic
//! chains of those sizes (the fixtures stop at 12 joints).
//!
//! Without arguments: the synthetic chains tests/fixtures/chains/chain{2..12}.urdf, then the NSK arm, the UR5,
//! the Panda and the Panda with a payload. Per URDF, prints one line
//! `SCALE name=.. dof=.. p0=.. p1=.. expand_ms=.. generate_ms=.. lines=.. M=a+/m*/t ... all=a+/m*/t`:
//! `expand_ms` is what the derive does inside rustc (parse, check, symbolic derivation, emission of the
//! token text; median of 3 runs), `generate_ms` is `tvdyn_codegen::generate` (the same plus prettyplease, what
//! `tvdyn generate` prints), `lines` the lines of that formatted output, and the op counts are adds, muls and
//! sin/cos per term (M, C, F, g, Y = Y0, Y1, Y2) and for M, C, F, g and Y together (shared subexpressions counted
//! once: what `terms()` + `regressor()` evaluate at most). The compile-time column of BENCHMARKS.md comes from
//! tools/build_cost.sh.

use std::time::Instant;
use tvdyn_codegen::terms::{Term, BUNDLES};
use tvdyn_codegen::Options;

fn median_ms(mut f: impl FnMut()) -> f64 {
    let mut t: Vec<f64> = (0..3)
        .map(|_| {
            let t0 = Instant::now();
            f();
            t0.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    t.sort_by(f64::total_cmp);
    t[1]
}

fn main() {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/..");
    let mut paths: Vec<String> = std::env::args().skip(1).collect();
    // `--write-chains DIR N…`: the synthetic chains of those sizes written to DIR (past the fixtures' 12
    // joints, for this report and the build-cost script), nothing else.
    if paths.first().map(String::as_str) == Some("--write-chains") {
        let dir = std::path::PathBuf::from(&paths[1]);
        std::fs::create_dir_all(&dir).expect("the directory can be created");
        for n in &paths[2..] {
            let n: usize = n.parse().expect("a chain size");
            let path = dir.join(format!("chain{n}.urdf"));
            std::fs::write(&path, tvdyn_tests::synthetic::chain_urdf(n)).expect("writable");
            println!("{}", path.display());
        }
        return;
    }
    if paths.is_empty() {
        paths = (2..=12)
            .map(|n| format!("tests/fixtures/chains/chain{n}.urdf"))
            .collect();
        paths.extend(
            [
                "robots/nsk_two_link.urdf",
                "tests/fixtures/reference/ur5.urdf",
                "tests/fixtures/reference/panda_arm.urdf",
                "tests/fixtures/reference/panda_payload.urdf",
            ]
            .map(String::from),
        );
    }
    let options = Options::default();
    for path in &paths {
        let full = if std::path::Path::new(path).is_absolute() {
            path.clone()
        } else {
            format!("{root}/{path}")
        };
        let text = std::fs::read_to_string(&full).unwrap_or_else(|e| panic!("{full}: {e}"));
        let model = tvdyn_codegen::load(path, &text, &options).unwrap_or_else(|e| panic!("{e}"));
        let expand_ms = median_ms(|| {
            let m = tvdyn_codegen::load(path, &text, &options).unwrap();
            std::hint::black_box(tvdyn_codegen::emit_code(path, &m, "Robot").unwrap());
        });
        let mut code = String::new();
        let generate_ms = median_ms(|| {
            code = tvdyn_codegen::generate(path, &text, "Robot", &options).unwrap();
        });
        let name = std::path::Path::new(path)
            .file_stem()
            .unwrap()
            .to_string_lossy()
            .into_owned();
        let mut line = format!(
            "SCALE name={name} dof={} p0={} p1={} expand_ms={expand_ms:.1} generate_ms={generate_ms:.1} lines={}",
            model.dof(),
            model.phi0.len(),
            model.phi1.len(),
            code.lines().count()
        );
        for (term, c) in model.op_counts() {
            line += &format!(" {term}={}+/{}*/{}t", c.adds, c.muls, c.trig);
        }
        // What a control step evaluates: `terms()` (the first bundle's members) and `regressor()`.
        let step = BUNDLES[0].members.iter().chain([&Term::Regressor]);
        let all: Vec<_> = step.flat_map(|t| model.exprs(*t)).collect();
        let c = model.graph.op_count(&all);
        line += &format!(" all={}+/{}*/{}t", c.adds, c.muls, c.trig);
        println!("{line}");
    }
}
