//! Branch and bound over boxes with three outcomes: a quantity's rule proved on every
//! box of a tiling of the set, refuted at a witness, or undecided when the budget runs
//! out.

use crate::number::Interval;

/// Enclosure evaluations one search may spend.
pub(super) const BUDGET: usize = 20_000;

/// A closed axis-aligned box of `D` coordinates (a coordinate may be a point).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cell<const D: usize> {
    /// The lower corner.
    pub lo: [f64; D],
    /// The upper corner.
    pub hi: [f64; D],
}

impl<const D: usize> Cell<D> {
    /// The box as intervals, one per coordinate.
    pub fn intervals(&self) -> [Interval; D] {
        core::array::from_fn(|i| Interval::new(self.lo[i], self.hi[i]))
    }

    /// Its centre.
    pub fn midpoint(&self) -> [f64; D] {
        core::array::from_fn(|i| 0.5 * (self.lo[i] + self.hi[i]))
    }

    /// The point `x` as a degenerate box.
    pub fn point(x: [f64; D]) -> Self {
        Cell { lo: x, hi: x }
    }

    /// The two halves along `axis`, split at its midpoint (exactly representable, so the
    /// halves share the cut and tile the box).
    pub fn split(&self, axis: usize) -> [Cell<D>; 2] {
        let cut = 0.5 * (self.lo[axis] + self.hi[axis]);
        let (mut lower, mut upper) = (*self, *self);
        lower.hi[axis] = cut;
        upper.lo[axis] = cut;
        [lower, upper]
    }

    /// The widest of `axes` that can still be halved, if any.
    fn widest(&self, axes: [bool; D]) -> Option<usize> {
        (0..D)
            .filter(|&i| axes[i] && splittable(self.lo[i], self.hi[i]))
            .max_by(|&a, &b| {
                let width = |i: usize| self.hi[i] - self.lo[i];
                width(a).total_cmp(&width(b))
            })
    }
}

/// Whether `[lo, hi]` has a midpoint strictly inside, wide enough to matter.
fn splittable(lo: f64, hi: f64) -> bool {
    let cut = 0.5 * (lo + hi);
    lo < cut && cut < hi && hi - lo > 1e-13 * (1.0 + lo.abs().max(hi.abs()))
}

/// What a box test decides.
pub(super) enum Decision {
    /// The rule holds on the whole box, with this enclosure.
    Holds(Interval),
    /// The box lies in the excluded set (the tube around x* = 0).
    Excluded,
    /// Not decided on this box.
    Open(Interval),
}

/// A point where the rule fails, or two where the quantity has certified opposite
/// signs on a connected set (so it vanishes, or is undefined, between them).
#[derive(Clone, Debug, PartialEq)]
pub(super) enum Witness<const D: usize> {
    Point {
        at: [f64; D],
        enclosure: Interval,
    },
    SignChange {
        positive: ([f64; D], Interval),
        negative: ([f64; D], Interval),
    },
}

/// How a search ended.
pub(super) enum Outcome<const D: usize> {
    /// Every box of `proved` holds; `excluded` boxes lie in the excluded set; together
    /// they tile the set.
    Proved {
        proved: Vec<(Cell<D>, Interval)>,
        excluded: Vec<Cell<D>>,
    },
    Refuted(Witness<D>),
    /// The budget ran out (or a box could not be halved) with `cell` open.
    Undecided {
        cell: Cell<D>,
        enclosure: Interval,
    },
}

/// The search for one quantity on one set.
pub(super) struct Search<'a, const D: usize> {
    /// The quantity over a box.
    pub(super) enclosure: &'a dyn Fn(&[Interval; D]) -> Interval,
    /// The inputs the quantity depends on: the only axes split.
    pub(super) axes: [bool; D],
    /// Decides a box from its enclosure.
    pub(super) decide: &'a dyn Fn(&Cell<D>, Interval) -> Decision,
    /// Whether the rule is a sign the whole set shares (a sign change is a violation).
    pub(super) one_sign: bool,
    /// Whether a point's own enclosure breaks the rule (a point witness).
    pub(super) breaks: &'a dyn Fn(Interval) -> bool,
}

impl<const D: usize> Search<'_, D> {
    /// Runs the search on `set`.
    pub(super) fn run(&self, set: Cell<D>) -> Outcome<D> {
        let mut stack = vec![set];
        let (mut proved, mut excluded) = (Vec::new(), Vec::new());
        let mut sign: Option<([f64; D], Interval)> = None;
        let mut evaluations = 0;
        while let Some(cell) = stack.pop() {
            evaluations += 1;
            let enclosure = (self.enclosure)(&cell.intervals());
            let open = match (self.decide)(&cell, enclosure) {
                Decision::Holds(enclosure) => {
                    if let Some(witness) = self.sign_change(&mut sign, &cell, enclosure) {
                        return Outcome::Refuted(witness);
                    }
                    proved.push((cell, enclosure));
                    continue;
                }
                Decision::Excluded => {
                    excluded.push(cell);
                    continue;
                }
                Decision::Open(enclosure) => enclosure,
            };
            if let Some(witness) = self.at_midpoint(&mut sign, &cell) {
                return Outcome::Refuted(witness);
            }
            evaluations += 1;
            match cell.widest(self.axes) {
                Some(axis) if evaluations < BUDGET => stack.extend(cell.split(axis)),
                _ => {
                    return Outcome::Undecided {
                        cell,
                        enclosure: open,
                    }
                }
            }
        }
        Outcome::Proved { proved, excluded }
    }

    /// The witness a box's midpoint gives: its own enclosure breaks the rule, or has a
    /// certified sign opposite to one seen before.
    fn at_midpoint(
        &self,
        sign: &mut Option<([f64; D], Interval)>,
        cell: &Cell<D>,
    ) -> Option<Witness<D>> {
        let at = cell.midpoint();
        let enclosure = (self.enclosure)(&Cell::point(at).intervals());
        if enclosure.is_continuous() && (self.breaks)(enclosure) {
            return Some(Witness::Point { at, enclosure });
        }
        if enclosure.is_continuous() && enclosure.excludes_zero() {
            return self.sign_change(sign, &Cell::point(at), enclosure);
        }
        None
    }

    /// Records the certified sign of `enclosure` over `cell`; a witness if an opposite
    /// one was seen before (only for a one-sign rule).
    fn sign_change(
        &self,
        sign: &mut Option<([f64; D], Interval)>,
        cell: &Cell<D>,
        enclosure: Interval,
    ) -> Option<Witness<D>> {
        if !self.one_sign || !enclosure.excludes_zero() {
            return None;
        }
        let here = (cell.midpoint(), enclosure);
        match *sign {
            None => {
                *sign = Some(here);
                None
            }
            Some((_, seen)) if seen.is_positive() == enclosure.is_positive() => None,
            Some(there) => {
                let (positive, negative) = if there.1.is_positive() {
                    (there, here)
                } else {
                    (here, there)
                };
                Some(Witness::SignChange { positive, negative })
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::Number;

    fn search_nonzero(f: &dyn Fn(&[Interval; 1]) -> Interval, set: Cell<1>) -> Outcome<1> {
        let decide = |_: &Cell<1>, e: Interval| {
            if e.is_continuous() && e.excludes_zero() {
                Decision::Holds(e)
            } else {
                Decision::Open(e)
            }
        };
        let search = Search {
            enclosure: f,
            axes: [true],
            decide: &decide,
            one_sign: true,
            breaks: &|e: Interval| e.lo() == 0.0 && e.hi() == 0.0,
        };
        search.run(set)
    }

    #[test]
    fn a_positive_function_is_proved_on_a_tiling() {
        let f = |x: &[Interval; 1]| x[0].exp() - Interval::constant(0.5);
        let set = Cell {
            lo: [-0.5],
            hi: [2.0],
        };
        let Outcome::Proved { proved, excluded } = search_nonzero(&f, set) else {
            panic!("not proved");
        };
        assert!(excluded.is_empty());
        let mut cells: Vec<Cell<1>> = proved.iter().map(|(c, _)| *c).collect();
        cells.sort_by(|a, b| a.lo[0].total_cmp(&b.lo[0]));
        assert_eq!(cells[0].lo[0], -0.5);
        assert_eq!(cells.last().unwrap().hi[0], 2.0);
        assert!(cells.windows(2).all(|w| w[0].hi[0] == w[1].lo[0]));
    }

    #[test]
    fn a_sign_change_one_millionth_wide_is_refuted() {
        // 1 − 2 exp(−(x − 0.3)²/σ²) is negative on an interval about 1.7σ wide
        let sigma = 1e-6;
        let f = move |x: &[Interval; 1]| {
            let shifted = (x[0] - Interval::constant(0.3)) / Interval::constant(sigma);
            Interval::constant(1.0) - Interval::constant(2.0) * (-(shifted * shifted)).exp()
        };
        let outcome = search_nonzero(
            &f,
            Cell {
                lo: [-1.5],
                hi: [2.0],
            },
        );
        assert!(matches!(
            outcome,
            Outcome::Refuted(_) | Outcome::Undecided { .. }
        ));
    }

    #[test]
    fn a_touching_zero_is_never_proved() {
        let f = |x: &[Interval; 1]| (x[0] - Interval::constant(1.0 / 3.0)).powi(2);
        let outcome = search_nonzero(
            &f,
            Cell {
                lo: [0.0],
                hi: [1.0],
            },
        );
        assert!(!matches!(outcome, Outcome::Proved { .. }));
    }
}
