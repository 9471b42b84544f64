//! The flux models of `<time_varying flux="…">` against the hand derivation for a planar two-link arm whose
//! forearm carries a vessel at its tip (issue 12):
//!
//! * vessel centre p = (l1 c1 + l2 c12, l1 s1 + l2 s12), so ∂M/∂m = J_pᵀ J_p and ∂M/∂izz = [1 1; 1 1];
//! * `at_rest`: F = ṁ J_pᵀ J_p + İ [1 1; 1 1] (the thesis' (2.43)), Q = 0;
//! * `comoving`: F = 0 (the matter carries its momentum away), Q = 0;
//! * `jet` at port (px, py) of the vessel frame with relative velocity (ux, uy): F = 0 and
//!   Q = ṁ J_portᵀ R(q1 + q2) u with the port at
//!   (l1 c1 + (l2 + px) c12 − py s12, l1 s1 + (l2 + px) s12 + py c12).
//!
//! Every mode also keeps τ = M a + C v + F v + g − Q = Y0 φ0 + Y1 φ1 + Y2 φ2.

use tvdyn_codegen::eval::{Evaluator, State};
use tvdyn_codegen::{load, Options, SplitMix64};

const L1: f64 = 0.4;
const L2: f64 = 0.3;
const PORT: [f64; 2] = [0.02, -0.05];
const U: [f64; 2] = [0.3, -1.2];

fn arm(annotation: &str) -> String {
    format!(
        r#"<robot name="two_link_vessel">
  <link name="base"/>
  <link name="upper"><inertial><origin xyz="0.2 0 0"/><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.05"/></inertial></link>
  <link name="fore"><inertial><origin xyz="0.15 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial></link>
  <link name="vessel"><inertial><origin xyz="0 0 0"/><mass value="1.5"/><inertia ixx="0.004" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.004"/></inertial>
    {annotation}</link>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/><axis xyz="0 0 1"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="fore"/><origin xyz="{L1} 0 0"/><axis xyz="0 0 1"/></joint>
  <joint name="mount" type="fixed"><parent link="fore"/><child link="vessel"/><origin xyz="{L2} 0 0"/></joint>
</robot>"#
    )
}

/// The flux of the hand derivation.
#[derive(Clone, Copy, Debug)]
enum Mode {
    AtRest,
    Comoving,
    Jet,
}

impl Mode {
    fn annotation(self) -> String {
        let flux = match self {
            Mode::AtRest => String::new(),
            Mode::Comoving => r#"flux="comoving""#.into(),
            Mode::Jet => format!(
                r#"flux="jet" port="{} {} 0" velocity="{} {} 0""#,
                PORT[0], PORT[1], U[0], U[1]
            ),
        };
        format!(r#"<time_varying mass="true" inertia="true" {flux}/>"#)
    }

    /// F and Q of the hand derivation at q with rates ṁ, İ (row-major F).
    fn hand(self, q: &[f64], m_dot: f64, i_dot: f64) -> ([f64; 4], [f64; 2]) {
        let (s1, c1) = q[0].sin_cos();
        let (s12, c12) = (q[0] + q[1]).sin_cos();
        match self {
            Mode::AtRest => {
                let jp = [
                    [-L1 * s1 - L2 * s12, -L2 * s12],
                    [L1 * c1 + L2 * c12, L2 * c12],
                ];
                let mut f = [0.0; 4];
                for i in 0..2 {
                    for j in 0..2 {
                        let jtj = jp[0][i] * jp[0][j] + jp[1][i] * jp[1][j];
                        f[i * 2 + j] = m_dot * jtj + i_dot;
                    }
                }
                (f, [0.0; 2])
            }
            Mode::Comoving => ([0.0; 4], [0.0; 2]),
            Mode::Jet => {
                let (a, b) = (L2 + PORT[0], PORT[1]);
                let col2 = [-a * s12 - b * c12, a * c12 - b * s12];
                let col1 = [-L1 * s1 + col2[0], L1 * c1 + col2[1]];
                let ru = [U[0] * c12 - U[1] * s12, U[0] * s12 + U[1] * c12];
                let dot = |c: [f64; 2]| c[0] * ru[0] + c[1] * ru[1];
                ([0.0; 4], [m_dot * dot(col1), m_dot * dot(col2)])
            }
        }
    }
}

fn close(got: &[f64], want: &[f64], what: &str) {
    let scale = want.iter().chain(got).fold(1.0f64, |m, x| m.max(x.abs()));
    for (g, w) in got.iter().zip(want) {
        assert!(
            (g - w).abs() <= 1e-12 * scale,
            "{what}: got {got:?}, expected {want:?}"
        );
    }
}

#[test]
fn f_and_q_per_mode_equal_the_hand_derivation() {
    for mode in [Mode::AtRest, Mode::Comoving, Mode::Jet] {
        let text = arm(&mode.annotation());
        let model = load("two_link_vessel.urdf", &text, &Options::default())
            .unwrap_or_else(|e| panic!("{mode:?}: {e}"));
        let names: Vec<&str> = model.phi1.iter().map(|p| p.name.as_str()).collect();
        assert_eq!(names, ["vessel.m", "vessel.izz"], "{mode:?}");
        let evaluator = Evaluator::new(&model);
        let mut rng = SplitMix64::new(0x0f1a);
        for _ in 0..50 {
            let mut x = |n: usize| (0..n).map(|_| rng.uniform(-2.0, 2.0)).collect::<Vec<f64>>();
            let state = State {
                q: x(2),
                qd: x(2),
                v: x(2),
                a: x(2),
                tau: x(2),
                phi1: vec![1.0 + x(1)[0].abs(), 0.004],
                phi2: x(2),
            };
            let e = evaluator.eval(&state).unwrap();
            let (f, q) = mode.hand(&state.q, state.phi2[0], state.phi2[1]);
            close(&e["F"], &f, &format!("{mode:?} F"));
            close(&e["Q"], &q, &format!("{mode:?} Q"));
            check_torque_and_regressor(&model, &e, &state, &format!("{mode:?}"));
        }
    }
}

/// τ = M a + C v + F v + g − Q, and Y0 φ0 + Y1 φ1 + Y2 φ2 equals it.
fn check_torque_and_regressor(
    model: &tvdyn_codegen::SymbolicModel,
    e: &tvdyn_codegen::eval::Evaluation,
    s: &State,
    what: &str,
) {
    let n = model.dof();
    let phi0: Vec<f64> = model.phi0.iter().map(|p| p.value).collect();
    let row = |m: &[f64], i: usize, x: &[f64]| -> f64 {
        (0..x.len()).map(|j| m[i * x.len() + j] * x[j]).sum()
    };
    let tau: Vec<f64> = (0..n)
        .map(|i| {
            row(&e["M"], i, &s.a) + row(&e["C"], i, &s.v) + row(&e["F"], i, &s.v) + e["g"][i]
                - e["Q"][i]
        })
        .collect();
    close(&e["tau"], &tau, &format!("{what} τ"));
    let y: Vec<f64> = (0..n)
        .map(|i| row(&e["Y0"], i, &phi0) + row(&e["Y1"], i, &s.phi1) + row(&e["Y2"], i, &s.phi2))
        .collect();
    close(&y, &tau, &format!("{what} Y φ"));
}

/// A robot without a jet has no `flux_force` method: the trait's zero serves; one with a jet has it.
#[test]
fn only_a_jet_generates_a_flux_force() {
    for (mode, emitted) in [
        (Mode::AtRest, false),
        (Mode::Comoving, false),
        (Mode::Jet, true),
    ] {
        let code = tvdyn_codegen::generate(
            "two_link_vessel.urdf",
            &arm(&mode.annotation()),
            "Arm",
            &Options::default(),
        )
        .unwrap();
        assert_eq!(code.contains("fn flux_force<"), emitted, "{mode:?}");
        let operations = code
            .lines()
            .find(|l| l.starts_with("// Operations:"))
            .unwrap();
        assert_eq!(
            operations.contains(", Q "),
            emitted,
            "{mode:?}: {operations}"
        );
    }
}
