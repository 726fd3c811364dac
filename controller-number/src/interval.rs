//! Intervals with outward rounding: [`Interval`] encloses an expression's value over a
//! box, from one evaluation over intervals instead of one at each point.
//!
//! # Meaning
//!
//! `[lo, hi]` with a flag: at every point of the box where the expression is defined,
//! its exact (real) value lies in `[lo, hi]`; [`Interval::is_continuous`] claims moreover
//! that the expression is defined and continuous at every point of the box. An
//! operation that meets a point outside its domain (ln of 0, a pole of tan, a divisor
//! holding 0, a switch of `select`) clears the flag, and so does an operand without it:
//! callers read a non-continuous enclosure as "not proved". Bounds may be infinite; the
//! points of a box are the reals in it. An operation defined nowhere on the box (ln of
//! `[−2, −1]`) returns [`Interval::ENTIRE`].
//!
//! # Rounding
//!
//! `+`, `−`, `×`, `÷` and sqrt are correctly rounded (error ≤ ½ ulp): each bound is
//! stepped one double outward (exact cases, a zero operand, are not). The elementary
//! functions come from the platform's libm (glibc with `std`, the `libm` crate's musl
//! port without), which is not correctly rounded and publishes no guaranteed bound.
//! This module assumes one per function and steps each computed bound outward by twice
//! it in ulps (a step is half an ulp just below a power of two):
//!
//! - 2 ulps (4 steps): sin, cos, tan, asin, acos, atan, exp, ln, log2, cbrt, pow
//!   (measured ≤ 0.85 ulp against mpmath over 20 000 points each, glibc 2.36 and
//!   libm 0.2.16);
//! - 4 ulps (8 steps): sinh, cosh, tanh, asinh, acosh, atanh, log10, atan2 (measured
//!   ≤ 1.92 ulp, tanh the worst);
//! - 4½ ulps (10 steps): cot, sec, csc as `1/tan`, `1/cos`, `1/sin`: a 2-ulp error of
//!   the denominator (relative 2⁻⁵¹) is below 4 ulps of the reciprocal, and the
//!   division adds ½.
//!
//! asinh, acosh and atanh are always musl's: std's are formulas of other functions that
//! lose accuracy (measured: acosh near 1 by ~10⁴ ulps, atanh near ±1 by ~10² ulps;
//! asinh overflows above 10³⁰⁸), so an `f64` evaluation with std may fall outside their
//! enclosures by that much. Bounds are then clamped to the function's range (sin in
//! `[−1, 1]`, exp ≥ 0, atan in `±π/2` rounded outward, …).
//!
//! The trigonometric functions locate their critical points (extrema, poles) in
//! quarter turns, `x / (π/2)` in `f64`, up to `|x| ≤ 65536`: rounding is monotone and
//! `FRAC_PI_2` is within 2⁻⁵⁴·⁵ of π/2 (relative), under half an ulp of the quotient,
//! so the quotient never puts a multiple of π/2 on the wrong side of a bound; a margin
//! of 10⁻⁹ quarter turns is added all the same. Past 65536 sin and cos give `[−1, 1]`
//! and tan, cot, sec, csc [`Interval::ENTIRE`].

use core::f64::consts::FRAC_PI_2;
use core::fmt;
use core::ops::{Add, Div, Mul, Neg, Sub};

use crate::{Number, Readable};

/// An enclosure `[lo, hi]` of a value over a box, with whether it is continuous there
/// (see the module documentation). The bounds are behind [`lo`](Interval::lo) and
/// [`hi`](Interval::hi) so that an interval is always ordered and free of NaN.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interval {
    lo: f64,
    hi: f64,
    continuous: bool,
}

/// Outward steps for the functions within 2 ulps (module documentation).
const STEPS_2ULP: u32 = 4;
/// Outward steps for the functions within 4 ulps.
const STEPS_4ULP: u32 = 8;
/// Outward steps for cot, sec and csc, within 4½ ulps.
const STEPS_RECIPROCAL: u32 = 10;

/// π/2 rounded up (the double `FRAC_PI_2` lies below it).
const FRAC_PI_2_UP: f64 = 1.570_796_326_794_896_8;
/// π rounded up.
const PI_UP: f64 = 3.141_592_653_589_793_6;

/// Above this magnitude the trigonometric functions give up locating critical points
/// (module documentation).
const REDUCTION_LIMIT: f64 = 65536.0;
/// Quarter turns by which a critical point or pole outside a box still counts as in it,
/// against an error in the reduction: an extremum counted this way widens the enclosure
/// by at most `1 − cos(10⁻⁹·π/2) ≈ 10⁻¹⁸`, below an ulp of 1.
const MARGIN: f64 = 1e-9;

impl Interval {
    /// `[−∞, ∞]`, not continuous: the enclosure that claims nothing, returned where an
    /// operation cannot bound its result. (The box of all reals as an input is
    /// `Interval::new(f64::NEG_INFINITY, f64::INFINITY)`, which is continuous.)
    pub const ENTIRE: Interval = Interval {
        lo: f64::NEG_INFINITY,
        hi: f64::INFINITY,
        continuous: false,
    };

    /// The box `[lo, hi]`, continuous. A NaN bound gives [`Interval::ENTIRE`] (it bounds
    /// nothing).
    ///
    /// # Panics
    ///
    /// If `lo > hi`.
    pub fn new(lo: f64, hi: f64) -> Interval {
        assert!(
            lo.is_nan() || hi.is_nan() || lo <= hi,
            "interval bounds out of order: [{lo}, {hi}]"
        );
        Interval::with(lo, hi, true)
    }

    /// The point `[x, x]` (exact), continuous; NaN gives [`Interval::ENTIRE`].
    pub fn point(x: f64) -> Interval {
        Interval::with(x, x, true)
    }

    /// An enclosure computed by this module: NaN bounds (an undefined operation, such as
    /// ∞ − ∞ of infinite ends) make it [`Interval::ENTIRE`].
    fn with(lo: f64, hi: f64, continuous: bool) -> Interval {
        if lo.is_nan() || hi.is_nan() {
            return Interval::ENTIRE;
        }
        debug_assert!(lo <= hi, "interval bounds out of order: [{lo}, {hi}]");
        Interval { lo, hi, continuous }
    }

    /// The lower bound (may be −∞).
    pub fn lo(self) -> f64 {
        self.lo
    }

    /// The upper bound (may be +∞).
    pub fn hi(self) -> f64 {
        self.hi
    }

    /// Whether the expression is defined and continuous on the whole box.
    pub fn is_continuous(self) -> bool {
        self.continuous
    }

    /// Whether `x` lies in `[lo, hi]` (never for NaN).
    pub fn contains(self, x: f64) -> bool {
        self.lo <= x && x <= self.hi
    }

    /// The smallest interval holding both, continuous only if both are.
    pub fn hull(a: Interval, b: Interval) -> Interval {
        Interval::with(a.lo.min(b.lo), a.hi.max(b.hi), a.continuous && b.continuous)
    }

    /// `hi − lo` rounded up (an upper bound of the width; ∞ for an unbounded interval).
    pub fn width(self) -> f64 {
        sub_up(self.hi, self.lo)
    }

    /// A finite point of the interval: the midpoint for finite bounds, 0 for
    /// `[−∞, ∞]`, ∓`f64::MAX` for a half-infinite one.
    pub fn midpoint(self) -> f64 {
        match (self.lo.is_infinite(), self.hi.is_infinite()) {
            (true, true) => 0.0,
            (true, false) => self.hi.min(-f64::MAX),
            (false, true) => self.lo.max(f64::MAX),
            // halves first: no overflow; halving a subnormal rounds, hence the clamp
            (false, false) => (0.5 * self.lo + 0.5 * self.hi).clamp(self.lo, self.hi),
        }
    }

    /// The two halves at [`midpoint`](Interval::midpoint), each as continuous as `self`.
    pub fn bisect(self) -> (Interval, Interval) {
        let middle = self.midpoint();
        (
            Interval::with(self.lo, middle, self.continuous),
            Interval::with(middle, self.hi, self.continuous),
        )
    }

    /// Whether `[lo, hi]` lies within `other`'s bounds.
    pub fn is_subset_of(&self, other: &Interval) -> bool {
        other.lo <= self.lo && self.hi <= other.hi
    }

    /// Whether 0 is outside the interval (`lo > 0` or `hi < 0`).
    pub fn excludes_zero(self) -> bool {
        self.is_positive() || self.is_negative()
    }

    /// Whether every value is `> 0`.
    pub fn is_positive(self) -> bool {
        self.lo > 0.0
    }

    /// Whether every value is `< 0`.
    pub fn is_negative(self) -> bool {
        self.hi < 0.0
    }

    /// Whether `0` lies in the interval (either sign of zero).
    fn holds_zero(self) -> bool {
        !self.excludes_zero()
    }

    /// The same bounds, continuous only if `self` and `continuous` are.
    fn and_continuous(self, continuous: bool) -> Interval {
        Interval::with(self.lo, self.hi, self.continuous && continuous)
    }

    /// `|x|` (exact).
    fn magnitude(self) -> Interval {
        if self.lo >= 0.0 {
            self
        } else if self.hi <= 0.0 {
            -self
        } else {
            Interval::with(0.0, (-self.lo).max(self.hi), self.continuous)
        }
    }

    /// `1/x` where `x` is not known to exclude zero: the reals of `x` other than 0 give a
    /// half-line when 0 is an end of `x`, else anything (not continuous either way).
    fn reciprocal_near_zero(self) -> Interval {
        if self.lo == 0.0 && self.hi > 0.0 {
            Interval::with(next_down(1.0 / self.hi), f64::INFINITY, false)
        } else if self.hi == 0.0 && self.lo < 0.0 {
            Interval::with(f64::NEG_INFINITY, next_up(1.0 / self.lo), false)
        } else {
            Interval::ENTIRE
        }
    }
}

impl fmt::Display for Interval {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "[{}, {}]", Readable(self.lo), Readable(self.hi))
    }
}

/// The next double above `x` (`f64::next_up`, stable only after this crate's MSRV).
fn next_up(x: f64) -> f64 {
    if x.is_nan() || x == f64::INFINITY {
        x
    } else if x == 0.0 {
        f64::from_bits(1)
    } else if x > 0.0 {
        f64::from_bits(x.to_bits() + 1)
    } else {
        f64::from_bits(x.to_bits() - 1)
    }
}

/// The next double below `x`.
fn next_down(x: f64) -> f64 {
    -next_up(-x)
}

/// `x` stepped `steps` doubles up.
fn up(x: f64, steps: u32) -> f64 {
    (0..steps).fold(x, |x, _| next_up(x))
}

/// `x` stepped `steps` doubles down.
fn down(x: f64, steps: u32) -> f64 {
    (0..steps).fold(x, |x, _| next_down(x))
}

/// A lower bound of `a + b`: a zero operand makes the sum exact.
fn add_down(a: f64, b: f64) -> f64 {
    if a == 0.0 {
        b
    } else if b == 0.0 {
        a
    } else {
        next_down(a + b)
    }
}

/// An upper bound of `a + b`.
fn add_up(a: f64, b: f64) -> f64 {
    -add_down(-a, -b)
}

/// An upper bound of `a − b`.
fn sub_up(a: f64, b: f64) -> f64 {
    add_up(a, -b)
}

/// Bounds of the product of two bounds: exactly 0 when a factor is 0, also against an
/// infinite one (the bound `0 × ∞` of interval multiplication stands for `0 × x`, x
/// finite); else the rounded product stepped once each way.
fn product(a: f64, b: f64) -> (f64, f64) {
    if a == 0.0 || b == 0.0 {
        return (0.0, 0.0);
    }
    let p = a * b;
    (next_down(p), next_up(p))
}

/// Bounds of the quotient of two bounds, the divisor nonzero: exact for a zero or
/// infinite operand (`0/b`, `a/∞`, `∞/b`; an underflow to 0 is not); `∞/∞` stands for
/// any quotient of its sign.
fn quotient(a: f64, b: f64) -> (f64, f64) {
    if a.is_infinite() && b.is_infinite() {
        return if (a > 0.0) == (b > 0.0) {
            (0.0, f64::INFINITY)
        } else {
            (f64::NEG_INFINITY, 0.0)
        };
    }
    let q = a / b;
    if a == 0.0 || a.is_infinite() || b.is_infinite() {
        (q, q)
    } else {
        (next_down(q), next_up(q))
    }
}

/// The hull of bound pairs.
fn hull_of(bounds: [(f64, f64); 4], continuous: bool) -> Interval {
    let lo = bounds.iter().fold(f64::INFINITY, |m, b| m.min(b.0));
    let hi = bounds.iter().fold(f64::NEG_INFINITY, |m, b| m.max(b.1));
    Interval::with(lo, hi, continuous)
}

impl Neg for Interval {
    type Output = Interval;

    fn neg(self) -> Interval {
        Interval::with(-self.hi, -self.lo, self.continuous)
    }
}

impl Add for Interval {
    type Output = Interval;

    fn add(self, other: Interval) -> Interval {
        Interval::with(
            add_down(self.lo, other.lo),
            add_up(self.hi, other.hi),
            self.continuous && other.continuous,
        )
    }
}

impl Sub for Interval {
    type Output = Interval;

    fn sub(self, other: Interval) -> Interval {
        self + -other
    }
}

impl Mul for Interval {
    type Output = Interval;

    fn mul(self, other: Interval) -> Interval {
        let (a, b) = (self, other);
        hull_of(
            [
                product(a.lo, b.lo),
                product(a.lo, b.hi),
                product(a.hi, b.lo),
                product(a.hi, b.hi),
            ],
            a.continuous && b.continuous,
        )
    }
}

impl Div for Interval {
    type Output = Interval;

    /// A divisor excluding zero: the hull of the corner quotients. Else the reals of the
    /// divisor other than 0 (a half-line of quotients when 0 is an end of the divisor,
    /// everything when it is inside; `0/b` stays 0), not continuous.
    fn div(self, other: Interval) -> Interval {
        let (a, b) = (self, other);
        if !b.excludes_zero() {
            return (a * b.reciprocal_near_zero()).and_continuous(false);
        }
        hull_of(
            [
                quotient(a.lo, b.lo),
                quotient(a.lo, b.hi),
                quotient(a.hi, b.lo),
                quotient(a.hi, b.hi),
            ],
            a.continuous && b.continuous,
        )
    }
}

/// The reals between `lo` and `hi`, the finite ends excluded when `open`.
struct Domain {
    lo: f64,
    hi: f64,
    open: bool,
}

/// All reals.
const REALS: Domain = Domain::new(f64::NEG_INFINITY, f64::INFINITY, true);
/// `(0, ∞)`: the logarithms'.
const POSITIVE: Domain = Domain::new(0.0, f64::INFINITY, true);
/// `[0, ∞)`: sqrt's.
const NONNEGATIVE: Domain = Domain::new(0.0, f64::INFINITY, false);
/// `[−1, 1]`: asin's and acos'.
const UNIT: Domain = Domain::new(-1.0, 1.0, false);
/// `(−1, 1)`: atanh's.
const OPEN_UNIT: Domain = Domain::new(-1.0, 1.0, true);
/// `[1, ∞)`: acosh's.
const FROM_ONE: Domain = Domain::new(1.0, f64::INFINITY, false);

impl Domain {
    const fn new(lo: f64, hi: f64, open: bool) -> Domain {
        Domain { lo, hi, open }
    }

    /// Whether a bound of a box is in the domain; an infinite one is at an infinite end
    /// of the domain (it is no point of the box).
    fn holds(&self, v: f64) -> bool {
        if v.is_infinite() {
            v == self.lo || v == self.hi
        } else if self.open {
            self.lo < v && v < self.hi
        } else {
            self.lo <= v && v <= self.hi
        }
    }

    /// `x` cut to the domain, continuous only if `x` lies in it; `None` if the two share
    /// no point.
    fn restrict(&self, x: Interval) -> Option<Interval> {
        let meets = if self.open {
            x.lo < self.hi && x.hi > self.lo
        } else {
            x.lo <= self.hi && x.hi >= self.lo
        };
        meets.then(|| {
            Interval::with(
                x.lo.max(self.lo),
                x.hi.min(self.hi),
                x.continuous && self.holds(x.lo) && self.holds(x.hi),
            )
        })
    }
}

/// A function monotone on its domain, evaluated within `steps / 2` ulps, with values in
/// `range` (its ends rounded outward).
struct Monotone {
    f: fn(f64) -> f64,
    steps: u32,
    domain: Domain,
    range: (f64, f64),
    decreasing: bool,
}

/// No bound on a function's values.
const ANY: (f64, f64) = (f64::NEG_INFINITY, f64::INFINITY);
/// atan's and asin's values, `[−π/2, π/2]` rounded outward.
const HALF_TURN: (f64, f64) = (-FRAC_PI_2_UP, FRAC_PI_2_UP);

const EXP: Monotone = Monotone::up(Number::exp, STEPS_2ULP, REALS, (0.0, f64::INFINITY));
const LN: Monotone = Monotone::up(Number::ln, STEPS_2ULP, POSITIVE, ANY);
const LOG2: Monotone = Monotone::up(Number::log2, STEPS_2ULP, POSITIVE, ANY);
const LOG10: Monotone = Monotone::up(Number::log10, STEPS_4ULP, POSITIVE, ANY);
/// Correctly rounded (IEEE 754, also musl's): one step.
const SQRT: Monotone = Monotone::up(Number::sqrt, 1, NONNEGATIVE, (0.0, f64::INFINITY));
const CBRT: Monotone = Monotone::up(Number::cbrt, STEPS_2ULP, REALS, ANY);
const SINH: Monotone = Monotone::up(Number::sinh, STEPS_4ULP, REALS, ANY);
const TANH: Monotone = Monotone::up(Number::tanh, STEPS_4ULP, REALS, (-1.0, 1.0));
const ASINH: Monotone = Monotone::up(libm::asinh, STEPS_4ULP, REALS, ANY);
const ACOSH: Monotone = Monotone::up(libm::acosh, STEPS_4ULP, FROM_ONE, (0.0, f64::INFINITY));
const ATANH: Monotone = Monotone::up(libm::atanh, STEPS_4ULP, OPEN_UNIT, ANY);
const ASIN: Monotone = Monotone::up(Number::asin, STEPS_2ULP, UNIT, HALF_TURN);
const ATAN: Monotone = Monotone::up(Number::atan, STEPS_2ULP, REALS, HALF_TURN);
const ACOS: Monotone = Monotone {
    decreasing: true,
    ..Monotone::up(Number::acos, STEPS_2ULP, UNIT, (0.0, PI_UP))
};
/// tan between two poles.
const TAN: Monotone = Monotone::up(Number::tan, STEPS_2ULP, REALS, ANY);
/// cot between two poles.
const COT: Monotone = Monotone {
    decreasing: true,
    ..Monotone::up(Number::cot, STEPS_RECIPROCAL, REALS, ANY)
};

impl Monotone {
    /// An increasing function.
    const fn up(f: fn(f64) -> f64, steps: u32, domain: Domain, range: (f64, f64)) -> Monotone {
        Monotone {
            f,
            steps,
            domain,
            range,
            decreasing: false,
        }
    }

    /// The image of `x` cut to the domain, its bounds stepped outward and clamped to the
    /// range; [`Interval::ENTIRE`] where `x` misses the domain.
    fn over(&self, x: Interval) -> Interval {
        let Some(x) = self.domain.restrict(x) else {
            return Interval::ENTIRE;
        };
        let (a, b) = ((self.f)(x.lo), (self.f)(x.hi));
        let (a, b) = if self.decreasing { (b, a) } else { (a, b) };
        Interval::with(
            down(a, self.steps).max(self.range.0),
            up(b, self.steps).min(self.range.1),
            x.continuous,
        )
    }
}

/// The box in quarter turns, `x / (π/2)`, widened by [`MARGIN`]; `None` past
/// [`REDUCTION_LIMIT`] (an infinite bound included).
fn quarter_turns(x: Interval) -> Option<(f64, f64)> {
    (-REDUCTION_LIMIT <= x.lo && x.hi <= REDUCTION_LIMIT)
        .then(|| (x.lo / FRAC_PI_2 - MARGIN, x.hi / FRAC_PI_2 + MARGIN))
}

/// Whether `[q.0, q.1]` holds an integer `≡ residue (mod modulus)`.
fn holds_multiple(q: (f64, f64), residue: f64, modulus: f64) -> bool {
    residue + modulus * libm::ceil((q.0 - residue) / modulus) <= q.1
}

/// sin or cos (`f`) over `x`: maxima at quarter turns `≡ top (mod 4)`, minima at
/// `top + 2`, else the ends' values.
fn wave(x: Interval, f: fn(f64) -> f64, top: f64) -> Interval {
    let Some(q) = quarter_turns(x) else {
        return Interval::with(-1.0, 1.0, x.continuous);
    };
    let (a, b) = (f(x.lo), f(x.hi));
    let hi = if holds_multiple(q, top, 4.0) {
        1.0
    } else {
        up(a.max(b), STEPS_2ULP).min(1.0)
    };
    let lo = if holds_multiple(q, top + 2.0, 4.0) {
        -1.0
    } else {
        down(a.min(b), STEPS_2ULP).max(-1.0)
    };
    Interval::with(lo, hi, x.continuous)
}

/// tan or cot over `x`: poles at quarter turns `≡ pole (mod 2)`, between two of them
/// `piece`.
fn branch(x: Interval, piece: &Monotone, pole: f64) -> Interval {
    match quarter_turns(x) {
        Some(q) if !holds_multiple(q, pole, 2.0) => piece.over(x),
        _ => Interval::ENTIRE,
    }
}

/// sec or csc (`f`) over `x`: poles at quarter turns `≡ pole (mod 2)`; between two of
/// them one sign, with the extremum 1 at `one (mod 4)`, or −1 at `one + 2`.
fn reciprocal_wave(x: Interval, f: fn(f64) -> f64, pole: f64, one: f64) -> Interval {
    let q = match quarter_turns(x) {
        Some(q) if !holds_multiple(q, pole, 2.0) => q,
        _ => return Interval::ENTIRE,
    };
    let (a, b) = (f(x.lo), f(x.hi));
    let (lo, hi) = (
        down(a.min(b), STEPS_RECIPROCAL),
        up(a.max(b), STEPS_RECIPROCAL),
    );
    let (lo, hi) = if a > 0.0 {
        let lo = if holds_multiple(q, one, 4.0) {
            1.0
        } else {
            lo.max(1.0)
        };
        (lo, hi)
    } else {
        let hi = if holds_multiple(q, one + 2.0, 4.0) {
            -1.0
        } else {
            hi.min(-1.0)
        };
        (lo, hi)
    };
    Interval::with(lo, hi, x.continuous)
}

/// `xⁿ` for `n ≥ 0`, by parity from enclosures of `|x|ⁿ`.
fn natural_power(x: Interval, n: u32) -> Interval {
    if n % 2 == 0 {
        return squaring(x.magnitude(), n);
    }
    // odd: increasing, each end the power of its magnitude, the sign put back
    let end = |v: f64, upper: bool| {
        let p = squaring(Interval::point(v).magnitude(), n);
        match (v < 0.0, upper) {
            (false, false) => p.lo,
            (false, true) => p.hi,
            (true, false) => -p.hi,
            (true, true) => -p.lo,
        }
    };
    Interval::with(end(x.lo, false), end(x.hi, true), x.continuous)
}

/// `xⁿ` for `x ≥ 0` by repeated squaring in interval arithmetic, which encloses each
/// product's rounding (the width grows by about `n` steps, as the `f64` `powi` by
/// squaring may err by about `n/2` ulps). `x⁰ = 1`.
fn squaring(x: Interval, mut n: u32) -> Interval {
    let (mut base, mut power) = (x, None);
    while n > 0 {
        if n & 1 == 1 {
            power = Some(power.map_or(base, |p: Interval| p * base));
        }
        n >>= 1;
        if n > 0 {
            base = base * base;
        }
    }
    let power = power.unwrap_or(Interval::with(1.0, 1.0, x.continuous));
    // a product of bounds ≥ 0 that underflows was stepped below 0
    Interval::with(power.lo.max(0.0), power.hi, power.continuous)
}

/// `b` as an `i32` if it is one integer.
fn as_i32(b: Interval) -> Option<i32> {
    let n = b.lo;
    let integer = b.lo == b.hi && libm::trunc(n) == n;
    (integer && f64::from(i32::MIN) <= n && n <= f64::from(i32::MAX)).then_some(n as i32)
}

/// `aᵇ` for `a ≥ 0`: monotone in each argument (in `a` as the sign of `b`, in `b` as
/// `a` against 1), so its extremes are at corners; `pow(+0, b)` gives the limits (0, 1
/// or ∞). Bounds stepped outward, the lower one clamped to 0.
fn corner_power(a: Interval, b: Interval, continuous: bool) -> Interval {
    let corner = |x: f64, y: f64| {
        let p = Number::powf(x, y);
        (down(p, STEPS_2ULP).max(0.0), up(p, STEPS_2ULP))
    };
    hull_of(
        [
            corner(a.lo, b.lo),
            corner(a.lo, b.hi),
            corner(a.hi, b.lo),
            corner(a.hi, b.hi),
        ],
        continuous,
    )
}

impl Number for Interval {
    /// The point `[value, value]`: a double is exact.
    fn constant(value: f64) -> Interval {
        Interval::point(value)
    }

    /// By parity: an even power of an interval holding 0 starts at 0, an odd one is
    /// increasing. A negative power is a power of the reciprocal, as the `f64` `powi`
    /// computes it (so that this value too, off by up to about `|n|` ulps, is enclosed),
    /// each side of 0 on its own (the division's rule: not continuous).
    fn powi(self, n: i32) -> Interval {
        if n >= 0 {
            natural_power(self, n.unsigned_abs())
        } else if self.lo < 0.0 && self.hi > 0.0 {
            let below = Interval::with(self.lo, 0.0, false);
            let above = Interval::with(0.0, self.hi, false);
            Interval::hull(below.powi(n), above.powi(n))
        } else {
            natural_power(Interval::point(1.0) / self, n.unsigned_abs())
        }
    }

    /// One integer exponent is [`powi`](Number::powi) (defined for negative bases too).
    /// Else a base `> 0` gives the corners' hull; a base reaching 0 or below is not
    /// continuous, and encloses where the power is defined: the part `≥ 0` of the base,
    /// and below 0 (integer exponents only) `±|a|ᵇ`.
    fn powf(self, exponent: Interval) -> Interval {
        let (a, b) = (self, exponent);
        if let Some(n) = as_i32(b) {
            return a.powi(n).and_continuous(b.continuous);
        }
        if a.lo > 0.0 {
            return corner_power(a, b, a.continuous && b.continuous);
        }
        let holds_integer = libm::floor(b.hi) >= b.lo;
        if a.lo < 0.0 && holds_integer {
            let magnitude = Interval::with(0.0, (-a.lo).max(a.hi), false);
            let p = corner_power(magnitude, b, false);
            Interval::with(-p.hi, p.hi, false)
        } else if a.hi >= 0.0 {
            corner_power(Interval::with(0.0, a.hi, false), b, false)
        } else {
            Interval::ENTIRE
        }
    }

    /// `[−π, π]` rounded outward, not continuous, when the box meets the branch cut
    /// `x < 0 = y` (touching counts: the sign of a zero `y` picks ±π) or the origin.
    /// Elsewhere the box is convex and sees the origin under less than π, so the angle's
    /// extremes are at corners.
    fn atan2(self, x: Interval) -> Interval {
        let y = self;
        if y.holds_zero() && x.lo <= 0.0 {
            return Interval::with(-PI_UP, PI_UP, false);
        }
        let corner = |y: f64, x: f64| {
            let angle = Number::atan2(y, x);
            (
                down(angle, STEPS_4ULP).max(-PI_UP),
                up(angle, STEPS_4ULP).min(PI_UP),
            )
        };
        hull_of(
            [
                corner(y.lo, x.lo),
                corner(y.lo, x.hi),
                corner(y.hi, x.lo),
                corner(y.hi, x.hi),
            ],
            y.continuous && x.continuous,
        )
    }

    /// `then` where `a < b` on the whole box, `otherwise` where `a ≥ b` on it; else
    /// either, not continuous (the switch may jump).
    fn select(a: Interval, b: Interval, then: Interval, otherwise: Interval) -> Interval {
        let decided = a.continuous && b.continuous;
        if a.hi < b.lo {
            then.and_continuous(decided)
        } else if a.lo >= b.hi {
            otherwise.and_continuous(decided)
        } else {
            Interval::hull(then, otherwise).and_continuous(false)
        }
    }

    fn sin(self) -> Interval {
        wave(self, Number::sin, 1.0)
    }

    fn cos(self) -> Interval {
        wave(self, Number::cos, 0.0)
    }

    fn tan(self) -> Interval {
        branch(self, &TAN, 1.0)
    }

    fn cot(self) -> Interval {
        branch(self, &COT, 0.0)
    }

    fn sec(self) -> Interval {
        reciprocal_wave(self, Number::sec, 1.0, 0.0)
    }

    fn csc(self) -> Interval {
        reciprocal_wave(self, Number::csc, 0.0, 1.0)
    }

    fn asin(self) -> Interval {
        ASIN.over(self)
    }

    fn acos(self) -> Interval {
        ACOS.over(self)
    }

    fn atan(self) -> Interval {
        ATAN.over(self)
    }

    fn sinh(self) -> Interval {
        SINH.over(self)
    }

    /// Even, its minimum 1 at 0.
    fn cosh(self) -> Interval {
        let (a, b) = (Number::cosh(self.lo), Number::cosh(self.hi));
        let lo = if self.holds_zero() {
            1.0
        } else {
            down(a.min(b), STEPS_4ULP).max(1.0)
        };
        Interval::with(lo, up(a.max(b), STEPS_4ULP), self.continuous)
    }

    fn tanh(self) -> Interval {
        TANH.over(self)
    }

    fn asinh(self) -> Interval {
        ASINH.over(self)
    }

    fn acosh(self) -> Interval {
        ACOSH.over(self)
    }

    fn atanh(self) -> Interval {
        ATANH.over(self)
    }

    fn exp(self) -> Interval {
        EXP.over(self)
    }

    fn ln(self) -> Interval {
        LN.over(self)
    }

    fn log2(self) -> Interval {
        LOG2.over(self)
    }

    fn log10(self) -> Interval {
        LOG10.over(self)
    }

    fn sqrt(self) -> Interval {
        SQRT.over(self)
    }

    fn cbrt(self) -> Interval {
        CBRT.over(self)
    }

    fn abs(self) -> Interval {
        self.magnitude()
    }

    /// ±1 off zero; an interval holding 0 (either sign of zero) gives `[−1, 1]`, not
    /// continuous.
    fn signum(self) -> Interval {
        if self.is_positive() {
            Interval::with(1.0, 1.0, self.continuous)
        } else if self.is_negative() {
            Interval::with(-1.0, -1.0, self.continuous)
        } else {
            Interval::with(-1.0, 1.0, false)
        }
    }
}

#[cfg(test)]
mod tests {
    // the tests run with std, also when the crate is built without it
    extern crate std;

    use super::*;
    use approx::assert_relative_eq;
    use core::f64::consts::{E, LN_2, PI};

    const INF: f64 = f64::INFINITY;

    fn iv(lo: f64, hi: f64) -> Interval {
        Interval::new(lo, hi)
    }

    /// Whether `x` encloses `[lo, hi]` with each bound at most `steps` doubles outside,
    /// and 2 more: the reference may come from another libm than the enclosure.
    fn tight(x: Interval, lo: f64, hi: f64, steps: u32) -> bool {
        let steps = steps + 2;
        x.lo <= lo && x.lo >= down(lo, steps) && x.hi >= hi && x.hi <= up(hi, steps)
    }

    #[test]
    fn steps_to_the_neighbouring_double() {
        assert_eq!(next_up(0.0), f64::from_bits(1));
        assert_eq!(next_up(-0.0), f64::from_bits(1));
        assert_eq!(next_down(0.0), -f64::from_bits(1));
        assert_eq!(next_up(1.0), 1.0 + f64::EPSILON);
        assert_eq!(next_down(1.0), 1.0 - f64::EPSILON / 2.0);
        assert_eq!(next_up(-1.0), -1.0 + f64::EPSILON / 2.0);
        assert_eq!(next_up(f64::MAX), INF);
        assert_eq!(next_up(INF), INF);
        assert_eq!(next_up(-INF), -f64::MAX);
        assert_eq!(next_down(INF), f64::MAX);
        assert_eq!(next_up(-f64::from_bits(1)), 0.0);
        assert!(next_up(f64::NAN).is_nan());
    }

    #[test]
    fn rounded_constants_lie_above() {
        assert_eq!(FRAC_PI_2_UP, next_up(FRAC_PI_2));
        assert_eq!(PI_UP, next_up(PI));
    }

    #[test]
    #[should_panic(expected = "out of order")]
    fn bounds_out_of_order_panic() {
        let _ = iv(2.0, 1.0);
    }

    #[test]
    fn nan_bounds_enclose_nothing() {
        assert_eq!(iv(f64::NAN, 1.0), Interval::ENTIRE);
        assert_eq!(Interval::point(f64::NAN), Interval::ENTIRE);
        assert!(!Interval::ENTIRE.is_continuous());
        assert!(iv(-INF, INF).is_continuous());
        // ∞ − ∞ of infinite ends
        assert_eq!(
            Interval::point(INF) + Interval::point(-INF),
            Interval::ENTIRE
        );
    }

    #[test]
    fn accessors_and_set_operations() {
        let x = iv(-1.0, 3.0);
        assert_eq!((x.lo(), x.hi()), (-1.0, 3.0));
        assert!(x.contains(0.0) && x.contains(3.0) && !x.contains(3.5) && !x.contains(f64::NAN));
        assert!(x.width() >= 4.0 && x.width() <= up(4.0, 1));
        assert_eq!(x.midpoint(), 1.0);
        let (left, right) = x.bisect();
        assert_eq!((left, right), (iv(-1.0, 1.0), iv(1.0, 3.0)));
        assert!(left.is_subset_of(&x) && !x.is_subset_of(&left));
        assert_eq!(Interval::hull(iv(0.0, 1.0), iv(2.0, 3.0)), iv(0.0, 3.0));
        assert!(!x.excludes_zero() && iv(0.5, 1.0).is_positive() && iv(-2.0, -1.0).is_negative());
        assert!(!iv(0.0, 1.0).is_positive() && iv(-2.0, -1.0).excludes_zero());
        assert_eq!(std::format!("{}", iv(1.0, 2.5)), "[1, 2.5]");
        assert_eq!(std::format!("{}", Interval::ENTIRE), "[-inf, inf]");
    }

    #[test]
    fn midpoint_of_unbounded_and_tiny_intervals() {
        assert_eq!(iv(-INF, INF).midpoint(), 0.0);
        assert_eq!(iv(-INF, 2.0).midpoint(), -f64::MAX);
        assert_eq!(iv(1.0, INF).midpoint(), f64::MAX);
        let tiny = f64::from_bits(1);
        assert_eq!(Interval::point(tiny).midpoint(), tiny);
        assert_eq!(iv(-f64::MAX, f64::MAX).midpoint(), 0.0);
    }

    #[test]
    fn arithmetic_rounds_outward() {
        let third = Interval::point(1.0) / Interval::point(3.0);
        assert!(tight(third, 1.0 / 3.0, 1.0 / 3.0, 1) && third.width() > 0.0);
        let sum = Interval::point(0.1) + Interval::point(0.2);
        assert!(sum.contains(0.1 + 0.2) && sum.lo() < sum.hi());
        // a zero operand is exact
        assert_eq!(Interval::point(0.0) + iv(1.0, 2.0), iv(1.0, 2.0));
        assert_eq!(iv(1.0, 2.0) - Interval::point(0.0), iv(1.0, 2.0));
        assert_eq!(-iv(1.0, 2.0), iv(-2.0, -1.0));
        let product = iv(-2.0, 3.0) * iv(-1.0, 4.0);
        assert!(tight(product, -8.0, 12.0, 1));
    }

    #[test]
    fn zero_times_infinity_is_zero() {
        assert_eq!(iv(0.0, 1.0) * iv(1.0, INF), iv(0.0, INF));
        let zero = Interval::point(0.0) * Interval::ENTIRE;
        assert_eq!((zero.lo(), zero.hi()), (0.0, 0.0));
        assert!(!zero.is_continuous());
    }

    #[test]
    fn division_by_intervals_holding_zero() {
        let half_line = iv(1.0, 2.0) / iv(0.0, 2.0);
        assert!(tight(half_line, 0.5, INF, 2) && !half_line.is_continuous());
        let below = iv(1.0, 2.0) / iv(-2.0, 0.0);
        assert!(tight(below, -INF, -0.5, 2) && !below.is_continuous());
        assert_eq!(iv(1.0, 2.0) / iv(-1.0, 1.0), Interval::ENTIRE);
        assert_eq!(iv(-1.0, 2.0) / iv(0.0, 2.0), Interval::ENTIRE);
        assert_eq!(iv(1.0, 2.0) / Interval::point(0.0), Interval::ENTIRE);
        let zero = Interval::point(0.0) / iv(-1.0, 1.0);
        assert_eq!(
            (zero.lo(), zero.hi(), zero.is_continuous()),
            (0.0, 0.0, false)
        );
        // unbounded operands: ∞/∞ stands for any quotient of its sign
        assert_eq!(iv(1.0, INF) / iv(1.0, INF), iv(0.0, INF));
        assert_eq!(iv(1.0, INF) / iv(-INF, -1.0), iv(-INF, 0.0));
        assert!((iv(1.0, 2.0) / iv(1.0, 4.0)).is_continuous());
    }

    #[test]
    fn underflow_is_not_exact() {
        let tiny = Interval::point(1e-300);
        let quotient = tiny / Interval::point(1e300);
        assert!(quotient.lo() <= 0.0 && quotient.hi() > 0.0);
        let product = tiny * tiny;
        assert!(product.lo() <= 0.0 && product.hi() > 0.0);
        let power = tiny.powi(2);
        assert!(power.lo() == 0.0 && power.hi() > 0.0);
        assert!(Interval::point(1e300).powi(-2).hi() > 0.0);
    }

    #[test]
    fn monotone_functions_are_tight() {
        assert!(tight(iv(0.0, 1.0).exp(), 1.0, E, STEPS_2ULP));
        assert!(tight(iv(1.0, 2.0).ln(), 0.0, LN_2, STEPS_2ULP));
        assert!(tight(iv(1.0, 8.0).log2(), 0.0, 3.0, STEPS_2ULP));
        assert!(tight(iv(1.0, 100.0).log10(), 0.0, 2.0, STEPS_4ULP));
        assert!(tight(iv(4.0, 9.0).sqrt(), 2.0, 3.0, 1));
        assert!(tight(iv(-8.0, 27.0).cbrt(), -2.0, 3.0, STEPS_2ULP));
        assert!(tight(
            iv(-1.0, 1.0).atan(),
            -FRAC_PI_2 / 2.0,
            FRAC_PI_2 / 2.0,
            STEPS_2ULP
        ));
        assert!(tight(iv(0.0, 1.0).acos(), 0.0, FRAC_PI_2, STEPS_2ULP));
        assert!(tight(
            iv(-1.0, 1.0).asin(),
            -FRAC_PI_2,
            FRAC_PI_2,
            STEPS_2ULP
        ));
        for x in [
            iv(0.0, 1.0).exp(),
            iv(4.0, 9.0).sqrt(),
            iv(-1.0, 1.0).asin(),
        ] {
            assert!(x.is_continuous());
        }
    }

    #[test]
    fn ranges_clamp_the_stepped_bounds() {
        assert_eq!(iv(-INF, 0.0).exp().lo(), 0.0);
        assert_eq!(iv(-INF, INF).tanh(), iv(-1.0, 1.0));
        assert_eq!(iv(-INF, INF).atan(), iv(-FRAC_PI_2_UP, FRAC_PI_2_UP));
        assert_eq!(iv(-1.0, 1.0).acos(), iv(0.0, PI_UP));
        assert_eq!(iv(0.0, 4.0).sqrt().lo(), 0.0);
        assert_eq!(iv(1.0, 2.0).acosh().lo(), 0.0);
    }

    #[test]
    fn domain_edges_clear_continuity() {
        let ln = iv(-1.0, 2.0).ln();
        assert!(!ln.is_continuous() && ln.lo() == -INF && tight(ln, -INF, LN_2, STEPS_2ULP));
        assert!(!iv(0.0, 2.0).ln().is_continuous());
        assert_eq!(iv(-2.0, -1.0).ln(), Interval::ENTIRE);
        assert_eq!(iv(-2.0, 0.0).log10(), Interval::ENTIRE);
        assert!(iv(0.0, 4.0).sqrt().is_continuous());
        let sqrt = iv(-1.0, 4.0).sqrt();
        assert!(!sqrt.is_continuous() && tight(sqrt, 0.0, 2.0, 1));
        assert!(!iv(0.5, 1.5).asin().is_continuous() && iv(-1.0, 1.0).acos().is_continuous());
        assert_eq!(iv(1.5, 2.0).acos(), Interval::ENTIRE);
        assert!(!iv(0.5, 2.0).acosh().is_continuous() && iv(1.0, 2.0).acosh().is_continuous());
        let atanh = iv(0.5, 1.0).atanh();
        assert!(!atanh.is_continuous() && atanh.hi() == INF);
        assert_eq!(iv(1.0, 2.0).atanh(), Interval::ENTIRE);
        assert!(iv(-0.5, 0.5).atanh().is_continuous() && iv(1.0, INF).ln().is_continuous());
    }

    #[test]
    fn sin_and_cos_reach_their_extremes() {
        let sin = iv(0.0, PI).sin();
        assert_eq!(sin.hi(), 1.0);
        assert!(sin.lo() <= 0.0 && sin.lo() > -1e-15 && sin.is_continuous());
        assert!(tight(
            iv(0.1, 0.2).sin(),
            0.1f64.sin(),
            0.2f64.sin(),
            STEPS_2ULP
        ));
        assert_eq!(iv(-0.1, 0.1).cos().hi(), 1.0);
        assert_eq!(iv(3.0, 3.5).cos().lo(), -1.0);
        assert_eq!(iv(0.0, 7.0).sin(), iv(-1.0, 1.0));
        assert_eq!(iv(1e6, 1e6 + 0.1).cos(), iv(-1.0, 1.0));
        assert_eq!(iv(-INF, 0.0).sin(), iv(-1.0, 1.0));
        // an extremum just past the end still counts
        let just_before = iv(0.0, next_down(FRAC_PI_2)).sin();
        assert_eq!(just_before.hi(), 1.0);
    }

    #[test]
    fn poles_of_tan_cot_sec_csc() {
        for f in [Number::tan, Number::sec] as [fn(Interval) -> Interval; 2] {
            assert_eq!(f(iv(1.5, 1.6)), Interval::ENTIRE);
            assert_eq!(f(iv(-1.6, -1.5)), Interval::ENTIRE);
            assert_eq!(f(iv(1.0, 1e6)), Interval::ENTIRE);
            assert!(f(iv(-1.0, 1.0)).is_continuous());
        }
        for f in [Number::cot, Number::csc] as [fn(Interval) -> Interval; 2] {
            assert_eq!(f(iv(-0.1, 0.1)), Interval::ENTIRE);
            assert_eq!(f(iv(3.0, 3.2)), Interval::ENTIRE);
            assert!(f(iv(0.5, 2.5)).is_continuous());
        }
        assert!(tight(iv(0.0, 1.0).tan(), 0.0, 1f64.tan(), STEPS_2ULP));
        assert!(tight(
            iv(0.5, 1.0).cot(),
            Number::cot(1.0),
            Number::cot(0.5),
            STEPS_RECIPROCAL
        ));
        let sec = iv(-0.5, 0.3).sec();
        assert!(sec.lo() == 1.0 && tight(sec, 1.0, Number::sec(-0.5), STEPS_RECIPROCAL));
        assert_eq!(iv(3.0, 3.5).sec().hi(), -1.0);
        assert_eq!(iv(1.0, 2.0).csc().lo(), 1.0);
        assert_eq!(iv(4.0, 5.0).csc().hi(), -1.0);
        assert!(iv(0.2, 0.3).sec().lo() >= 1.0);
    }

    #[test]
    fn cosh_abs_signum() {
        let cosh = iv(-1.0, 2.0).cosh();
        assert!(cosh.lo() == 1.0 && tight(cosh, 1.0, 2f64.cosh(), STEPS_4ULP));
        assert!(tight(
            iv(1.0, 2.0).cosh(),
            1f64.cosh(),
            2f64.cosh(),
            STEPS_4ULP
        ));
        assert_eq!(iv(-3.0, 2.0).abs(), iv(0.0, 3.0));
        assert_eq!(iv(-3.0, -2.0).abs(), iv(2.0, 3.0));
        assert_eq!(iv(0.5, 2.0).signum(), iv(1.0, 1.0));
        assert_eq!(iv(-2.0, -0.5).signum(), iv(-1.0, -1.0));
        for touching in [
            iv(0.0, 1.0),
            iv(-1.0, 0.0),
            iv(-1.0, 1.0),
            Interval::point(0.0),
        ] {
            let s = touching.signum();
            assert_eq!((s.lo(), s.hi(), s.is_continuous()), (-1.0, 1.0, false));
        }
    }

    #[test]
    fn integer_powers_by_parity() {
        let x = iv(-2.0, 3.0);
        assert_eq!(x.powi(0), iv(1.0, 1.0));
        assert_eq!(x.powi(1), x);
        let square = x.powi(2);
        assert!(square.lo() == 0.0 && tight(square, 0.0, 9.0, 1) && square.is_continuous());
        assert!(tight(x.powi(3), -8.0, 27.0, 4));
        assert!(tight(iv(-3.0, -2.0).powi(4), 16.0, 81.0, 4));
        assert!(tight(iv(-3.0, -2.0).powi(3), -27.0, -8.0, 4));
        assert_eq!(x.powi(-1), Interval::ENTIRE);
        let inverse_square = x.powi(-2);
        assert!(tight(inverse_square, 1.0 / 9.0, INF, 8) && !inverse_square.is_continuous());
        assert!(tight(iv(2.0, 4.0).powi(-2), 1.0 / 16.0, 0.25, 4));
        assert!(iv(2.0, 4.0).powi(-2).is_continuous());
        let underflow = iv(1.5, 1.5).powi(i32::MIN);
        assert!(underflow.lo() == 0.0 && underflow.hi() < 1e-300);
    }

    #[test]
    fn real_powers() {
        let p = iv(2.0, 4.0).powf(iv(0.5, 2.0));
        assert!(tight(p, 2f64.sqrt(), 16.0, STEPS_2ULP) && p.is_continuous());
        let root = iv(-1.0, 4.0).powf(Interval::point(0.5));
        assert!(tight(root, 0.0, 2.0, STEPS_2ULP) && !root.is_continuous());
        // one integer exponent: a power of a negative base, continuous
        let square = iv(-2.0, -1.0).powf(Interval::point(2.0));
        assert!(tight(square, 1.0, 4.0, 1) && square.is_continuous());
        assert_eq!(iv(-2.0, -1.0).powf(iv(0.5, 0.7)), Interval::ENTIRE);
        // integer exponents in a box: either sign
        let mixed = iv(-2.0, 1.0).powf(iv(2.5, 3.5));
        assert!(mixed.contains(-8.0) && mixed.contains(8.0) && !mixed.is_continuous());
        assert!(iv(0.0, 1.0).powf(iv(-1.0, 1.0)).contains(f64::MAX));
        assert_relative_eq!(
            iv(0.5, 2.0).powf(iv(-1.0, 1.0)).lo(),
            0.5,
            max_relative = 1e-15
        );
    }

    #[test]
    fn atan2_off_and_on_the_branch_cut() {
        let quadrant = iv(1.0, 2.0).atan2(iv(1.0, 2.0));
        assert!(tight(quadrant, 0.5f64.atan(), 2f64.atan(), STEPS_4ULP));
        assert!(quadrant.is_continuous());
        // above the origin, across x = 0: continuous, corners give the span
        let above = iv(1.0, 2.0).atan2(iv(-1.0, 1.0));
        assert!(tight(
            above,
            FRAC_PI_2 / 2.0,
            3.0 * FRAC_PI_2 / 2.0,
            STEPS_4ULP
        ));
        assert!(above.is_continuous());
        // right of the origin, across y = 0
        assert!(iv(-1.0, 1.0).atan2(iv(1.0, 2.0)).is_continuous());
        let full = iv(-PI_UP, PI_UP);
        for (y, x) in [
            (iv(-1.0, 1.0), iv(-2.0, -1.0)),
            (iv(0.0, 1.0), iv(-2.0, -1.0)),
            (iv(-1.0, 1.0), iv(-1.0, 1.0)),
            (iv(0.0, 0.0), iv(0.0, 1.0)),
        ] {
            let angle = y.atan2(x);
            assert_eq!((angle.lo(), angle.hi()), (full.lo(), full.hi()));
            assert!(!angle.is_continuous());
        }
        let below = iv(-2.0, -1.0).atan2(iv(-2.0, -1.0));
        assert!(below.hi() < -FRAC_PI_2 && below.lo() >= -PI_UP && below.is_continuous());
    }

    #[test]
    fn select_by_the_comparison() {
        let (then, otherwise) = (iv(10.0, 11.0), iv(20.0, 21.0));
        let select = |a, b| Interval::select(a, b, then, otherwise);
        assert_eq!(select(iv(0.0, 1.0), iv(2.0, 3.0)), then);
        assert_eq!(select(iv(2.0, 3.0), iv(0.0, 2.0)), otherwise);
        let both = select(iv(0.0, 2.5), iv(2.0, 3.0));
        assert_eq!(
            (both.lo(), both.hi(), both.is_continuous()),
            (10.0, 21.0, false)
        );
        // an undecided comparison makes the pick not continuous either
        assert!(!select(iv(-1.0, 1.0).ln(), iv(2.0, 3.0)).is_continuous());
    }

    #[test]
    fn constants_are_points() {
        assert_eq!(Interval::constant(0.1), Interval::point(0.1));
        assert!(Interval::constant(0.1).is_continuous());
    }
}
