//! The heat map of a region-of-attraction sweep: each initial state of the plane coloured
//! by what became of it, with ∂Ω, ∂Ω′ and the paper's initial states marked.

use std::f64::consts::PI;
use std::ops::Range;
use std::path::Path;

use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint};
use plotters::coord::types::RangedCoordf64;
use plotters::element::DashedPathElement;
use plotters::prelude::*;

use super::{render, write, Area, PlotError, FONT};
use controller_core::angle::Omega;

use crate::experiments::{XI0_OMEGA, XI0_OPPOSITE};
use crate::sweep::{boundaries, Axis, Category, Grid, Outcome, Plane, Sweep};

/// Size of the heat map in pixels.
const HEATMAP_SIZE: (u32, u32) = (1150, 850);
/// The width of the map's part of the canvas; the key takes the rest.
const MAP_WIDTH: u32 = 850;
/// The colour of a run the horizon ended.
const NOT_CONVERGED: RGBColor = RGBColor(214, 39, 40);
/// The colour of a run a control error ended.
const STOPPED: RGBColor = RGBColor(0, 0, 0);
/// The colour of a start where the controller is not defined.
const INFEASIBLE: RGBColor = RGBColor(210, 210, 210);
/// The colour of the guides and markers.
const INK: RGBColor = RGBColor(20, 20, 20);
/// Viridis at nine evenly spaced stops, dark to light.
const VIRIDIS: [(u8, u8, u8); 9] = [
    (68, 1, 84),
    (71, 45, 123),
    (59, 82, 139),
    (44, 114, 142),
    (33, 145, 140),
    (40, 174, 128),
    (94, 201, 98),
    (173, 220, 48),
    (253, 231, 37),
];

/// A chart over the plane, with ticks where we put them.
type MapChart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<Ticked, Ticked>>;

/// A linear axis with ticks of our choosing (plotters' own key-point binder drops the
/// label formatter).
struct Ticked {
    linear: RangedCoordf64,
    ticks: Vec<f64>,
}

impl Ranged for Ticked {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        self.linear.map(value, limit)
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            Vec::new()
        } else {
            self.ticks.clone()
        }
    }

    fn range(&self) -> Range<f64> {
        self.linear.range()
    }
}

/// The heat map of `sweep`, written to `path`: every cell coloured by its outcome — a
/// converged run by its time to converge on the scale `times` (light is fast), a run
/// the horizon ended red, a run a control error ended black, an infeasible start grey —
/// with the boundaries of Ω and Ω′ dashed, the paper's initial states marked and a key.
///
/// # Errors
///
/// [`PlotError`] if the figure cannot be drawn or `path` cannot be written.
pub fn heatmap(path: &Path, sweep: &Sweep, times: Range<f64>) -> Result<(), PlotError> {
    let title = format!(
        "Region of attraction: System {}, {} law",
        sweep.system,
        crate::sweep::law_name(sweep.law)
    );
    let svg = render(HEATMAP_SIZE, |root| {
        let root = root.titled(&title, (FONT, 26))?;
        let (map, key) = root.split_horizontally(MAP_WIDTH);
        draw_map(&map, sweep, &times)?;
        draw_key(&key, sweep, &times)
    })?;
    write(path, &svg)
}

/// The colour of a cell's outcome.
fn colour(outcome: &Outcome, times: &Range<f64>) -> RGBColor {
    match outcome {
        Outcome::Converged { t } => time_colour(*t, times),
        Outcome::NotConverged { .. } => NOT_CONVERGED,
        Outcome::Stopped { .. } => STOPPED,
        Outcome::Infeasible(_) => INFEASIBLE,
    }
}

/// Viridis from light (fast, `times.start`) to dark (slow, `times.end`), stopping short
/// of its darkest end, which would pass for black.
fn time_colour(t: f64, times: &Range<f64>) -> RGBColor {
    let span = (times.end - times.start).max(1e-12);
    let slowness = ((t - times.start) / span).clamp(0.0, 1.0);
    viridis(1.0 - 0.85 * slowness)
}

/// Viridis at `f` ∈ [0, 1], linear between its stops.
fn viridis(f: f64) -> RGBColor {
    let x = f.clamp(0.0, 1.0) * (VIRIDIS.len() - 1) as f64;
    let i = (x.floor() as usize).min(VIRIDIS.len() - 2);
    let w = x - i as f64;
    let (a, b) = (VIRIDIS[i], VIRIDIS[i + 1]);
    let mix = |p: u8, q: u8| (f64::from(p) + w * (f64::from(q) - f64::from(p))).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// The cells, the axes, the guides and the markers.
fn draw_map(area: &Area<'_>, sweep: &Sweep, times: &Range<f64>) -> Result<(), PlotError> {
    let [across, up] = sweep.grid.axes();
    let mut chart = ChartBuilder::on(area)
        .caption(sweep.goal(), (FONT, 16))
        .margin(15)
        .x_label_area_size(55)
        .y_label_area_size(75)
        .build_cartesian_2d(ranged(&across), ranged(&up))?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc(across.label)
        .y_desc(up.label)
        .x_label_formatter(&|v| tick_label(&across, *v))
        .y_label_formatter(&|v| tick_label(&up, *v))
        .label_style((FONT, 15))
        .axis_desc_style((FONT, 19))
        .draw()?;
    draw_cells(&mut chart, sweep, times)?;
    draw_guides(&mut chart, sweep)?;
    draw_markers(&mut chart, &sweep.grid)
}

/// An axis' range with its ticks: multiples of π/2 on α, whole numbers on ξ.
fn ranged(axis: &Axis) -> Ticked {
    let ticks = if axis.name == "alpha" {
        (-2..=2).map(|k| f64::from(k) * PI / 2.0).collect()
    } else {
        let step = if axis.hi - axis.lo > 12.0 { 2.0 } else { 1.0 };
        let first = (axis.lo / step).ceil() as i64;
        let last = (axis.hi / step).floor() as i64;
        (first..=last).map(|k| k as f64 * step).collect()
    };
    Ticked {
        linear: (axis.lo..axis.hi).into(),
        ticks,
    }
}

/// A tick label: α in multiples of π/2, ξ as a number.
fn tick_label(axis: &Axis, value: f64) -> String {
    if axis.name != "alpha" {
        return format!("{value}");
    }
    match (2.0 * value / PI).round() as i64 {
        -2 => "−π".to_owned(),
        -1 => "−π/2".to_owned(),
        0 => "0".to_owned(),
        1 => "π/2".to_owned(),
        _ => "π".to_owned(),
    }
}

/// The edge `k` of an axis' cells.
fn edge(axis: &Axis, k: usize) -> f64 {
    axis.lo + k as f64 * (axis.hi - axis.lo) / axis.cells as f64
}

/// One filled rectangle per cell, each reaching a little into the next cell right and
/// up (which is drawn later), so that no anti-aliased seam shows between cells.
fn draw_cells(
    chart: &mut MapChart<'_, '_>,
    sweep: &Sweep,
    times: &Range<f64>,
) -> Result<(), PlotError> {
    let [across, up] = sweep.grid.axes();
    let n = sweep.grid.resolution;
    let overlap = |axis: &Axis, k: usize| {
        let width = (axis.hi - axis.lo) / axis.cells as f64;
        (edge(axis, k + 1) + 0.25 * width).min(axis.hi)
    };
    let rectangles = sweep.cells.iter().enumerate().map(|(index, cell)| {
        let (i, j) = (index % n, index / n);
        let corners = [
            (edge(&across, i), edge(&up, j)),
            (overlap(&across, i), overlap(&up, j)),
        ];
        Rectangle::new(corners, colour(&cell.outcome, times).filled())
    });
    chart.draw_series(rectangles)?;
    Ok(())
}

/// The angles bounding Ω and Ω′ inside (−π, π): ±π is the frame already.
fn boundary_angles(omega: Omega) -> Vec<f64> {
    let mut angles = boundaries(omega);
    angles.retain(|a| a.abs() < PI - 1e-9);
    angles
}

/// ∂Ω and ∂Ω′ dashed: lines of constant α, or rays from the target in the (ξ2, ξ3) plane.
fn draw_guides(chart: &mut MapChart<'_, '_>, sweep: &Sweep) -> Result<(), PlotError> {
    let [across, up] = sweep.grid.axes();
    let target = sweep.grid.target;
    let segments: Vec<[(f64, f64); 2]> = boundary_angles(sweep.omega)
        .into_iter()
        .map(|alpha| match sweep.grid.plane {
            Plane::Xi1Alpha { .. } => [(across.lo, alpha), (across.hi, alpha)],
            Plane::Xi2Xi3 { .. } => ray((target[1], target[2]), alpha, &across, &up),
        })
        .collect();
    let style = INK.stroke_width(1);
    chart.draw_series(
        segments
            .into_iter()
            .map(|s| DashedPathElement::new(s.to_vec(), 6, 6, style)),
    )?;
    Ok(())
}

/// The segment from `from` in the direction `angle` to the edge of the plot.
fn ray(from: (f64, f64), angle: f64, across: &Axis, up: &Axis) -> [(f64, f64); 2] {
    let (dx, dy) = (angle.cos(), angle.sin());
    let reach = |d: f64, at: f64, lo: f64, hi: f64| {
        if d > 1e-12 {
            (hi - at) / d
        } else if d < -1e-12 {
            (lo - at) / d
        } else {
            f64::INFINITY
        }
    };
    let length = reach(dx, from.0, across.lo, across.hi).min(reach(dy, from.1, up.lo, up.hi));
    [from, (from.0 + length * dx, from.1 + length * dy)]
}

/// The paper's initial states (projected onto the plane) and, in the (ξ2, ξ3) plane, the
/// target.
fn draw_markers(chart: &mut MapChart<'_, '_>, grid: &Grid) -> Result<(), PlotError> {
    let inside = |&(u, v): &(f64, f64)| {
        let [across, up] = grid.axes();
        (across.lo..=across.hi).contains(&u) && (up.lo..=up.hi).contains(&v)
    };
    let omega_start = Some(grid.project(XI0_OMEGA)).filter(inside);
    let opposite_start = Some(grid.project(XI0_OPPOSITE)).filter(inside);
    chart.draw_series(omega_start.map(|p| Circle::new(p, 8, WHITE.filled())))?;
    chart.draw_series(omega_start.map(|p| Circle::new(p, 8, INK.stroke_width(3))))?;
    chart.draw_series(opposite_start.map(|p| TriangleMarker::new(p, 9, WHITE.filled())))?;
    chart.draw_series(opposite_start.map(|p| TriangleMarker::new(p, 9, INK.stroke_width(3))))?;
    let target = match grid.plane {
        Plane::Xi2Xi3 { .. } => Some((grid.target[1], grid.target[2])),
        Plane::Xi1Alpha { .. } => None,
    };
    chart.draw_series(target.map(|p| Cross::new(p, 9, INK.stroke_width(3))))?;
    Ok(())
}

/// The key: the time scale, the categories with their shares, the guides and markers.
fn draw_key(area: &Area<'_>, sweep: &Sweep, times: &Range<f64>) -> Result<(), PlotError> {
    let text = |s: &str, x: i32, y: i32, size: u32| {
        area.draw(&Text::new(s.to_owned(), (x, y), (FONT, size).into_font()))
    };
    text("converged: time to goal [s]", 10, 60, 16)?;
    draw_colour_bar(area, times, (20, 90), (26, 260))?;
    let counts = sweep.counts();
    let total = sweep.cells.len().max(1) as f64;
    let mut y = 400;
    for category in Category::ALL {
        let share = 100.0 * *counts.get(category) as f64 / total;
        let swatch = match category {
            Category::Converged => time_colour(0.5 * (times.start + times.end), times),
            Category::NotConverged => NOT_CONVERGED,
            Category::Stopped => STOPPED,
            Category::Infeasible => INFEASIBLE,
        };
        area.draw(&Rectangle::new([(20, y), (42, y + 18)], swatch.filled()))?;
        area.draw(&Rectangle::new(
            [(20, y), (42, y + 18)],
            INK.stroke_width(1),
        ))?;
        text(
            &format!("{}: {share:.1} %", category_label(category)),
            52,
            y + 1,
            15,
        )?;
        y += 30;
    }
    draw_legend_marks(area, sweep, y + 15)
}

/// A category's words in the key.
fn category_label(category: Category) -> &'static str {
    match category {
        Category::Converged => "converged",
        Category::NotConverged => "not converged",
        Category::Stopped => "stopped (control error)",
        Category::Infeasible => "infeasible at t = 0",
    }
}

/// A vertical colour bar at `(x, y)` of `(width, height)` pixels, slow at the top, with
/// ticks at whole seconds.
fn draw_colour_bar(
    area: &Area<'_>,
    times: &Range<f64>,
    (x, y): (i32, i32),
    (width, height): (i32, i32),
) -> Result<(), PlotError> {
    let steps = 64;
    for k in 0..steps {
        let (top, bottom) = (y + height * k / steps, y + height * (k + 1) / steps);
        let t = times.end - (times.end - times.start) * (f64::from(k) + 0.5) / f64::from(steps);
        area.draw(&Rectangle::new(
            [(x, top), (x + width, bottom)],
            time_colour(t, times).filled(),
        ))?;
    }
    area.draw(&Rectangle::new(
        [(x, y), (x + width, y + height)],
        INK.stroke_width(1),
    ))?;
    let span = (times.end - times.start).max(1e-12);
    for t in colour_bar_ticks(times) {
        let at = y + (f64::from(height) * (times.end - t) / span).round() as i32;
        let tick = PathElement::new(
            vec![(x + width, at), (x + width + 5, at)],
            INK.stroke_width(1),
        );
        area.draw(&tick)?;
        let label = Text::new(
            format!("{t}"),
            (x + width + 9, at - 8),
            (FONT, 14).into_font(),
        );
        area.draw(&label)?;
    }
    Ok(())
}

/// Ticks at whole multiples of 1, 2, 5 or 10 s: at most six over `times`.
fn colour_bar_ticks(times: &Range<f64>) -> Vec<f64> {
    let span = times.end - times.start;
    let step = [1.0, 2.0, 5.0, 10.0, 20.0, 50.0]
        .into_iter()
        .find(|step| span / step <= 5.0)
        .unwrap_or(100.0);
    let first = (times.start / step).ceil() as i64;
    let last = (times.end / step).floor() as i64;
    (first..=last).map(|k| k as f64 * step).collect()
}

/// The dashed guides, the markers and a note on the plane, from `y` down.
fn draw_legend_marks(area: &Area<'_>, sweep: &Sweep, y: i32) -> Result<(), PlotError> {
    let text = |s: &str, x: i32, y: i32| {
        area.draw(&Text::new(s.to_owned(), (x, y), (FONT, 15).into_font()))
    };
    let dashed = DashedPathElement::new(vec![(18, y + 9), (44, y + 9)], 6, 6, INK.stroke_width(1));
    area.draw(&dashed)?;
    text("∂Ω and ∂Ω′", 52, y)?;
    area.draw(&Circle::new((31, y + 39), 8, INK.stroke_width(3)))?;
    text("ξ(0) of Sim A1, B1", 52, y + 30)?;
    area.draw(&TriangleMarker::new((31, y + 69), 9, INK.stroke_width(3)))?;
    text("ξ(0) of Sim A2, B2", 52, y + 60)?;
    let notes: &[&str] = match sweep.grid.plane {
        Plane::Xi1Alpha { .. } => &["ρα(0) = 1 across the map;", "the Sims' (ξ1, α) shown"],
        Plane::Xi2Xi3 { .. } => {
            area.draw(&Cross::new((31, y + 99), 9, INK.stroke_width(3)))?;
            text("target ξd", 52, y + 90)?;
            &[]
        }
    };
    for (k, note) in notes.iter().enumerate() {
        text(note, 18, y + 100 + 20 * k as i32)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    #[test]
    fn viridis_runs_from_dark_to_light() {
        assert_eq!(viridis(0.0), RGBColor(68, 1, 84));
        assert_eq!(viridis(1.0), RGBColor(253, 231, 37));
        assert_eq!(time_colour(0.0, &(0.0..10.0)), viridis(1.0));
    }

    #[test]
    fn colour_bar_ticks_are_whole_seconds() {
        assert_eq!(colour_bar_ticks(&(7.0..24.0)), vec![10.0, 15.0, 20.0]);
        assert_eq!(
            colour_bar_ticks(&(0.0..5.0)),
            vec![0.0, 1.0, 2.0, 3.0, 4.0, 5.0]
        );
    }

    #[test]
    fn boundaries_of_omega_and_its_opposite() {
        assert_eq!(
            boundary_angles(systems::SystemA::OMEGA),
            vec![-PI / 2.0, PI / 2.0]
        );
        let b = boundary_angles(systems::SystemB::OMEGA);
        assert_eq!(b.len(), 3, "{b:?}");
    }

    #[test]
    fn a_ray_ends_on_the_frame() {
        let axis = |lo, hi| Axis {
            name: "xi2",
            label: "",
            lo,
            hi,
            cells: 1,
        };
        let [_, end] = ray((2.0, 4.0), PI / 4.0, &axis(-2.0, 6.0), &axis(0.0, 8.0));
        assert_abs_diff_eq!(end.0, 6.0, epsilon = 1e-12);
        assert_abs_diff_eq!(end.1, 8.0, epsilon = 1e-12);
    }
}
