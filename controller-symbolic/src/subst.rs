//! Substitution of a variable by an expression.

use std::collections::HashMap;

use crate::node::{ExprId, Node, Symbol};
use crate::Arena;

impl Arena {
    /// `expr` with every occurrence of `var` replaced by `replacement`, rebuilt through the
    /// canonicalising constructors (so the result is simplified again).
    ///
    /// # Example
    ///
    /// ```
    /// use controller_symbolic::Arena;
    ///
    /// let mut arena = Arena::new();
    /// let (x, y) = (arena.var("x"), arena.var("y"));
    /// let x2 = arena.pow(x, 2);
    /// let minus_y = arena.neg(y);
    /// let result = arena.substitute(x2, arena.as_var(x).unwrap(), minus_y);
    /// assert_eq!(result, arena.pow(y, 2));
    /// ```
    pub fn substitute(&mut self, expr: ExprId, var: Symbol, replacement: ExprId) -> ExprId {
        self.substitute_all(expr, &[(var, replacement)])
    }

    /// `expr` with each variable of `pairs` replaced, simultaneously, by its expression.
    pub fn substitute_all(&mut self, expr: ExprId, pairs: &[(Symbol, ExprId)]) -> ExprId {
        let mut memo = HashMap::new();
        self.substitute_memo(expr, pairs, &mut memo)
    }

    fn substitute_memo(
        &mut self,
        expr: ExprId,
        pairs: &[(Symbol, ExprId)],
        memo: &mut HashMap<ExprId, ExprId>,
    ) -> ExprId {
        if let Some(&done) = memo.get(&expr) {
            return done;
        }
        let node = self.node(expr).clone();
        let mut children: Vec<ExprId> = Vec::with_capacity(node.children().len());
        for &child in node.children() {
            children.push(self.substitute_memo(child, pairs, memo));
        }
        let result = match node {
            Node::Var(s) => pairs
                .iter()
                .find(|(v, _)| *v == s)
                .map_or(expr, |&(_, r)| r),
            _ => self.rebuild(expr, &node, children),
        };
        memo.insert(expr, result);
        result
    }
}
