//! Local refinement of sampled extremes: a check that needs a bound on the minimum of a
//! quantity over a region samples it, then polishes the worst samples with Nelder–Mead
//! steps inside the box, and locates the zero between two samples of opposite sign by
//! bisection. A uniform bound is then a bound on the refined minimum, not on the samples.

/// Nelder–Mead iterations per start.
const ITERATIONS: usize = 400;
/// How many of the worst samples are refined.
pub(super) const STARTS: usize = 6;
/// Bisection steps between two samples of opposite sign.
const BISECTIONS: usize = 80;

/// A point of a box and the value there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Extremum<const N: usize> {
    pub(super) at: [f64; N],
    pub(super) value: f64,
}

/// The closed box `[lo, hi]` a refinement stays in.
#[derive(Clone, Copy, Debug)]
pub(super) struct Bounds<const N: usize> {
    pub(super) lo: [f64; N],
    pub(super) hi: [f64; N],
}

impl<const N: usize> Bounds<N> {
    fn clamp(&self, p: [f64; N]) -> [f64; N] {
        core::array::from_fn(|i| p[i].clamp(self.lo[i], self.hi[i]))
    }

    fn width(&self, i: usize) -> f64 {
        self.hi[i] - self.lo[i]
    }
}

/// NaN ranks below every number, so a minimisation walks into it and the caller sees it.
fn key(value: f64) -> f64 {
    if value.is_nan() {
        f64::NEG_INFINITY
    } else {
        value
    }
}

/// The `k` lowest of `samples` by `f`, lowest first (NaN lowest).
pub(super) fn lowest<const N: usize>(
    samples: impl IntoIterator<Item = [f64; N]>,
    f: impl Fn(&[f64; N]) -> f64,
    k: usize,
) -> Vec<Extremum<N>> {
    let mut all: Vec<Extremum<N>> = samples
        .into_iter()
        .map(|at| Extremum { value: f(&at), at })
        .collect();
    all.sort_by(|a, b| key(a.value).total_cmp(&key(b.value)));
    all.truncate(k);
    all
}

/// The minimum of `f` over `bounds` found from `starts` by Nelder–Mead: no sample of the
/// result is higher than the lowest start.
pub(super) fn minimize<const N: usize>(
    f: impl Fn(&[f64; N]) -> f64,
    starts: &[Extremum<N>],
    bounds: &Bounds<N>,
) -> Option<Extremum<N>> {
    starts
        .iter()
        .map(|start| nelder_mead(&f, start.at, bounds))
        .min_by(|a, b| key(a.value).total_cmp(&key(b.value)))
}

/// One Nelder–Mead descent from `start`, every vertex clamped into `bounds`; the initial
/// simplex spans 5 % of each side.
fn nelder_mead<const N: usize>(
    f: &impl Fn(&[f64; N]) -> f64,
    start: [f64; N],
    bounds: &Bounds<N>,
) -> Extremum<N> {
    let eval = |p: [f64; N]| {
        let at = bounds.clamp(p);
        Extremum { value: f(&at), at }
    };
    let mut simplex: Vec<Extremum<N>> = vec![eval(start)];
    for i in 0..N {
        let mut p = start;
        let step = 0.05 * bounds.width(i);
        p[i] += if p[i] + step <= bounds.hi[i] {
            step
        } else {
            -step
        };
        simplex.push(eval(p));
    }
    for _ in 0..ITERATIONS {
        simplex.sort_by(|a, b| key(a.value).total_cmp(&key(b.value)));
        if !key(simplex[0].value).is_finite() || converged(&simplex, bounds) {
            break;
        }
        let worst = simplex[N];
        let centroid: [f64; N] =
            core::array::from_fn(|i| simplex[..N].iter().map(|v| v.at[i]).sum::<f64>() / N as f64);
        let along =
            |t: f64| core::array::from_fn(|i| centroid[i] + t * (worst.at[i] - centroid[i]));
        let reflected = eval(along(-1.0));
        let replacement = if key(reflected.value) < key(simplex[0].value) {
            let expanded = eval(along(-2.0));
            if key(expanded.value) < key(reflected.value) {
                expanded
            } else {
                reflected
            }
        } else if key(reflected.value) < key(simplex[N - 1].value) {
            reflected
        } else {
            let contracted = eval(along(0.5));
            if key(contracted.value) < key(worst.value) {
                contracted
            } else {
                shrink(&mut simplex, &eval);
                continue;
            }
        };
        simplex[N] = replacement;
    }
    simplex
        .into_iter()
        .min_by(|a, b| key(a.value).total_cmp(&key(b.value)))
        .expect("N + 1 vertices")
}

/// Every vertex halfway towards the best.
fn shrink<const N: usize>(simplex: &mut [Extremum<N>], eval: &impl Fn([f64; N]) -> Extremum<N>) {
    let best = simplex[0].at;
    for vertex in &mut simplex[1..] {
        *vertex = eval(core::array::from_fn(|i| 0.5 * (best[i] + vertex.at[i])));
    }
}

/// The simplex has collapsed to rounding relative to the box.
fn converged<const N: usize>(simplex: &[Extremum<N>], bounds: &Bounds<N>) -> bool {
    (0..N).all(|i| {
        let (lo, hi) = simplex
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                (lo.min(v.at[i]), hi.max(v.at[i]))
            });
        hi - lo <= 1e-13 * bounds.width(i).max(1.0)
    })
}

/// The point between `a` and `b` where `f` changes sign, by bisection on the segment;
/// `f(a)` and `f(b)` must have opposite signs.
pub(super) fn zero_between<const N: usize>(
    f: impl Fn(&[f64; N]) -> f64,
    a: [f64; N],
    b: [f64; N],
) -> Extremum<N> {
    let point = |t: f64| core::array::from_fn(|i| a[i] + t * (b[i] - a[i]));
    let negative_at_a = f(&a) < 0.0;
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..BISECTIONS {
        let mid = 0.5 * (lo + hi);
        let value = f(&point(mid));
        if value == 0.0 || value.is_nan() {
            return Extremum {
                at: point(mid),
                value,
            };
        }
        if (value < 0.0) == negative_at_a {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let at = point(0.5 * (lo + hi));
    Extremum { value: f(&at), at }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    const UNIT: Bounds<3> = Bounds {
        lo: [0.0; 3],
        hi: [1.0; 3],
    };

    #[test]
    fn nelder_mead_finds_an_isolated_zero_of_a_norm() {
        // ‖(x − 0.3, y − 0.7)‖ vanishes on a line through the box, missed by the samples
        let f = |p: &[f64; 3]| (p[0] - 0.3).hypot(p[1] - 0.7);
        let starts = lowest([[0.1, 0.2, 0.5], [0.9, 0.9, 0.1], [0.5, 0.5, 0.5]], f, 2);
        let found = minimize(f, &starts, &UNIT).unwrap();
        assert!(found.value < 1e-9, "{found:?}");
        assert_abs_diff_eq!(found.at[0], 0.3, epsilon = 1e-9);
        assert_abs_diff_eq!(found.at[1], 0.7, epsilon = 1e-9);
    }

    #[test]
    fn nelder_mead_stays_in_the_box() {
        // the unconstrained minimum lies outside: the refined one is on the face x = 1
        let f = |p: &[f64; 3]| (p[0] - 2.0).powi(2) + (p[1] - 0.5).powi(2);
        let starts = lowest([[0.5; 3]], f, 1);
        let found = minimize(f, &starts, &UNIT).unwrap();
        assert_abs_diff_eq!(found.at[0], 1.0, epsilon = 1e-12);
        assert_abs_diff_eq!(found.value, 1.0, epsilon = 1e-9);
    }

    #[test]
    fn a_nan_is_the_lowest_value() {
        let f = |p: &[f64; 1]| if p[0] > 0.8 { f64::NAN } else { 1.0 };
        let starts = lowest([[0.1], [0.9]], f, 2);
        assert!(starts[0].value.is_nan());
    }

    #[test]
    fn bisection_locates_the_sign_change() {
        let f = |p: &[f64; 2]| p[0] + p[1] - 0.75;
        let zero = zero_between(f, [0.0, 0.0], [1.0, 1.0]);
        assert_abs_diff_eq!(zero.at[0], 0.375, epsilon = 1e-12);
        assert_abs_diff_eq!(zero.value, 0.0, epsilon = 1e-12);
    }
}
