//! Canonicalising constructors: every expression is built through these, so equal
//! expressions meet in the same node.
//!
//! Sums collect like terms (`2x + 3x = 5x`) and fold constants; products collect like
//! factors (`x · x² = x³`, `x · x⁻¹ = 1`), fold constants, absorb zero and drop one, and
//! distribute a constant over a single sum (`2 (x + y) = 2x + 2y`).

use std::collections::BTreeMap;

use crate::func::{Func, Func2};
use crate::identities;
use crate::node::{ExprId, Node};
use crate::Arena;

impl Arena {
    /// A node of `node`'s kind over new `children`, through the canonicalising
    /// constructors; leaves are returned as `id`, the node they are.
    pub(crate) fn rebuild(&mut self, id: ExprId, node: &Node, children: Vec<ExprId>) -> ExprId {
        match *node {
            Node::Const(_) | Node::Var(_) => id,
            Node::Add(_) => self.sum(children),
            Node::Mul(_) => self.product(children),
            Node::Pow(_, n) => self.pow(children[0], n),
            Node::Call(f, _) => self.call(f, children[0]),
            Node::Call2(f, _) => self.call2(f, children[0], children[1]),
            Node::Select(_) => self.select(children[0], children[1], children[2], children[3]),
        }
    }

    /// `a + b`.
    pub fn add(&mut self, a: ExprId, b: ExprId) -> ExprId {
        self.sum([a, b])
    }

    /// `a − b`.
    pub fn sub(&mut self, a: ExprId, b: ExprId) -> ExprId {
        let minus_b = self.neg(b);
        self.sum([a, minus_b])
    }

    /// `−a`.
    pub fn neg(&mut self, a: ExprId) -> ExprId {
        let minus_one = self.constant(-1.0);
        self.product([minus_one, a])
    }

    /// `a · b`.
    pub fn mul(&mut self, a: ExprId, b: ExprId) -> ExprId {
        self.product([a, b])
    }

    /// `a / b`.
    pub fn div(&mut self, a: ExprId, b: ExprId) -> ExprId {
        let inverse = self.pow(b, -1);
        self.product([a, inverse])
    }

    /// `c · a` for a number `c`.
    pub fn scale(&mut self, c: f64, a: ExprId) -> ExprId {
        let c = self.constant(c);
        self.product([c, a])
    }

    /// The sum of `terms` (zero when empty).
    pub fn sum(&mut self, terms: impl IntoIterator<Item = ExprId>) -> ExprId {
        let mut constant = 0.0;
        let mut like: BTreeMap<ExprId, f64> = BTreeMap::new();
        for term in terms {
            self.collect_term(term, &mut constant, &mut like);
        }
        let mut operands = Vec::with_capacity(like.len() + 1);
        if constant != 0.0 {
            operands.push(self.constant(constant));
        }
        for (monomial, coefficient) in like {
            if coefficient != 0.0 {
                operands.push(self.scaled_monomial(coefficient, monomial));
            }
        }
        match operands.len() {
            0 => self.constant(0.0),
            1 => operands[0],
            _ => self.intern(Node::Add(operands.into())),
        }
    }

    /// Adds `term` to a sum under construction, flattening nested sums.
    fn collect_term(&mut self, term: ExprId, constant: &mut f64, like: &mut BTreeMap<ExprId, f64>) {
        match self.node(term).clone() {
            Node::Const(c) => *constant += c.value(),
            Node::Add(operands) => {
                for &operand in operands.iter() {
                    self.collect_term(operand, constant, like);
                }
            }
            _ => {
                let (coefficient, monomial) = self.split_coefficient(term);
                *like.entry(monomial).or_insert(0.0) += coefficient;
            }
        }
    }

    /// Splits `c · m` into `(c, m)`; `(1, term)` for a term without a coefficient.
    fn split_coefficient(&mut self, term: ExprId) -> (f64, ExprId) {
        let Node::Mul(factors) = self.node(term) else {
            return (1.0, term);
        };
        let Some(c) = self.as_constant(factors[0]) else {
            return (1.0, term);
        };
        let rest: Box<[ExprId]> = factors[1..].into();
        let monomial = if rest.len() == 1 {
            rest[0]
        } else {
            self.intern(Node::Mul(rest))
        };
        (c, monomial)
    }

    /// `c · m` for a monomial `m` (never a sum, never carrying a coefficient).
    fn scaled_monomial(&mut self, c: f64, monomial: ExprId) -> ExprId {
        if c == 1.0 {
            return monomial;
        }
        let c = self.constant(c);
        let mut factors = vec![c];
        match self.node(monomial) {
            Node::Mul(rest) => factors.extend_from_slice(rest),
            _ => factors.push(monomial),
        }
        self.intern(Node::Mul(factors.into()))
    }

    /// The product of `factors` (one when empty).
    pub fn product(&mut self, factors: impl IntoIterator<Item = ExprId>) -> ExprId {
        let mut coefficient = 1.0;
        let mut powers: BTreeMap<ExprId, i64> = BTreeMap::new();
        for factor in factors {
            self.collect_factor(factor, &mut coefficient, &mut powers);
        }
        if coefficient == 0.0 {
            return self.constant(0.0);
        }
        let mut operands = Vec::with_capacity(powers.len() + 1);
        let mut simplified = Vec::new();
        for (base, exponent) in powers {
            if exponent == 0 {
                continue;
            }
            let power = self.integer_power(base, exponent);
            match self.node(power) {
                Node::Pow(b, _) if *b == base => operands.push(power),
                _ if power == base => operands.push(power),
                // an identity changed the base (√a · √a = a): multiply it in again
                _ => simplified.push(power),
            }
        }
        if simplified.is_empty() {
            return self.finish_product(coefficient, operands);
        }
        let c = self.constant(coefficient);
        self.product(operands.into_iter().chain(simplified).chain([c]))
    }

    /// Multiplies `factor` into a product under construction.
    fn collect_factor(
        &mut self,
        factor: ExprId,
        coefficient: &mut f64,
        powers: &mut BTreeMap<ExprId, i64>,
    ) {
        match self.node(factor).clone() {
            Node::Const(c) if c.value() != 0.0 => *coefficient *= c.value(),
            Node::Const(_) => *coefficient = 0.0,
            Node::Mul(operands) => {
                for &operand in operands.iter() {
                    self.collect_factor(operand, coefficient, powers);
                }
            }
            Node::Pow(base, n) => *powers.entry(base).or_insert(0) += i64::from(n),
            _ => *powers.entry(factor).or_insert(0) += 1,
        }
    }

    /// Assembles `c · f₁ ⋯ fₙ` from collected factors.
    fn finish_product(&mut self, coefficient: f64, mut operands: Vec<ExprId>) -> ExprId {
        if operands.is_empty() {
            return self.constant(coefficient);
        }
        if coefficient == 1.0 && operands.len() == 1 {
            return operands[0];
        }
        if operands.len() == 1 {
            if let Node::Add(terms) = self.node(operands[0]).clone() {
                let scaled: Vec<ExprId> =
                    terms.iter().map(|&t| self.scale(coefficient, t)).collect();
                return self.sum(scaled);
            }
        }
        // Operands arrive ordered by base, which is canonical; the coefficient goes first.
        if coefficient != 1.0 {
            operands.insert(0, self.constant(coefficient));
        }
        self.intern(Node::Mul(operands.into()))
    }

    /// `baseⁿ`, as `powf` where `n` does not fit an `i32` (exact below 2⁵³).
    fn integer_power(&mut self, base: ExprId, n: i64) -> ExprId {
        match i32::try_from(n) {
            Ok(n) => self.pow(base, n),
            Err(_) => {
                let exponent = self.constant(n as f64);
                self.intern(Node::Call2(Func2::Powf, [base, exponent]))
            }
        }
    }

    /// `baseⁿ` for an integer `n`.
    pub fn pow(&mut self, base: ExprId, n: i32) -> ExprId {
        match n {
            0 => return self.constant(1.0),
            1 => return base,
            _ => {}
        }
        match self.node(base).clone() {
            Node::Const(c) => {
                let value = c.value().powi(n);
                if value.is_finite() {
                    return self.constant(value);
                }
            }
            Node::Pow(inner, m) => return self.integer_power(inner, i64::from(m) * i64::from(n)),
            Node::Mul(factors) => {
                let powered: Vec<ExprId> = factors.iter().map(|&f| self.pow(f, n)).collect();
                return self.product(powered);
            }
            _ => {}
        }
        if let Some(simplified) = identities::power(self, base, n) {
            return simplified;
        }
        self.intern(Node::Pow(base, n))
    }

    /// `f(a)`.
    pub fn call(&mut self, f: Func, a: ExprId) -> ExprId {
        if let Some(c) = self.as_constant(a) {
            let value = f.apply(c);
            if value.is_finite() {
                return self.constant(value);
            }
        }
        if let Some(simplified) = identities::call(self, f, a) {
            return simplified;
        }
        self.intern(Node::Call(f, a))
    }

    /// `f(a, b)`.
    pub fn call2(&mut self, f: Func2, a: ExprId, b: ExprId) -> ExprId {
        if let (Some(x), Some(y)) = (self.as_constant(a), self.as_constant(b)) {
            let value = f.apply(x, y);
            if value.is_finite() {
                return self.constant(value);
            }
        }
        if let Some(simplified) = identities::call2(self, f, a, b) {
            return simplified;
        }
        self.intern(Node::Call2(f, [a, b]))
    }

    /// `if a < b { then } else { otherwise }`.
    ///
    /// Differentiation and substitution go into both branches; emission evaluates the
    /// condition at run time.
    pub fn select(&mut self, a: ExprId, b: ExprId, then: ExprId, otherwise: ExprId) -> ExprId {
        if then == otherwise {
            return then;
        }
        if let (Some(x), Some(y)) = (self.as_constant(a), self.as_constant(b)) {
            return if x < y { then } else { otherwise };
        }
        self.intern(Node::Select([a, b, then, otherwise]))
    }

    /// `√(a² + b²)`: stored as a square root, so it shares and differentiates like one.
    pub fn hypot(&mut self, a: ExprId, b: ExprId) -> ExprId {
        let a2 = self.pow(a, 2);
        let b2 = self.pow(b, 2);
        let sum = self.add(a2, b2);
        self.call(Func::Sqrt, sum)
    }
}
