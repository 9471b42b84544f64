//! `tvdyn eval`: the derived model evaluated at the states of a JSON file.
//!
//! A state is held to the same rules as the URDF: masses finite and ≥ 0, inertias finite, positive
//! semi-definite and obeying the triangle inequality, none on a zero mass (those two waived for a link whose
//! URDF data `--accept-inertia` took as written), every magnitude within [`MAX_MAGNITUDE`], links that
//! exist and are annotated; what breaks a rule is refused as `file: states[i].links.<name>.<field>: what is
//! wrong`, before anything is printed, as is a state with `tau` where M is singular at every state (a joint
//! that moves no mass). The output is written as it is computed, one state at a time, so that memory stays
//! bounded however many states there are; no non-finite number is ever printed: a state at which the
//! model overflows or M is not positive definite (a zero mass given) stops the output there with status 1,
//! the document unfinished.

use std::collections::BTreeMap;
use std::io::Write;

use serde::de::{self, DeserializeSeed, Deserializer, MapAccess, SeqAccess, Visitor};
use serde::Deserialize;
use serde_json::{json, Value};
use tvdyn_codegen::check::{tensor_problem, TensorProblem, MAX_MAGNITUDE};
use tvdyn_codegen::dynamics::INERTIA_FIELDS;
use tvdyn_codegen::eval::{Evaluator, State};
use tvdyn_codegen::terms::{Shape, Sizes, Term, TERMS};
use tvdyn_codegen::{Options, SymbolicModel};

use crate::CliError;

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
    tau: Option<Vec<f64>>,
    #[serde(default, deserialize_with = "links_once")]
    links: BTreeMap<String, LinkValues>,
}

/// `links`, each link at most once: a map would keep the last of two entries, and the first, never
/// checked, could be anything (a mass of −1).
fn links_once<'de, D: Deserializer<'de>>(d: D) -> Result<BTreeMap<String, LinkValues>, D::Error> {
    struct Links;
    impl<'de> Visitor<'de> for Links {
        type Value = BTreeMap<String, LinkValues>;

        fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
            f.write_str("an object of annotated links")
        }

        fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Self::Value, A::Error> {
            let mut links = BTreeMap::new();
            while let Some((link, values)) = map.next_entry::<String, LinkValues>()? {
                if links.contains_key(&link) {
                    return Err(de::Error::custom(format!(
                        "link {link:?} is given twice in `links`; give each link once"
                    )));
                }
                links.insert(link, values);
            }
            Ok(links)
        }
    }
    d.deserialize_map(Links)
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct LinkValues {
    mass: Option<f64>,
    inertia: Option<[f64; 6]>,
    mass_rate: Option<f64>,
    inertia_rate: Option<[f64; 6]>,
}

/// Evaluates `input` (the states file's bytes); `urdf_path`/`states_path` name the files in messages;
/// `options` are the command line's (`--snap-angles`, `--lock`, `--tip`, `--accept-inertia`), to which the
/// states' gravity is added.
///
/// The states are walked three times, each time holding one state at most: for the gravity (which the
/// model needs, wherever it stands in the object), to check every state before anything is printed, and to
/// evaluate and print them. Memory is the input's bytes plus one state, however many states there are.
pub fn run(
    urdf_path: &str,
    urdf: &str,
    states_path: &str,
    input: &[u8],
    options: Options,
    out: &mut dyn Write,
) -> Result<(), CliError> {
    let fail = |message: String| CliError::Input(format!("{states_path}: {message}"));
    let text = decode(input).map_err(fail)?;
    if text.trim().is_empty() {
        return Err(fail(
            "the file is empty; expected an object with `states` (an array of states) and optionally `gravity`"
                .into(),
        ));
    }
    let gravity = walk_states(text, states_path, &mut |_, _| Ok(()))?;
    let mut options = options;
    if let Some(g) = gravity {
        // Finite, and within what any planet's surface (or a test rig) exerts: 1e308 would overflow later.
        tvdyn_codegen::dynamics::check_gravity(g).map_err(fail)?;
        options = options.with_gravity(g);
    }
    let model = tvdyn_codegen::load(urdf_path, urdf, &options)
        .map_err(|e| CliError::Input(e.to_string()))?;
    let singular = structurally_singular(&model);
    let checked = |k: usize, s: &InputState| {
        let checked = state(&model, urdf_path, s).map_err(|e| fail(format!("states[{k}]{e}")))?;
        match (&singular, &s.tau) {
            (Some(why), Some(_)) => Err(fail(format!("states[{k}]: {NO_FORWARD_DYNAMICS}{why}"))),
            _ => Ok(checked),
        }
    };
    walk_states(text, states_path, &mut |k, s| checked(k, &s).map(drop))?;
    let mut results = Results::start(&model, out, states_path)?;
    walk_states(text, states_path, &mut |k, s| {
        results.write(k, &checked(k, &s)?, s.tau.is_some())
    })?;
    results.finish()
}

/// Calls `each` on the states of the file in order, deserialising one at a time; returns the gravity.
/// `each`'s error stops the walk and is returned as it is; the file's own errors name `states_path`.
fn walk_states(
    text: &str,
    states_path: &str,
    each: &mut dyn FnMut(usize, InputState) -> Result<(), CliError>,
) -> Result<Option<[f64; 3]>, CliError> {
    let mut stopped = None;
    let mut de = serde_json::Deserializer::from_str(text);
    let walked = FileSeed {
        each,
        stopped: &mut stopped,
    }
    .deserialize(&mut de)
    .and_then(|gravity| de.end().map(|()| gravity));
    match (stopped, walked) {
        (Some(e), _) => Err(e),
        (None, Ok(gravity)) => Ok(gravity),
        (None, Err(e)) => Err(CliError::Input(format!("{states_path}: {e}"))),
    }
}

/// The file's object: `gravity` kept, each of `states` handed to `each` as it is read.
struct FileSeed<'a, 'f> {
    each: &'a mut dyn FnMut(usize, InputState) -> Result<(), CliError>,
    stopped: &'f mut Option<CliError>,
}

impl<'de> DeserializeSeed<'de> for FileSeed<'_, '_> {
    type Value = Option<[f64; 3]>;

    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<Self::Value, D::Error> {
        d.deserialize_map(self)
    }
}

impl<'de> Visitor<'de> for FileSeed<'_, '_> {
    type Value = Option<[f64; 3]>;

    fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("an object with `states` and optionally `gravity`")
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Self::Value, A::Error> {
        const FIELDS: &[&str] = &["gravity", "states"];
        let (mut gravity, mut states) = (None, false);
        while let Some(key) = map.next_key::<String>()? {
            match key.as_str() {
                "gravity" if gravity.is_some() => {
                    return Err(de::Error::duplicate_field("gravity"))
                }
                "gravity" => gravity = Some(map.next_value::<Option<[f64; 3]>>()?),
                "states" if states => return Err(de::Error::duplicate_field("states")),
                "states" => {
                    states = true;
                    map.next_value_seed(StatesSeed {
                        each: &mut *self.each,
                        stopped: &mut *self.stopped,
                    })?;
                }
                other => return Err(de::Error::unknown_field(other, FIELDS)),
            }
        }
        if !states {
            return Err(de::Error::missing_field("states"));
        }
        Ok(gravity.flatten())
    }
}

/// The `states` array, each element deserialised and handed on before the next is read.
struct StatesSeed<'a, 'f> {
    each: &'a mut dyn FnMut(usize, InputState) -> Result<(), CliError>,
    stopped: &'f mut Option<CliError>,
}

impl<'de> DeserializeSeed<'de> for StatesSeed<'_, '_> {
    type Value = ();

    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<(), D::Error> {
        d.deserialize_seq(self)
    }
}

impl<'de> Visitor<'de> for StatesSeed<'_, '_> {
    type Value = ();

    fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("an array of states")
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<(), A::Error> {
        let mut k = 0;
        // The file's own errors inside a state name it, as the rules' do.
        while let Some(state) = seq
            .next_element::<InputState>()
            .map_err(|e| de::Error::custom(format!("states[{k}]: {e}")))?
        {
            if let Err(e) = (self.each)(k, state) {
                *self.stopped = Some(e);
                return Err(de::Error::custom("stopped by the caller"));
            }
            k += 1;
        }
        Ok(())
    }
}

/// The text of the states file: UTF-8, with or without a byte-order mark.
fn decode(input: &[u8]) -> Result<&str, String> {
    let input = input.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(input);
    std::str::from_utf8(input).map_err(|e| {
        let at = e.valid_up_to();
        format!(
            "not valid UTF-8: byte 0x{:02X} at offset {at}; save the file as UTF-8",
            input[at]
        )
    })
}

/// A state of the file checked and completed (what is omitted takes the URDF value and zero rate); an
/// error is the path below `states[i]` and what is wrong.
fn state(model: &SymbolicModel, urdf_path: &str, s: &InputState) -> Result<State, String> {
    let n = model.dof();
    let joints = model.joints.join(", ");
    let vector = |name: &str, xs: Option<&Vec<f64>>| -> Result<Vec<f64>, String> {
        let Some(xs) = xs else {
            return Ok(vec![0.0; n]);
        };
        if xs.len() != n {
            let values = if xs.len() == 1 { "value" } else { "values" };
            return Err(format!(
                ".{name}: {} {values}, expected {n} (one per joint: {joints})",
                xs.len()
            ));
        }
        for (j, x) in xs.iter().enumerate() {
            check_magnitude(*x).map_err(|why| format!(".{name}[{j}]: {why}"))?;
        }
        Ok(xs.clone())
    };
    let mut phi1: Vec<f64> = model.phi1.iter().map(|p| p.value).collect();
    let mut phi2 = vec![0.0; model.phi2.len()];
    for (link, values) in &s.links {
        link_values(model, urdf_path, link, values, &mut phi1, &mut phi2)
            .map_err(|e| format!(".links.{link}{e}"))?;
    }
    Ok(State {
        q: vector("q", Some(&s.q))?,
        qd: vector("qd", Some(&s.qd))?,
        v: vector("v", s.v.as_ref())?,
        a: vector("a", s.a.as_ref())?,
        tau: vector("tau", s.tau.as_ref())?,
        phi1,
        phi2,
    })
}

/// A number of a state: finite and within [`MAX_MAGNITUDE`], as the URDF's are.
fn check_magnitude(x: f64) -> Result<(), String> {
    if !x.is_finite() {
        Err(format!("{x} is not a finite number"))
    } else if x.abs() > MAX_MAGNITUDE {
        Err(format!(
            "{x:e} is beyond {MAX_MAGNITUDE:e} in magnitude; expected a value of a robot's size in SI units"
        ))
    } else {
        Ok(())
    }
}

/// The values of one annotated link written into φ1 and φ2, each checked as the URDF's are.
fn link_values(
    model: &SymbolicModel,
    urdf_path: &str,
    link: &str,
    v: &LinkValues,
    phi1: &mut [f64],
    phi2: &mut [f64],
) -> Result<(), String> {
    let Some(element) = model.varying_links().find(|e| e.link == link) else {
        if model.chain.frames.iter().any(|f| f.link == link) {
            return Err(format!(
                ": link \"{link}\" is not annotated <time_varying> in {urdf_path}"
            ));
        }
        let annotated: Vec<&str> = model.varying_links().map(|e| e.link.as_str()).collect();
        let hint = match tvdyn_codegen::urdf::near_miss::near_miss(link, &annotated) {
            Some(meant) => format!("; did you mean \"{meant}\"?"),
            None => String::new(),
        };
        return Err(format!(": {urdf_path} has no link \"{link}\"{hint}"));
    };
    let mut w = Writer {
        model,
        urdf_path,
        link,
        phi1,
        phi2,
    };
    if let Some(m) = v.mass {
        w.varying(element.mass.is_some(), "mass", "mass")?;
        check_magnitude(m).map_err(|why| format!(".mass: {why}"))?;
        if m < 0.0 {
            return Err(format!(".mass: {m} is negative; expected a mass ≥ 0"));
        }
        w.set("m", m, false);
    }
    if let Some(r) = v.mass_rate {
        w.varying(element.mass.is_some(), "mass_rate", "mass")?;
        check_magnitude(r).map_err(|why| format!(".mass_rate: {why}"))?;
        w.set("m", r, true);
    }
    if let Some(i) = v.inertia {
        w.varying(element.inertia.is_some(), "inertia", "inertia")?;
        // A link whose URDF data `--accept-inertia` took as written is held to the same rules here.
        let accepted = model.chain.accepted_inertia.iter().any(|a| a.link == link);
        check_inertia(&i, accepted).map_err(|why| format!(".inertia: {why}"))?;
        let massless = v.mass.or(element.mass) == Some(0.0);
        if massless && !accepted && i.iter().any(|x| *x != 0.0) {
            return Err(
                ": zero mass but a non-zero inertia; a massless body has no inertia".into(),
            );
        }
        w.set_inertia(i, false);
    } else if let (Some(0.0), Some(nominal)) = (v.mass, element.inertia) {
        // The same body as one given with its inertia: a zero mass keeps the URDF's time-varying inertia.
        let accepted = model.chain.accepted_inertia.iter().any(|a| a.link == link);
        if !accepted && nominal.iter().any(|x| *x != 0.0) {
            return Err(format!(
                ": zero mass but the URDF's inertia {nominal:?}, time-varying and not given; a massless body has no inertia: give \"inertia\" too"
            ));
        }
    }
    if let Some(r) = v.inertia_rate {
        w.varying(element.inertia.is_some(), "inertia_rate", "inertia")?;
        for (k, x) in r.iter().enumerate() {
            check_magnitude(*x).map_err(|why| format!(".inertia_rate[{k}]: {why}"))?;
        }
        w.set_inertia(r, true);
    }
    Ok(())
}

/// Writes one annotated link's values into φ1 and φ2.
struct Writer<'a> {
    model: &'a SymbolicModel,
    urdf_path: &'a str,
    link: &'a str,
    phi1: &'a mut [f64],
    phi2: &'a mut [f64],
}

impl Writer<'_> {
    /// `link.field` of φ1 (or of φ2, its rate), where the model has it.
    fn set(&mut self, field: &str, value: f64, rate: bool) {
        let name = format!("{}.{field}", self.link);
        if let Some(i) = self.model.phi1.iter().position(|p| p.name == name) {
            if rate {
                self.phi2[i] = value;
            } else {
                self.phi1[i] = value;
            }
        }
    }

    /// The six moments (or their rates), in [`INERTIA_FIELDS`] order.
    fn set_inertia(&mut self, values: [f64; 6], rate: bool) {
        for (field, x) in INERTIA_FIELDS.iter().zip(values) {
            self.set(field, x, rate);
        }
    }

    /// A value given for `key` needs the link's `what` annotated time-varying.
    fn varying(&self, annotated: bool, key: &str, what: &str) -> Result<(), String> {
        if annotated {
            return Ok(());
        }
        Err(format!(
            ".{key}: the {what} of link \"{}\" is not annotated time-varying in {}",
            self.link, self.urdf_path
        ))
    }
}

/// An inertia about the centre of mass, [ixx, ixy, ixz, iyy, iyz, izz]: as the URDF's `<inertia>`, the
/// triangle inequality waived where the link's were `accepted` (`--accept-inertia`).
fn check_inertia(i: &[f64; 6], accepted: bool) -> Result<(), String> {
    for (k, x) in i.iter().enumerate() {
        check_magnitude(*x).map_err(|why| format!("[{k}] {why}"))?;
    }
    match tensor_problem(*i, 0.0) {
        Some(TensorProblem::NotPositiveSemiDefinite(e)) => Err(format!(
            "{i:?} is not positive semi-definite: principal moments {:.6e}, {:.6e}, {:.6e}",
            e[0], e[1], e[2]
        )),
        Some(TensorProblem::Triangle(_)) if accepted => Ok(()),
        Some(TensorProblem::Triangle(e)) => Err(format!(
            "{i:?} violates the triangle inequality: principal moments {:.6e} + {:.6e} < {:.6e}",
            e[0], e[1], e[2]
        )),
        None => Ok(()),
    }
}

/// What a state with `tau` is refused with where M is not positive definite.
const NO_FORWARD_DYNAMICS: &str = "M is not positive definite at this state: no forward dynamics";

/// Why M is singular at every state, where it is (a joint or a motion that moves no mass), so that a
/// state with `tau` is refused before anything is printed.
fn structurally_singular(model: &SymbolicModel) -> Option<String> {
    let chain = &model.chain;
    match (
        chain.joints_moving_no_mass().first(),
        model.massless_motions.first(),
    ) {
        (Some(&k), _) => Some(format!(
            " (joint {:?} moves no mass: M is singular at every state)",
            chain.joints[k].name
        )),
        (None, Some(motion)) => Some(format!(
            " ({}: M is singular at every configuration drawn)",
            motion.what()
        )),
        (None, None) => None,
    }
}

/// Writes `{"dof": …, "joints": …, …, "results": [...]}`, pretty-printed, one result at a time.
/// The output, written as it is computed: the header's keys, then `results`, one state at a time.
struct Results<'m, 'o> {
    model: &'m SymbolicModel,
    evaluator: Evaluator<'m>,
    sizes: Sizes,
    out: std::io::BufWriter<&'o mut dyn Write>,
    states_path: &'m str,
    written: usize,
}

impl<'m, 'o> Results<'m, 'o> {
    /// Writes the header and opens `results`.
    fn start(
        model: &'m SymbolicModel,
        out: &'o mut dyn Write,
        states_path: &'m str,
    ) -> Result<Self, CliError> {
        let names = |ps: &[tvdyn_codegen::dynamics::Parameter]| {
            ps.iter().map(|p| p.name.clone()).collect::<Vec<_>>()
        };
        let header = pretty(&json!({
            "dof": model.dof(),
            "joints": model.joints,
            "phi0_names": names(&model.phi0),
            "phi1_names": names(&model.phi1),
            "phi2_names": names(&model.phi2),
        }));
        // Every key of the header sorts before "results": the object stays in key order.
        let open = header.strip_suffix("\n}").expect("an object");
        let mut out = std::io::BufWriter::new(out);
        write!(out, "{open},\n  \"results\": [")?;
        Ok(Results {
            model,
            evaluator: Evaluator::new(model),
            sizes: model.sizes(),
            out,
            states_path,
            written: 0,
        })
    }

    /// Evaluates state `k` and writes its terms; a term that overflows is an error, never a `null`. `qdd`
    /// is written when the state gives `tau`. The one `null`: the centre of mass (`com`, `com_jacobian`)
    /// of links without mass, which have none (a URDF without `<inertial>`, whose frames and regressor are
    /// what its user wants).
    fn write(&mut self, k: usize, state: &State, has_tau: bool) -> Result<(), CliError> {
        let at =
            |what: String| CliError::Input(format!("{}: states[{k}]: {what}", self.states_path));
        let e = self.evaluator.eval(state).map_err(|e| at(e.to_string()))?;
        // Before the blocks' finiteness: where M is singular, q̈ is infinite for that reason.
        if has_tau && !e["pivots"].iter().all(|&d| d > 0.0) {
            let why = structurally_singular(self.model).unwrap_or_default();
            return Err(at(format!("{NO_FORWARD_DYNAMICS}{why}")));
        }
        let mut result = serde_json::Map::new();
        for spec in &TERMS {
            if spec.term == Term::ForwardDynamics && !has_tau {
                continue;
            }
            if spec.term == Term::CenterOfMass && self.model.total_mass(&state.phi1) == 0.0 {
                for block in spec.blocks.iter().filter(|b| b.json) {
                    result.insert(block.key.into(), Value::Null);
                }
                continue;
            }
            for block in spec.blocks.iter().filter(|b| b.json) {
                let values = finite(&e[block.key], block.key).map_err(at)?;
                result.insert(block.key.into(), shaped(values, block.shape, &self.sizes));
            }
        }
        result.insert("frames".into(), self.frames(&e).map_err(at)?);
        let phi0: Vec<f64> = self.model.phi0.iter().map(|p| p.value).collect();
        result.insert("phi0".into(), json!(phi0));
        result.insert("phi1".into(), json!(state.phi1));
        result.insert("phi2".into(), json!(state.phi2));
        let text = pretty(&Value::Object(result));
        let sep = if self.written == 0 { "" } else { "," };
        write!(self.out, "{sep}\n    {}", text.replace('\n', "\n    "))?;
        self.written += 1;
        Ok(())
    }

    /// `{link: {position, rotation, jacobian}}` of every link.
    fn frames(&self, e: &tvdyn_codegen::eval::Evaluation) -> Result<Value, String> {
        let mut frames = serde_json::Map::new();
        let n = self.sizes.n;
        for f in e.frames() {
            let rows = |xs: &[f64], cols: usize| -> Value {
                Value::Array(xs.chunks(cols).map(|r| json!(r)).collect())
            };
            let what = |field: &str| format!("frames.{}.{field}", f.link);
            let frame = json!({
                "position": finite(&f.position, &what("position"))?,
                "rotation": rows(finite(&f.rotation, &what("rotation"))?, 3),
                "jacobian": rows(finite(&f.jacobian, &what("jacobian"))?, n.max(1)),
            });
            frames.insert(f.link.clone(), frame);
        }
        Ok(Value::Object(frames))
    }

    /// Closes `results` and the object.
    fn finish(mut self) -> Result<(), CliError> {
        let close = if self.written == 0 { "" } else { "\n  " };
        write!(self.out, "{close}]\n}}\n")?;
        self.out.flush()?;
        Ok(())
    }
}

/// `values`, if every one is finite; else what overflowed.
fn finite<'v>(values: &'v [f64], key: &str) -> Result<&'v [f64], String> {
    match values.iter().position(|x| !x.is_finite()) {
        None => Ok(values),
        Some(i) => Err(format!(
            "the model overflows at this state ({key}[{i}] is {})",
            values[i]
        )),
    }
}

fn pretty(v: &Value) -> String {
    serde_json::to_string_pretty(v).expect("a Value always serialises")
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

#[cfg(test)]
mod tests {
    use super::*;

    /// Streaming writes what serialising the whole object at once would.
    #[test]
    fn streamed_output_is_the_pretty_json_of_the_whole() {
        let urdf = include_str!("../../robots/nsk_two_link.urdf");
        let input = br#"{"states": [{"q": [0.1, 0.2], "qd": [0.3, 0.4]}, {"q": [0, 1], "qd": [1, 0], "a": [1, 2]}]}"#;
        let mut out = Vec::new();
        run(
            "nsk.urdf",
            urdf,
            "s.json",
            input,
            Options::default(),
            &mut out,
        )
        .unwrap();
        let text = String::from_utf8(out).unwrap();
        let whole: Value = serde_json::from_str(&text).unwrap();
        assert_eq!(text, format!("{}\n", pretty(&whole)));
        assert_eq!(whole["results"].as_array().unwrap().len(), 2);
        let mut out = Vec::new();
        run(
            "nsk.urdf",
            urdf,
            "s.json",
            br#"{"states": []}"#,
            Options::default(),
            &mut out,
        )
        .unwrap();
        let text = String::from_utf8(out).unwrap();
        assert_eq!(
            text,
            format!("{}\n", pretty(&serde_json::from_str(&text).unwrap()))
        );
    }
}
