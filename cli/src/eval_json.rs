//! `tvdyn eval`: the derived model evaluated at the states of a JSON file.

use std::collections::BTreeMap;

use serde::Deserialize;
use serde_json::{json, Value};
use tvdyn_codegen::eval::{Evaluator, State};
use tvdyn_codegen::terms::{Shape, Sizes, TERMS};
use tvdyn_codegen::Options;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Input {
    gravity: Option<[f64; 3]>,
    states: Vec<InputState>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct InputState {
    q: Vec<f64>,
    qd: Vec<f64>,
    #[serde(default)]
    v: Option<Vec<f64>>,
    #[serde(default)]
    a: Option<Vec<f64>>,
    #[serde(default)]
    links: BTreeMap<String, LinkValues>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct LinkValues {
    mass: Option<f64>,
    inertia: Option<[f64; 6]>,
    mass_rate: Option<f64>,
    inertia_rate: Option<[f64; 6]>,
}

const INERTIA_FIELDS: [&str; 6] = ["ixx", "ixy", "ixz", "iyy", "iyz", "izz"];

/// Evaluates; `urdf_path`/`states_path` name the files in messages.
pub fn run(urdf_path: &str, urdf: &str, states_path: &str, input: &str) -> Result<String, String> {
    let input: Input = serde_json::from_str(input).map_err(|e| format!("{states_path}: {e}"))?;
    let mut options = Options::default();
    if let Some(g) = input.gravity {
        // Finite, and within what any planet's surface (or a test rig) exerts: 1e308 would overflow later.
        if !g.iter().all(|x| x.is_finite() && x.abs() <= 1e4) {
            return Err(format!("{states_path}: gravity {g:?}: expected three finite components of at most 1e4 m/s²"));
        }
        options.gravity = g;
    }
    let model = tvdyn_codegen::load(urdf_path, urdf, &options).map_err(|e| e.to_string())?;
    let annotated = tvdyn_codegen::annotated_links(urdf_path, urdf).map_err(|e| e.to_string())?;
    let evaluator = Evaluator::new(&model);
    let n = model.dof();
    let sizes = model.sizes();
    let mut results = Vec::with_capacity(input.states.len());
    for (k, s) in input.states.iter().enumerate() {
        let at = format!("{states_path}: states[{k}]");
        let values =
            s.q.iter()
                .chain(&s.qd)
                .chain(s.v.iter().flatten())
                .chain(s.a.iter().flatten());
        if let Some(x) = values.clone().find(|x| !x.is_finite()) {
            return Err(format!("{at}: {x} is not a finite number"));
        }
        let mut phi1: Vec<f64> = model.phi1.iter().map(|p| p.value).collect();
        let mut phi2 = vec![0.0; model.phi2.len()];
        for (link, vals) in &s.links {
            let Some((mass_varies, inertia_varies)) = annotated.get(link) else {
                return Err(format!(
                    "{at}: link \"{link}\" is not annotated <time_varying> in {urdf_path}"
                ));
            };
            let set =
                |field: &str, value: f64, rate: bool, phi1: &mut Vec<f64>, phi2: &mut Vec<f64>| {
                    let name = format!("{link}.{field}");
                    if let Some(i) = model.phi1.iter().position(|p| p.name == name) {
                        if rate {
                            phi2[i] = value;
                        } else {
                            phi1[i] = value;
                        }
                    }
                };
            let finite = |x: f64, what: &str| -> Result<f64, String> {
                if x.is_finite() {
                    Ok(x)
                } else {
                    Err(format!(
                        "{at}: link \"{link}\" {what} is {x}, not a finite number"
                    ))
                }
            };
            for (value, rate, what) in [
                (vals.mass, false, "mass"),
                (vals.mass_rate, true, "mass_rate"),
            ] {
                if let Some(x) = value {
                    if !mass_varies {
                        return Err(format!(
                            "{at}: link \"{link}\" {what}: its mass is not annotated time-varying"
                        ));
                    }
                    set("m", finite(x, what)?, rate, &mut phi1, &mut phi2);
                }
            }
            for (value, rate, what) in [
                (vals.inertia, false, "inertia"),
                (vals.inertia_rate, true, "inertia_rate"),
            ] {
                if let Some(xs) = value {
                    if !inertia_varies {
                        return Err(format!("{at}: link \"{link}\" {what}: its inertia is not annotated time-varying"));
                    }
                    for (field, x) in INERTIA_FIELDS.iter().zip(xs) {
                        set(field, finite(x, what)?, rate, &mut phi1, &mut phi2);
                    }
                }
            }
        }
        let state = State {
            q: s.q.clone(),
            qd: s.qd.clone(),
            v: s.v.clone().unwrap_or_else(|| vec![0.0; n]),
            a: s.a.clone().unwrap_or_else(|| vec![0.0; n]),
            phi1: phi1.clone(),
            phi2: phi2.clone(),
        };
        let e = evaluator.eval(&state).map_err(|e| format!("{at}: {e}"))?;
        let mut result = serde_json::Map::new();
        for spec in &TERMS {
            for block in spec.blocks {
                result.insert(block.key.into(), shaped(&e[block.key], block.shape, &sizes));
            }
        }
        result.insert(
            "phi0".into(),
            json!(model.phi0.iter().map(|p| p.value).collect::<Vec<_>>()),
        );
        result.insert("phi1".into(), json!(phi1));
        result.insert("phi2".into(), json!(phi2));
        results.push(Value::Object(result));
    }
    let names = |ps: &[tvdyn_codegen::dynamics::Parameter]| {
        ps.iter().map(|p| p.name.clone()).collect::<Vec<_>>()
    };
    let out = json!({
        "dof": n,
        "joints": model.joints,
        "phi0_names": names(&model.phi0),
        "phi1_names": names(&model.phi1),
        "phi2_names": names(&model.phi2),
        "results": results,
    });
    Ok(format!(
        "{}\n",
        serde_json::to_string_pretty(&out).map_err(|e| e.to_string())?
    ))
}

/// A block's entries (row-major) as JSON: a number, an array, or an array of rows.
fn shaped(xs: &[f64], shape: Shape, sizes: &Sizes) -> Value {
    match shape {
        Shape::Scalar => json!(xs[0]),
        Shape::Vector(_) => json!(xs),
        Shape::Matrix(..) => {
            let (rows, cols) = shape.rows_cols(sizes);
            Value::Array(
                (0..rows)
                    .map(|i| json!(xs[i * cols..(i + 1) * cols].to_vec()))
                    .collect(),
            )
        }
    }
}
