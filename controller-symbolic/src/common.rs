//! Common operands: the sub-sums and sub-products several sums (products) share, made
//! nodes so that emission computes each once — the `match_common_args` step of SymPy's
//! `cse`, on canonical n-ary nodes.

use std::collections::HashSet;

use crate::node::{ExprId, Node};
use crate::Arena;

/// A sum or a product, by the non-constant operands it is still written with.
struct Operands {
    is_sum: bool,
    /// The node whose operands these are.
    owner: ExprId,
    /// Sorted by id.
    members: Vec<ExprId>,
}

/// Groups for [`Emitter::share`](crate::Emitter::share): sums (products) of operands
/// shared by two or more of the sums (products) reachable from `roots`, chosen greedily
/// by the operations they save, `(size − 1) · (users − 1)`. Below the nodes of
/// `available` (computed elsewhere) nothing is searched; those that are sums or products
/// are applied first, as groups that cost nothing.
///
/// # Example
///
/// ```
/// use controller_symbolic::{common_operands, Arena, OpCount};
///
/// let mut arena = Arena::new();
/// let [a, b, c, d] = ["a", "b", "c", "d"].map(|name| arena.var(name));
/// let abc = arena.product([a, b, c]);
/// let abd = arena.product([a, b, d]);
/// let roots = [abc, abd];
/// let groups = common_operands(&mut arena, &roots, &[]);
/// assert_eq!(groups, vec![arena.product([a, b])]); // t0 = a * b; t0 * c, t0 * d
/// ```
pub fn common_operands(arena: &mut Arena, roots: &[ExprId], available: &[ExprId]) -> Vec<ExprId> {
    let stop: HashSet<ExprId> = available.iter().copied().collect();
    let order = arena.reachable_until(roots, |id| stop.contains(&id));
    let mut sets: Vec<Operands> = order
        .iter()
        .filter(|id| !stop.contains(id))
        .filter_map(|&id| operands_of(arena, id))
        .collect();
    // a seed stands for exactly its operands: not one with a constant of its own
    let mut seeds: Vec<Operands> = available
        .iter()
        .filter_map(|&id| operands_of(arena, id))
        .filter(|seed| {
            seed.members.len() >= 2 && seed.members.len() == arena.node(seed.owner).children().len()
        })
        .collect();
    seeds.sort_by_key(|seed| std::cmp::Reverse(seed.members.len()));
    for seed in &seeds {
        substitute(&mut sets, seed.is_sum, &seed.members, seed.owner);
    }
    let mut rejected = HashSet::new();
    let mut groups = Vec::new();
    // the search ends where no two sets share two operands; as a guard against a cycle
    // of equal savings, it is bounded by the number of operands
    let mut budget: usize = sets.iter().map(|set| set.members.len()).sum();
    while let Some((is_sum, members)) = best_shared(&sets, &rejected) {
        if budget == 0 {
            break;
        }
        budget -= 1;
        let Some(group) = arena
            .group(is_sum, &members)
            .filter(|&group| substitute(&mut sets, is_sum, &members, group) > 0)
        else {
            rejected.insert(members);
            continue;
        };
        if !sets.iter().any(|set| set.owner == group) {
            sets.push(Operands {
                is_sum,
                owner: group,
                members,
            });
        }
        groups.push(group);
    }
    groups
}

impl Arena {
    /// The sum (`is_sum`) or product of `operands`, if the constructors keep it as
    /// exactly those operands (they may simplify): only such a node can stand for them
    /// in a larger sum or product (see [`Emitter::share`](crate::Emitter::share)).
    pub fn group(&mut self, is_sum: bool, operands: &[ExprId]) -> Option<ExprId> {
        let group = if is_sum {
            self.sum(operands.iter().copied())
        } else {
            self.product(operands.iter().copied())
        };
        let mut built = self.node(group).children().to_vec();
        built.sort_unstable();
        let mut wanted = operands.to_vec();
        wanted.sort_unstable();
        (built == wanted).then_some(group)
    }
}

/// The non-constant operands of `id`, if it is a sum or a product.
fn operands_of(arena: &Arena, id: ExprId) -> Option<Operands> {
    let (is_sum, operands) = match arena.node(id) {
        Node::Add(operands) => (true, operands),
        Node::Mul(operands) => (false, operands),
        _ => return None,
    };
    let mut members: Vec<ExprId> = operands
        .iter()
        .copied()
        .filter(|&operand| arena.as_constant(operand).is_none())
        .collect();
    members.sort_unstable();
    Some(Operands {
        is_sum,
        owner: id,
        members,
    })
}

/// In every set of the kind that holds all of `members` (but `group`'s own), `group` in
/// their place; returns how many sets changed.
fn substitute(sets: &mut [Operands], is_sum: bool, members: &[ExprId], group: ExprId) -> usize {
    let mut changed = 0;
    for set in sets
        .iter_mut()
        .filter(|set| set.is_sum == is_sum && set.owner != group)
    {
        if contains_all(&set.members, members) {
            set.members.retain(|member| !members.contains(member));
            let at = set.members.partition_point(|&member| member < group);
            set.members.insert(at, group);
            changed += 1;
        }
    }
    changed
}

/// The shared operands that save the most operations, if any pair of sets shares two.
fn best_shared(sets: &[Operands], rejected: &HashSet<Vec<ExprId>>) -> Option<(bool, Vec<ExprId>)> {
    let mut best: Option<(usize, bool, Vec<ExprId>)> = None;
    for (i, first) in sets.iter().enumerate() {
        for second in sets[i + 1..].iter().filter(|s| s.is_sum == first.is_sum) {
            let shared = intersection(&first.members, &second.members);
            if shared.len() < 2 || rejected.contains(&shared) {
                continue;
            }
            let users = sets
                .iter()
                .filter(|set| {
                    set.is_sum == first.is_sum
                        && set.members.len() >= shared.len()
                        && contains_all(&set.members, &shared)
                })
                .count();
            // each user but one saves the operations of the group: where the group is
            // a node already computed, that one is the group itself
            let saved = (shared.len() - 1) * (users - 1);
            if saved > 0 && best.as_ref().map_or(true, |(most, ..)| saved > *most) {
                best = Some((saved, first.is_sum, shared));
            }
        }
    }
    best.map(|(_, is_sum, shared)| (is_sum, shared))
}

fn intersection(a: &[ExprId], b: &[ExprId]) -> Vec<ExprId> {
    a.iter()
        .copied()
        .filter(|x| b.binary_search(x).is_ok())
        .collect()
}

fn contains_all(set: &[ExprId], members: &[ExprId]) -> bool {
    members.iter().all(|m| set.binary_search(m).is_ok())
}
