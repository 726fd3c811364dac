//! Controller constants: the parts of the law that depend on the target and the gains
//! alone (1/c or k2/c, cot 2β0, …), computed once by `new` and read by every call.

use controller_symbolic::{Arena, ExprId, Node};

/// The controller constants of `roots`, where `is_parameter` tells the variables fixed
/// by `new`: each largest compound node of parameters that a node of the state uses,
/// and, for a sum (product) of the state, the sum (product) of its parameter operands
/// when they are two or more.
pub(crate) fn controller_constants(
    arena: &mut Arena,
    roots: &[ExprId],
    is_parameter: impl Fn(ExprId) -> bool,
) -> Vec<ExprId> {
    let order = arena.reachable(roots);
    let fixed = fixed_nodes(arena, &order, is_parameter);
    let mut constants: Vec<ExprId> = roots
        .iter()
        .copied()
        .filter(|&root| fixed[root.index()] && worth_storing(arena, root))
        .collect();
    for &id in order.iter().filter(|id| !fixed[id.index()]) {
        let node = arena.node(id).clone();
        let parameters: Vec<ExprId> = node
            .children()
            .iter()
            .copied()
            .filter(|&child| fixed[child.index()] && arena.as_constant(child).is_none())
            .collect();
        let group = match node {
            Node::Add(_) | Node::Mul(_) if parameters.len() >= 2 => {
                arena.group(matches!(node, Node::Add(_)), &parameters)
            }
            _ => None,
        };
        match group {
            Some(group) => constants.push(group),
            None => constants.extend(parameters.into_iter().filter(|&p| worth_storing(arena, p))),
        }
    }
    constants.sort_unstable();
    constants.dedup();
    constants
}

/// For each node of `order` (children first), whether it depends on parameters and
/// constants alone.
fn fixed_nodes(
    arena: &Arena,
    order: &[ExprId],
    is_parameter: impl Fn(ExprId) -> bool,
) -> Vec<bool> {
    let mut fixed = vec![false; order.last().map_or(0, |id| id.index() + 1)];
    for &id in order {
        fixed[id.index()] = match arena.node(id) {
            Node::Const(_) => true,
            Node::Var(_) => is_parameter(id),
            node => node.children().iter().all(|child| fixed[child.index()]),
        };
    }
    fixed
}

/// Whether a fixed node costs something per call: not a leaf, nor a negated one (−d is
/// written as a subtraction, for nothing).
fn worth_storing(arena: &Arena, id: ExprId) -> bool {
    match arena.node(id) {
        Node::Const(_) | Node::Var(_) => false,
        Node::Mul(operands) => {
            !(operands.len() == 2 && arena.as_constant(operands[0]) == Some(-1.0))
        }
        _ => true,
    }
}
