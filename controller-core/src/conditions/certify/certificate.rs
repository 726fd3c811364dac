//! The proof as data: for each condition and quantity, the set, and the boxes that tile
//! it with the enclosure of the quantity over each (`polar check --certificate`).

use super::quantity::Rule;
use super::search::Cell;
use crate::number::{Interval, Readable};

/// Every proved condition of one system.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Certificate {
    /// The system's name.
    pub system: String,
    /// One entry per condition, quantity and set.
    pub conditions: Vec<Entry>,
}

/// A quantity proved to satisfy its rule on a set.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Entry {
    /// The generated test's tag (`a3`, `rank`, …).
    pub tag: String,
    /// The bounded quantity, as the docs print it (`g11`, `gamma_dbeta`, …).
    pub quantity: String,
    /// What it satisfies on every box.
    pub rule: Rule,
    /// The set the boxes tile.
    pub set: SetEntry,
    /// `xi` (boxes of ξ1, ξ2, ξ3) or `alpha_beta` (boxes of α, β).
    pub coordinates: String,
    /// The proved boxes, each with the quantity's enclosure over it.
    pub boxes: Vec<BoxEntry>,
    /// Boxes inside the tube around x* = 0 that the rule leaves out (their enclosure
    /// is not used); with `boxes` they tile the set.
    #[cfg_attr(
        feature = "serde",
        serde(default, skip_serializing_if = "Vec::is_empty")
    )]
    pub excluded: Vec<BoxEntry>,
}

/// The set a condition holds on: a box, possibly minus a tube around x* = 0.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct SetEntry {
    /// Its lower corner.
    pub lo: Vec<f64>,
    /// Its upper corner.
    pub hi: Vec<f64>,
    /// What it is, in words.
    pub description: String,
    /// The half-width of the tube max(|x2|, |x3|) ≤ width left out, if any.
    #[cfg_attr(
        feature = "serde",
        serde(default, skip_serializing_if = "Option::is_none")
    )]
    pub tube: Option<f64>,
}

/// One box and the quantity's enclosure over it.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct BoxEntry {
    /// Its lower corner.
    pub lo: Vec<f64>,
    /// Its upper corner.
    pub hi: Vec<f64>,
    /// `[lo, hi]` enclosing the quantity at every point of the box.
    pub enclosure: [f64; 2],
    /// For γ on a box across the diagonal: the enclosure of ∂γ/∂β, which excludes 0.
    #[cfg_attr(
        feature = "serde",
        serde(default, skip_serializing_if = "Option::is_none")
    )]
    pub gamma_dbeta: Option<[f64; 2]>,
}

impl SetEntry {
    pub(super) fn new<const D: usize>(
        cell: &Cell<D>,
        description: String,
        tube: Option<f64>,
    ) -> Self {
        SetEntry {
            lo: cell.lo.to_vec(),
            hi: cell.hi.to_vec(),
            description,
            tube,
        }
    }
}

impl BoxEntry {
    pub(super) fn new<const D: usize>(cell: &Cell<D>, enclosure: Interval) -> Self {
        BoxEntry {
            lo: cell.lo.to_vec(),
            hi: cell.hi.to_vec(),
            enclosure: [enclosure.lo(), enclosure.hi()],
            gamma_dbeta: None,
        }
    }

    /// The box as a cell of `D` coordinates (missing ones are 0).
    pub fn cell<const D: usize>(&self) -> Cell<D> {
        let at = |v: &[f64], i: usize| v.get(i).copied().unwrap_or(0.0);
        Cell {
            lo: core::array::from_fn(|i| at(&self.lo, i)),
            hi: core::array::from_fn(|i| at(&self.hi, i)),
        }
    }

    /// `[lo₁, hi₁] × [lo₂, hi₂] × …`.
    pub fn describe(&self) -> String {
        let sides: Vec<String> = self
            .lo
            .iter()
            .zip(&self.hi)
            .map(|(lo, hi)| format!("[{}, {}]", Readable(*lo), Readable(*hi)))
            .collect();
        sides.join(" × ")
    }
}
