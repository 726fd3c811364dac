//! Symbolic differentiation, memoised per (node, variable).

use crate::func::{Func, Func2};
use crate::node::{ExprId, Node, Symbol};
use crate::Arena;

impl Arena {
    /// `∂expr/∂var`, built through the canonicalising constructors.
    ///
    /// Results are memoised in the arena, so differentiating a DAG costs one visit per node
    /// and derivatives of shared subterms are themselves shared.
    ///
    /// # Example
    ///
    /// ```
    /// use controller_symbolic::{Arena, Func};
    ///
    /// let mut arena = Arena::new();
    /// let x = arena.var("x");
    /// let sin_x = arena.call(Func::Sin, x);
    /// let symbol = arena.as_var(x).unwrap();
    /// let derivative = arena.diff(sin_x, symbol);
    /// assert_eq!(derivative, arena.call(Func::Cos, x));
    /// ```
    pub fn diff(&mut self, expr: ExprId, var: Symbol) -> ExprId {
        if let Some(&known) = self.derivatives.get(&(expr, var)) {
            return known;
        }
        let derivative = self.diff_node(expr, var);
        self.derivatives.insert((expr, var), derivative);
        derivative
    }

    fn diff_node(&mut self, expr: ExprId, var: Symbol) -> ExprId {
        match self.node(expr).clone() {
            Node::Const(_) => self.constant(0.0),
            Node::Var(s) => self.constant(if s == var { 1.0 } else { 0.0 }),
            Node::Add(terms) => {
                let parts: Vec<ExprId> = terms.iter().map(|&t| self.diff(t, var)).collect();
                self.sum(parts)
            }
            Node::Mul(factors) => self.diff_product(&factors, var),
            Node::Pow(base, n) => {
                // d(aⁿ) = n aⁿ⁻¹ a′
                let inner = self.diff(base, var);
                let lowered = self.pow(base, n - 1);
                let scaled = self.scale(f64::from(n), lowered);
                self.mul(scaled, inner)
            }
            Node::Call(f, a) => {
                let inner = self.diff(a, var);
                if self.as_constant(inner) == Some(0.0) {
                    return inner;
                }
                let outer = self.derivative_of(f, a);
                self.mul(outer, inner)
            }
            Node::Call2(f, [a, b]) => self.diff_call2(f, a, b, var),
            // piecewise: each branch's derivative (the switch itself is not differentiated)
            Node::Select([a, b, then, otherwise]) => {
                let then = self.diff(then, var);
                let otherwise = self.diff(otherwise, var);
                self.select(a, b, then, otherwise)
            }
        }
    }

    /// Product rule: `(f₁⋯fₙ)′ = Σᵢ f₁⋯fᵢ′⋯fₙ`.
    fn diff_product(&mut self, factors: &[ExprId], var: Symbol) -> ExprId {
        let mut terms = Vec::with_capacity(factors.len());
        for (i, &factor) in factors.iter().enumerate() {
            let derivative = self.diff(factor, var);
            if self.as_constant(derivative) == Some(0.0) {
                continue;
            }
            let others = factors
                .iter()
                .enumerate()
                .filter(|&(j, _)| j != i)
                .map(|(_, &f)| f);
            let rest = self.product(others);
            terms.push(self.mul(rest, derivative));
        }
        self.sum(terms)
    }

    fn diff_call2(&mut self, f: Func2, a: ExprId, b: ExprId, var: Symbol) -> ExprId {
        let da = self.diff(a, var);
        let db = self.diff(b, var);
        match f {
            // d atan2(y, x) = (x y′ − y x′) / (x² + y²)
            Func2::Atan2 => {
                let x_dy = self.mul(b, da);
                let y_dx = self.mul(a, db);
                let numerator = self.sub(x_dy, y_dx);
                let x2 = self.pow(b, 2);
                let y2 = self.pow(a, 2);
                let denominator = self.add(x2, y2);
                self.div(numerator, denominator)
            }
            // d aᵇ = aᵇ (b′ ln a + b a′ / a)
            Func2::Powf => {
                let power = self.call2(Func2::Powf, a, b);
                let ln_a = self.call(Func::Ln, a);
                let from_exponent = self.mul(db, ln_a);
                let b_da = self.mul(b, da);
                let from_base = self.div(b_da, a);
                let bracket = self.add(from_exponent, from_base);
                self.mul(power, bracket)
            }
        }
    }

    /// `f′(a)`, the outer derivative of a unary function.
    fn derivative_of(&mut self, f: Func, a: ExprId) -> ExprId {
        let one = self.constant(1.0);
        match f {
            Func::Sin => self.call(Func::Cos, a),
            Func::Cos => {
                let sin = self.call(Func::Sin, a);
                self.neg(sin)
            }
            // tan′ = 1 + tan², reusing the tan node the expression already has
            Func::Tan => {
                let tan = self.call(Func::Tan, a);
                let tan2 = self.pow(tan, 2);
                self.add(one, tan2)
            }
            Func::Cot => {
                let cot = self.call(Func::Cot, a);
                let cot2 = self.pow(cot, 2);
                let csc2 = self.add(one, cot2);
                self.neg(csc2)
            }
            Func::Sec => {
                let sec = self.call(Func::Sec, a);
                let tan = self.call(Func::Tan, a);
                self.mul(sec, tan)
            }
            Func::Csc => {
                let csc = self.call(Func::Csc, a);
                let cot = self.call(Func::Cot, a);
                let product = self.mul(csc, cot);
                self.neg(product)
            }
            Func::Asin => self.inverse_sqrt_one_minus_square(a, 1.0),
            Func::Acos => self.inverse_sqrt_one_minus_square(a, -1.0),
            Func::Atan => {
                let a2 = self.pow(a, 2);
                let sum = self.add(one, a2);
                self.pow(sum, -1)
            }
            Func::Sinh => self.call(Func::Cosh, a),
            Func::Cosh => self.call(Func::Sinh, a),
            Func::Tanh => {
                let tanh = self.call(Func::Tanh, a);
                let tanh2 = self.pow(tanh, 2);
                self.sub(one, tanh2)
            }
            Func::Asinh => self.inverse_sqrt_square_plus(a, 1.0),
            Func::Acosh => self.inverse_sqrt_square_plus(a, -1.0),
            Func::Atanh => {
                let a2 = self.pow(a, 2);
                let difference = self.sub(one, a2);
                self.pow(difference, -1)
            }
            Func::Exp => self.call(Func::Exp, a),
            Func::Ln => self.pow(a, -1),
            Func::Log2 => self.inverse_times(a, std::f64::consts::LN_2),
            Func::Log10 => self.inverse_times(a, std::f64::consts::LN_10),
            // √a′ = 1 / (2 √a)
            Func::Sqrt => {
                let sqrt = self.call(Func::Sqrt, a);
                let inverse = self.pow(sqrt, -1);
                self.scale(0.5, inverse)
            }
            // ∛a′ = 1 / (3 ∛a²)
            Func::Cbrt => {
                let cbrt = self.call(Func::Cbrt, a);
                let inverse = self.pow(cbrt, -2);
                self.scale(1.0 / 3.0, inverse)
            }
            Func::Abs => self.call(Func::Signum, a),
            Func::Signum => self.constant(0.0),
        }
    }

    /// `sign / √(1 − a²)`.
    fn inverse_sqrt_one_minus_square(&mut self, a: ExprId, sign: f64) -> ExprId {
        let one = self.constant(1.0);
        let a2 = self.pow(a, 2);
        let difference = self.sub(one, a2);
        let root = self.call(Func::Sqrt, difference);
        let inverse = self.pow(root, -1);
        self.scale(sign, inverse)
    }

    /// `1 / √(a² + offset)`.
    fn inverse_sqrt_square_plus(&mut self, a: ExprId, offset: f64) -> ExprId {
        let offset = self.constant(offset);
        let a2 = self.pow(a, 2);
        let sum = self.add(a2, offset);
        let root = self.call(Func::Sqrt, sum);
        self.pow(root, -1)
    }

    /// `1 / (c a)`.
    fn inverse_times(&mut self, a: ExprId, c: f64) -> ExprId {
        let inverse = self.pow(a, -1);
        self.scale(1.0 / c, inverse)
    }
}
