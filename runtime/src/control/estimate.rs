//! The state every adaptive controller keeps: K estimates of R entries each, their initial values, and the
//! optional box of the projection modification (see the [module documentation](super)).

use super::{all_finite, ControlError, GainError};
use crate::{Real, Vector};

/// Estimates θ̂ (K vectors of R entries), reset to their initial values and kept in a box if one is set.
#[derive(Clone, Copy, Debug, PartialEq)]
#[allow(clippy::type_complexity)]
pub(crate) struct Estimates<const R: usize, const K: usize, T = f64> {
    value: [Vector<R, T>; K],
    initial: [Vector<R, T>; K],
    projection: Option<([Vector<R, T>; K], [Vector<R, T>; K])>,
}

impl<const R: usize, const K: usize, T: Real> Estimates<R, K, T> {
    /// Zero estimates, no box.
    pub(crate) fn zero() -> Self {
        let zero = [Vector::<R, T>::zeros(); K];
        Estimates {
            value: zero,
            initial: zero,
            projection: None,
        }
    }

    /// The current estimates.
    pub(crate) fn value(&self) -> &[Vector<R, T>; K] {
        &self.value
    }

    /// The initial estimates (what [`Estimates::reset`] returns to).
    pub(crate) fn initial(&self) -> &[Vector<R, T>; K] {
        &self.initial
    }

    /// Sets the initial (and current) estimates, projected into the box if one is set; refused if not
    /// finite.
    pub(crate) fn set_initial(&mut self, initial: [Vector<R, T>; K]) -> Result<(), GainError> {
        if !initial.iter().all(all_finite) {
            return Err(GainError::new(
                "initial",
                "expected finite initial estimates",
            ));
        }
        let initial = self.project(initial);
        self.initial = initial;
        self.value = initial;
        Ok(())
    }

    /// Sets the box `[lower, upper]` (entry-wise; infinite faces allowed) and projects the initial and
    /// current estimates into it. Refused if a face is NaN, `lower > upper`, a lower face +∞ or an upper one
    /// −∞ somewhere (no finite estimate would be in the box), or — for a bound
    /// estimate, `non_negative` — if a lower face is negative (a bound of a norm is ≥ 0).
    pub(crate) fn set_projection(
        &mut self,
        lower: [Vector<R, T>; K],
        upper: [Vector<R, T>; K],
        non_negative: bool,
    ) -> Result<(), GainError> {
        for (j, (lo, hi)) in lower.iter().zip(&upper).enumerate() {
            for i in 0..R {
                let refused = |needs: &str| {
                    let (lo, hi) = (lo[i].to_f64(), hi[i].to_f64());
                    let reason =
                        format_args!("{needs}, got [{lo}, {hi}] at estimate {j}, entry {i}");
                    Err(GainError::new("projection", reason))
                };
                #[allow(clippy::eq_op)]
                let nan = lo[i] != lo[i] || hi[i] != hi[i];
                if nan || lo[i] > hi[i] {
                    return refused("the box needs lower <= upper and no nan");
                }
                // A face at +∞ below or −∞ above holds no finite estimate: the clip would put it there.
                let beyond = |x: T, sign: T| !x.is_finite() && x * sign > T::zero();
                if beyond(lo[i], T::one()) || beyond(hi[i], -T::one()) {
                    return refused(
                        "the box needs a finite estimate in it: lower < inf and upper > -inf",
                    );
                }
                if non_negative && lo[i] < T::zero() {
                    return Err(GainError::new(
                        "projection",
                        format_args!(
                            "the bound estimate is non-negative: lower must be >= 0, got {} at entry {i}",
                            lo[i].to_f64()
                        ),
                    ));
                }
            }
        }
        self.projection = Some((lower, upper));
        self.initial = self.project(self.initial);
        self.value = self.project(self.value);
        Ok(())
    }

    /// Estimates clipped into the box (unchanged without one).
    fn project(&self, mut x: [Vector<R, T>; K]) -> [Vector<R, T>; K] {
        if let Some((lower, upper)) = &self.projection {
            for ((xj, lo), hi) in x.iter_mut().zip(lower).zip(upper) {
                *xj = Vector::<R, T>::from_fn(|i, _| clip(xj[i], lo[i], hi[i]));
            }
        }
        x
    }

    /// The Euler step to `next`, projected into the box; a non-finite `next` is refused and leaves the
    /// estimates as they were (the projection must not hide it).
    pub(crate) fn advance(&mut self, next: [Vector<R, T>; K]) -> Result<(), ControlError> {
        if !next.iter().all(all_finite) {
            return Err(ControlError::NonFiniteTorque);
        }
        self.value = self.project(next);
        Ok(())
    }

    /// Back to the initial estimates.
    pub(crate) fn reset(&mut self) {
        self.value = self.initial;
    }

    /// Writes the estimates into `out`, estimate after estimate; returns how many it wrote.
    pub(crate) fn write(&self, out: &mut [T]) -> usize {
        let mut w = 0;
        for x in &self.value {
            for v in x.iter() {
                if w == out.len() {
                    return w;
                }
                out[w] = *v;
                w += 1;
            }
        }
        w
    }
}

/// `x.max(lo).min(hi)` of f64 for any scalar: the box's faces are not NaN (checked when it is set).
fn clip<T: Real>(x: T, lo: T, hi: T) -> T {
    let x = if lo > x { lo } else { x };
    if x > hi {
        hi
    } else {
        x
    }
}
