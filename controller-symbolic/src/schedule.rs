//! Which nodes of a DAG are bound to a name when it is written out.

use std::collections::HashMap;

use crate::node::{ExprId, Node};
use crate::Arena;

/// How shared nodes are written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Binding {
    /// Every compound node used more than once is bound once (emitted code, listings).
    Shared,
    /// Nothing is bound: each expression is written out in full (readable printing).
    Inline,
}

/// The nodes reachable from some roots, in topological order, which are bound, and how
/// sums and products are regrouped to reuse smaller ones.
#[derive(Debug)]
pub(crate) struct Schedule {
    order: Vec<ExprId>,
    bound: Vec<bool>,
    known: Vec<bool>,
    /// Operands a sum or product is written with, where they differ from its own: a
    /// smaller sum (product) whose operands are among its operands stands for them.
    regrouped: HashMap<ExprId, Vec<ExprId>>,
}

impl Schedule {
    pub(crate) fn new(arena: &Arena, roots: &[ExprId], binding: Binding) -> Self {
        Self::with_known(arena, roots, binding, &[])
    }

    /// A schedule in which the nodes flagged in `known` (indexed by id) are already
    /// available by name: they and what lies below them are not written again.
    pub(crate) fn with_known(
        arena: &Arena,
        roots: &[ExprId],
        binding: Binding,
        known: &[bool],
    ) -> Self {
        let is_known = |id: ExprId| known.get(id.index()).copied().unwrap_or(false);
        let order = arena.reachable_until(roots, is_known);
        let size = order.last().map_or(0, |id| id.index() + 1);
        let known: Vec<bool> = (0..size).map(|i| is_known(ExprId(i as u32))).collect();
        let mut bound = vec![false; size];
        let mut regrouped = HashMap::new();
        if binding == Binding::Shared {
            regrouped = regroup(arena, &order, &known);
            let uses = count_uses(arena, &order, roots, &known, &regrouped);
            for &id in order.iter().filter(|id| !known[id.index()]) {
                let node = arena.node(id);
                bound[id.index()] =
                    matches!(node, Node::Select(_)) || (uses[id.index()] > 1 && !is_leaf(node));
            }
        }
        Schedule {
            order,
            bound,
            known,
            regrouped,
        }
    }

    /// The power `(b, k)` a power node `id` is written as, `bᵏ`: its own base and exponent,
    /// or an earlier power of the same base it is a power of (`x⁴ = (x²)²`, `x⁻² = 1/x²`).
    pub(crate) fn power(&self, arena: &Arena, id: ExprId) -> (ExprId, i32) {
        power_of(arena, &self.regrouped, id)
    }

    /// The operands `id` is written with: its own, or its regrouping.
    pub(crate) fn operands<'a>(&'a self, arena: &'a Arena, id: ExprId) -> &'a [ExprId] {
        self.regrouped
            .get(&id)
            .map_or_else(|| arena.node(id).children(), Vec::as_slice)
    }

    /// Whether `id` gets a `let` binding in this schedule.
    pub(crate) fn is_bound(&self, id: ExprId) -> bool {
        self.bound[id.index()]
    }

    /// Whether `id` is written by a name of its own: bound here or known from before.
    pub(crate) fn is_opaque(&self, id: ExprId) -> bool {
        self.bound[id.index()] || self.known[id.index()]
    }

    /// Whether `id` is written by name: bound here, known from before, or a leaf.
    pub(crate) fn is_named(&self, arena: &Arena, id: ExprId) -> bool {
        self.bound[id.index()] || self.known[id.index()] || is_leaf(arena.node(id))
    }

    /// The bound nodes, each after every node it depends on.
    pub(crate) fn bound_nodes(&self) -> impl Iterator<Item = ExprId> + '_ {
        self.order.iter().copied().filter(|id| self.is_bound(*id))
    }
}

/// Whether a node is written as itself (a name or a literal), never bound.
pub(crate) fn is_leaf(node: &Node) -> bool {
    matches!(node, Node::Const(_) | Node::Var(_))
}

/// How many times each node is written: once per parent and once per root, and once per
/// repetition where a small power `b²`, `b³` is written as `b * b`, `b * b * b`.
fn count_uses(
    arena: &Arena,
    order: &[ExprId],
    roots: &[ExprId],
    known: &[bool],
    regrouped: &HashMap<ExprId, Vec<ExprId>>,
) -> Vec<u32> {
    let mut uses = vec![0u32; order.last().map_or(0, |id| id.index() + 1)];
    for &root in roots {
        uses[root.index()] += 1;
    }
    for &id in order.iter().filter(|id| !known[id.index()]) {
        let node = arena.node(id);
        let children = regrouped.get(&id).map_or(node.children(), Vec::as_slice);
        for child in children {
            uses[child.index()] += 1;
        }
        if let Node::Pow(..) = node {
            let (base, n) = power_of(arena, regrouped, id);
            if crate::form::is_small_power(n.unsigned_abs()) {
                uses[base.index()] += n.unsigned_abs() - 1;
            }
        }
    }
    uses
}

/// For each sum (product) of `order`, the largest earlier sums (products) of `order`
/// whose operands are all among its own, taken greedily: `a + b + c` is written `t + c`
/// when `t = a + b` is computed anyway. A group has no constant operand (it would bring
/// its constant along); the regrouped node keeps its own.
fn regroup(arena: &Arena, order: &[ExprId], known: &[bool]) -> HashMap<ExprId, Vec<ExprId>> {
    let groups: Vec<(ExprId, &[ExprId])> = order
        .iter()
        .filter_map(|&id| match arena.node(id) {
            Node::Add(operands) | Node::Mul(operands)
                if arena.as_constant(operands[0]).is_none() =>
            {
                Some((id, &operands[..]))
            }
            _ => None,
        })
        .collect();
    let mut regrouped = HashMap::new();
    for &id in order.iter().filter(|id| !known[id.index()]) {
        if let Some(power) = earlier_power(arena, order, id) {
            regrouped.insert(id, vec![power]);
            continue;
        }
        let (Node::Add(operands) | Node::Mul(operands)) = arena.node(id) else {
            continue;
        };
        let kind = core::mem::discriminant(arena.node(id));
        let (constant, mut rest) = match arena.as_constant(operands[0]) {
            Some(_) => (Some(operands[0]), operands[1..].to_vec()),
            None => (None, operands.to_vec()),
        };
        let mut taken = Vec::new();
        while let Some(&(group, members)) = groups
            .iter()
            .filter(|(other, members)| {
                // an earlier node, so that id order stays an order of dependence
                *other < id
                    && core::mem::discriminant(arena.node(*other)) == kind
                    && members.len() < operands.len()
                    && members.iter().all(|m| rest.contains(m))
            })
            .max_by_key(|(_, members)| members.len())
        {
            rest.retain(|operand| !members.contains(operand));
            taken.push(group);
        }
        if !taken.is_empty() {
            regrouped.insert(id, constant.into_iter().chain(taken).chain(rest).collect());
        }
    }
    regrouped
}

/// The earlier power `b^m` of `order` that `id = bⁿ` is a power of (m divides n, |m| > 1),
/// the largest such.
fn earlier_power(arena: &Arena, order: &[ExprId], id: ExprId) -> Option<ExprId> {
    let &Node::Pow(base, n) = arena.node(id) else {
        return None;
    };
    order
        .iter()
        .take_while(|other| **other < id)
        .filter_map(|&other| match *arena.node(other) {
            Node::Pow(b, m) if b == base && m.abs() > 1 && m != n && n % m == 0 => Some((other, m)),
            _ => None,
        })
        .max_by_key(|(_, m)| m.abs())
        .map(|(other, _)| other)
}

/// `(b, k)` with `id = bᵏ` as written: through its regrouping, if any.
fn power_of(arena: &Arena, regrouped: &HashMap<ExprId, Vec<ExprId>>, id: ExprId) -> (ExprId, i32) {
    let &Node::Pow(base, n) = arena.node(id) else {
        unreachable!("not a power")
    };
    match regrouped.get(&id).map(Vec::as_slice) {
        Some(&[earlier]) => match *arena.node(earlier) {
            Node::Pow(_, m) => (earlier, n / m),
            _ => (base, n),
        },
        _ => (base, n),
    }
}
