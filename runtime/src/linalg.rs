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

#[cfg(test)]
mod tests {
    use super::solve_positive_definite;
    use crate::{Matrix, Vector};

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
