//! Argument types shared by the commands.

use std::str::FromStr;

use controller_core::simulate::Coordinates;
use polar::experiments::SystemKind;

/// Three comma-separated numbers: `1,4,6`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Vector3(pub(crate) [f64; 3]);

impl FromStr for Vector3 {
    type Err = String;

    fn from_str(text: &str) -> Result<Self, String> {
        let parts: Vec<&str> = text.split(',').map(str::trim).collect();
        let [a, b, c] = parts.as_slice() else {
            return Err(format!(
                "expected three comma-separated numbers like `1,4,6`, got `{text}`"
            ));
        };
        let number = |s: &str| {
            s.parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| format!("`{s}` is not a finite number"))
        };
        Ok(Vector3([number(a)?, number(b)?, number(c)?]))
    }
}

impl std::fmt::Display for Vector3 {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let [a, b, c] = self.0;
        write!(f, "{a},{b},{c}")
    }
}

/// One of the paper's systems: `--system a|b`.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
pub(crate) enum SystemName {
    /// System A, eq. (52).
    A,
    /// System B, eq. (53).
    B,
}

impl From<SystemName> for SystemKind {
    fn from(name: SystemName) -> Self {
        match name {
            SystemName::A => SystemKind::A,
            SystemName::B => SystemKind::B,
        }
    }
}

/// The coordinates a run integrates: `--coordinates original|error`.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
pub(crate) enum CoordinatesName {
    /// ξ, as the paper's runs.
    Original,
    /// x = ξ − ξd.
    Error,
}

impl From<CoordinatesName> for Coordinates {
    fn from(name: CoordinatesName) -> Self {
        match name {
            CoordinatesName::Original => Coordinates::Original,
            CoordinatesName::Error => Coordinates::Error,
        }
    }
}

/// `NAME=VALUE`, the value a finite number.
pub(crate) fn parse_param(text: &str) -> Result<(String, f64), String> {
    let (name, value) = text
        .split_once('=')
        .ok_or_else(|| format!("`{text}`: expected NAME=VALUE, e.g. m=1.5"))?;
    let value: f64 = value
        .trim()
        .parse()
        .map_err(|_| format!("`{text}`: `{value}` is not a number"))?;
    if !value.is_finite() {
        return Err(format!("`{text}`: the value must be finite"));
    }
    Ok((name.trim().to_owned(), value))
}
