//! The little dense linear algebra the defaults of [`crate::Model`] need, for any [`Real`] (nalgebra's
//! factorisations ask for a `ComplexField`, which `f32`, `f64` are but a dual number is not).

use crate::{Matrix, Real, Vector};

/// `x` with `m x = b` by an LDLᵀ factorisation, or `None` where a pivot is not positive (m not positive
/// definite). Allocates nothing.
pub(crate) fn solve_positive_definite<const N: usize, T: Real>(
    m: &Matrix<N, N, T>,
    b: &Vector<N, T>,
) -> Option<Vector<N, T>> {
    let zero = T::zero();
    let mut l = Matrix::<N, N, T>::identity();
    let mut d = Vector::<N, T>::zeros();
    for j in 0..N {
        let mut dj = m[(j, j)];
        for k in 0..j {
            dj -= l[(j, k)] * l[(j, k)] * d[k];
        }
        // Not `dj <= zero`: a NaN pivot must fail too.
        if dj.partial_cmp(&zero) != Some(core::cmp::Ordering::Greater) {
            return None;
        }
        d[j] = dj;
        for i in j + 1..N {
            let mut x = m[(i, j)];
            for k in 0..j {
                x -= l[(i, k)] * l[(j, k)] * d[k];
            }
            l[(i, j)] = x / dj;
        }
    }
    let mut x = *b;
    for i in 0..N {
        for k in 0..i {
            let lx = l[(i, k)] * x[k];
            x[i] -= lx;
        }
    }
    for i in 0..N {
        x[i] /= d[i];
    }
    for i in (0..N).rev() {
        for k in i + 1..N {
            let lx = l[(k, i)] * x[k];
            x[i] -= lx;
        }
    }
    Some(x)
}

/// Eigenvalues of a symmetric matrix (its upper triangle read), unordered, by cyclic Jacobi rotations:
/// nalgebra's `symmetric_eigenvalues` needs `Const<N>: DimSub<U1>`, which a generic N cannot state.
/// Allocates nothing.
pub(crate) fn symmetric_eigenvalues<const N: usize>(a: &Matrix<N, N>) -> Vector<N> {
    let mut a = Matrix::<N, N>::from_fn(|i, j| if i <= j { a[(i, j)] } else { a[(j, i)] });
    for _sweep in 0..64 {
        let mut off = 0.0;
        let mut diagonal = 0.0;
        for i in 0..N {
            diagonal += a[(i, i)] * a[(i, i)];
            for j in i + 1..N {
                off += a[(i, j)] * a[(i, j)];
            }
        }
        if off <= 1e-30 * diagonal || off == 0.0 {
            break;
        }
        for p in 0..N {
            for q in p + 1..N {
                if a[(p, q)] != 0.0 {
                    rotate(&mut a, p, q);
                }
            }
        }
    }
    a.diagonal()
}

/// `a ← Jᵀ a J` with the rotation J in the (p, q) plane that zeroes a[(p, q)].
fn rotate<const N: usize>(a: &mut Matrix<N, N>, p: usize, q: usize) {
    use crate::Real;
    let theta = (a[(q, q)] - a[(p, p)]) / (2.0 * a[(p, q)]);
    let t = if Real::abs(theta) > 1e150 {
        0.5 / theta
    } else {
        let sign = if theta < 0.0 { -1.0 } else { 1.0 };
        sign / (Real::abs(theta) + Real::sqrt(theta * theta + 1.0))
    };
    let c = 1.0 / Real::sqrt(t * t + 1.0);
    let s = t * c;
    for k in 0..N {
        let (akp, akq) = (a[(k, p)], a[(k, q)]);
        a[(k, p)] = c * akp - s * akq;
        a[(k, q)] = s * akp + c * akq;
    }
    for k in 0..N {
        let (apk, aqk) = (a[(p, k)], a[(q, k)]);
        a[(p, k)] = c * apk - s * aqk;
        a[(q, k)] = s * apk + c * aqk;
    }
}

#[cfg(test)]
mod tests {
    use super::{solve_positive_definite, symmetric_eigenvalues};
    use crate::{Matrix, Vector};

    #[test]
    fn eigenvalues_of_a_symmetric_matrix_are_its_spectrum() {
        // Q diag(3, −1, 0.5, 7) Qᵀ with Q a product of rotations: the spectrum back, to rounding
        let d = Matrix::<4, 4>::from_diagonal(&Vector::<4>::new(3.0, -1.0, 0.5, 7.0));
        let r = |i: usize, j: usize, a: f64| {
            let mut m = Matrix::<4, 4>::identity();
            (m[(i, i)], m[(i, j)], m[(j, i)], m[(j, j)]) = (a.cos(), -a.sin(), a.sin(), a.cos());
            m
        };
        let q = r(0, 1, 0.3) * r(1, 3, -1.1) * r(0, 2, 2.0) * r(2, 3, 0.7);
        let mut eig = symmetric_eigenvalues(&(q * d * q.transpose()));
        eig.as_mut_slice().sort_by(f64::total_cmp);
        assert!(
            (eig - Vector::<4>::new(-1.0, 0.5, 3.0, 7.0)).amax() < 1e-14,
            "{eig}"
        );
        // already diagonal, and equal eigenvalues
        assert_eq!(
            symmetric_eigenvalues(&(Matrix::<3, 3>::identity() * 2.0)),
            Vector::<3>::repeat(2.0)
        );
    }

    #[test]
    fn solves_a_positive_definite_system_and_refuses_an_indefinite_one() {
        let m = Matrix::<3, 3>::new(4.0, 1.0, 0.5, 1.0, 3.0, 0.2, 0.5, 0.2, 2.0);
        let b = Vector::<3>::new(1.0, -2.0, 0.5);
        let x = solve_positive_definite(&m, &b).unwrap();
        assert!((m * x - b).norm() < 1e-14);
        let indefinite = Matrix::<2, 2>::new(1.0, 2.0, 2.0, 1.0);
        assert!(solve_positive_definite(&indefinite, &Vector::<2>::new(1.0, 1.0)).is_none());
    }
}
