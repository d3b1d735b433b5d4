//! Why a plot fails: bad canvas size, mismatched series, backend or file errors.

use std::fmt;
use std::path::PathBuf;

/// Smallest accepted canvas side, in px.
pub const MIN_SIZE: u32 = 200;
/// Largest accepted canvas side, in px.
pub const MAX_SIZE: u32 = 10_000;

/// Why a plot could not be made or written.
#[derive(Debug)]
pub enum PlotError {
    /// The canvas size is outside [`MIN_SIZE`]..=[`MAX_SIZE`].
    Size {
        /// Requested width in px.
        width: u32,
        /// Requested height in px.
        height: u32,
    },
    /// Vectors of one series have different lengths.
    Length {
        /// Series name.
        series: String,
        /// Name of the mismatched vector.
        field: &'static str,
        /// Length of the abscissa vector.
        expected: usize,
        /// Length of the mismatched vector.
        found: usize,
    },
    /// The SVG backend failed.
    Render(String),
    /// The file could not be written.
    Io {
        /// Target path.
        path: PathBuf,
        /// Underlying error.
        source: std::io::Error,
    },
}

impl fmt::Display for PlotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PlotError::Size { width, height } => write!(
                f,
                "plot size {width}×{height} px is outside the supported {MIN_SIZE}–{MAX_SIZE} px per side"
            ),
            PlotError::Length {
                series,
                field,
                expected,
                found,
            } => write!(
                f,
                "series \"{series}\" has {expected} abscissa values but {found} {field} values"
            ),
            PlotError::Render(msg) => write!(f, "could not render the plot: {msg}"),
            PlotError::Io { path, source } => {
                write!(f, "could not write plot file {}: {source}", path.display())
            }
        }
    }
}

impl std::error::Error for PlotError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            PlotError::Io { source, .. } => Some(source),
            _ => None,
        }
    }
}

pub(super) type Res = Result<(), PlotError>;

pub(super) fn check_size(width: u32, height: u32) -> Res {
    let good = |v| (MIN_SIZE..=MAX_SIZE).contains(&v);
    if good(width) && good(height) {
        Ok(())
    } else {
        Err(PlotError::Size { width, height })
    }
}

pub(super) fn check_len(series: &str, field: &'static str, expected: usize, found: usize) -> Res {
    if expected == found {
        Ok(())
    } else {
        Err(PlotError::Length {
            series: series.to_string(),
            field,
            expected,
            found,
        })
    }
}
