//! Knot vector of the cubic B-splines and their cumulative basis functions with exact time derivatives.
//!
//! With n keyframe times tau_1 < ... < tau_n the curve has n + 2 control points and n - 1 polynomial pieces, one per
//! keyframe interval: the interior knots are the keyframe times and three phantom knots on each side repeat the
//! first and last interval. The knots are a smooth function of the keyframe times, so the optimiser can move them.

use crate::math::{c, Real};

pub const DEGREE: usize = 3;

/// Knot vector u_0 .. u_{n+5}, built from n >= 2 strictly increasing keyframe times.
#[derive(Clone, Debug)]
pub struct Knots<T: Real> {
    u: Vec<T>,
}

/// Knot u_m (0-based) of the keyframe times `times`: the times themselves for DEGREE <= m < DEGREE + n, and phantom
/// knots repeating the first and last interval outside.
pub fn knot<T: Real>(times: &[T], m: usize) -> T {
    let n = times.len();
    if m < DEGREE {
        times[0] - (times[1] - times[0]) * c((DEGREE - m) as f64)
    } else if m < DEGREE + n {
        times[m - DEGREE]
    } else {
        times[n - 1] + (times[n - 1] - times[n - 2]) * c((m + 1 - DEGREE - n) as f64)
    }
}

/// Cumulative basis functions beta_i(t) = sum_{l >= i} B_l(t) and their first two time derivatives at one instant,
/// for the three control increments i = span-2, span-1, span that vary there (earlier ones are 1, later ones 0).
#[derive(Clone, Copy, Debug)]
pub struct CumulativeBasis<T: Real> {
    pub span: usize,
    pub beta: [T; 3],
    pub d_beta: [T; 3],
    pub dd_beta: [T; 3],
}

impl<T: Real> Knots<T> {
    /// Knots for the given keyframe times; the caller guarantees at least two, strictly increasing.
    pub fn from_times(times: &[T]) -> Self {
        assert!(times.len() >= 2, "a curve needs at least two keyframes");
        Self { u: (0..times.len() + 2 * DEGREE).map(|m| knot(times, m)).collect() }
    }

    /// Knots given directly (e.g. the window of one span); at least 2 * DEGREE + 2, strictly increasing.
    pub fn from_knots(u: Vec<T>) -> Self {
        assert!(u.len() >= 2 * DEGREE + 2, "a cubic B-spline needs at least 8 knots");
        Self { u }
    }

    /// Number of control points of a curve on these knots.
    pub fn control_count(&self) -> usize {
        self.u.len() - DEGREE - 1
    }

    /// First and last time of the curve's domain.
    pub fn domain(&self) -> (T, T) {
        (self.u[DEGREE], self.u[self.control_count()])
    }

    /// Knot span j with u_j <= t < u_{j+1}, clamped to the curve's pieces.
    pub fn span(&self, t: T) -> usize {
        let last = self.control_count() - 1;
        // Binary search over the spans DEGREE..=last.
        let (mut lo, mut hi) = (DEGREE, last);
        while lo < hi {
            let mid = (lo + hi).div_ceil(2);
            if self.u[mid] <= t {
                lo = mid;
            } else {
                hi = mid - 1;
            }
        }
        lo
    }

    /// Cubic B-spline basis functions B_{j-3..=j}(t) of span j and their first and second derivatives, by the
    /// Cox-de Boor recurrence and the derivative formula B'_{i,p} = p (B_{i,p-1}/(u_{i+p}-u_i) -
    /// B_{i+1,p-1}/(u_{i+p+1}-u_{i+1})).
    pub fn basis(&self, t: T) -> (usize, [[T; 4]; 3]) {
        let j = self.span(t);
        let u = &self.u;
        // n[d][r] = B_{j-d+r, d}(t) for d = 0..=3, r = 0..=d (zero-padded).
        let mut n = [[T::zero(); 4]; 4];
        n[0][0] = T::one();
        for d in 1..=DEGREE {
            for r in 0..=d {
                let i = j + r - d;
                let left = if r >= 1 { n[d - 1][r - 1] * (t - u[i]) / (u[i + d] - u[i]) } else { T::zero() };
                let right =
                    if r < d { n[d - 1][r] * (u[i + d + 1] - t) / (u[i + d + 1] - u[i + 1]) } else { T::zero() };
                n[d][r] = left + right;
            }
        }
        // Derivative of B_{i,d} from the degree d-1 values `lower` (lower[r] = B_{j-d+1+r, d-1}).
        let derive = |d: usize, lower: &[T; 4]| -> [T; 4] {
            let mut out = [T::zero(); 4];
            for r in 0..=d {
                let i = j + r - d;
                let a = if r >= 1 { lower[r - 1] / (u[i + d] - u[i]) } else { T::zero() };
                let b = if r < d { lower[r] / (u[i + d + 1] - u[i + 1]) } else { T::zero() };
                out[r] = (a - b) * c(d as f64);
            }
            out
        };
        let d1_deg2 = derive(2, &n[1]);
        let d1 = derive(3, &n[2]);
        let d2 = derive(3, &d1_deg2);
        (j, [n[3], d1, d2])
    }

    /// The cumulative basis at time t.
    pub fn cumulative(&self, t: T) -> CumulativeBasis<T> {
        let (span, [b, db, ddb]) = self.basis(t);
        // beta for increments span-2, span-1, span: suffix sums of B_{span-2..=span}.
        let suffix = |x: [T; 4]| [x[1] + x[2] + x[3], x[2] + x[3], x[3]];
        CumulativeBasis { span, beta: suffix(b), d_beta: suffix(db), dd_beta: suffix(ddb) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn knots() -> Knots<f64> {
        Knots::from_times(&[0.0, 0.3, 0.45, 1.1, 2.04])
    }

    #[test]
    fn basis_is_a_partition_of_unity_with_zero_derivative_sums() {
        let k = knots();
        for i in 0..=100 {
            let t = 2.04 * i as f64 / 100.0;
            let (_, [b, db, ddb]) = k.basis(t);
            assert!((b.iter().sum::<f64>() - 1.0).abs() < 1e-14);
            assert!(db.iter().sum::<f64>().abs() < 1e-10);
            assert!(ddb.iter().sum::<f64>().abs() < 1e-8);
            assert!(b.iter().all(|&x| x >= -1e-15));
        }
    }

    #[test]
    fn derivatives_match_central_differences() {
        let k = knots();
        let h = 1e-6;
        for &t in &[0.1, 0.31, 0.7, 1.5, 2.0] {
            let (s, [_, db, ddb]) = k.basis(t);
            let (s1, [bp, dbp, _]) = k.basis(t + h);
            let (s2, [bm, dbm, _]) = k.basis(t - h);
            assert_eq!((s, s), (s1, s2), "stay inside one span");
            for r in 0..4 {
                assert!((db[r] - (bp[r] - bm[r]) / (2.0 * h)).abs() < 1e-7);
                assert!((ddb[r] - (dbp[r] - dbm[r]) / (2.0 * h)).abs() < 1e-5);
            }
        }
    }

    #[test]
    fn spans_follow_the_keyframe_intervals() {
        let k = knots();
        assert_eq!(k.control_count(), 7);
        assert_eq!(k.domain(), (0.0, 2.04));
        assert_eq!(k.span(0.0), 3);
        assert_eq!(k.span(0.31), 4);
        assert_eq!(k.span(2.04), 6, "the end belongs to the last piece");
    }
}
