//! SVG figures of simulated runs, laid out like the paper's: the four-panel time plots
//! (Figs 2–5, 7–10, 12–13) and the paths in ξ-space (Figs 6 and 11).
//!
//! Text is written as SVG `<text>` elements and laid out with plotters' built-in size
//! estimate, so no font file, fontconfig or C library is needed to draw a figure; the
//! viewer picks a sans-serif font.
//!
//! # Example
//!
//! ```no_run
//! use controller_core::simulate::Trajectory;
//! use std::path::Path;
//!
//! let run = Trajectory::default(); // from a closed-loop simulation
//! systems::plot::four_panel(Path::new("fig2.svg"), "Sim A1", &run)?;
//! systems::plot::paths(Path::new("fig6.svg"), "Paths", [3.0, 2.0, 4.0], &[("A1", &run)])?;
//! # Ok::<(), systems::plot::PlotError>(())
//! ```

use std::fmt;
use std::ops::Range;
use std::path::Path;

use controller_core::simulate::{Sample, Trajectory};
use plotters::coord::cartesian::Cartesian3d;
use plotters::coord::ranged1d::ValueFormatter;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;

/// Size of the four-panel figure in pixels.
const FOUR_PANEL_SIZE: (u32, u32) = (1200, 900);
/// Size of the ξ-space path figure in pixels.
const PATHS_SIZE: (u32, u32) = (1000, 800);
/// The most points drawn per series; longer runs are decimated evenly.
const MAX_POINTS: usize = 2000;
/// The smallest value a log axis shows: below double precision's resolution of ‖x‖ ≈ 1.
const LOG_FLOOR: f64 = 1e-17;
/// One colour per series, told apart in print and by most colour-blind readers.
const COLOURS: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
];
/// The colour of the hybrid mode-change markers.
const SWITCH_COLOUR: RGBColor = RGBColor(60, 60, 60);
/// The most mode-change markers drawn per panel; a chattering run is thinned evenly.
const MAX_SWITCHES: usize = 200;
/// The most points drawn per path in ξ-space: plotters rounds projected points to whole
/// pixels, so denser paths look jagged.
const MAX_PATH_POINTS: usize = 600;
/// The font family of every text; the SVG viewer resolves it.
const FONT: &str = "sans-serif";

/// The whole SVG canvas, or a part of it.
type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;
/// A 2D chart with a linear time axis and a y axis `Y`.
type Chart<'a, 'b, Y> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, Y>>;

/// An error writing a figure (wraps the plotters / io error text).
#[derive(Debug)]
pub struct PlotError(String);

impl fmt::Display for PlotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "cannot draw the figure: {}", self.0)
    }
}

impl std::error::Error for PlotError {}

impl From<DrawingAreaErrorKind<std::io::Error>> for PlotError {
    fn from(error: DrawingAreaErrorKind<std::io::Error>) -> Self {
        PlotError(error.to_string())
    }
}

/// The paper's four-panel figure (Figs 2–5, 7–10, 12–13) for one run, written to `path`:
/// (a) ξ1, ξ2, ξ3 over time; (b) |x1|, |x2|, |x3| on a log axis; (c) |u1|, |u2| on a log
/// axis; (d) α and β over time.
///
/// Values below 10⁻¹⁷ (exact zeros among them) are drawn at 10⁻¹⁷ on the log panels;
/// non-finite values break the line. A hybrid run gets a thin dashed marker at each mode
/// change on every panel.
///
/// # Errors
///
/// [`PlotError`] if the figure cannot be drawn or `path` cannot be written.
pub fn four_panel(path: &Path, title: &str, run: &Trajectory) -> Result<(), PlotError> {
    let samples = thin(&run.samples, MAX_POINTS);
    let switches = run.switch_times();
    let frame = Frame {
        time: time_range(&samples),
        switches: &switches,
    };
    let svg = render(FOUR_PANEL_SIZE, |root| {
        let root = root.titled(title, (FONT, 28))?;
        let areas = root.split_evenly((2, 2));
        for (area, panel) in areas.iter().zip(panels(&samples)) {
            match panel.axis {
                Axis::Linear => linear_panel(area, &panel, &frame)?,
                Axis::Log => log_panel(area, &panel, &frame)?,
            }
        }
        Ok(())
    })?;
    write(path, &svg)
}

/// Paths in ξ-space (the paper's Figs 6 and 11): several runs' (ξ1, ξ2, ξ3) curves in one
/// 3D view, with a legend, marking the start and the target.
///
/// ξ3 is drawn vertical.
///
/// # Errors
///
/// [`PlotError`] if the figure cannot be drawn or `path` cannot be written.
pub fn paths(
    path: &Path,
    title: &str,
    target: [f64; 3],
    runs: &[(&str, &Trajectory)],
) -> Result<(), PlotError> {
    let curves: Vec<Curve<'_>> = runs
        .iter()
        .map(|&(label, run)| Curve::of(label, run))
        .collect();
    let bounds = Bounds::of(&curves, target);
    let svg = render(PATHS_SIZE, |root| {
        let root = root.titled(title, (FONT, 28))?;
        let [x, y, z] = bounds.view();
        let mut chart = ChartBuilder::on(&root)
            .margin(30)
            .build_cartesian_3d(x, y, z)?;
        chart.with_projection(|mut view| {
            view.yaw = 0.6;
            view.pitch = 0.35;
            view.scale = 0.85;
            view.into_matrix()
        });
        chart.configure_axes().label_style((FONT, 14)).draw()?;
        draw_axis_names(&mut chart, &bounds)?;
        draw_curves(&mut chart, &curves)?;
        draw_markers(&mut chart, &curves, target)?;
        draw_legend(&mut chart, SeriesLabelPosition::UpperLeft)
    })?;
    write(path, &svg)
}

/// Draws onto a white SVG canvas of `size` pixels and returns the document.
fn render(
    size: (u32, u32),
    draw: impl FnOnce(&Area<'_>) -> Result<(), PlotError>,
) -> Result<String, PlotError> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        root.fill(&WHITE)?;
        draw(&root)?;
        root.present()?;
    }
    Ok(svg)
}

/// Writes the SVG document to `path`, so that an io error surfaces instead of being
/// dropped (plotters' own file target ignores errors on drop).
fn write(path: &Path, svg: &str) -> Result<(), PlotError> {
    std::fs::write(path, svg).map_err(|e| PlotError(format!("{}: {e}", path.display())))
}

/// At most `max` items spread evenly over `items`, keeping the first and the last.
fn thin<T: Copy>(items: &[T], max: usize) -> Vec<T> {
    let n = items.len();
    if n <= max || max < 2 {
        return items.to_vec();
    }
    (0..max).map(|i| items[i * (n - 1) / (max - 1)]).collect()
}

/// The time span of the samples; one unit long when they span no time.
fn time_range(samples: &[Sample]) -> Range<f64> {
    let first = samples.first().map_or(0.0, |s| s.t);
    let last = samples.last().map_or(0.0, |s| s.t);
    if first.is_finite() && last.is_finite() && last > first {
        first..last
    } else if first.is_finite() {
        first..first + 1.0
    } else {
        0.0..1.0
    }
}

// ---------------------------------------------------------------------------------------
// The four panels

/// How a panel scales its y axis.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Axis {
    /// Linear, padded around the data.
    Linear,
    /// Base 10, decade-aligned, with values floored at [`LOG_FLOOR`].
    Log,
}

/// One named curve of a panel, as (t, value) points.
#[derive(Clone, Debug)]
struct Series {
    /// The legend text, after the paper's symbol.
    label: &'static str,
    /// The points in time order.
    points: Vec<(f64, f64)>,
}

/// One panel of the four-panel figure.
struct Panel {
    /// The caption above the panel, starting with its letter (a)–(d).
    caption: &'static str,
    /// The y axis description, with its unit.
    y_desc: &'static str,
    /// The y axis scale.
    axis: Axis,
    /// The curves.
    series: Vec<Series>,
}

/// What the four panels share: the time axis and the hybrid mode changes.
struct Frame<'a> {
    /// The time axis range.
    time: Range<f64>,
    /// The times of the hybrid mode changes.
    switches: &'a [f64],
}

/// The series `label` of `value` at each sample.
fn series(samples: &[Sample], label: &'static str, value: impl Fn(&Sample) -> f64) -> Series {
    let points = samples.iter().map(|s| (s.t, value(s))).collect();
    Series { label, points }
}

/// The four panels (a)–(d) of one run.
fn panels(samples: &[Sample]) -> [Panel; 4] {
    let panel = |caption, y_desc, axis, series| Panel {
        caption,
        y_desc,
        axis,
        series,
    };
    [
        panel("(a) state ξ", "ξ [–]", Axis::Linear, state_series(samples)),
        panel(
            "(b) error x = ξ − ξd",
            "|x| [–]",
            Axis::Log,
            error_series(samples),
        ),
        panel(
            "(c) control u",
            "|u| [–]",
            Axis::Log,
            control_series(samples),
        ),
        panel(
            "(d) angles α, β",
            "angle [rad]",
            Axis::Linear,
            angle_series(samples),
        ),
    ]
}

/// Panel (a): ξ1, ξ2, ξ3.
fn state_series(samples: &[Sample]) -> Vec<Series> {
    vec![
        series(samples, "ξ1", |s| s.xi[0]),
        series(samples, "ξ2", |s| s.xi[1]),
        series(samples, "ξ3", |s| s.xi[2]),
    ]
}

/// Panel (b): |x1|, |x2|, |x3|, floored for the log axis.
fn error_series(samples: &[Sample]) -> Vec<Series> {
    vec![
        series(samples, "|x1|", |s| log_floor(s.x[0].abs())),
        series(samples, "|x2|", |s| log_floor(s.x[1].abs())),
        series(samples, "|x3|", |s| log_floor(s.x[2].abs())),
    ]
}

/// Panel (c): |u1|, |u2|, floored for the log axis.
fn control_series(samples: &[Sample]) -> Vec<Series> {
    vec![
        series(samples, "|u1|", |s| log_floor(s.control.u1.abs())),
        series(samples, "|u2|", |s| log_floor(s.control.u2.abs())),
    ]
}

/// Panel (d): α and β in radians.
fn angle_series(samples: &[Sample]) -> Vec<Series> {
    vec![
        series(samples, "α", |s| s.alpha),
        series(samples, "β", |s| s.beta),
    ]
}

/// `value` raised to [`LOG_FLOOR`] if it is finite and below it; NaN and ∞ pass through
/// (they break the line instead).
fn log_floor(value: f64) -> f64 {
    if value.is_finite() && value < LOG_FLOOR {
        LOG_FLOOR
    } else {
        value
    }
}

/// The finite values of all the series' points.
fn finite_values(series: &[Series]) -> impl Iterator<Item = f64> + '_ {
    series
        .iter()
        .flat_map(|s| s.points.iter().map(|&(_, v)| v))
        .filter(|v| v.is_finite())
}

/// The smallest and largest finite value, if any.
fn extent(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    values
        .filter(|v| v.is_finite())
        .fold(None, |acc, v| match acc {
            None => Some((v, v)),
            Some((lo, hi)) => Some((lo.min(v), hi.max(v))),
        })
}

/// The data's extent padded by 5 %.
fn linear_range(series: &[Series]) -> Range<f64> {
    padded_range(finite_values(series))
}

/// The extent of finite `values` padded by 5 %, or by 1 when they are constant.
fn padded_range(values: impl Iterator<Item = f64>) -> Range<f64> {
    match extent(values) {
        None => -1.0..1.0,
        Some((lo, hi)) if hi - lo < 1e-12 * hi.abs().max(1.0) => lo - 1.0..hi + 1.0,
        Some((lo, hi)) => {
            let pad = 0.05 * (hi - lo);
            lo - pad..hi + pad
        }
    }
}

/// The decades enclosing the data's positive extent, never below [`LOG_FLOOR`], and at
/// least two decades wide (a narrower log axis gets crowded 2e0…9e0 labels).
fn log_range(series: &[Series]) -> Range<f64> {
    let positive = finite_values(series).filter(|&v| v > 0.0);
    let Some((lo, hi)) = extent(positive) else {
        return LOG_FLOOR..1.0;
    };
    let mut lo = 10f64.powf(lo.log10().floor()).max(LOG_FLOOR);
    let mut hi = 10f64.powf(hi.log10().ceil()).max(lo * 10.0);
    if hi / lo < 99.0 {
        lo = (lo / 10.0).max(LOG_FLOOR);
    }
    if hi / lo < 99.0 {
        hi *= 10.0;
    }
    lo..hi
}

/// Splits points into runs of finite points, so that a NaN or ∞ breaks the line.
fn segments(points: &[(f64, f64)]) -> Vec<Vec<(f64, f64)>> {
    points
        .split(|&(t, v)| !(t.is_finite() && v.is_finite()))
        .filter(|run| !run.is_empty())
        .map(<[(f64, f64)]>::to_vec)
        .collect()
}

/// A panel with a linear y axis.
fn linear_panel(area: &Area<'_>, panel: &Panel, frame: &Frame<'_>) -> Result<(), PlotError> {
    let y = linear_range(&panel.series);
    let mut chart = chart_builder(area, panel).build_cartesian_2d(frame.time.clone(), y.clone())?;
    let span = y.end - y.start;
    chart
        .configure_mesh()
        .x_desc("t [s]")
        .y_desc(panel.y_desc)
        .y_label_formatter(&|v| tick_label(*v, span))
        .label_style((FONT, 14))
        .draw()?;
    draw_panel(&mut chart, panel, frame, y)
}

/// A linear axis' tick label: plotters' own, except that a tick within rounding of zero
/// reads "0.0", not "-0.0".
fn tick_label(value: f64, span: f64) -> String {
    let value = if value.abs() < 1e-9 * span {
        0.0
    } else {
        value
    };
    RangedCoordf64::format(&value)
}

/// A panel with a decade-aligned log y axis.
fn log_panel(area: &Area<'_>, panel: &Panel, frame: &Frame<'_>) -> Result<(), PlotError> {
    let y = log_range(&panel.series);
    let mut chart =
        chart_builder(area, panel).build_cartesian_2d(frame.time.clone(), y.clone().log_scale())?;
    chart
        .configure_mesh()
        .x_desc("t [s]")
        .y_desc(panel.y_desc)
        .y_labels(10)
        .y_label_formatter(&|v| format!("{v:.0e}"))
        .label_style((FONT, 14))
        .draw()?;
    draw_panel(&mut chart, panel, frame, y)
}

/// The chart frame shared by all panels: caption, margins and label areas.
fn chart_builder<'a, 'b>(
    area: &'a Area<'b>,
    panel: &Panel,
) -> ChartBuilder<'a, 'b, SVGBackend<'b>> {
    let mut builder = ChartBuilder::on(area);
    builder
        .caption(panel.caption, (FONT, 20))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(70);
    builder
}

/// The curves, the mode-change markers spanning `y`, and the legend of one panel.
fn draw_panel<'a, 'b: 'a, Y>(
    chart: &mut Chart<'a, 'b, Y>,
    panel: &Panel,
    frame: &Frame<'_>,
    y: Range<f64>,
) -> Result<(), PlotError>
where
    Y: Ranged<ValueType = f64>,
{
    draw_switches(chart, frame.switches, &y)?;
    for (series, &colour) in panel.series.iter().zip(COLOURS.iter().cycle()) {
        draw_series(chart, series, colour)?;
    }
    draw_legend(chart, quietest_corner(panel, frame, &y))
}

/// One series as lines in `colour`, with a dot for each lone finite point (a one-sample
/// run, or a value between two NaNs), which a line cannot show.
fn draw_series<'a, 'b: 'a, Y>(
    chart: &mut Chart<'a, 'b, Y>,
    series: &Series,
    colour: RGBColor,
) -> Result<(), PlotError>
where
    Y: Ranged<ValueType = f64>,
{
    let (lone, paths): (Vec<_>, Vec<_>) = segments(&series.points)
        .into_iter()
        .partition(|p| p.len() == 1);
    chart.draw_series(
        lone.into_iter()
            .map(|p| Circle::new(p[0], 3, colour.filled())),
    )?;
    chart
        .draw_series(
            paths
                .into_iter()
                .map(|p| PathElement::new(p, colour.stroke_width(2))),
        )?
        .label(series.label)
        .legend(move |(x, y)| legend_line(x, y, colour.stroke_width(2)));
    Ok(())
}

/// The corner of a panel where a legend box of its size covers the fewest points, the
/// upper right on a tie.
fn quietest_corner(panel: &Panel, frame: &Frame<'_>, y: &Range<f64>) -> SeriesLabelPosition {
    let points = plot_fractions(panel, frame, y);
    let size = legend_size(panel.series.len() + usize::from(!frame.switches.is_empty()));
    let covered = |corner: &Corner| points.iter().filter(|&&p| corner.covers(p, size)).count();
    let quietest = Corner::PREFERENCE
        .iter()
        .min_by_key(|corner| covered(corner));
    quietest.map_or(SeriesLabelPosition::UpperRight, Corner::position)
}

/// Each point's place in the plot as fractions (across, up) of its width and height.
fn plot_fractions(panel: &Panel, frame: &Frame<'_>, y: &Range<f64>) -> Vec<(f64, f64)> {
    let scale = |v: f64| {
        if panel.axis == Axis::Log {
            v.log10()
        } else {
            v
        }
    };
    let (y0, y1) = (scale(y.start), scale(y.end));
    let Range { start: t0, end: t1 } = frame.time;
    let points = panel.series.iter().flat_map(|s| &s.points);
    points
        .map(|&(t, v)| ((t - t0) / (t1 - t0), (scale(v) - y0) / (y1 - y0)))
        .collect()
}

/// A legend box's (width, height) as fractions of a panel's plot, for `entries` rows.
fn legend_size(entries: usize) -> (f64, f64) {
    (0.3, 0.07 * entries as f64 + 0.08)
}

/// A corner of a panel's plot, where a legend box may go.
#[derive(Clone, Copy, Debug)]
struct Corner {
    /// On the right, else on the left.
    right: bool,
    /// At the top, else at the bottom.
    upper: bool,
}

impl Corner {
    /// The corners, best first: the upper ones, where converging curves leave room.
    const PREFERENCE: [Corner; 4] = [
        Corner {
            right: true,
            upper: true,
        },
        Corner {
            right: false,
            upper: true,
        },
        Corner {
            right: true,
            upper: false,
        },
        Corner {
            right: false,
            upper: false,
        },
    ];

    /// The plotters position of this corner.
    fn position(&self) -> SeriesLabelPosition {
        match (self.right, self.upper) {
            (true, true) => SeriesLabelPosition::UpperRight,
            (false, true) => SeriesLabelPosition::UpperLeft,
            (true, false) => SeriesLabelPosition::LowerRight,
            (false, false) => SeriesLabelPosition::LowerLeft,
        }
    }

    /// Whether a box of `(width, height)` in this corner covers the point `(across, up)`,
    /// all as fractions of the plot.
    fn covers(&self, (across, up): (f64, f64), (width, height): (f64, f64)) -> bool {
        let across = if self.right {
            across > 1.0 - width
        } else {
            across < width
        };
        let up = if self.upper {
            up > 1.0 - height
        } else {
            up < height
        };
        across && up
    }
}

/// A thin dashed vertical line at each hybrid mode change, from `y.start` to `y.end`.
fn draw_switches<Y>(
    chart: &mut Chart<'_, '_, Y>,
    switches: &[f64],
    y: &Range<f64>,
) -> Result<(), PlotError>
where
    Y: Ranged<ValueType = f64>,
{
    if switches.is_empty() {
        return Ok(());
    }
    let style = SWITCH_COLOUR.stroke_width(1);
    let lines = thin(switches, MAX_SWITCHES)
        .into_iter()
        .map(|t| DashedPathElement::new(vec![(t, y.start), (t, y.end)], 5, 4, style));
    chart
        .draw_series(lines)?
        .label("mode switch")
        .legend(move |(x, y)| DashedPathElement::new(vec![(x, y), (x + 20, y)], 5, 3, style));
    Ok(())
}

/// The short line that stands for a series in a legend, at legend position (x, y).
fn legend_line(x: i32, y: i32, style: ShapeStyle) -> PathElement<(i32, i32)> {
    PathElement::new(vec![(x, y), (x + 20, y)], style)
}

/// The legend box of a chart, at `position`.
fn draw_legend<'a, 'b: 'a, CT>(
    chart: &mut ChartContext<'a, SVGBackend<'b>, CT>,
    position: SeriesLabelPosition,
) -> Result<(), PlotError>
where
    CT: CoordTranslate,
{
    chart
        .configure_series_labels()
        .position(position)
        .label_font((FONT, 15))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK.mix(0.5))
        .draw()?;
    Ok(())
}

// ---------------------------------------------------------------------------------------
// Paths in ξ-space

/// A 3D chart with linear axes, in view coordinates (see [`view`]).
type Chart3d<'a, 'b> =
    ChartContext<'a, SVGBackend<'b>, Cartesian3d<RangedCoordf64, RangedCoordf64, RangedCoordf64>>;

/// One run's path through ξ-space.
struct Curve<'a> {
    /// The legend text.
    label: &'a str,
    /// The finite states ξ, in time order.
    xi: Vec<[f64; 3]>,
}

impl<'a> Curve<'a> {
    /// The decimated, finite states of `run`.
    fn of(label: &'a str, run: &Trajectory) -> Self {
        let xi = thin(&run.samples, MAX_PATH_POINTS)
            .iter()
            .map(|s| s.xi)
            .filter(|xi| xi.iter().all(|v| v.is_finite()))
            .collect();
        Curve { label, xi }
    }
}

/// The padded ranges of ξ1, ξ2, ξ3 covering every path and the target.
struct Bounds([Range<f64>; 3]);

impl Bounds {
    /// The ranges covering `curves` and `target`, padded by 5 % (by 1 when flat).
    fn of(curves: &[Curve<'_>], target: [f64; 3]) -> Self {
        Bounds(std::array::from_fn(|i| {
            let values = curves.iter().flat_map(|c| c.xi.iter().map(move |xi| xi[i]));
            padded_range(values.chain([target[i]]))
        }))
    }

    /// The ranges in the chart's coordinates, ordered as [`view`] orders ξ.
    fn view(&self) -> [Range<f64>; 3] {
        let [xi1, xi2, xi3] = self.0.clone();
        [xi2, xi3, xi1]
    }
}

/// ξ in the chart's coordinates. Plotters' axes (x, y, z) are right-handed with y
/// vertical, and the paper draws ξ3 vertical; the cyclic (ξ1, ξ2, ξ3) ↦ (ξ2, ξ3, ξ1)
/// keeps the view right-handed, where swapping ξ2 and ξ3 would mirror it.
fn view(xi: [f64; 3]) -> (f64, f64, f64) {
    (xi[1], xi[2], xi[0])
}

/// The names of the axes beside their tick labels: plotters draws the x axis along the
/// front edge (z at its end), the z axis along the right edge (x at its end) and the
/// vertical axis on the left front edge.
fn draw_axis_names(chart: &mut Chart3d<'_, '_>, bounds: &Bounds) -> Result<(), PlotError> {
    let [x, y, z] = bounds.view();
    let mid = |r: &Range<f64>| 0.5 * (r.start + r.end);
    let beyond = |r: &Range<f64>| r.end + 0.15 * (r.end - r.start);
    let names = [
        ("ξ2", (mid(&x), y.start, beyond(&z))),
        ("ξ3", (x.start, mid(&y), beyond(&z))),
        ("ξ1", (beyond(&x), y.start, mid(&z))),
    ];
    let style = TextStyle::from((FONT, 20)).color(&BLACK);
    chart.draw_series(names.map(|(name, at)| Text::new(name, at, style.clone())))?;
    Ok(())
}

/// Each run's path, in its own colour, labelled for the legend.
fn draw_curves(chart: &mut Chart3d<'_, '_>, curves: &[Curve<'_>]) -> Result<(), PlotError> {
    for (curve, &colour) in curves.iter().zip(COLOURS.iter().cycle()) {
        let points: Vec<_> = curve.xi.iter().copied().map(view).collect();
        chart
            .draw_series(std::iter::once(PathElement::new(
                points,
                colour.stroke_width(2),
            )))?
            .label(curve.label)
            .legend(move |(x, y)| legend_line(x, y, colour.stroke_width(2)));
    }
    Ok(())
}

/// A hollow circle at each run's start and a cross at the target, both in the legend.
fn draw_markers(
    chart: &mut Chart3d<'_, '_>,
    curves: &[Curve<'_>],
    target: [f64; 3],
) -> Result<(), PlotError> {
    let start = BLACK.stroke_width(2);
    let starts = curves
        .iter()
        .filter_map(|c| c.xi.first())
        .map(|&xi| Circle::new(view(xi), 6, start));
    chart
        .draw_series(starts)?
        .label("start")
        .legend(move |(x, y)| Circle::new((x + 10, y), 6, start));
    let cross = BLACK.stroke_width(3);
    let finite = target.iter().all(|v| v.is_finite());
    let targets = finite.then(|| Cross::new(view(target), 8, cross));
    chart
        .draw_series(targets)?
        .label("target ξd")
        .legend(move |(x, y)| Cross::new((x + 10, y), 8, cross));
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use controller_core::hybrid::Mode;
    use controller_core::Control;
    use std::path::PathBuf;

    /// A fresh directory under the system temp dir, removed when dropped.
    struct TempDir(PathBuf);

    impl TempDir {
        fn new(name: &str) -> Self {
            let dir =
                std::env::temp_dir().join(format!("polar-plot-{}-{name}", std::process::id()));
            std::fs::create_dir_all(&dir).unwrap();
            TempDir(dir)
        }
    }

    impl Drop for TempDir {
        fn drop(&mut self) {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }

    /// The state at time t of a run converging to ξd = [3, 2, 4], with x3 and u2 exactly
    /// zero after the switch to the local mode at t = 15.
    fn sample(t: f64) -> Sample {
        let local = t >= 15.0;
        let x = [
            -2.0 * (-t).exp(),
            2.0 * (-0.5 * t).exp(),
            if local { 0.0 } else { 2.0 * (-2.0 * t).exp() },
        ];
        Sample {
            t,
            xi: [3.0 + x[0], 2.0 + x[1], 4.0 + x[2]],
            x,
            control: Control {
                u1: (-t).exp(),
                u2: if local { 0.0 } else { -(-0.3 * t).exp() },
            },
            alpha: 1.0 * (-0.2 * t).exp(),
            beta: -0.5 * (-0.2 * t).exp(),
            rho_alpha: (x[1] * x[1] + x[2] * x[2]).sqrt(),
            mode: Some(if local { Mode::Local } else { Mode::Polar }),
        }
    }

    /// `n` samples over 0 ≤ t ≤ 30 s.
    fn run(n: usize) -> Trajectory {
        let samples = (0..n)
            .map(|i| sample(30.0 * i as f64 / (n - 1).max(1) as f64))
            .collect();
        Trajectory {
            samples,
            ..Trajectory::default()
        }
    }

    fn read_svg(path: &Path) -> String {
        let svg = std::fs::read_to_string(path).unwrap();
        assert!(
            svg.starts_with("<svg"),
            "not an SVG: {}",
            &svg[..svg.len().min(80)]
        );
        svg
    }

    #[test]
    fn four_panel_has_title_panels_and_legends() {
        let dir = TempDir::new("four-panel");
        let path = dir.0.join("fig.svg");
        four_panel(&path, "Sim B1 hybrid", &run(3001)).unwrap();
        let svg = read_svg(&path);
        let labels = [
            "Sim B1 hybrid",
            "(a)",
            "(b)",
            "(c)",
            "(d)",
            "t [s]",
            "angle [rad]",
        ];
        let legends = [
            "ξ1", "ξ2", "ξ3", "|x1|", "|x2|", "|x3|", "|u1|", "|u2|", "α", "β",
        ];
        for text in labels.iter().chain(&legends).chain(&["mode switch"]) {
            assert!(svg.contains(text), "missing {text}");
        }
    }

    #[test]
    fn four_panel_draws_zeros_single_and_empty_runs() {
        let dir = TempDir::new("degenerate");
        let mut zeros = run(5);
        zeros.samples.iter_mut().for_each(|s| {
            s.x = [0.0; 3];
            s.control = Control::default();
        });
        let mut broken = run(50);
        broken.samples[20].x[0] = f64::NAN;
        broken.samples[21].control.u1 = f64::INFINITY;
        for (name, run) in [
            ("zeros", zeros),
            ("single", run(1)),
            ("empty", Trajectory::default()),
            ("nan", broken),
        ] {
            let path = dir.0.join(format!("{name}.svg"));
            four_panel(&path, name, &run).unwrap();
            assert!(read_svg(&path).contains(name));
        }
    }

    #[test]
    fn paths_has_runs_start_and_target() {
        let dir = TempDir::new("paths");
        let path = dir.0.join("paths.svg");
        let (a, b) = (run(500), run(1));
        paths(
            &path,
            "Paths in ξ-space",
            [3.0, 2.0, 4.0],
            &[("m = 1", &a), ("m = 9", &b)],
        )
        .unwrap();
        let svg = read_svg(&path);
        for text in [
            "Paths in ξ-space",
            "m = 1",
            "m = 9",
            "start",
            "target",
            "ξ1",
            "ξ2",
            "ξ3",
        ] {
            assert!(svg.contains(text), "missing {text}");
        }
        paths(&path, "no runs", [3.0, 2.0, 4.0], &[]).unwrap();
        paths(&path, "no target", [f64::NAN; 3], &[("a", &a)]).unwrap();
    }

    #[test]
    fn unwritable_path_is_an_error() {
        let path = std::env::temp_dir()
            .join("polar-plot-no-such-dir")
            .join("deeper")
            .join("fig.svg");
        let error = four_panel(&path, "x", &run(10)).unwrap_err();
        assert!(error.to_string().contains("fig.svg"), "{error}");
        assert!(paths(&path, "x", [0.0; 3], &[("a", &run(10))]).is_err());
    }

    #[test]
    fn thin_keeps_first_last_and_caps_length() {
        let long = run(4999).samples;
        let short = thin(&long, MAX_POINTS);
        assert_eq!(short.len(), MAX_POINTS);
        assert_eq!(short.first(), long.first());
        assert_eq!(short.last(), long.last());
        assert!(short.windows(2).all(|w| w[0].t < w[1].t));
        assert_eq!(thin(&long[..10], MAX_POINTS).len(), 10);
    }

    #[test]
    fn log_range_is_decade_aligned_and_floored() {
        let series = |values: &[f64]| {
            let points = values.iter().map(|&v| (0.0, log_floor(v))).collect();
            vec![Series { label: "", points }]
        };
        let range = log_range(&series(&[3e-7, 0.5, 42.0]));
        assert!(
            (range.start / 1e-7 - 1.0).abs() < 1e-9 && (range.end / 100.0 - 1.0).abs() < 1e-9,
            "{range:?}"
        );
        let range = log_range(&series(&[0.0, 1e-30, 2.0]));
        assert!(
            range.start >= LOG_FLOOR && range.start < 1.01 * LOG_FLOOR,
            "{range:?}"
        );
        assert_eq!(log_range(&series(&[])), LOG_FLOOR..1.0);
        let flat = log_range(&series(&[1e-3, 1e-3]));
        assert!(
            flat.start < 1e-3 && flat.end >= 1e-3 && flat.end / flat.start > 99.0,
            "{flat:?}"
        );
        let floored = log_range(&series(&[0.0]));
        assert!(
            floored.start >= LOG_FLOOR && floored.end / floored.start > 99.0,
            "{floored:?}"
        );
    }

    #[test]
    fn legend_avoids_the_curves() {
        let panel = |points: Vec<(f64, f64)>| Panel {
            caption: "",
            y_desc: "",
            axis: Axis::Linear,
            series: vec![Series { label: "", points }],
        };
        let frame = Frame {
            time: 0.0..1.0,
            switches: &[],
        };
        let settles_high = panel((0..=100).map(|i| (f64::from(i) / 100.0, 0.95)).collect());
        let corner = quietest_corner(&settles_high, &frame, &(0.0..1.0));
        assert_eq!(corner, SeriesLabelPosition::LowerRight);
        let empty = panel(vec![]);
        let corner = quietest_corner(&empty, &frame, &(0.0..1.0));
        assert_eq!(corner, SeriesLabelPosition::UpperRight);
    }

    #[test]
    fn tick_label_has_no_negative_zero() {
        assert_eq!(tick_label(-2.7e-17, 1.5), "0.0");
        assert_eq!(tick_label(-0.2, 1.5), "-0.2");
    }

    #[test]
    fn segments_break_at_non_finite_values() {
        let points = [
            (0.0, 1.0),
            (1.0, f64::NAN),
            (2.0, 2.0),
            (3.0, 3.0),
            (4.0, f64::INFINITY),
        ];
        assert_eq!(
            segments(&points),
            vec![vec![(0.0, 1.0)], vec![(2.0, 2.0), (3.0, 3.0)]]
        );
    }
}
