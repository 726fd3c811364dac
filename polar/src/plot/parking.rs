//! A parking run of the robot: its path in the plane with its heading drawn along the
//! way, and its inputs v, ω over time.

use std::ops::Range;
use std::path::Path;

use plotters::prelude::*;

use super::{draw_legend, legend_line, render, write, PlotError, COLOURS, FONT};
use crate::park::unicycle::Pose;
use crate::park::Parking;

/// Size of the path figure in pixels (square: the plane is drawn to scale).
const PATH_SIZE: (u32, u32) = (900, 900);
/// Size of the inputs figure in pixels.
const INPUTS_SIZE: (u32, u32) = (1000, 700);
/// One panel of the inputs figure: caption, axis name, (t, value) points.
type InputPanel<'a> = (&'a str, &'a str, Vec<(f64, f64)>);

/// Headings drawn along the path: one every this many seconds while the robot moves.
const HEADING_EVERY: f64 = 0.5;

/// The robot's path in the (x, y) plane, to scale, with its heading drawn every 0.5 s
/// along the way, the start and the goal pose.
///
/// # Errors
///
/// [`PlotError`] if the figure cannot be drawn or `path` cannot be written.
pub fn parking_path(path: &Path, title: &str, parking: &Parking) -> Result<(), PlotError> {
    let poses: Vec<Pose> = parking.steps.iter().map(|s| s.pose).collect();
    let (x, y) = square_bounds(&poses, parking.goal);
    let arrow = 0.06 * (x.end - x.start);
    let svg = render(PATH_SIZE, |root| {
        let root = root.titled(title, (FONT, 26))?;
        let mut chart = ChartBuilder::on(&root)
            .margin(20)
            .x_label_area_size(45)
            .y_label_area_size(60)
            .build_cartesian_2d(x.clone(), y.clone())?;
        chart
            .configure_mesh()
            .x_desc("x [m]")
            .y_desc("y [m]")
            .label_style((FONT, 14))
            .draw()?;
        let track = COLOURS[0];
        chart
            .draw_series([PathElement::new(
                poses.iter().map(|p| (p.x, p.y)).collect::<Vec<_>>(),
                track.stroke_width(2),
            )])?
            .label("path")
            .legend(move |(x, y)| legend_line(x, y, track.stroke_width(2)));
        let heading = COLOURS[2];
        chart
            .draw_series(
                headings(parking, arrow)
                    .map(|pose| arrow_at(&pose, arrow, heading.stroke_width(2))),
            )?
            .label("heading")
            .legend(move |(x, y)| legend_line(x, y, heading.stroke_width(2)));
        let goal = COLOURS[1];
        chart
            .draw_series([arrow_at(&parking.goal, 1.5 * arrow, goal.stroke_width(3))])?
            .label("goal")
            .legend(move |(x, y)| legend_line(x, y, goal.stroke_width(3)));
        if let Some(start) = poses.first() {
            chart.draw_series([Circle::new((start.x, start.y), 5, BLACK.filled())])?;
        }
        draw_legend(&mut chart, SeriesLabelPosition::UpperLeft)
    })?;
    write(path, &svg)
}

/// The inputs v(t) and ω(t), one panel each.
///
/// # Errors
///
/// [`PlotError`] if the figure cannot be drawn or `path` cannot be written.
pub fn parking_inputs(path: &Path, title: &str, parking: &Parking) -> Result<(), PlotError> {
    let t_end = parking.steps.last().map_or(1.0, |s| s.t.max(1e-3));
    let panels: [InputPanel<'_>; 2] = [
        (
            "forward speed",
            "v [m/s]",
            parking.steps.iter().map(|s| (s.t, s.velocity.v)).collect(),
        ),
        (
            "turning rate",
            "ω [rad/s]",
            parking
                .steps
                .iter()
                .map(|s| (s.t, s.velocity.omega))
                .collect(),
        ),
    ];
    let svg = render(INPUTS_SIZE, |root| {
        let root = root.titled(title, (FONT, 26))?;
        let areas = root.split_evenly((2, 1));
        for ((area, (caption, unit, points)), colour) in areas.iter().zip(&panels).zip(COLOURS) {
            let y = value_range(points);
            let mut chart = ChartBuilder::on(area)
                .caption(*caption, (FONT, 20))
                .margin(12)
                .x_label_area_size(45)
                .y_label_area_size(70)
                .build_cartesian_2d(0.0..t_end, y)?;
            chart
                .configure_mesh()
                .x_desc("t [s]")
                .y_desc(*unit)
                .label_style((FONT, 14))
                .draw()?;
            chart.draw_series([PathElement::new(points.clone(), colour.stroke_width(2))])?;
        }
        Ok(())
    })?;
    write(path, &svg)
}

/// The poses at which a heading is drawn: every 0.5 s, once the robot has moved half an
/// arrow's `length` from the last one drawn (where it creeps to the goal, arrows would
/// pile up).
fn headings(parking: &Parking, length: f64) -> impl Iterator<Item = Pose> + '_ {
    let (mut next, mut last): (f64, Option<Pose>) = (0.0, None);
    parking.steps.iter().filter_map(move |s| {
        let moved = last.map_or(true, |p| {
            (s.pose.x - p.x).hypot(s.pose.y - p.y) > 0.5 * length
        });
        (s.t >= next && moved).then(|| {
            (next, last) = (s.t + HEADING_EVERY, Some(s.pose));
            s.pose
        })
    })
}

/// An arrow of length `length` from the pose's position along its heading.
pub(super) fn arrow_at(pose: &Pose, length: f64, style: ShapeStyle) -> PathElement<(f64, f64)> {
    let (c, s) = (pose.theta.cos(), pose.theta.sin());
    let tip = (pose.x + length * c, pose.y + length * s);
    let barb = 0.35 * length;
    let left = (tip.0 - barb * (c - 0.5 * s), tip.1 - barb * (s + 0.5 * c));
    let right = (tip.0 - barb * (c + 0.5 * s), tip.1 - barb * (s - 0.5 * c));
    PathElement::new(vec![(pose.x, pose.y), tip, left, tip, right], style)
}

/// x and y ranges of equal length around every pose and the goal, padded.
pub(super) fn square_bounds(poses: &[Pose], goal: Pose) -> (Range<f64>, Range<f64>) {
    let points = poses.iter().chain([&goal]);
    let (mut x0, mut x1, mut y0, mut y1) = (goal.x, goal.x, goal.y, goal.y);
    for p in points.filter(|p| p.x.is_finite() && p.y.is_finite()) {
        (x0, x1, y0, y1) = (x0.min(p.x), x1.max(p.x), y0.min(p.y), y1.max(p.y));
    }
    let half = 0.5 * (x1 - x0).max(y1 - y0).max(0.5) * 1.2;
    let (cx, cy) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
    (cx - half..cx + half, cy - half..cy + half)
}

/// The range of the finite values, padded, never empty.
fn value_range(points: &[(f64, f64)]) -> Range<f64> {
    let finite = points.iter().map(|p| p.1).filter(|v| v.is_finite());
    let (lo, hi) = finite.fold((0.0f64, 0.0f64), |(lo, hi), v| (lo.min(v), hi.max(v)));
    let pad = 0.08 * (hi - lo).max(1e-3);
    lo - pad..hi + pad
}
