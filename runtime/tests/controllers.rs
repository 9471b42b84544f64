//! Must-show 1: every controller's law against a hand computation on one fixed input.
//!
//! The plant structure is a toy model with a hand-writable regressor, so that the expected torques below are
//! worked out from the thesis formulas with plain arithmetic, independently of the controller code:
//! M = diag(J1 + m, J2 + m), C = 0, F = diag(ṁ, ṁ), g = 0, φ0 = [J1 J2], φ1 = [m], φ2 = [ṁ];
//! so Y0 = diag(a1, a2), Y1 = [a1; a2], Y2 = [v1; v2].
//!
//! Fixed input: q = (0.1, −0.2), q̇ = (0.3, 0.1), q_d = (0, 0), q̇_d = (0.2, 0.3), q̈_d = (1, −1),
//! Λ = diag(2, 4), K_D = diag(10, 5). By hand: e = (0.1, −0.2), ė = (0.1, −0.2),
//! ζ̇ = q̇_d − Λe = (0, 1.1), ζ̈ = q̈_d − Λė = (0.8, −0.2), e_v = ė + Λe = (0.3, −1.0), ‖e_v‖ = √1.09.
//! Nominal φ̂0 = (1, 0.5), φ̂1 = 2, φ̂2 = 0.5: M̂ζ̈ = (3·0.8, 2.5·(−0.2)) = (2.4, −0.5), F̂ζ̇ = (0, 0.55),
//! −K_D e_v = (−3, 5).

use tvdyn::control::{
    AdaptiveRobust, AdaptiveRobustForm, AdaptiveRobustGains, BoundingFunction, Compensator,
    ComputedTorque, ControlError, Controller, Gains, InScalar, InnerLaw, IntegralSaturation,
    IntegralSaturationGains, Measurement, NominalModel, Pd, PolynomialAdaptive, Reference,
    RegressorNorm, Robust, Saturate,
};
use tvdyn::{Matrix, Model, Real, Regressor, Vector};

#[derive(Clone, Copy, Debug)]
struct Toy;

impl Model<2, 2, 1> for Toy {
    const ROBOT: &'static str = "toy";
    const JOINT_NAMES: [&'static str; 2] = ["a", "b"];
    const PHI0_NAMES: [&'static str; 2] = ["j1", "j2"];
    const PHI1_NAMES: [&'static str; 1] = ["m"];
    const PHI2_NAMES: [&'static str; 1] = ["m_dot"];
    const PHI0: [f64; 2] = [1.0, 0.5];
    const PHI1_NOMINAL: [f64; 1] = [2.0];
    const GRAVITY: [f64; 3] = [0.0, 0.0, 0.0];
    fn mass_matrix<T: Real>(&self, _q: &Vector<2, T>, phi1: &Vector<1, T>) -> Matrix<2, 2, T> {
        let (one, half, zero) = (T::one(), T::from_f64(0.5), T::zero());
        Matrix::<2, 2, T>::new(one + phi1[0], zero, zero, half + phi1[0])
    }
    fn coriolis<T: Real>(
        &self,
        _q: &Vector<2, T>,
        _qd: &Vector<2, T>,
        _phi1: &Vector<1, T>,
    ) -> Matrix<2, 2, T> {
        Matrix::zeros()
    }
    fn mass_rate_term<T: Real>(&self, _q: &Vector<2, T>, phi2: &Vector<1, T>) -> Matrix<2, 2, T> {
        Matrix::<2, 2, T>::identity() * phi2[0]
    }
    fn gravity<T: Real>(&self, _q: &Vector<2, T>, _phi1: &Vector<1, T>) -> Vector<2, T> {
        Vector::zeros()
    }
    fn regressor<T: Real>(
        &self,
        _q: &Vector<2, T>,
        _qd: &Vector<2, T>,
        v: &Vector<2, T>,
        a: &Vector<2, T>,
    ) -> Regressor<2, 2, 1, T> {
        Regressor {
            y0: Matrix::<2, 2, T>::new(a[0], T::zero(), T::zero(), a[1]),
            y1: Matrix::<2, 1, T>::new(a[0], a[1]),
            y2: Matrix::<2, 1, T>::new(v[0], v[1]),
        }
    }
}

fn nominal() -> NominalModel<Toy, 2, 1> {
    NominalModel::new(
        Toy,
        Vector::<2>::new(1.0, 0.5),
        Vector::<1>::new(2.0),
        Vector::<1>::new(0.5),
    )
}
/// K_D = diag(10, 5), Λ = diag(2, 4).
fn gains() -> Gains<2> {
    Gains::diagonal([10.0, 5.0], [2.0, 4.0])
}
fn law() -> InnerLaw<Toy, 2, 2, 1> {
    InnerLaw::new(nominal(), gains()).unwrap()
}
/// k_r, ε, Γ = diag(γ) and the norm of ρ2.
fn bound(kr: f64, eps: f64, gamma: [f64; 2]) -> AdaptiveRobustGains<2> {
    AdaptiveRobustGains {
        kr,
        eps,
        gamma: Vector::<2>::from(gamma),
        norm: RegressorNorm::TimeVarying,
    }
}
fn meas() -> Measurement<2> {
    Measurement {
        q: Vector::<2>::new(0.1, -0.2),
        qd: Vector::<2>::new(0.3, 0.1),
    }
}
fn refr() -> Reference<2> {
    Reference {
        q: Vector::<2>::zeros(),
        qd: Vector::<2>::new(0.2, 0.3),
        qdd: Vector::<2>::new(1.0, -1.0),
    }
}

const EV: [f64; 2] = [0.3, -1.0];
/// (3.10) without τ1, by hand: M̂ζ̈ + F̂ζ̇ − K_D e_v.
const TAU0: [f64; 2] = [2.4 - 3.0, -0.5 + 0.55 + 5.0];

fn ev_norm() -> f64 {
    (0.09f64 + 1.0).sqrt()
}

fn assert_close(got: Vector<2>, want: [f64; 2]) {
    for i in 0..2 {
        assert!(
            (got[i] - want[i]).abs() < 1e-12,
            "joint {i}: got {}, want {}",
            got[i],
            want[i]
        );
    }
}

#[test]
fn pd_is_minus_kd_ev() {
    // (4.15), E26: τ = −K_D e_v = (−10·0.3, −5·(−1)).
    let tau = Pd::new(gains())
        .unwrap()
        .step(0.0, &meas(), &refr())
        .unwrap();
    assert_close(tau, [-3.0, 5.0]);
}

#[test]
fn computed_torque_leaves_out_f() {
    // (4.16): M̂ζ̈ + Ĉζ̇ − K_D e_v = (2.4 − 3, −0.5 + 5).
    let mut c = ComputedTorque::new(law());
    assert_close(c.step(0.0, &meas(), &refr()).unwrap(), [-0.6, 4.5]);
    // with F̂ζ̇ it is the inner law (3.10).
    let mut c = c.with_mass_rate(true);
    assert_close(c.step(0.0, &meas(), &refr()).unwrap(), TAU0);
}

#[test]
fn robust_bounding_functions() {
    // (3.15), ρ = (k_r/4)‖[Y1 Y2]‖² with Y1 = ζ̈ = (0.8, −0.2), Y2 = ζ̇ = (0, 1.1), k_r = 2.
    let rho_tv = 0.5 * (0.64 + 0.04 + 0.0 + 1.21);
    // full Y adds ‖Y0‖² = 0.8² + 0.2².
    let rho_full = 0.5 * (0.64 + 0.04 + 0.0 + 1.21 + 0.64 + 0.04);
    // (3.14), x = [e; ė] with ‖x‖² = 0.05 + 0.05.
    let rho_poly = 1.0 + 2.0 * 0.1f64.sqrt() + 3.0 * 0.1;
    let n = ev_norm();
    for (bound, rho) in [
        (
            BoundingFunction::Regressor {
                kr: 2.0,
                norm: RegressorNorm::TimeVarying,
            },
            rho_tv,
        ),
        (
            BoundingFunction::Regressor {
                kr: 2.0,
                norm: RegressorNorm::Full,
            },
            rho_full,
        ),
        (
            BoundingFunction::Polynomial {
                c0: 1.0,
                c1: 2.0,
                c2: 3.0,
            },
            rho_poly,
        ),
    ] {
        // (3.19) discontinuous
        let robust = |compensator| Robust::new(law(), compensator, bound).unwrap();
        let mut c = robust(Compensator::Discontinuous);
        let tau = c.step(0.0, &meas(), &refr()).unwrap();
        assert_close(tau, [TAU0[0] - EV[0] / n * rho, TAU0[1] - EV[1] / n * rho]);
        // (3.20) outside the layer (ε = 0.5 < ‖e_v‖) = discontinuous; inside (ε = 2): −(e_v/ε)ρ
        let mut c = robust(Compensator::Saturation { eps: 0.5 });
        let tau = c.step(0.0, &meas(), &refr()).unwrap();
        assert_close(tau, [TAU0[0] - EV[0] / n * rho, TAU0[1] - EV[1] / n * rho]);
        let mut c = robust(Compensator::Saturation { eps: 2.0 });
        let tau = c.step(0.0, &meas(), &refr()).unwrap();
        assert_close(
            tau,
            [TAU0[0] - EV[0] / 2.0 * rho, TAU0[1] - EV[1] / 2.0 * rho],
        );
        // (3.21) at t = 2 with a = 1, b = 0.5: −ρ tanh(2 e_v)
        let mut c = robust(Compensator::Smooth { a: 1.0, b: 0.5 });
        let tau = c.step(2.0, &meas(), &refr()).unwrap();
        assert_close(
            tau,
            [
                TAU0[0] - rho * 0.6f64.tanh(),
                TAU0[1] - rho * (-2.0f64).tanh(),
            ],
        );
        // Before its start (a + b t ≤ 0: t ≤ −2) the gain would push along e_v: refused, as at t = −2.
        assert_eq!(
            c.step(-2.0, &meas(), &refr()),
            Err(ControlError::BeforeStart)
        );
        assert!(c.step(-1.999, &meas(), &refr()).is_ok());
        assert!(ControlError::BeforeStart
            .to_string()
            .contains("a + b t > 0"));
    }
    // discontinuous at e_v = 0 gives τ1 = 0: on the reference with q̇ = q̇_d.
    let mut c = Robust::new(
        law(),
        Compensator::Discontinuous,
        BoundingFunction::Polynomial {
            c0: 5.0,
            c1: 0.0,
            c2: 0.0,
        },
    )
    .unwrap();
    let r = refr();
    let tau = c.step(0.0, &Measurement { q: r.q, qd: r.qd }, &r).unwrap();
    // ζ̇ = q̇_d = (0.2, 0.3), ζ̈ = q̈_d: M̂q̈_d + F̂q̇_d = (3·1 + 0.5·0.2, 2.5·(−1) + 0.5·0.3)
    assert_close(tau, [3.1, -2.35]);
}

#[test]
fn adaptive_robust_theorem_3_2() {
    let rho2 = 0.5 * (0.64 + 0.04 + 1.21); // (k_r/4)‖[Y1 Y2]‖², k_r = 2
    let n = ev_norm();
    let (ts, gamma) = (0.01, [2.0, 1.0]);
    let with_eps = |eps| {
        AdaptiveRobust::new(law(), bound(2.0, eps, gamma), ts)
            .unwrap()
            .with_initial_bound(Vector::<2>::new(0.4, 0.2))
            .unwrap()
    };
    let mut c = with_eps(0.5);
    // (3.23) outside the layer: −(e_v,i/‖e_v‖)(ρ̂1,i/k_r + ρ2)
    let tau = c.step(0.0, &meas(), &refr()).unwrap();
    assert_close(
        tau,
        [
            TAU0[0] - EV[0] / n * (0.2 + rho2),
            TAU0[1] - EV[1] / n * (0.1 + rho2),
        ],
    );
    // (3.24): ρ̂1 += (Γ/k_r)‖e_v‖ Ts
    let rho1 = [0.4 + gamma[0] / 2.0 * n * ts, 0.2 + gamma[1] / 2.0 * n * ts];
    assert_close(c.rho1(), rho1);
    let tau = c.step(0.002, &meas(), &refr()).unwrap();
    assert_close(
        tau,
        [
            TAU0[0] - EV[0] / n * (rho1[0] / 2.0 + rho2),
            TAU0[1] - EV[1] / n * (rho1[1] / 2.0 + rho2),
        ],
    );
    // the second sample was outside the layer too: ρ̂1 grew by the same step again.
    let rho1 = [
        rho1[0] + gamma[0] / 2.0 * n * ts,
        rho1[1] + gamma[1] / 2.0 * n * ts,
    ];
    assert_close(c.rho1(), rho1);
    // inside the layer (ε = 2): −(e_v/ε)(ρ̂1/k_r + ρ2), and ρ̂1 is frozen.
    let before = c.rho1();
    let mut c = with_eps(2.0).with_initial_bound(before).unwrap();
    let tau = c.step(0.004, &meas(), &refr()).unwrap();
    assert_close(
        tau,
        [
            TAU0[0] - EV[0] / 2.0 * (rho1[0] / 2.0 + rho2),
            TAU0[1] - EV[1] / 2.0 * (rho1[1] / 2.0 + rho2),
        ],
    );
    assert_eq!(c.rho1(), before);
    let mut est = [0.0; 4];
    assert_eq!(c.estimates(&mut est), 2);
    assert_close(Vector::<2>::new(est[0], est[1]), rho1);
    c.reset();
    assert_close(c.rho1(), rho1);
    let mut c = with_eps(0.5);
    c.step(0.0, &meas(), &refr()).unwrap();
    c.reset();
    assert_close(c.rho1(), [0.4, 0.2]);
}

#[test]
fn adaptive_robust_section_4_4_variant() {
    // (4.18)–(4.19): in e = (0.1, −0.2), ‖e‖ = √0.05; ρ2 = ‖[Y1 Y2]‖²; ρ̂1 += Γ/k_r² ‖e_v‖ Ts always.
    let rho2 = 0.64 + 0.04 + 1.21;
    let en = 0.05f64.sqrt();
    let n = ev_norm();
    let ts = 0.01;
    let with_eps = |eps, rho1| {
        AdaptiveRobust::new(law(), bound(2.0, eps, [2.0, 1.0]), ts)
            .unwrap()
            .with_form(AdaptiveRobustForm::Section44)
            .with_initial_bound(rho1)
            .unwrap()
    };
    let mut c = with_eps(0.08, Vector::<2>::new(0.4, 0.2));
    let tau = c.step(0.0, &meas(), &refr()).unwrap();
    assert_close(
        tau,
        [
            TAU0[0] - 0.1 / en * (0.2 + rho2),
            TAU0[1] + 0.2 / en * (0.1 + rho2),
        ],
    );
    let rho1 = [0.4 + 2.0 / 4.0 * n * ts, 0.2 + 1.0 / 4.0 * n * ts];
    assert_close(c.rho1(), rho1);
    // inside ‖e‖ < ε = 0.5: −(e/ε)ρ2 (no ρ̂1), and ρ̂1 still grows.
    let mut c = with_eps(0.5, c.rho1());
    let tau = c.step(0.002, &meas(), &refr()).unwrap();
    assert_close(
        tau,
        [TAU0[0] - 0.1 / 0.5 * rho2, TAU0[1] + 0.2 / 0.5 * rho2],
    );
    assert_close(c.rho1(), [rho1[0] + 0.5 * n * ts, rho1[1] + 0.25 * n * ts]);
}

#[test]
fn integral_saturation_theorem_3_4() {
    let rho2 = 0.5 * (0.64 + 0.04 + 1.21);
    let n = ev_norm();
    let ts = 0.01;
    let ki = Matrix::<2, 2>::new(3.0, 0.0, 0.0, 7.0);
    let g = IntegralSaturationGains {
        adaptive: bound(2.0, 0.5, [2.0, 1.0]),
        ki,
        t_eps: 1.0,
    };
    let mut c = IntegralSaturation::new(law(), g, ts).unwrap();
    // t ≤ t_ε: −(e_v/‖e_v‖)(ρ̂1/k_r + ρ2) with ρ̂1 = 0, then ρ̂1 = (Γ/k_r)‖e_v‖ Ts (outside the layer).
    let tau = c.step(0.5, &meas(), &refr()).unwrap();
    assert_close(
        tau,
        [TAU0[0] - EV[0] / n * rho2, TAU0[1] - EV[1] / n * rho2],
    );
    let rho_f = [1.0 * n * ts, 0.5 * n * ts];
    assert_close(c.rho1(), rho_f);
    // t > t_ε: −(e_v/ε)(ρ̂_f/k_r + ρ2) − K_I ∫e_v (the integral starts at 0)
    let tau = c.step(1.5, &meas(), &refr()).unwrap();
    assert_close(
        tau,
        [
            TAU0[0] - EV[0] / 0.5 * (rho_f[0] / 2.0 + rho2),
            TAU0[1] - EV[1] / 0.5 * (rho_f[1] / 2.0 + rho2),
        ],
    );
    // next sample: ∫e_v = e_v Ts, ρ̂_f frozen although ‖e_v‖ > ε.
    let tau = c.step(1.51, &meas(), &refr()).unwrap();
    assert_close(
        tau,
        [
            TAU0[0] - EV[0] / 0.5 * (rho_f[0] / 2.0 + rho2) - 3.0 * EV[0] * ts,
            TAU0[1] - EV[1] / 0.5 * (rho_f[1] / 2.0 + rho2) - 7.0 * EV[1] * ts,
        ],
    );
    assert_close(c.rho1(), rho_f);
    assert_close(c.integral(), [2.0 * EV[0] * ts, 2.0 * EV[1] * ts]);
}

#[test]
fn polynomial_adaptive_theorem_3_3() {
    let ts = 0.01;
    let gamma = [
        Vector::<1>::new(0.1),
        Vector::<1>::new(0.2),
        Vector::<1>::new(0.3),
    ];
    let mut c = PolynomialAdaptive::new(law(), gamma, ts).unwrap();
    // k̂ = 0: (3.33) is the inner law (3.10).
    let t = 2.0;
    assert_close(c.step(t, &meas(), &refr()).unwrap(), TAU0);
    // Y1ᵀe_v = 0.8·0.3 + 0.2·1 = 0.44, Y2ᵀe_v = −1.1.
    // k̂0' = −0.1·0.44; k̂1' = −0.2·(0.44·t − 1.1); k̂2' = −0.3·(0.44·t − 2·1.1)·t
    let k0 = -0.1 * 0.44 * ts;
    let k1 = -0.2 * (0.44 * t - 1.1) * ts;
    let k2 = -0.3 * (0.44 * t - 2.2) * t * ts;
    let k = c.coefficients();
    assert!(
        (k[0][0] - k0).abs() < 1e-15
            && (k[1][0] - k1).abs() < 1e-15
            && (k[2][0] - k2).abs() < 1e-15
    );
    // φ̂1 = 2 + k0 + k1 t + k2 t², φ̂2 = 0.5 + k1 + 2 k2 t
    let phi1 = 2.0 + k0 + k1 * t + k2 * t * t;
    let phi2 = 0.5 + k1 + 2.0 * k2 * t;
    let tau = c.step(t, &meas(), &refr()).unwrap();
    assert_close(
        tau,
        [
            (1.0 + phi1) * 0.8 - 3.0,
            (0.5 + phi1) * -0.2 + phi2 * 1.1 + 5.0,
        ],
    );
    let mut est = [0.0; 3];
    assert_eq!(c.estimates(&mut est), 3);
    c.reset();
    assert_eq!(c.coefficients()[2][0], 0.0);
}

#[test]
fn polynomial_adaptive_carries_the_nominal_rates_in_k1() {
    // nominal φ̂1 = 2, φ̂2 = 0.5: moved into k̂1(0) = 0.5 with φ̂2,nom = 0, so that φ̂2 = dφ̂1/dt.
    let ts = 0.01;
    let gamma = [Vector::<1>::new(0.1), Vector::<1>::new(0.2)];
    let before = PolynomialAdaptive::new(law(), gamma, ts).unwrap();
    let mut c = before.with_nominal_rates_in_k1().unwrap();
    assert_eq!(c.coefficients()[1][0], 0.5);
    // φ̂1(t) = 2 + k̂0 + k̂1 t, φ̂2 = k̂1: at t = 2 that is (3, 0.5), where the old form gave (2, 0.5).
    assert_eq!(
        before.parameters(2.0),
        (Vector::<1>::new(2.0), Vector::<1>::new(0.5))
    );
    assert_eq!(
        c.parameters(2.0),
        (Vector::<1>::new(3.0), Vector::<1>::new(0.5))
    );
    // at t = 0 the torque is the inner law's, as before the move
    assert_close(c.clone().step(0.0, &meas(), &refr()).unwrap(), TAU0);
    // at t = 2: (J1 + 3)·0.8 − 3, (J2 + 3)·(−0.2) + 0.5·1.1 + 5
    let tau = c.step(2.0, &meas(), &refr()).unwrap();
    assert_close(tau, [4.0 * 0.8 - 3.0, 3.5 * -0.2 + 0.55 + 5.0]);
    // reset returns to k̂1(0) = 0.5
    c.reset();
    assert_eq!(c.coefficients()[1][0], 0.5);
    // without nominal rates it changes nothing
    let plain = InnerLaw::new(
        NominalModel::new(
            Toy,
            Vector::<2>::new(1.0, 0.5),
            Vector::<1>::new(2.0),
            Vector::<1>::zeros(),
        ),
        gains(),
    )
    .unwrap();
    let c = PolynomialAdaptive::new(plain, gamma, ts).unwrap();
    let moved = c.with_nominal_rates_in_k1().unwrap();
    assert_eq!(moved.coefficients(), c.coefficients());
    assert_eq!(moved.parameters(2.0), c.parameters(2.0));
}

#[test]
fn polynomial_adaptive_sigma_modification_leaks_toward_the_initial_estimates() {
    // k̂j' = −Γj (Wjᵀ e_v + σ (k̂j − k̂j(0))), σ = 0.5, from k̂(0) = (0.3, −0.4), at t = 2:
    // W0ᵀe_v = Y1ᵀe_v = 0.44, W1ᵀe_v = (Y1 t + Y2)ᵀ e_v = 0.88 − 1.1 = −0.22.
    let (ts, sigma, t) = (0.01, 0.5, 2.0);
    let gamma = [Vector::<1>::new(0.1), Vector::<1>::new(0.2)];
    let start = [Vector::<1>::new(0.3), Vector::<1>::new(-0.4)];
    let mut c = PolynomialAdaptive::new(law(), gamma, ts)
        .unwrap()
        .with_initial_coefficients(start)
        .unwrap()
        .with_sigma_modification(sigma)
        .unwrap();
    // first step: k̂ = k̂(0), nothing to leak
    c.step(t, &meas(), &refr()).unwrap();
    let k0 = 0.3 - 0.1 * 0.44 * ts;
    let k1 = -0.4 + 0.2 * 0.22 * ts;
    let k = c.coefficients();
    assert!(
        (k[0][0] - k0).abs() < 1e-15 && (k[1][0] - k1).abs() < 1e-15,
        "{k:?}"
    );
    // second step: the leak σ (k̂ − k̂(0)) joins the gradient
    c.step(t, &meas(), &refr()).unwrap();
    let k0 = k0 - 0.1 * (0.44 + sigma * (k0 - 0.3)) * ts;
    let k1 = k1 - 0.2 * (-0.22 + sigma * (k1 + 0.4)) * ts;
    let k = c.coefficients();
    assert!(
        (k[0][0] - k0).abs() < 1e-15 && (k[1][0] - k1).abs() < 1e-15,
        "{k:?}"
    );
    // σ = 0 is the law as printed
    let mut plain = PolynomialAdaptive::new(law(), gamma, ts).unwrap();
    let mut zero = plain.with_sigma_modification(0.0).unwrap();
    for _ in 0..3 {
        assert_eq!(
            plain.step(t, &meas(), &refr()),
            zero.step(t, &meas(), &refr())
        );
    }
    assert_eq!(plain.coefficients(), zero.coefficients());
}

#[test]
fn saturate_clips_per_joint() {
    let mut c = Saturate::new(Pd::new(gains()).unwrap(), Vector::<2>::new(1.0, 10.0));
    assert_close(c.step(0.0, &meas(), &refr()).unwrap(), [-1.0, 5.0]);
}

#[test]
fn non_finite_inputs_are_errors_not_nan_torques() {
    let ts = 0.01;
    let every = || -> Vec<Box<dyn Controller<2>>> {
        vec![
            Box::new(Pd::new(gains()).unwrap()),
            Box::new(ComputedTorque::new(law())),
            Box::new(
                Robust::new(
                    law(),
                    Compensator::Saturation { eps: 0.1 },
                    BoundingFunction::Regressor {
                        kr: 2.0,
                        norm: RegressorNorm::Full,
                    },
                )
                .unwrap(),
            ),
            Box::new(AdaptiveRobust::new(law(), bound(2.0, 0.1, [1.0, 1.0]), ts).unwrap()),
            Box::new(
                IntegralSaturation::new(
                    law(),
                    IntegralSaturationGains {
                        adaptive: bound(2.0, 0.1, [1.0, 1.0]),
                        ki: gains().kd,
                        t_eps: 0.0,
                    },
                    ts,
                )
                .unwrap(),
            ),
            Box::new(PolynomialAdaptive::new(law(), [Vector::<1>::new(1.0); 2], ts).unwrap()),
        ]
    };
    // Each controller beside a twin that sees only the good inputs.
    for (c, twin) in every().iter_mut().zip(every().iter_mut()) {
        let good = c.step(0.0, &meas(), &refr()).unwrap();
        assert_eq!(twin.step(0.0, &meas(), &refr()).unwrap(), good);
        let mut m = meas();
        m.q[1] = f64::NAN;
        let non_finite = |input, index| Err(ControlError::NonFiniteInput { input, index });
        assert_eq!(c.step(0.0, &m, &refr()), non_finite("measurement.q", 1));
        let mut m = meas();
        m.qd[0] = f64::INFINITY;
        assert_eq!(c.step(0.0, &m, &refr()), non_finite("measurement.qd", 0));
        let mut r = refr();
        r.qdd[0] = f64::NEG_INFINITY;
        assert_eq!(c.step(0.0, &meas(), &r), non_finite("reference.qdd", 0));
        assert_eq!(c.step(f64::NAN, &meas(), &refr()), non_finite("t", 0));
        // the state was not corrupted: the next good input gives the twin's torque, to the bit.
        let again = c.step(0.0, &meas(), &refr()).unwrap();
        assert_eq!(again, twin.step(0.0, &meas(), &refr()).unwrap());
    }
    // a law that overflows reports it instead of returning ∞.
    let huge = NominalModel::new(
        Toy,
        Vector::<2>::new(f64::MAX, f64::MAX),
        Vector::<1>::new(f64::MAX),
        Vector::<1>::zeros(),
    );
    let huge = InnerLaw::new(huge, gains()).unwrap();
    let mut c = ComputedTorque::new(huge);
    assert_eq!(
        c.step(0.0, &meas(), &refr()),
        Err(ControlError::NonFiniteTorque)
    );
    let mut c = PolynomialAdaptive::new(huge, [Vector::<1>::new(1.0); 2], ts).unwrap();
    assert_eq!(
        c.step(0.0, &meas(), &refr()),
        Err(ControlError::NonFiniteTorque)
    );
    assert_eq!(c.coefficients()[0][0], 0.0);
}

/// Gains that break a precondition of their theorem are refused when the controller is built, naming the
/// gain: ε ≤ 0 (which gives 0·∞ = NaN at e_v = 0), K_D or Λ not positive definite, a non-positive
/// adaptation gain or sample period, a projection box that is empty or holds a NaN.
#[test]
fn constructors_refuse_inadmissible_gains_by_name() {
    let ts = 0.01;
    let refused = |r: Result<(), tvdyn::control::GainError>, gain: &str| {
        let e = r.expect_err(gain);
        assert_eq!(e.gain, gain, "{e}");
        // the nominal parameters are not a gain, and say so
        let shown = match gain {
            "nominal" => "invalid nominal model: ".to_string(),
            gain => format!("invalid gain {gain}: "),
        };
        assert!(e.to_string().starts_with(&shown), "{e}");
    };
    let indefinite = Gains::diagonal([10.0, -5.0], [2.0, 4.0]);
    refused(Pd::new(indefinite).map(drop), "kd");
    refused(
        Pd::new(Gains::diagonal([10.0, 5.0], [2.0, 0.0])).map(drop),
        "lambda",
    );
    refused(InnerLaw::new(nominal(), indefinite).map(drop), "kd");
    let nan_nominal = NominalModel::new(
        Toy,
        Vector::<2>::new(1.0, f64::NAN),
        Vector::<1>::new(2.0),
        Vector::<1>::zeros(),
    );
    refused(InnerLaw::new(nan_nominal, gains()).map(drop), "nominal");
    for eps in [0.0, -0.1, f64::NAN] {
        refused(
            AdaptiveRobust::new(law(), bound(2.0, eps, [2.0, 1.0]), ts).map(drop),
            "eps",
        );
        refused(
            Robust::new(
                law(),
                Compensator::Saturation { eps },
                BoundingFunction::Regressor {
                    kr: 2.0,
                    norm: RegressorNorm::Full,
                },
            )
            .map(drop),
            "eps",
        );
        let g = IntegralSaturationGains {
            adaptive: bound(2.0, eps, [2.0, 1.0]),
            ki: gains().kd,
            t_eps: 1.0,
        };
        refused(IntegralSaturation::new(law(), g, ts).map(drop), "eps");
    }
    refused(
        AdaptiveRobust::new(law(), bound(0.0, 0.1, [2.0, 1.0]), ts).map(drop),
        "kr",
    );
    refused(
        AdaptiveRobust::new(law(), bound(2.0, 0.1, [2.0, 0.0]), ts).map(drop),
        "gamma",
    );
    refused(
        AdaptiveRobust::new(law(), bound(2.0, 0.1, [2.0, 1.0]), 0.0).map(drop),
        "ts",
    );
    let g = IntegralSaturationGains {
        adaptive: bound(2.0, 0.1, [2.0, 1.0]),
        ki: -gains().kd,
        t_eps: 1.0,
    };
    refused(IntegralSaturation::new(law(), g, ts).map(drop), "ki");
    let g = IntegralSaturationGains {
        adaptive: bound(2.0, 0.1, [2.0, 1.0]),
        ki: gains().kd,
        t_eps: -1.0,
    };
    refused(IntegralSaturation::new(law(), g, ts).map(drop), "t_eps");
    refused(
        PolynomialAdaptive::new(law(), [Vector::<1>::new(1.0), Vector::<1>::new(-1.0)], ts)
            .map(drop),
        "gamma",
    );
    refused(
        Robust::new(
            law(),
            Compensator::Smooth { a: 0.0, b: 1.0 },
            BoundingFunction::Regressor {
                kr: 2.0,
                norm: RegressorNorm::Full,
            },
        )
        .map(drop),
        "a",
    );
    refused(
        Robust::new(
            law(),
            Compensator::Discontinuous,
            BoundingFunction::Polynomial {
                c0: -1.0,
                c1: 0.0,
                c2: 0.0,
            },
        )
        .map(drop),
        "c0",
    );
    // Projection boxes: empty, NaN, or a negative lower face for a bound estimate.
    let ar = AdaptiveRobust::new(law(), bound(2.0, 0.1, [2.0, 1.0]), ts).unwrap();
    refused(
        ar.with_projection(Vector::<2>::new(1.0, 0.0), Vector::<2>::new(0.5, 1.0))
            .map(drop),
        "projection",
    );
    refused(
        ar.with_projection(Vector::<2>::new(-1.0, 0.0), Vector::<2>::new(0.5, 1.0))
            .map(drop),
        "projection",
    );
    let poly = PolynomialAdaptive::new(law(), [Vector::<1>::new(1.0); 2], ts).unwrap();
    refused(
        poly.with_projection([Vector::<1>::new(f64::NAN); 2], [Vector::<1>::new(1.0); 2])
            .map(drop),
        "projection",
    );
    refused(
        poly.with_initial_coefficients([Vector::<1>::new(f64::INFINITY); 2])
            .map(drop),
        "initial",
    );
}

/// The rest of the preconditions, each refused by name with what was expected and what was given: the
/// sample period of every adaptive law, the smooth compensator's b, the bounding function's ς1, ς2 and k_r,
/// a NaN switching time, no coefficient at all, a σ of the σ-modification that is negative or not finite,
/// and nominal rates that an order-0 law has no k̂1 to carry.
#[test]
fn constructors_refuse_the_remaining_preconditions_by_name() {
    let refused = |r: Result<(), tvdyn::control::GainError>, gain: &str, says: &str| {
        let e = r.expect_err(gain);
        assert_eq!(e.gain, gain, "{e}");
        assert!(
            e.to_string().starts_with(&match gain {
                "nominal" => "invalid nominal model: expected ".to_string(),
                gain => format!("invalid gain {gain}: expected "),
            }) && e.reason.contains(says),
            "{e}"
        );
    };
    let g1 = [Vector::<1>::new(1.0); 2];
    for ts in [0.0, -0.002, f64::NAN, f64::INFINITY] {
        refused(
            PolynomialAdaptive::new(law(), g1, ts).map(drop),
            "ts",
            "got",
        );
        let g = IntegralSaturationGains {
            adaptive: bound(2.0, 0.1, [2.0, 1.0]),
            ki: gains().kd,
            t_eps: 1.0,
        };
        refused(IntegralSaturation::new(law(), g, ts).map(drop), "ts", "got");
    }
    let regressor = BoundingFunction::Regressor {
        kr: -2.0,
        norm: RegressorNorm::Full,
    };
    refused(
        Robust::new(law(), Compensator::Discontinuous, regressor).map(drop),
        "kr",
        "got -2",
    );
    let smooth = Compensator::Smooth { a: 1.0, b: -1.0 };
    let poly = |c0, c1, c2| BoundingFunction::Polynomial { c0, c1, c2 };
    refused(
        Robust::new(law(), smooth, poly(1.0, 0.0, 0.0)).map(drop),
        "b",
        "got -1",
    );
    for (c1, c2, gain) in [(-1.0, 0.0, "c1"), (0.0, f64::NAN, "c2")] {
        refused(
            Robust::new(law(), Compensator::Discontinuous, poly(1.0, c1, c2)).map(drop),
            gain,
            "got",
        );
    }
    let g = IntegralSaturationGains {
        adaptive: bound(2.0, 0.1, [2.0, 1.0]),
        ki: gains().kd,
        t_eps: f64::NAN,
    };
    refused(
        IntegralSaturation::new(law(), g, 0.01).map(drop),
        "t_eps",
        "got NaN",
    );
    refused(
        PolynomialAdaptive::<_, 2, 2, 1, 0>::new(law(), [], 0.01).map(drop),
        "gamma",
        "got K = 0",
    );
    let c = PolynomialAdaptive::new(law(), g1, 0.01).unwrap();
    for sigma in [-0.1, f64::NAN, f64::INFINITY] {
        refused(c.with_sigma_modification(sigma).map(drop), "sigma", "got");
    }
    let order_0 = PolynomialAdaptive::new(law(), [Vector::<1>::new(1.0)], 0.01).unwrap();
    refused(
        order_0.with_nominal_rates_in_k1().map(drop),
        "nominal",
        "got K = 1",
    );
}

/// An f32 controller in an f64 loop: the sample rounded to f32, the torque and the estimates widened, an
/// error passed on; the same law as in f64 to f32's rounding.
#[test]
fn in_scalar_runs_an_f32_controller_on_f64_samples() {
    let f = |x: f64| x as f32;
    let n = nominal();
    let nominal32 = NominalModel::new(Toy, n.phi0.map(f), n.phi1.map(f), n.phi2.map(f));
    let g = gains();
    let gains32 = Gains {
        kd: g.kd.map(f),
        lambda: g.lambda.map(f),
    };
    let b = bound(2.0, 0.5, [2.0, 1.0]);
    let bound32 = AdaptiveRobustGains {
        kr: f(b.kr),
        eps: f(b.eps),
        gamma: b.gamma.map(f),
        norm: b.norm,
    };
    let law32 = InnerLaw::new(nominal32, gains32).unwrap();
    let mut c32 = InScalar::<_, f32>::new(AdaptiveRobust::new(law32, bound32, 0.01).unwrap());
    let mut c64 = AdaptiveRobust::new(law(), b, 0.01).unwrap();
    for k in 0..3 {
        let t = 0.01 * k as f64;
        let (tau32, tau64) = (
            c32.step(t, &meas(), &refr()).unwrap(),
            c64.step(t, &meas(), &refr()).unwrap(),
        );
        assert!(
            (tau32 - tau64).norm() <= 1e-6 * tau64.norm(),
            "{tau32} {tau64}"
        );
    }
    let (mut e32, mut e64) = ([0.0; 4], [0.0; 4]);
    assert_eq!((c32.estimates(&mut e32), c64.estimates(&mut e64)), (2, 2));
    assert!(e32
        .iter()
        .zip(&e64)
        .all(|(a, b)| (a - b).abs() <= 1e-6 * b.abs()));
    let glitch = Measurement {
        q: Vector::<2>::new(f64::NAN, 0.0),
        qd: Vector::zeros(),
    };
    assert_eq!(
        c32.step(0.03, &glitch, &refr()),
        Err(ControlError::NonFiniteInput {
            input: "measurement.q",
            index: 0
        })
    );
}
