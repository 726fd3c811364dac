//! The elementary functions the engine knows, in one table: each row holds a
//! function's name (the source's, the printer's and the Rust math module's), its C
//! spelling, its derivative rule, its value over any [`Number`], and the `extern "C"`
//! entry compiled code calls. A new function is one row here (and its [`Number`]
//! methods); every back end reads it from the row.
//!
//! Simplifying identities live with the constructors.

use controller_number::Number;

use crate::{Arena, ExprId};

/// One row of the table of unary functions.
#[derive(Clone, Copy, Debug)]
pub struct UnaryRow {
    /// The function.
    pub func: Func,
    /// The name used in source, in printing and in the Rust math module.
    pub name: &'static str,
    /// The `<math.h>` name of the `double` function (`float`'s adds `f`); `None` where
    /// C has none and the export defines it.
    pub c: Option<&'static str>,
    /// The function it is the reciprocal of, as code computes it (`cot = 1 / tan`).
    pub reciprocal_of: Option<Func>,
    /// `f′(a)`, the outer derivative, built in the arena.
    pub derivative: fn(&mut Arena, ExprId) -> ExprId,
    /// `f(x)` in `f64` with the C calling convention, for compiled code.
    pub entry: extern "C" fn(f64) -> f64,
}

/// One row of the table of binary functions.
#[derive(Clone, Copy, Debug)]
pub struct BinaryRow {
    /// The function.
    pub func: Func2,
    /// The name used in source, in printing and in the Rust math module.
    pub name: &'static str,
    /// The `<math.h>` name of the `double` function (`float`'s adds `f`).
    pub c: &'static str,
    /// `∂f/∂a · a′ + ∂f/∂b · b′` from `(a, b, a′, b′)`, built in the arena.
    pub derivative: fn(&mut Arena, [ExprId; 4]) -> ExprId,
    /// `f(a, b)` in `f64` with the C calling convention, for compiled code.
    pub entry: extern "C" fn(f64, f64) -> f64,
}

/// Defines [`Func`], its table [`UNARY`] and [`Func::apply`] from one row per function:
/// `Variant "name", c: Some("c name") | None, reciprocal_of, derivative, Number method`.
macro_rules! unary_functions {
    ($($(#[$doc:meta])* $variant:ident $name:literal, c: $c:expr, reciprocal_of: $reciprocal:expr,
       derivative: $derivative:expr, value: $method:ident;)*) => {
        /// A function of one argument.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
        pub enum Func {
            $($(#[$doc])* $variant,)*
        }

        /// Every unary function, one row each, in the order of [`Func`].
        pub static UNARY: &[UnaryRow] = &[$({
            extern "C" fn entry(x: f64) -> f64 {
                Number::$method(x)
            }
            UnaryRow {
                func: Func::$variant,
                name: $name,
                c: $c,
                reciprocal_of: $reciprocal,
                derivative: $derivative,
                entry,
            }
        },)*];

        impl Func {
            /// `f(x)` over any number type: `f64`, dual numbers, intervals.
            #[inline]
            pub fn apply<N: Number>(self, x: N) -> N {
                match self {
                    $(Func::$variant => Number::$method(x),)*
                }
            }
        }
    };
}

unary_functions! {
    /// Sine.
    Sin "sin", c: Some("sin"), reciprocal_of: None,
        derivative: |arena, a| arena.call(Func::Cos, a), value: sin;
    /// Cosine.
    Cos "cos", c: Some("cos"), reciprocal_of: None,
        derivative: |arena, a| {
            let sin = arena.call(Func::Sin, a);
            arena.neg(sin)
        }, value: cos;
    /// Tangent; `tan′ = 1 + tan²`, reusing the tan node the expression already has.
    Tan "tan", c: Some("tan"), reciprocal_of: None,
        derivative: |arena, a| {
            let tan = arena.call(Func::Tan, a);
            square_plus_one(arena, tan, 1.0)
        }, value: tan;
    /// Cotangent, `1 / tan`; `cot′ = −(1 + cot²)`.
    Cot "cot", c: None, reciprocal_of: Some(Func::Tan),
        derivative: |arena, a| {
            let cot = arena.call(Func::Cot, a);
            square_plus_one(arena, cot, -1.0)
        }, value: cot;
    /// Secant, `1 / cos`; `sec′ = sec tan`.
    Sec "sec", c: None, reciprocal_of: Some(Func::Cos),
        derivative: |arena, a| {
            let sec = arena.call(Func::Sec, a);
            let tan = arena.call(Func::Tan, a);
            arena.mul(sec, tan)
        }, value: sec;
    /// Cosecant, `1 / sin`; `csc′ = −csc cot`.
    Csc "csc", c: None, reciprocal_of: Some(Func::Sin),
        derivative: |arena, a| {
            let csc = arena.call(Func::Csc, a);
            let cot = arena.call(Func::Cot, a);
            let product = arena.mul(csc, cot);
            arena.neg(product)
        }, value: csc;
    /// Arcsine; `1 / √(1 − a²)`.
    Asin "asin", c: Some("asin"), reciprocal_of: None,
        derivative: |arena, a| inverse_sqrt_one_minus_square(arena, a, 1.0), value: asin;
    /// Arccosine; `−1 / √(1 − a²)`.
    Acos "acos", c: Some("acos"), reciprocal_of: None,
        derivative: |arena, a| inverse_sqrt_one_minus_square(arena, a, -1.0), value: acos;
    /// Arctangent, in `(−π/2, π/2)`; `1 / (1 + a²)`.
    Atan "atan", c: Some("atan"), reciprocal_of: None,
        derivative: |arena, a| {
            let sum = square_plus_one(arena, a, 1.0);
            arena.pow(sum, -1)
        }, value: atan;
    /// Hyperbolic sine.
    Sinh "sinh", c: Some("sinh"), reciprocal_of: None,
        derivative: |arena, a| arena.call(Func::Cosh, a), value: sinh;
    /// Hyperbolic cosine.
    Cosh "cosh", c: Some("cosh"), reciprocal_of: None,
        derivative: |arena, a| arena.call(Func::Sinh, a), value: cosh;
    /// Hyperbolic tangent; `1 − tanh²`.
    Tanh "tanh", c: Some("tanh"), reciprocal_of: None,
        derivative: |arena, a| {
            let one = arena.constant(1.0);
            let tanh = arena.call(Func::Tanh, a);
            let tanh2 = arena.pow(tanh, 2);
            arena.sub(one, tanh2)
        }, value: tanh;
    /// Inverse hyperbolic sine; `1 / √(a² + 1)`.
    Asinh "asinh", c: Some("asinh"), reciprocal_of: None,
        derivative: |arena, a| inverse_sqrt_square_plus(arena, a, 1.0), value: asinh;
    /// Inverse hyperbolic cosine; `1 / √(a² − 1)`.
    Acosh "acosh", c: Some("acosh"), reciprocal_of: None,
        derivative: |arena, a| inverse_sqrt_square_plus(arena, a, -1.0), value: acosh;
    /// Inverse hyperbolic tangent; `1 / (1 − a²)`.
    Atanh "atanh", c: Some("atanh"), reciprocal_of: None,
        derivative: |arena, a| {
            let one = arena.constant(1.0);
            let a2 = arena.pow(a, 2);
            let difference = arena.sub(one, a2);
            arena.pow(difference, -1)
        }, value: atanh;
    /// Exponential.
    Exp "exp", c: Some("exp"), reciprocal_of: None,
        derivative: |arena, a| arena.call(Func::Exp, a), value: exp;
    /// Natural logarithm; `1 / a`.
    Ln "ln", c: Some("log"), reciprocal_of: None,
        derivative: |arena, a| arena.pow(a, -1), value: ln;
    /// Base-2 logarithm; `1 / (a ln 2)`.
    Log2 "log2", c: Some("log2"), reciprocal_of: None,
        derivative: |arena, a| inverse_times(arena, a, core::f64::consts::LN_2), value: log2;
    /// Base-10 logarithm; `1 / (a ln 10)`.
    Log10 "log10", c: Some("log10"), reciprocal_of: None,
        derivative: |arena, a| inverse_times(arena, a, core::f64::consts::LN_10), value: log10;
    /// Square root; `1 / (2 √a)`.
    Sqrt "sqrt", c: Some("sqrt"), reciprocal_of: None,
        derivative: |arena, a| {
            let sqrt = arena.call(Func::Sqrt, a);
            let inverse = arena.pow(sqrt, -1);
            arena.scale(0.5, inverse)
        }, value: sqrt;
    /// Cube root; `1 / (3 ∛a²)`.
    Cbrt "cbrt", c: Some("cbrt"), reciprocal_of: None,
        derivative: |arena, a| {
            let cbrt = arena.call(Func::Cbrt, a);
            let inverse = arena.pow(cbrt, -2);
            arena.scale(1.0 / 3.0, inverse)
        }, value: cbrt;
    /// Absolute value; `signum a` (away from 0).
    Abs "abs", c: Some("fabs"), reciprocal_of: None,
        derivative: |arena, a| arena.call(Func::Signum, a), value: abs;
    /// `1` for `x ≥ +0`, `−1` for `x ≤ −0`; derivative 0 (away from 0).
    Signum "signum", c: None, reciprocal_of: None,
        derivative: |arena, _| arena.constant(0.0), value: signum;
}

/// A function of two arguments.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Func2 {
    /// `atan2(y, x)`: the angle of the point `(x, y)`, in `(−π, π]`.
    Atan2,
    /// `powf(a, b) = aᵇ` for a real exponent.
    Powf,
}

extern "C" fn atan2_entry(y: f64, x: f64) -> f64 {
    Number::atan2(y, x)
}

extern "C" fn powf_entry(a: f64, b: f64) -> f64 {
    Number::powf(a, b)
}

/// Every binary function, one row each, in the order of [`Func2`].
pub static BINARY: &[BinaryRow] = &[
    BinaryRow {
        func: Func2::Atan2,
        name: "atan2",
        c: "atan2",
        // d atan2(y, x) = (x y′ − y x′) / (x² + y²)
        derivative: |arena, [y, x, dy, dx]| {
            let x_dy = arena.mul(x, dy);
            let y_dx = arena.mul(y, dx);
            let numerator = arena.sub(x_dy, y_dx);
            let x2 = arena.pow(x, 2);
            let y2 = arena.pow(y, 2);
            let denominator = arena.add(x2, y2);
            arena.div(numerator, denominator)
        },
        entry: atan2_entry,
    },
    BinaryRow {
        func: Func2::Powf,
        name: "powf",
        c: "pow",
        // d aᵇ = aᵇ (b′ ln a + b a′ / a)
        derivative: |arena, [a, b, da, db]| {
            let power = arena.call2(Func2::Powf, a, b);
            let ln_a = arena.call(Func::Ln, a);
            let from_exponent = arena.mul(db, ln_a);
            let b_da = arena.mul(b, da);
            let from_base = arena.div(b_da, a);
            let bracket = arena.add(from_exponent, from_base);
            arena.mul(power, bracket)
        },
        entry: powf_entry,
    },
];

impl Func {
    /// Every unary function, for tables and tests.
    pub fn all() -> impl Iterator<Item = Func> {
        UNARY.iter().map(|row| row.func)
    }

    /// Its row of the table.
    pub fn row(self) -> &'static UnaryRow {
        &UNARY[self as usize]
    }

    /// The name used in source, in printing and in the math module.
    pub fn name(self) -> &'static str {
        self.row().name
    }

    /// Looks a function up by its source name.
    pub fn from_name(name: &str) -> Option<Func> {
        UNARY
            .iter()
            .find(|row| row.name == name)
            .map(|row| row.func)
    }
}

impl Func2 {
    /// Every binary function.
    pub fn all() -> impl Iterator<Item = Func2> {
        BINARY.iter().map(|row| row.func)
    }

    /// Its row of the table.
    pub fn row(self) -> &'static BinaryRow {
        &BINARY[self as usize]
    }

    /// The name used in source, in printing and in the math module.
    pub fn name(self) -> &'static str {
        self.row().name
    }

    /// Looks a function up by its source name.
    pub fn from_name(name: &str) -> Option<Func2> {
        BINARY
            .iter()
            .find(|row| row.name == name)
            .map(|row| row.func)
    }

    /// `f(a, b)` over any number type: `f64`, dual numbers, intervals.
    #[inline]
    pub fn apply<N: Number>(self, a: N, b: N) -> N {
        match self {
            Func2::Atan2 => a.atan2(b),
            Func2::Powf => a.powf(b),
        }
    }
}

/// `sign · (1 + a²)`.
fn square_plus_one(arena: &mut Arena, a: ExprId, sign: f64) -> ExprId {
    let one = arena.constant(1.0);
    let a2 = arena.pow(a, 2);
    let sum = arena.add(one, a2);
    arena.scale(sign, sum)
}

/// `sign / √(1 − a²)`.
fn inverse_sqrt_one_minus_square(arena: &mut Arena, a: ExprId, sign: f64) -> ExprId {
    let one = arena.constant(1.0);
    let a2 = arena.pow(a, 2);
    let difference = arena.sub(one, a2);
    let root = arena.call(Func::Sqrt, difference);
    let inverse = arena.pow(root, -1);
    arena.scale(sign, inverse)
}

/// `1 / √(a² + offset)`.
fn inverse_sqrt_square_plus(arena: &mut Arena, a: ExprId, offset: f64) -> ExprId {
    let offset = arena.constant(offset);
    let a2 = arena.pow(a, 2);
    let sum = arena.add(a2, offset);
    let root = arena.call(Func::Sqrt, sum);
    arena.pow(root, -1)
}

/// `1 / (c a)`.
fn inverse_times(arena: &mut Arena, a: ExprId, c: f64) -> ExprId {
    let inverse = arena.pow(a, -1);
    arena.scale(1.0 / c, inverse)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_are_in_the_order_of_the_enums() {
        for (index, row) in UNARY.iter().enumerate() {
            assert_eq!(row.func as usize, index, "{}", row.name);
            assert_eq!(Func::from_name(row.name), Some(row.func));
        }
        for (index, row) in BINARY.iter().enumerate() {
            assert_eq!(row.func as usize, index, "{}", row.name);
            assert_eq!(Func2::from_name(row.name), Some(row.func));
        }
    }

    /// Each function's compiled entry at a point where its value is known in closed
    /// form: every row needs one, so a new function comes with its own.
    #[test]
    fn entries_compute_known_values() {
        use core::f64::consts::{E, FRAC_PI_3, FRAC_PI_4, FRAC_PI_6, LN_2, SQRT_2};
        let phi = (1.0 + 5f64.sqrt()) / 2.0;
        let known: &[(&str, f64, f64)] = &[
            ("sin", FRAC_PI_6, 0.5),
            ("cos", FRAC_PI_3, 0.5),
            ("tan", FRAC_PI_4, 1.0),
            ("cot", FRAC_PI_4, 1.0),
            ("sec", FRAC_PI_3, 2.0),
            ("csc", FRAC_PI_6, 2.0),
            ("asin", 0.5, FRAC_PI_6),
            ("acos", 0.5, FRAC_PI_3),
            ("atan", 1.0, FRAC_PI_4),
            // sinh ln φ = 1/2, cosh ln φ = √5/2, tanh ln 2 = 3/5
            ("sinh", phi.ln(), 0.5),
            ("cosh", phi.ln(), 5f64.sqrt() / 2.0),
            ("tanh", LN_2, 0.6),
            ("asinh", 0.75, LN_2),
            ("acosh", 1.25, LN_2),
            ("atanh", 0.6, LN_2),
            ("exp", 1.0, E),
            ("ln", E, 1.0),
            ("log2", 8.0, 3.0),
            ("log10", 1e-3, -3.0),
            ("sqrt", 2.0, SQRT_2),
            ("cbrt", -27.0, -3.0),
            ("abs", -2.5, 2.5),
            ("signum", -0.3, -1.0),
        ];
        for row in UNARY {
            let &(_, x, expected) = known
                .iter()
                .find(|(name, ..)| *name == row.name)
                .unwrap_or_else(|| panic!("no known value of {}", row.name));
            let value = (row.entry)(x);
            approx::assert_relative_eq!(value, expected, max_relative = 4.0 * f64::EPSILON);
        }
        approx::assert_relative_eq!(
            (Func2::Atan2.row().entry)(1.0, -1.0),
            3.0 * FRAC_PI_4,
            max_relative = f64::EPSILON
        );
        assert_eq!((Func2::Powf.row().entry)(4.0, 1.5), 8.0);
    }
}
