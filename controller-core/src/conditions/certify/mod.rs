//! Certified conditions: each quantity a condition bounds is enclosed over boxes by
//! interval arithmetic on the declaration's own expressions ([`Enclosed`]), and a branch
//! and bound ends in a proof (a tiling of the set, every box's enclosure excluding the
//! forbidden value), a refutation (a witness point, or two points of certified
//! opposite signs), or "undecided within the budget", which fails too.
//!
//! | tag | quantity | set | rule |
//! |---|---|---|---|
//! | a3 | `g11`, `g_star_norm` | region | one sign; positive |
//! | a4 | `g_star_dxi1_norm` | region, and the line x* = 0 | positive |
//! | rank | `lie_bracket_det` | region, and the line x* = 0 | one sign |
//! | alpha_in_omega_or_opposite | `alpha_gap_clearance` | region minus the tube around x* = 0 | nonnegative: α in the closure of Ω ∪ Ω′ |
//! | beta_in_omega | `beta_omega_clearance` | region | positive: β = arg g*2 in Ω |
//! | a6 | `gamma` | Ω ∪ Ω′ × Ω clear of the ends | nonzero off the diagonal, ∂γ/∂β ≠ 0 across it |
//! | a7 | `gamma_dalpha`, `gamma_dbeta` | each part of Ω ∪ Ω′ × Ω | one sign |
//! | a9 | `gamma_dalpha`, `gamma_dbeta` | Ω ∪ Ω′ × Ω | finite |
//! | a10 | the three second partials | Ω ∪ Ω′ × Ω | finite |

mod certificate;
mod quantity;
mod search;
mod sets;
mod verify;

pub use certificate::{BoxEntry, Certificate, Entry, SetEntry};
pub use quantity::{
    alpha_gap_clearance, angle_quantity, beta_omega_clearance, enclose_state, state_quantity, Rule,
    ANGLE_QUANTITIES, STATE_QUANTITIES,
};
pub use search::Cell;
pub use sets::TUBE_WIDTH;
pub use verify::verify;

use super::report::{violation, Num, Report, Violation};
use super::sampling::Region;
use super::Condition;
use crate::angle::Branch;
use crate::enclosed::Enclosed;
use crate::number::Interval;
use search::{Decision, Outcome, Search, Witness, BUDGET};

/// The conditions proved by branch and bound; the others are checked by sampling.
pub const CERTIFIED: [Condition; 9] = [
    Condition::A3,
    Condition::A4,
    Condition::Rank,
    Condition::AlphaInOmegaOrOpposite,
    Condition::BetaInOmega,
    Condition::A6,
    Condition::A7,
    Condition::A9,
    Condition::A10,
];

/// The certificate entries proving `condition` for `sys` on `regions`, or the
/// violation (a witness, or undecided within the budget) naming the quantity, the box
/// or point and the enclosure. `None` for a condition that is not certified.
pub fn certify<S: Enclosed>(
    condition: Condition,
    sys: &S,
    regions: &[Region],
) -> Option<Result<Vec<Entry>, Violation>> {
    let mut entries = Vec::new();
    let tag = condition.tag();
    let mut state = |quantity: &'static str, rule: Rule, what: Set3| -> Result<(), Violation> {
        for region in regions {
            let (cell, description, tube) = match what {
                Set3::Region => (sets::region_cell(region), format!("region {region}"), None),
                Set3::Line => {
                    let line = sets::target_line(region, sys.target());
                    (
                        line,
                        format!("the line x* = 0 through ξd, ξ1 over {region}"),
                        None,
                    )
                }
                Set3::RegionMinusTube => {
                    let width = sets::tube_width(region);
                    let description = format!(
                        "region {region} minus the tube |x2|, |x3| ≤ {width:e} around x* = 0"
                    );
                    (sets::region_cell(region), description, Some(width))
                }
            };
            let entry = state_search(sys, tag, quantity, rule, cell, description, tube)?;
            entries.push(entry);
        }
        Ok(())
    };
    let outcome = match condition {
        Condition::A3 => state("g11", Rule::OneSign, Set3::Region)
            .and_then(|()| state("g_star_norm", Rule::Positive, Set3::Region)),
        Condition::A4 => state("g_star_dxi1_norm", Rule::Positive, Set3::Region)
            .and_then(|()| state("g_star_dxi1_norm", Rule::Positive, Set3::Line)),
        Condition::Rank => state("lie_bracket_det", Rule::OneSign, Set3::Region)
            .and_then(|()| state("lie_bracket_det", Rule::OneSign, Set3::Line)),
        Condition::AlphaInOmegaOrOpposite => state(
            "alpha_gap_clearance",
            Rule::NonNegative,
            Set3::RegionMinusTube,
        ),
        Condition::BetaInOmega => state("beta_omega_clearance", Rule::Positive, Set3::Region),
        Condition::A6 => angle(sys, &mut entries, tag, &["gamma"], Rule::OffDiagonal),
        Condition::A7 => angle(
            sys,
            &mut entries,
            tag,
            &["gamma_dalpha", "gamma_dbeta"],
            Rule::OneSign,
        ),
        Condition::A9 => angle(
            sys,
            &mut entries,
            tag,
            &["gamma_dalpha", "gamma_dbeta"],
            Rule::Finite,
        ),
        Condition::A10 => angle(
            sys,
            &mut entries,
            tag,
            &[
                "gamma_dalpha_dalpha",
                "gamma_dalpha_dbeta",
                "gamma_dbeta_dbeta",
            ],
            Rule::Finite,
        ),
        _ => return None,
    };
    Some(outcome.map(|()| entries))
}

/// A report of a proof: the number of boxes, and the least magnitude each nonzero
/// quantity is proved to keep (a lower bound such as A3's M1).
pub fn report(condition: Condition, entries: &[Entry]) -> Report {
    let boxes = entries.iter().map(|e| e.boxes.len()).sum();
    let mut report = Report::new(assumption(condition), boxes);
    report.proved = true;
    if let Some(width) = entries.iter().filter_map(|e| e.set.tube).reduce(f64::max) {
        report = report.with("half-width of the tube around x* = 0 left out", width);
    }
    for entry in entries
        .iter()
        .filter(|e| matches!(e.rule, Rule::OneSign | Rule::NonZero | Rule::Positive))
    {
        let least = entry
            .boxes
            .iter()
            .map(|b| b.enclosure[0].abs().min(b.enclosure[1].abs()))
            .fold(f64::INFINITY, f64::min);
        if let Some(label) = proved_bound(&entry.quantity) {
            let known = report.bound(label).unwrap_or(f64::INFINITY);
            report.bounds.retain(|b| b.name != label);
            report = report.with(label, least.min(known));
        }
    }
    report
}

/// The assumption as violations and reports name it (`A3`, `rank`, `(48)`).
fn assumption(condition: Condition) -> &'static str {
    match condition {
        Condition::A3 => "A3",
        Condition::A4 => "A4",
        Condition::A6 => "A6",
        Condition::A7 => "A7",
        Condition::A9 => "A9",
        Condition::A10 => "A10",
        Condition::Rank => "rank",
        Condition::BetaInOmega => "β ∈ Ω",
        _ => "α ∈ Ω ∪ Ω′ (48)",
    }
}

/// How a report names the least magnitude proved of `quantity`.
fn proved_bound(quantity: &str) -> Option<&'static str> {
    Some(match quantity {
        "g11" => "proved min |g11|",
        "g_star_norm" => "proved min ‖g*2‖",
        "g_star_dxi1_norm" => "proved min ‖∂g*2/∂ξ1‖",
        "beta_omega_clearance" => "proved min clearance of g*2 inside Ω",
        "lie_bracket_det" => "proved min |det[g1, g2, [g1, g2]]|",
        "gamma_dalpha" => "proved min |∂γ/∂α|",
        "gamma_dbeta" => "proved min |∂γ/∂β|",
        _ => return None,
    })
}

/// Which state set a search runs on.
#[derive(Clone, Copy)]
enum Set3 {
    Region,
    Line,
    RegionMinusTube,
}

/// One search of a state quantity on `cell`, as a certificate entry or the violation.
fn state_search<S: Enclosed>(
    sys: &S,
    tag: &'static str,
    quantity: &'static str,
    rule: Rule,
    cell: Cell<3>,
    description: String,
    tube: Option<f64>,
) -> Result<Entry, Violation> {
    let target = sys.target();
    let enclosure =
        |xi: &[Interval; 3]| enclose_state(sys, quantity, *xi).unwrap_or(Interval::ENTIRE);
    let decide = |cell: &Cell<3>, e: Interval| match tube {
        Some(width) if sets::in_tube(cell, target, width) => Decision::Excluded,
        _ if rule.holds(e) => Decision::Holds(e),
        _ => Decision::Open(e),
    };
    let search = Search {
        enclosure: &enclosure,
        axes: quantity::state_support(sys, quantity),
        decide: &decide,
        one_sign: rule == Rule::OneSign,
        breaks: &|e| rule.broken_by(e),
    };
    let outcome = search.run(cell);
    let set = SetEntry::new(&cell, description, tube);
    finish(tag, quantity, rule, "xi", set, outcome)
}

/// The searches of angle quantities on every box of Ω ∪ Ω′ × Ω (a one-sign rule on each
/// part separately).
fn angle<S: Enclosed>(
    sys: &S,
    entries: &mut Vec<Entry>,
    tag: &'static str,
    quantities: &[&'static str],
    rule: Rule,
) -> Result<(), Violation> {
    for &quantity in quantities {
        for (branch, cell) in sets::angle_cells(sys.omega()) {
            let enclosure =
                |ab: &[Interval; 2]| angle_quantity(sys, quantity, *ab).unwrap_or(Interval::ENTIRE);
            let dbeta = |ab: &[Interval; 2]| sys.angle_quantities(ab[0], ab[1]).gamma_dbeta;
            let decide = |cell: &Cell<2>, e: Interval| {
                if rule.holds(e) {
                    return Decision::Holds(e);
                }
                let across = rule == Rule::OffDiagonal && sets::meets_diagonal(branch, cell);
                if across && Rule::NonZero.holds(dbeta(&cell.intervals())) {
                    return Decision::Holds(e);
                }
                Decision::Open(e)
            };
            let search = Search {
                enclosure: &enclosure,
                axes: quantity::angle_support(sys, quantity),
                decide: &decide,
                one_sign: rule == Rule::OneSign,
                breaks: &|e| rule.broken_by(e),
            };
            let part = match branch {
                Branch::Omega => "Ω",
                Branch::Opposite => "Ω′",
            };
            let description = format!("α in {part}, β in Ω, clear of the ends by 2 % of |Ω|");
            let set = SetEntry::new(&cell, description, None);
            let mut entry = finish(tag, quantity, rule, "alpha_beta", set, search.run(cell))?;
            if rule == Rule::OffDiagonal {
                for b in &mut entry.boxes {
                    let cell = b.cell::<2>();
                    if sets::meets_diagonal(branch, &cell) {
                        let d = dbeta(&cell.intervals());
                        b.gamma_dbeta = Some([d.lo(), d.hi()]);
                    }
                }
            }
            entries.push(entry);
        }
    }
    Ok(())
}

/// The entry of a proof, or the violation a refutation or an undecided box gives.
fn finish<const D: usize>(
    tag: &'static str,
    quantity: &'static str,
    rule: Rule,
    coordinates: &'static str,
    set: SetEntry,
    outcome: Outcome<D>,
) -> Result<Entry, Violation> {
    let names = if coordinates == "xi" {
        "ξ"
    } else {
        "(α, β)"
    };
    let message = match outcome {
        Outcome::Proved { proved, excluded } => {
            return Ok(Entry {
                tag: tag.to_owned(),
                quantity: quantity.to_owned(),
                rule,
                set,
                coordinates: coordinates.to_owned(),
                boxes: proved.iter().map(|(c, e)| BoxEntry::new(c, *e)).collect(),
                excluded: excluded.iter().map(|c| BoxEntry::new(c, Interval::ENTIRE)).collect(),
            })
        }
        Outcome::Refuted(Witness::Point { at, enclosure }) => format!(
            "{quantity} violates its rule ({rule:?}) at {names} = {}: its enclosure there is {enclosure}, on {}",
            point(&at),
            set.description
        ),
        Outcome::Refuted(Witness::SignChange { positive, negative }) => format!(
            "{quantity} changes sign on {}: certified positive at {names} = {} ({quantity} ∈ {}) \
             and negative at {names} = {} ({quantity} ∈ {}), so it vanishes (or is undefined) \
             between them",
            set.description,
            point(&positive.0),
            positive.1,
            point(&negative.0),
            negative.1
        ),
        Outcome::Undecided { cell, enclosure } => format!(
            "undecided within the budget of {BUDGET} enclosures: {quantity} ∈ {enclosure} on the box {} \
             of {} ({rule:?} neither proved nor refuted there)",
            BoxEntry::new(&cell, enclosure).describe(),
            set.description
        ),
    };
    let condition = Condition::from_tag(tag).expect("a condition's tag");
    Err(violation(assumption(condition), message))
}

fn point(x: &[f64]) -> String {
    let parts: Vec<String> = x.iter().map(|v| Num(*v).to_string()).collect();
    format!("({})", parts.join(", "))
}
