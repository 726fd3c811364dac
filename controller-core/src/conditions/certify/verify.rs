//! The certificate checker: far simpler than the search. It re-evaluates every box with
//! the same interval functions, checks each enclosure proves the rule, and checks that
//! the boxes tile the set exactly (by retracing the bisections).

use super::certificate::{BoxEntry, Certificate, Entry};
use super::quantity::{angle_quantity, enclose_state, Rule};
use super::search::Cell;
use super::sets;
use super::CERTIFIED;
use crate::conditions::Region;
use crate::enclosed::Enclosed;
use crate::number::Interval;

/// Checks `certificate` for `sys` on `regions`: every certified condition present, each
/// entry's set one of the condition's sets, tiled exactly by its boxes, and each box's
/// enclosure, evaluated anew, proving the rule. The number of boxes checked.
///
/// # Errors
///
/// The first entry that fails, and why.
pub fn verify<S: Enclosed>(
    sys: &S,
    regions: &[Region],
    certificate: &Certificate,
) -> Result<usize, String> {
    for condition in CERTIFIED {
        if !certificate
            .conditions
            .iter()
            .any(|e| e.tag == condition.tag())
        {
            return Err(format!("no entry for `{}`", condition.tag()));
        }
    }
    let mut boxes = 0;
    for entry in &certificate.conditions {
        let at = format!(
            "`{}` of `{}` on {}",
            entry.quantity, entry.tag, entry.set.description
        );
        boxes += match entry.coordinates.as_str() {
            "xi" => verify_states(sys, regions, entry),
            "alpha_beta" => verify_angles(sys, entry),
            other => Err(format!("unknown coordinates `{other}`")),
        }
        .map_err(|why| format!("{at}: {why}"))?;
    }
    Ok(boxes)
}

fn verify_states<S: Enclosed>(sys: &S, regions: &[Region], entry: &Entry) -> Result<usize, String> {
    let set = Cell::<3>::from_entry(&entry.set.lo, &entry.set.hi)?;
    let known = regions.iter().any(|region| {
        set == sets::region_cell(region) || set == sets::target_line(region, sys.target())
    });
    if !known {
        return Err("the set is neither a `check` region nor the line x* = 0".to_owned());
    }
    let evaluate = |cell: &Cell<3>| enclose_state(sys, &entry.quantity, cell.intervals());
    let width = entry.set.tube.unwrap_or(0.0);
    for excluded in &entry.excluded {
        if entry.set.tube.is_none() || !sets::in_tube(&excluded.cell(), sys.target(), width) {
            return Err(format!(
                "the excluded box {} is not in the tube",
                excluded.describe()
            ));
        }
    }
    verify_boxes(entry, set, &evaluate, |_, _| false)
}

fn verify_angles<S: Enclosed>(sys: &S, entry: &Entry) -> Result<usize, String> {
    let set = Cell::<2>::from_entry(&entry.set.lo, &entry.set.hi)?;
    let cells = sets::angle_cells(sys.omega());
    let Some(&(branch, _)) = cells.iter().find(|(_, cell)| *cell == set) else {
        return Err("the set is not a box of Ω ∪ Ω′ × Ω".to_owned());
    };
    if !entry.excluded.is_empty() {
        return Err("a set of angles excludes nothing".to_owned());
    }
    let evaluate = |cell: &Cell<2>| angle_quantity(sys, &entry.quantity, cell.intervals());
    let across = |cell: &Cell<2>, b: &BoxEntry| {
        let dbeta = sys
            .angle_quantities(cell.intervals()[0], cell.intervals()[1])
            .gamma_dbeta;
        entry.rule == Rule::OffDiagonal
            && sets::meets_diagonal(branch, cell)
            && Rule::NonZero.holds(dbeta)
            && b.gamma_dbeta.is_some()
    };
    verify_boxes(entry, set, &evaluate, across)
}

/// The tiling, and every box's fresh enclosure against the rule (or `alternative`).
fn verify_boxes<const D: usize>(
    entry: &Entry,
    set: Cell<D>,
    evaluate: &dyn Fn(&Cell<D>) -> Option<Interval>,
    alternative: impl Fn(&Cell<D>, &BoxEntry) -> bool,
) -> Result<usize, String> {
    let cells: Vec<Cell<D>> = entry
        .boxes
        .iter()
        .chain(&entry.excluded)
        .map(|b| Cell::from_entry(&b.lo, &b.hi))
        .collect::<Result<_, _>>()?;
    if !tiles(set, &cells) {
        return Err("the boxes do not tile the set".to_owned());
    }
    let mut sign = None;
    for b in &entry.boxes {
        let cell = b.cell::<D>();
        let fresh =
            evaluate(&cell).ok_or_else(|| format!("unknown quantity `{}`", entry.quantity))?;
        let [lo, hi] = b.enclosure;
        if !(lo <= fresh.lo() && fresh.hi() <= hi) {
            return Err(format!(
                "on {}, {} ∈ {fresh}, not within the enclosure [{lo}, {hi}] given",
                b.describe(),
                entry.quantity
            ));
        }
        if !(entry.rule.holds(fresh) || alternative(&cell, b)) {
            return Err(format!(
                "on {}, {} ∈ {fresh} does not prove {:?}",
                b.describe(),
                entry.quantity,
                entry.rule
            ));
        }
        if entry.rule == Rule::OneSign
            && *sign.get_or_insert(fresh.is_positive()) != fresh.is_positive()
        {
            return Err(format!("the sign changes on {}", b.describe()));
        }
    }
    Ok(entry.boxes.len())
}

/// Whether `cells` tile `set` exactly: `set` itself, or the two halves of a bisection of
/// it along some axis, each tiled by the cells on its side.
fn tiles<const D: usize>(set: Cell<D>, cells: &[Cell<D>]) -> bool {
    if let [only] = cells {
        return *only == set;
    }
    (0..D).any(|axis| {
        let [lower, upper] = set.split(axis);
        let cut = lower.hi[axis];
        let (below, above): (Vec<Cell<D>>, Vec<Cell<D>>) =
            cells.iter().partition(|cell| cell.hi[axis] <= cut);
        !below.is_empty()
            && !above.is_empty()
            && above.iter().all(|cell| cell.lo[axis] >= cut)
            && tiles(lower, &below)
            && tiles(upper, &above)
    })
}

impl<const D: usize> Cell<D> {
    /// A cell of `D` coordinates from a certificate's corners.
    fn from_entry(lo: &[f64], hi: &[f64]) -> Result<Self, String> {
        if lo.len() != D || hi.len() != D || !lo.iter().zip(hi).all(|(l, h)| l <= h) {
            return Err(format!(
                "a box needs {D} ordered coordinates, found {lo:?}, {hi:?}"
            ));
        }
        Ok(Cell {
            lo: core::array::from_fn(|i| lo[i]),
            hi: core::array::from_fn(|i| hi[i]),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cell(lo: [f64; 2], hi: [f64; 2]) -> Cell<2> {
        Cell { lo, hi }
    }

    #[test]
    fn bisections_tile_and_a_gap_or_an_overlap_does_not() {
        let set = cell([0.0, 0.0], [1.0, 1.0]);
        let [left, right] = set.split(0);
        let [low, high] = right.split(1);
        assert!(tiles(set, &[left, low, high]));
        assert!(!tiles(set, &[left, low]));
        assert!(!tiles(set, &[left, low, high, high]));
        let shifted = cell([0.5, 0.5], [1.0, 1.0 + 1e-12]);
        assert!(!tiles(set, &[left, low, shifted]));
    }
}
