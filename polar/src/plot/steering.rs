//! Paths of several steering laws in the plane, one panel per manoeuvre, to scale.

use plotters::prelude::*;

use super::parking::{arrow_at, square_bounds};
use super::{draw_legend, legend_line, render, write, PlotError, COLOURS, FONT};
use crate::park::unicycle::Pose;
use std::path::Path;

/// One panel: a manoeuvre's goal and each law's path to it.
pub struct PathPanel {
    /// The panel's caption.
    pub caption: String,
    /// The goal pose.
    pub goal: Pose,
    /// Each law's name and the poses it drove through.
    pub paths: Vec<(String, Vec<Pose>)>,
}

/// Side of one panel in pixels.
const PANEL: u32 = 700;

/// The panels side by side, two to a row: every law's path, the start and the goal.
///
/// # Errors
///
/// [`PlotError`] if the figure cannot be drawn or `path` cannot be written.
pub fn steering_paths(path: &Path, title: &str, panels: &[PathPanel]) -> Result<(), PlotError> {
    let columns = panels.len().clamp(1, 2);
    let rows = panels.len().div_ceil(columns).max(1);
    let size = (PANEL * columns as u32, PANEL * rows as u32 + 40);
    let svg = render(size, |root| {
        let root = root.titled(title, (FONT, 26))?;
        for (area, panel) in root.split_evenly((rows, columns)).iter().zip(panels) {
            draw_panel(area, panel)?;
        }
        Ok(())
    })?;
    write(path, &svg)
}

fn draw_panel(area: &super::Area<'_>, panel: &PathPanel) -> Result<(), PlotError> {
    let poses: Vec<Pose> = panel
        .paths
        .iter()
        .flat_map(|(_, p)| p.iter().copied())
        .collect();
    let (x, y) = square_bounds(&poses, panel.goal);
    let arrow = 0.06 * (x.end - x.start);
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.caption, (FONT, 18))
        .margin(14)
        .x_label_area_size(40)
        .y_label_area_size(50)
        .build_cartesian_2d(x, y)?;
    chart
        .configure_mesh()
        .x_desc("x [m]")
        .y_desc("y [m]")
        .label_style((FONT, 13))
        .draw()?;
    for ((name, poses), colour) in panel.paths.iter().zip(COLOURS.iter().cycle()) {
        let style = colour.stroke_width(2);
        chart
            .draw_series([PathElement::new(
                poses.iter().map(|p| (p.x, p.y)).collect::<Vec<_>>(),
                style,
            )])?
            .label(name.as_str())
            .legend(move |(x, y)| legend_line(x, y, style));
    }
    chart.draw_series([arrow_at(&panel.goal, 1.5 * arrow, BLACK.stroke_width(3))])?;
    if let Some(start) = panel.paths.first().and_then(|(_, p)| p.first()) {
        chart.draw_series([arrow_at(start, 1.5 * arrow, BLACK.mix(0.5).stroke_width(3))])?;
    }
    draw_legend(&mut chart, SeriesLabelPosition::UpperLeft)
}
