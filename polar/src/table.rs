//! A trajectory as CSV: a header row, then one row of plain numbers per sample (in
//! scientific notation where tiny or huge, every digit kept), read as is by pandas'
//! `read_csv` and MATLAB's `readtable`.

use std::fmt::Write as _;

use controller_core::hybrid::Mode;
use controller_core::simulate::Trajectory;
use controller_core::Readable;

/// The header row: time, ξ, x = ξ − ξd, the inputs, α, β, ρα and the hybrid mode.
pub const HEADER: &str = "t,xi1,xi2,xi3,x1,x2,x3,u1,u2,alpha,beta,rho_alpha,mode";

/// The samples of `trajectory` as CSV, the mode `polar`, `local`, or `""` for the
/// original law: a quoted empty field, which both readers take as missing, so that no
/// row ends in a comma.
///
/// # Example
///
/// ```
/// use controller_core::simulate::Trajectory;
///
/// let text = polar::table::csv(&Trajectory::default());
/// assert_eq!(text, format!("{}\n", polar::table::HEADER));
/// ```
pub fn csv(trajectory: &Trajectory) -> String {
    let mut text = format!("{HEADER}\n");
    for s in &trajectory.samples {
        let mode = match s.mode {
            None => "\"\"",
            Some(Mode::Polar) => "polar",
            Some(Mode::Local) => "local",
        };
        let row = [
            s.t,
            s.xi[0],
            s.xi[1],
            s.xi[2],
            s.x[0],
            s.x[1],
            s.x[2],
            s.control.u1,
            s.control.u2,
            s.alpha,
            s.beta,
            s.rho_alpha,
        ];
        for value in row {
            let _ = write!(text, "{},", Readable(value));
        }
        let _ = writeln!(text, "{mode}");
    }
    text
}

#[cfg(test)]
mod tests {
    use approx::assert_relative_eq;
    use controller_core::simulate::Sample;
    use controller_core::Control;

    use super::*;

    fn sample(t: f64, mode: Option<Mode>) -> Sample {
        Sample {
            t,
            xi: [1.0, 4.0, 6.0],
            x: [-2.0, 2.0, 2.0],
            control: Control {
                u1: 0.5,
                u2: -1.0e-7,
            },
            alpha: 0.25,
            beta: -0.5,
            rho_alpha: 2.0,
            mode,
        }
    }

    #[test]
    fn every_row_has_the_header_s_columns_and_reads_back() {
        let trajectory = Trajectory {
            samples: vec![sample(0.0, None), sample(0.01, Some(Mode::Local))],
            ..Trajectory::default()
        };
        let text = csv(&trajectory);
        let rows: Vec<&str> = text.lines().collect();
        assert_eq!(rows[0], HEADER);
        assert_eq!(rows.len(), 3);
        let columns = HEADER.split(',').count();
        for row in &rows[1..] {
            let cells: Vec<&str> = row.split(',').collect();
            assert_eq!(cells.len(), columns, "{row}");
            let numbers: Vec<f64> = cells[..columns - 1]
                .iter()
                .map(|cell| cell.parse().unwrap())
                .collect();
            assert_relative_eq!(numbers[8], -1.0e-7);
            assert_relative_eq!(numbers[10], -0.5);
        }
        assert!(rows[1].ends_with(",2,\"\""));
        assert!(rows[2].ends_with(",local"));
    }
}
