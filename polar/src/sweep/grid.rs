//! The planes of initial states, their axes and grids, and where α lies relative to Ω.

use std::f64::consts::PI;

use controller_core::angle::{ominus, oplus, Omega};
use serde::Serialize;

/// A plane of initial states ξ(0) around the target ξd.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Plane {
    /// ξ1(0) ∈ ξd1 ± `half_width` across, α(0) ∈ (−π, π] up, at ρα(0) = `rho_alpha`:
    /// ξ(0) = [ξ1, ξd2 + ρα cos α, ξd3 + ρα sin α]. Shows Ω, Ω′ and the sign of ξ1.
    Xi1Alpha {
        /// Half the width of the ξ1 axis.
        half_width: f64,
        /// ρα(0) = ‖x*(0)‖.
        rho_alpha: f64,
    },
    /// ξ2(0) ∈ ξd2 ± `half_width` across, ξ3(0) ∈ ξd3 ± `half_width` up, ξ1(0) fixed.
    Xi2Xi3 {
        /// ξ1(0).
        xi1: f64,
        /// Half the width of both axes.
        half_width: f64,
    },
}

impl Plane {
    /// The default plane: ξ1(0) ∈ ξd1 ± 4 (so System B's ξ1 < 0 shows), ρα(0) = 1.
    pub const XI1_ALPHA: Plane = Plane::Xi1Alpha {
        half_width: 4.0,
        rho_alpha: 1.0,
    };

    /// The (ξ2, ξ3) plane through ξ1(0) = 1, the paper's, ±4 around the target (so both
    /// of the paper's initial states lie inside).
    pub const XI2_XI3: Plane = Plane::Xi2Xi3 {
        xi1: 1.0,
        half_width: 4.0,
    };

    /// The plane's name on the command line and in JSON.
    pub fn name(&self) -> &'static str {
        match self {
            Plane::Xi1Alpha { .. } => "xi1-alpha",
            Plane::Xi2Xi3 { .. } => "xi2-xi3",
        }
    }
}

/// One axis of a grid: `cells` cells of equal width over `[lo, hi]`, sampled at their
/// centres: with a multiple of 4 cells, α(0) lands on none of 0, ±π/2, π (the ends of
/// Ω and Ω′ of both systems), and an even count keeps (ξ2, ξ3) off the target.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Axis {
    /// The coordinate's key: `xi1`, `alpha`, `xi2` or `xi3`.
    pub name: &'static str,
    /// The axis label, after the paper's symbol.
    pub label: &'static str,
    /// The lower end.
    pub lo: f64,
    /// The upper end.
    pub hi: f64,
    /// The number of cells.
    pub cells: usize,
}

impl Axis {
    /// The centre of cell `k`.
    pub fn centre(&self, k: usize) -> f64 {
        self.lo + (k as f64 + 0.5) * (self.hi - self.lo) / self.cells as f64
    }
}

/// An N × N grid of initial states over a plane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid {
    /// The plane.
    pub plane: Plane,
    /// N: cells per axis.
    pub resolution: usize,
    /// ξd, the plane's centre.
    pub target: [f64; 3],
}

impl Grid {
    /// `resolution` × `resolution` cells over `plane` around `target`.
    pub fn new(plane: Plane, resolution: usize, target: [f64; 3]) -> Self {
        Grid {
            plane,
            resolution,
            target,
        }
    }

    /// The number of cells, N².
    pub fn cell_count(&self) -> usize {
        self.resolution * self.resolution
    }

    /// The axes: across, then up.
    pub fn axes(&self) -> [Axis; 2] {
        let n = self.resolution;
        let axis = |name, label, centre: f64, half: f64| Axis {
            name,
            label,
            lo: centre - half,
            hi: centre + half,
            cells: n,
        };
        let [xi1, xi2, xi3] = self.target;
        match self.plane {
            Plane::Xi1Alpha { half_width, .. } => [
                axis("xi1", "ξ1(0)", xi1, half_width),
                axis("alpha", "α(0) [rad]", 0.0, PI),
            ],
            Plane::Xi2Xi3 { half_width, .. } => [
                axis("xi2", "ξ2(0)", xi2, half_width),
                axis("xi3", "ξ3(0)", xi3, half_width),
            ],
        }
    }

    /// The plane coordinates of cell `index` (row by row, from the bottom left).
    pub fn point(&self, index: usize) -> (f64, f64) {
        let [across, up] = self.axes();
        let n = self.resolution;
        (across.centre(index % n), up.centre(index / n))
    }

    /// ξ(0) at plane coordinates `(u, v)`.
    pub fn xi0(&self, (u, v): (f64, f64)) -> [f64; 3] {
        let [_, xi2, xi3] = self.target;
        match self.plane {
            Plane::Xi1Alpha { rho_alpha, .. } => {
                [u, xi2 + rho_alpha * v.cos(), xi3 + rho_alpha * v.sin()]
            }
            Plane::Xi2Xi3 { xi1, .. } => [xi1, u, v],
        }
    }

    /// The plane coordinates of a state ξ: (ξ1, α) or (ξ2, ξ3), dropping ρα or ξ1.
    pub fn project(&self, xi: [f64; 3]) -> (f64, f64) {
        match self.plane {
            Plane::Xi1Alpha { .. } => (xi[0], alpha_of(xi, self.target)),
            Plane::Xi2Xi3 { .. } => (xi[1], xi[2]),
        }
    }
}

/// The angles where Ω and Ω′ end, in (−π, π], sorted: α on one of them lies in neither
/// (eq. 24), and γ(α, β) → ∞ as α nears the ends of Ω (A11).
pub fn boundaries(omega: Omega) -> Vec<f64> {
    let mut angles = vec![omega.lo, omega.hi, oplus(omega.lo, PI), oplus(omega.hi, PI)];
    angles.sort_by(f64::total_cmp);
    angles.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
    angles
}

/// The distance of α to the nearest end of Ω or Ω′, rad (NaN for α = NaN).
pub fn distance_to_boundary(alpha: f64, omega: Omega) -> f64 {
    if alpha.is_nan() {
        return f64::NAN;
    }
    let distances = boundaries(omega)
        .into_iter()
        .map(|b| ominus(alpha, b).abs());
    distances.fold(f64::INFINITY, f64::min)
}

/// α = arg x* of ξ, or NaN where ρα = 0.
pub(super) fn alpha_of(xi: [f64; 3], target: [f64; 3]) -> f64 {
    let (x2, x3) = (xi[1] - target[1], xi[2] - target[2]);
    if x2 == 0.0 && x3 == 0.0 {
        f64::NAN
    } else {
        x3.atan2(x2)
    }
}
