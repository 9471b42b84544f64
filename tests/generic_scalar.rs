//! The generated code under other scalars than f64 (issue 15): f32 against f64 over Pinocchio's reference
//! states of the UR5 and the Panda, and, on the arms with a draining payload, dual numbers against f64 (the
//! values to the bit, the derivatives of `tvdyn::derivatives` against central differences).

use serde_json::Value;
use tvdyn::{derivatives, Dual, Matrix, Model, Vector};
use tvdyn_tests::properties::Rng;
use tvdyn_tests::reference::{reference, vector};

#[derive(Debug, tvdyn::Model)]
#[tvdyn(urdf = "fixtures/reference/ur5.urdf")]
struct Ur5;

#[derive(Debug, tvdyn::Model)]
#[tvdyn(urdf = "fixtures/reference/panda_arm.urdf")]
struct Panda;

#[derive(Debug, tvdyn::Model)]
#[tvdyn(urdf = "fixtures/reference/ur5_payload.urdf")]
struct Ur5Payload;

#[derive(Debug, tvdyn::Model)]
#[tvdyn(urdf = "fixtures/reference/panda_payload.urdf")]
struct PandaPayload;

/// max |a − b| / max |b|: an error relative to the size of the quantity, as a user reads it.
fn rel<const R: usize, const C: usize>(a: &Matrix<R, C>, b: &Matrix<R, C>) -> f64 {
    let scale = b.iter().fold(1e-300f64, |s, x| s.max(x.abs()));
    (a - b).iter().fold(0.0f64, |s, x| s.max(x.abs())) / scale
}

fn to32<const R: usize, const C: usize>(x: &Matrix<R, C>) -> Matrix<R, C, f32> {
    x.map(|v| v as f32)
}

fn to64<const R: usize, const C: usize>(x: &Matrix<R, C, f32>) -> Matrix<R, C> {
    x.map(f64::from)
}

/// Every term in f32 against f64 at the fixture's states; returns the worst relative error of each.
fn f32_against_f64<const N: usize, const P0: usize, M: Model<N, P0, 0>>(
    model: &M,
    json: &str,
) -> [f64; 6] {
    let r: Value = reference(json);
    let none = Vector::<0>::zeros();
    let none32 = Vector::<0, f32>::zeros();
    let mut worst = [0.0f64; 6];
    for s in r["states"].as_array().unwrap() {
        let (q, qd, qdd) = (
            vector::<N>(&s["q"]),
            vector::<N>(&s["qd"]),
            vector::<N>(&s["qdd"]),
        );
        let (q32, qd32, qdd32) = (to32(&q), to32(&qd), to32(&qdd));
        let t = model.terms(&q, &qd, &none, &none);
        let t32 = model.terms(&q32, &qd32, &none32, &none32);
        let y = model.regressor(&q, &qd, &qd, &qdd);
        let y32 = model.regressor(&q32, &qd32, &qd32, &qdd32);
        let tau = model.inverse_dynamics(&q, &qd, &qd, &qdd, &none, &none);
        let qdd_back = model
            .forward_dynamics(&q32, &qd32, &to32(&tau), &none32, &none32)
            .unwrap();
        let errors = [
            rel(&to64(&t32.mass_matrix), &t.mass_matrix),
            rel(&to64(&t32.coriolis), &t.coriolis),
            rel(&to64(&t32.gravity), &t.gravity),
            rel(&to64(&y32.y0), &y.y0),
            rel(&to64(&(y32.y0 * to32(&model.phi0()))), &tau),
            rel(&to64(&qdd_back), &qdd),
        ];
        for (w, e) in worst.iter_mut().zip(errors) {
            *w = w.max(e);
        }
    }
    worst
}

#[test]
fn f32_agrees_with_f64_on_the_ur5_and_the_panda() {
    for (name, worst) in [
        ("ur5", f32_against_f64(&Ur5, "ur5.json")),
        ("panda", f32_against_f64(&Panda, "panda_arm.json")),
    ] {
        let labels = ["M", "C", "g", "Y0", "Y0 φ0", "q̈ of forward dynamics"];
        for (label, e) in labels.iter().zip(worst) {
            assert!(e <= 1e-4, "{name} {label}: f32 off f64 by {e:e} relative");
        }
        eprintln!(
            "{name}: f32 against f64, worst relative errors {worst:?} (M, C, g, Y0, Y0 φ0, q̈)"
        );
    }
}

/// Random joint states: q, q̇, q̈.
fn states<const N: usize>(rng: &mut Rng) -> Vec<[Vector<N>; 3]> {
    (0..8)
        .map(|_| {
            [
                Vector::<N>::from_fn(|_, _| rng.uniform(-3.0, 3.0)),
                Vector::<N>::from_fn(|_, _| rng.uniform(-2.0, 2.0)),
                Vector::<N>::from_fn(|_, _| rng.uniform(-5.0, 5.0)),
            ]
        })
        .collect()
}

/// A central difference of `f` along each unit vector, step `h` scaled to the input.
fn central<const N: usize>(x: &Vector<N>, f: impl Fn(&Vector<N>) -> Vector<N>) -> Matrix<N, N> {
    let mut j = Matrix::<N, N>::zeros();
    for k in 0..N {
        let h = 1e-6 * x[k].abs().max(1.0);
        let mut up = *x;
        let mut down = *x;
        up[k] += h;
        down[k] -= h;
        j.set_column(k, &((f(&up) - f(&down)) / (2.0 * h)));
    }
    j
}

/// Dual numbers through the generated code: values bit-identical to f64, the partials of
/// `tvdyn::derivatives` equal to central differences to 1e-6 relative.
fn dual_against_differences<
    const N: usize,
    const P0: usize,
    const P1: usize,
    M: Model<N, P0, P1>,
>(
    model: &M,
    seed: u64,
) -> f64 {
    let mut rng = Rng::new(seed);
    let phi1 = model.phi1_nominal() * 1.3;
    let phi2 = Vector::<P1>::from_fn(|i, _| if i == 0 { -0.4 } else { -1e-3 });
    let mut worst = 0.0f64;
    for [q, qd, qdd] in states::<N>(&mut rng) {
        // The values: the same operations in the same order, so the same bits.
        let dual_q = q.map(Dual::<N>::constant);
        let m = model.mass_matrix(&dual_q, &phi1.map(Dual::<N>::constant));
        assert_eq!(m.map(|d| d.re), model.mass_matrix(&q, &phi1));
        // `derivatives` differentiates the joint torques (the inverse dynamics at v = q̇): its τ is theirs.
        let tau_of = |q: &Vector<N>, qd: &Vector<N>| model.joint_torques(q, qd, &qdd, &phi1, &phi2);
        let d = derivatives::inverse_dynamics(model, &q, &qd, &qdd, &phi1, &phi2);
        assert_eq!(d.tau, tau_of(&q, &qd));
        let by_q = central(&q, |q| tau_of(q, &qd));
        let by_qd = central(&qd, |qd| tau_of(&q, qd));
        let by_qdd = central(&qdd, |a| model.joint_torques(&q, &qd, a, &phi1, &phi2));
        // q̈ of the forward dynamics, and its partials.
        let f = derivatives::forward_dynamics(model, &q, &qd, &d.tau, &phi1, &phi2).unwrap();
        let fd_of = |q: &Vector<N>, qd: &Vector<N>, tau: &Vector<N>| {
            model.forward_dynamics(q, qd, tau, &phi1, &phi2).unwrap()
        };
        let f_q = central(&q, |q| fd_of(q, &qd, &d.tau));
        let f_qd = central(&qd, |qd| fd_of(&q, qd, &d.tau));
        let f_tau = central(&d.tau, |tau| fd_of(&q, &qd, tau));
        for (name, exact, diff) in [
            ("∂τ/∂q", d.dtau_dq, by_q),
            ("∂τ/∂q̇", d.dtau_dqd, by_qd),
            ("∂τ/∂q̈", d.dtau_dqdd, by_qdd),
            ("∂q̈/∂q", f.dqdd_dq, f_q),
            ("∂q̈/∂q̇", f.dqdd_dqd, f_qd),
            ("∂q̈/∂τ", f.dqdd_dtau, f_tau),
        ] {
            let e = rel(&exact, &diff);
            assert!(
                e <= 1e-6,
                "{}: {name} off the central difference by {e:e}",
                M::ROBOT
            );
            worst = worst.max(e);
        }
        assert!(rel(&f.qdd, &qdd) <= 1e-9);
    }
    worst
}

/// The partials `tvdyn::derivatives` takes in closed form (∂τ/∂q̇ = 2C + F, the forward dynamics'
/// through M⁻¹ and the inverse dynamics' ∂τ/∂q) against dual numbers seeded on every input of the
/// generated code, one pass each (q̇ of the inverse dynamics; q, q̇ and τ of the forward dynamics'
/// closed form), the way they were computed before: the same to 1e-12 of each matrix's largest entry.
fn closed_forms_against_seeded_passes<
    const N: usize,
    const P0: usize,
    const P1: usize,
    M: Model<N, P0, P1>,
>(
    model: &M,
    seed: u64,
) -> f64 {
    let seeded = |x: &Vector<N>| Vector::<N, Dual<N>>::from_fn(|i, _| Dual::variable(x[i], i));
    let jacobian = |y: Vector<N, Dual<N>>| Matrix::<N, N>::from_fn(|i, k| y[i].du[k]);
    let c = |x: &Vector<N>| x.map(Dual::<N>::constant);
    let mut rng = Rng::new(seed);
    let phi1 = model.phi1_nominal() * 1.3;
    let phi2 = Vector::<P1>::from_fn(|i, _| if i == 0 { -0.4 } else { -1e-3 });
    let (p1, p2) = (phi1.map(Dual::<N>::constant), phi2.map(Dual::<N>::constant));
    let mut worst = 0.0f64;
    for [q, qd, qdd] in states::<N>(&mut rng) {
        let d = derivatives::inverse_dynamics(model, &q, &qd, &qdd, &phi1, &phi2);
        let qd_s = seeded(&qd);
        let by_qd = jacobian(model.inverse_dynamics(&c(&q), &qd_s, &qd_s, &c(&qdd), &p1, &p2));
        let f = derivatives::forward_dynamics(model, &q, &qd, &d.tau, &phi1, &phi2).unwrap();
        let fd = |q, qd, tau| jacobian(model.forward_dynamics(&q, &qd, &tau, &p1, &p2).unwrap());
        let by = [
            fd(seeded(&q), c(&qd), c(&d.tau)),
            fd(c(&q), seeded(&qd), c(&d.tau)),
            fd(c(&q), c(&qd), seeded(&d.tau)),
        ];
        for (name, closed, dual) in [
            ("∂τ/∂q̇", d.dtau_dqd, by_qd),
            ("∂q̈/∂q", f.dqdd_dq, by[0]),
            ("∂q̈/∂q̇", f.dqdd_dqd, by[1]),
            ("∂q̈/∂τ", f.dqdd_dtau, by[2]),
        ] {
            let e = rel(&closed, &dual);
            assert!(e <= 1e-12, "{}: {name} {e:e} off the seeded pass", M::ROBOT);
            worst = worst.max(e);
        }
    }
    worst
}

#[test]
fn the_closed_form_partials_are_those_of_seeded_dual_numbers() {
    let worst = [
        closed_forms_against_seeded_passes(&tvdyn_robots::NskTwoLink, 4),
        closed_forms_against_seeded_passes(&Ur5Payload, 5),
        closed_forms_against_seeded_passes(&PandaPayload, 6),
    ];
    eprintln!("closed forms against seeded dual numbers, worst relative differences {worst:?}");
}

#[test]
fn dual_numbers_give_the_exact_partials_of_the_time_varying_dynamics() {
    let worst = [
        dual_against_differences(&tvdyn_robots::NskTwoLink, 1),
        dual_against_differences(&Ur5Payload, 2),
        dual_against_differences(&PandaPayload, 3),
    ];
    eprintln!("dual numbers against central differences, worst relative differences {worst:?} (NSK, UR5, Panda with payloads)");
}

/// ∂τ/∂φ1 and ∂τ/∂φ2 need no differentiation: they are the regressor's Y1 and Y2 (the dynamics are linear in
/// the parameters); checked here through dual numbers seeded on φ1, then on φ2.
#[test]
fn the_partials_in_the_time_varying_parameters_are_the_regressor() {
    let arm = Ur5Payload;
    let mut rng = Rng::new(9);
    const P1: usize = Ur5Payload::P1;
    let [q, qd, qdd] = states::<6>(&mut rng)[0];
    let phi1 = arm.phi1_nominal();
    let phi2 = Vector::<P1>::from_fn(|i, _| -0.01 * (i + 1) as f64);
    let seeded = Vector::<P1, Dual<P1>>::from_fn(|i, _| Dual::variable(phi1[i], i));
    let c = |x: &Vector<6>| x.map(Dual::<P1>::constant);
    let tau = arm.inverse_dynamics(
        &c(&q),
        &c(&qd),
        &c(&qd),
        &c(&qdd),
        &seeded,
        &phi2.map(Dual::constant),
    );
    let dtau_dphi1 = Matrix::<6, P1>::from_fn(|i, k| tau[i].du[k]);
    let y = arm.regressor(&q, &qd, &qd, &qdd);
    assert!(
        rel(&dtau_dphi1, &y.y1) <= 1e-12,
        "{:e}",
        rel(&dtau_dphi1, &y.y1)
    );
    let seeded = Vector::<P1, Dual<P1>>::from_fn(|i, _| Dual::variable(phi2[i], i));
    let tau = arm.inverse_dynamics(
        &c(&q),
        &c(&qd),
        &c(&qd),
        &c(&qdd),
        &phi1.map(Dual::constant),
        &seeded,
    );
    let dtau_dphi2 = Matrix::<6, P1>::from_fn(|i, k| tau[i].du[k]);
    assert!(y.y2.amax() > 0.0, "the payload's rates move τ");
    assert!(
        rel(&dtau_dphi2, &y.y2) <= 1e-12,
        "{:e}",
        rel(&dtau_dphi2, &y.y2)
    );
}
