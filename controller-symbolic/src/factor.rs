//! Factoring sums: a factor several terms share, taken out of them — `a·b + a·c + d` as
//! `a·(b + c) + d`, one multiplication fewer per term but one — and like terms collected
//! again inside (`t + t·(8 + 2q) + 4q·t = t·(9 + 6q)`).

use std::collections::HashMap;

use crate::node::{ExprId, Node};
use crate::Arena;

impl Arena {
    /// `roots` rebuilt with every sum factored: repeatedly, the factor most of its terms
    /// share (two at least) taken out of them. An identity wherever both sides are
    /// defined; it changes rounding, not values.
    ///
    /// # Example
    ///
    /// ```
    /// use controller_symbolic::Arena;
    ///
    /// let mut arena = Arena::new();
    /// let [a, b, c, d] = ["a", "b", "c", "d"].map(|name| arena.var(name));
    /// let (ab, ac) = (arena.mul(a, b), arena.mul(a, c));
    /// let sum = arena.sum([ab, ac, d]);
    /// let [factored] = arena.factor_sums(&[sum])[..] else { panic!() };
    /// assert_eq!(arena.print(factored), "d + a * (b + c)");
    /// ```
    pub fn factor_sums(&mut self, roots: &[ExprId]) -> Vec<ExprId> {
        let mut memo = HashMap::new();
        roots
            .iter()
            .map(|&root| self.factor_memo(root, &mut memo))
            .collect()
    }

    fn factor_memo(&mut self, id: ExprId, memo: &mut HashMap<ExprId, ExprId>) -> ExprId {
        if let Some(&done) = memo.get(&id) {
            return done;
        }
        let node = self.node(id).clone();
        let children: Vec<ExprId> = node
            .children()
            .iter()
            .map(|&child| self.factor_memo(child, memo))
            .collect();
        let rebuilt = match node {
            Node::Add(_) => {
                let sum = self.sum(children);
                self.factor_sum(sum)
            }
            _ => self.rebuild(id, &node, children),
        };
        memo.insert(id, rebuilt);
        rebuilt
    }

    /// `sum` with the factor most of its terms share taken out of them, then the same
    /// for the rest and for what is left inside.
    fn factor_sum(&mut self, sum: ExprId) -> ExprId {
        let Node::Add(terms) = self.node(sum).clone() else {
            return sum;
        };
        let Some(factor) = self.most_shared_factor(&terms) else {
            return sum;
        };
        let (with, mut without): (Vec<ExprId>, Vec<ExprId>) = terms
            .iter()
            .partition(|&&term| self.factors(term).contains(&factor));
        let mut quotients: Vec<ExprId> = with
            .iter()
            .map(|&term| {
                let rest: Vec<ExprId> = self
                    .operands(term)
                    .into_iter()
                    .filter(|&operand| operand != factor)
                    .collect();
                self.product(rest)
            })
            .collect();
        // the factor's own terms, flattened into this sum, are the factor times one
        if let Some(own) = self.terms_within(factor, &without) {
            without.retain(|term| !own.contains(term));
            quotients.push(self.constant(1.0));
        }
        let inner = self.sum(quotients);
        let inner = self.factor_sum(inner);
        let taken = self.mul(factor, inner);
        let outer = self.sum(without.into_iter().chain([taken]));
        // fewer terms than before: this ends
        self.factor_sum(outer)
    }

    /// The non-constant factor that the most of `terms` have (two at least; a sum whose
    /// terms are all among them has itself), the last of those in id order: the most
    /// compound.
    fn most_shared_factor(&self, terms: &[ExprId]) -> Option<ExprId> {
        let mut counts: HashMap<ExprId, usize> = HashMap::new();
        for &term in terms {
            for factor in self.factors(term) {
                *counts.entry(factor).or_default() += 1;
            }
        }
        for (&factor, count) in counts.iter_mut() {
            if self.terms_within(factor, terms).is_some() {
                *count += 1;
            }
        }
        counts
            .into_iter()
            .filter(|&(_, count)| count >= 2)
            .max_by_key(|&(factor, count)| (count, factor))
            .map(|(factor, _)| factor)
    }

    /// The terms of `factor`, if it is a sum whose terms are all among `terms`.
    fn terms_within(&self, factor: ExprId, terms: &[ExprId]) -> Option<Vec<ExprId>> {
        match self.node(factor) {
            Node::Add(own) if own.iter().all(|term| terms.contains(term)) => Some(own.to_vec()),
            _ => None,
        }
    }

    /// The operands of a product, or the term itself.
    fn operands(&self, term: ExprId) -> Vec<ExprId> {
        match self.node(term) {
            Node::Mul(operands) => operands.to_vec(),
            _ => vec![term],
        }
    }

    /// The non-constant factors of a term.
    fn factors(&self, term: ExprId) -> Vec<ExprId> {
        let mut factors = self.operands(term);
        factors.retain(|&factor| self.as_constant(factor).is_none());
        factors
    }
}
