//! SVG plots of flutter results: V-g / V-ω, fan (Campbell) diagram, root locus and
//! parameter sweep.
//!
//! Plain data in, SVG text out. Text stays SVG `<text>` (sans-serif), so the files
//! render anywhere without a font library. All plots share one look: the same
//! palette, font sizes, margins, a boxed frame with a light grid and a legend that
//! is placed where it hides the least data (inside the frame, or to its right when
//! every inside spot would cover data).
//!
//! Input rules common to every plot:
//! * Non-finite values (and absurd ones, |v| ≥ 1e100) are gaps: a line breaks there
//!   instead of joining across.
//! * Vectors that belong together must have equal lengths, else [`PlotError::Length`].
//! * Nothing plottable (no series, or only gaps) still gives a valid SVG: title, axes
//!   with their labels, and a centred "no data" message.
//! * Curves are clipped at the frame; marks outside the axis window are not drawn.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{FontDesc, FontFamily, FontStyle, FontTransform};
use std::fmt;
use std::path::{Path, PathBuf};

/// Smallest accepted canvas side, in px.
pub const MIN_SIZE: u32 = 200;
/// Largest accepted canvas side, in px.
pub const MAX_SIZE: u32 = 10_000;
/// Lowest damping shown on a V-g plot (see [`vg_svg`]).
pub const DAMPING_MIN: f64 = -1.0;
/// Highest damping shown on a V-g plot (see [`vg_svg`]).
pub const DAMPING_MAX: f64 = 0.5;
/// At most this many per-rev lines are drawn on a fan plot.
pub const MAX_PER_REV: usize = 48;

/// One mode of a V-g / V-ω plot; `x`, `damping` and `frequency` have equal lengths.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ModeCurve {
    /// Legend name, e.g. "mode 2 (torsion)".
    pub name: String,
    /// Abscissa (airspeed, dynamic pressure, …).
    pub x: Vec<f64>,
    /// Structural damping g required for neutral stability.
    pub damping: Vec<f64>,
    /// Frequency in rad/s.
    pub frequency: Vec<f64>,
}

/// A flutter or divergence point.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Mark {
    /// Abscissa of the point.
    pub x: f64,
    /// Frequency in rad/s.
    pub frequency: f64,
    /// Annotation, e.g. "flutter 165.2 m/s, 70.1 rad/s"; empty for none.
    pub label: String,
}

/// Two stacked panels: damping g (top) and frequency ω (bottom) against `x`.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct VgPlot {
    /// Title above the plot.
    pub title: String,
    /// Shared x-axis label with unit, e.g. "Airspeed U (m/s)".
    pub x_label: String,
    /// Damping-axis label, e.g. "Damping g".
    pub damping_label: String,
    /// The modes, one colour each.
    pub modes: Vec<ModeCurve>,
    /// Flutter points (red circles).
    pub flutter: Vec<Mark>,
    /// Divergence points (dark triangles).
    pub divergence: Vec<Mark>,
}

/// Fan (Campbell) diagram: mode frequencies against rotor speed.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct FanPlot {
    /// Title above the plot.
    pub title: String,
    /// Rotor speeds in rpm.
    pub rpm: Vec<f64>,
    /// (name, frequencies in rad/s), each as long as `rpm`.
    pub modes: Vec<(String, Vec<f64>)>,
    /// Draw the per-rev lines n·Ω for n = 1..=per_rev (at most [`MAX_PER_REV`]).
    pub per_rev: usize,
    /// Nominal rotor speed in rpm, drawn as a vertical line "Ω0".
    pub nominal_rpm: Option<f64>,
}

/// One root path of a root-locus plot, points ordered by increasing speed.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct LocusCurve {
    /// Legend name.
    pub name: String,
    /// Real parts σ in 1/s.
    pub sigma: Vec<f64>,
    /// Imaginary parts ω in rad/s, as long as `sigma`.
    pub omega: Vec<f64>,
}

/// Root locus: ω against σ for each root as the speed increases.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RootLocus {
    /// Title above the plot.
    pub title: String,
    /// One curve per root; each curve's points go by increasing speed.
    pub curves: Vec<LocusCurve>,
}

/// One method of a sweep plot; `y[i] == None` means no flutter at `x[i]`.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SweepCurve {
    /// Legend name (the method).
    pub name: String,
    /// Swept parameter values.
    pub x: Vec<f64>,
    /// Result at each value, as long as `x`.
    pub y: Vec<Option<f64>>,
}

/// Flutter speed (or any result) against a swept parameter, one curve per method.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SweepPlot {
    /// Title above the plot.
    pub title: String,
    /// x-axis label with unit.
    pub x_label: String,
    /// y-axis label with unit.
    pub y_label: String,
    /// The curves, one colour and marker shape each.
    pub curves: Vec<SweepCurve>,
}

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

/// Writes `svg` to `path` whole or not at all (see [`crate::report::output::write`]).
pub fn write_svg(path: &Path, svg: &str) -> Result<(), PlotError> {
    crate::report::output::write(path, svg.as_bytes()).map_err(|source| PlotError::Io {
        path: path.to_path_buf(),
        source,
    })
}

type Res = Result<(), PlotError>;
type Pt = (f64, f64);

const PALETTE: [RGBColor; 10] = [
    RGBColor(0x1F, 0x77, 0xB4),
    RGBColor(0xFF, 0x7F, 0x0E),
    RGBColor(0x2C, 0xA0, 0x2C),
    RGBColor(0x94, 0x67, 0xBD),
    RGBColor(0x8C, 0x56, 0x4B),
    RGBColor(0xE3, 0x77, 0xC2),
    RGBColor(0x17, 0xBE, 0xCF),
    RGBColor(0xBC, 0xBD, 0x22),
    RGBColor(0x39, 0x3B, 0x79),
    RGBColor(0x8C, 0x6D, 0x31),
];
const TEXT: RGBColor = RGBColor(0x22, 0x22, 0x22);
const TEXT_SOFT: RGBColor = RGBColor(0x55, 0x55, 0x55);
const AXIS: RGBColor = RGBColor(0x44, 0x44, 0x44);
const GRID: RGBColor = RGBColor(0xE4, 0xE4, 0xE4);
const GUIDE: RGBColor = RGBColor(0x99, 0x99, 0x99);
const FLUTTER: RGBColor = RGBColor(0xD6, 0x27, 0x28);
const FLUTTER_EDGE: RGBColor = RGBColor(0x7A, 0x10, 0x10);
const DIVERGENCE: RGBColor = RGBColor(0x22, 0x22, 0x22);
const BOX_EDGE: RGBColor = RGBColor(0xBB, 0xBB, 0xBB);

/// Blend towards white by `t` (0 = unchanged, 1 = white).
fn lighten(c: RGBColor, t: f64) -> RGBColor {
    let f = |v: u8| (v as f64 + (255.0 - v as f64) * t).round() as u8;
    RGBColor(f(c.0), f(c.1), f(c.2))
}

fn colour(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

fn ok(v: f64) -> bool {
    v.is_finite() && v.abs() < 1e100
}

fn name_or(name: &str, kind: &str, i: usize) -> String {
    let name = name.trim();
    if name.is_empty() {
        format!("{kind} {}", i + 1)
    } else if name.chars().count() > 48 {
        let short: String = name.chars().take(47).collect();
        format!("{short}…")
    } else {
        name.to_string()
    }
}

fn check_size(width: u32, height: u32) -> Res {
    let good = |v| (MIN_SIZE..=MAX_SIZE).contains(&v);
    if good(width) && good(height) {
        Ok(())
    } else {
        Err(PlotError::Size { width, height })
    }
}

fn check_len(series: &str, field: &'static str, expected: usize, found: usize) -> Res {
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

// ---------------------------------------------------------------------------
// Geometry and ranges

#[derive(Debug, Clone, Copy, PartialEq)]
struct Rect {
    x0: f64,
    y0: f64,
    x1: f64,
    y1: f64,
}

impl Rect {
    fn new(x: f64, y: f64, w: f64, h: f64) -> Self {
        Rect {
            x0: x,
            y0: y,
            x1: x + w,
            y1: y + h,
        }
    }
    fn w(&self) -> f64 {
        self.x1 - self.x0
    }
    fn h(&self) -> f64 {
        self.y1 - self.y0
    }
    fn inflate(&self, d: f64) -> Self {
        Rect {
            x0: self.x0 - d,
            y0: self.y0 - d,
            x1: self.x1 + d,
            y1: self.y1 + d,
        }
    }
    fn contains(&self, p: Pt) -> bool {
        p.0 >= self.x0 && p.0 <= self.x1 && p.1 >= self.y0 && p.1 <= self.y1
    }
    fn contains_rect(&self, o: &Rect) -> bool {
        o.x0 >= self.x0 - 0.5
            && o.x1 <= self.x1 + 0.5
            && o.y0 >= self.y0 - 0.5
            && o.y1 <= self.y1 + 0.5
    }
    fn overlaps(&self, o: &Rect) -> bool {
        self.x0 < o.x1 && o.x0 < self.x1 && self.y0 < o.y1 && o.y0 < self.y1
    }
    fn nearest(&self, p: Pt) -> Pt {
        (p.0.clamp(self.x0, self.x1), p.1.clamp(self.y0, self.y1))
    }
}

/// Min and max of the plottable values.
fn extent(values: impl IntoIterator<Item = f64>) -> Option<(f64, f64)> {
    values
        .into_iter()
        .filter(|v| ok(*v))
        .fold(None, |acc, v| match acc {
            None => Some((v, v)),
            Some((lo, hi)) => Some((lo.min(v), hi.max(v))),
        })
}

fn merge(a: Option<(f64, f64)>, b: Option<(f64, f64)>) -> Option<(f64, f64)> {
    match (a, b) {
        (Some(a), Some(b)) => Some((a.0.min(b.0), a.1.max(b.1))),
        (a, None) => a,
        (None, b) => b,
    }
}

/// Widens a degenerate range so that it has a usable, finite span.
fn widen(lo: f64, hi: f64, min_span: f64) -> (f64, f64) {
    let mid = 0.5 * (lo + hi);
    let need = min_span.max(mid.abs() * 1e-6).max(1e-12);
    if hi - lo >= need {
        (lo, hi)
    } else {
        (mid - 0.5 * need, mid + 0.5 * need)
    }
}

/// Axis window from a data extent: `zero` pulls the axis to 0 when that costs at most
/// half the axis, `pad` is the margin added on each side as a fraction of the span.
fn axis_window(ext: Option<(f64, f64)>, fallback: (f64, f64), zero: bool, pad: f64) -> (f64, f64) {
    let (mut lo, mut hi) = ext.unwrap_or(fallback);
    let (mut pad_lo, mut pad_hi) = (pad, pad);
    if zero && lo >= 0.0 && lo <= 0.5 * hi {
        lo = 0.0;
        pad_lo = 0.0;
    } else if zero && hi <= 0.0 && hi >= 0.5 * lo {
        hi = 0.0;
        pad_hi = 0.0;
    }
    let min_span = if lo == hi {
        lo.abs().max(1.0) * 0.2
    } else {
        0.0
    };
    let (lo, hi) = widen(lo, hi, min_span);
    let span = hi - lo;
    (lo - pad_lo * span, hi + pad_hi * span)
}

#[derive(Debug, Clone, Copy)]
struct Window {
    x: (f64, f64),
    y: (f64, f64),
}

impl Window {
    fn inside(&self, p: Pt) -> bool {
        p.0 >= self.x.0 && p.0 <= self.x.1 && p.1 >= self.y.0 && p.1 <= self.y.1
    }
}

/// Liang–Barsky: the part of segment a→b inside the window, as parameters (t0, t1).
fn clip_segment(a: Pt, b: Pt, w: &Window) -> Option<(f64, f64)> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let mut t0: f64 = 0.0;
    let mut t1: f64 = 1.0;
    for (p, q) in [
        (-dx, a.0 - w.x.0),
        (dx, w.x.1 - a.0),
        (-dy, a.1 - w.y.0),
        (dy, w.y.1 - a.1),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let r = q / p;
            if p < 0.0 {
                t0 = t0.max(r);
            } else {
                t1 = t1.min(r);
            }
        }
    }
    (t0 <= t1).then_some((t0, t1))
}

/// Clipped pieces of a polyline (gaps at non-plottable points) plus the isolated
/// points that have no neighbour to join to.
fn clip_polyline(points: &[Pt], w: &Window) -> (Vec<Vec<Pt>>, Vec<Pt>) {
    let mut lines = Vec::new();
    let mut singles = Vec::new();
    let mut cur: Vec<Pt> = Vec::new();
    let good = |p: &Pt| ok(p.0) && ok(p.1);
    for (i, &a) in points.iter().enumerate() {
        if !good(&a) {
            continue;
        }
        let prev_good = i > 0 && good(&points[i - 1]);
        let next = points.get(i + 1).filter(|p| good(p));
        if !prev_good && next.is_none() && w.inside(a) {
            singles.push(a);
        }
        let Some(&b) = next else {
            if cur.len() > 1 {
                lines.push(std::mem::take(&mut cur));
            }
            cur.clear();
            continue;
        };
        match clip_segment(a, b, w) {
            Some((t0, t1)) => {
                let at = |t: f64| (a.0 + (b.0 - a.0) * t, a.1 + (b.1 - a.1) * t);
                if t0 > 0.0 || cur.is_empty() {
                    if cur.len() > 1 {
                        lines.push(std::mem::take(&mut cur));
                    }
                    cur.clear();
                    cur.push(at(t0));
                }
                cur.push(if t1 >= 1.0 { b } else { at(t1) });
                if t1 < 1.0 {
                    lines.push(std::mem::take(&mut cur));
                }
            }
            None => {
                if cur.len() > 1 {
                    lines.push(std::mem::take(&mut cur));
                }
                cur.clear();
            }
        }
    }
    if cur.len() > 1 {
        lines.push(cur);
    }
    (lines, singles)
}

/// Points every `step` px along a pixel polyline (for legend / label placement).
fn sample_px(line: &[Pt], step: f64, out: &mut Vec<Pt>) {
    for seg in line.windows(2) {
        let (a, b) = (seg[0], seg[1]);
        let len = (b.0 - a.0).hypot(b.1 - a.1);
        let n = ((len / step).ceil() as usize).clamp(1, 10_000);
        for k in 0..n {
            let t = k as f64 / n as f64;
            out.push((a.0 + (b.0 - a.0) * t, a.1 + (b.1 - a.1) * t));
        }
    }
    if let Some(&last) = line.last() {
        out.push(last);
    }
}

// ---------------------------------------------------------------------------
// Ticks and number formatting

struct Ticks {
    values: Vec<f64>,
    labels: Vec<String>,
}

fn nice_step(span: f64, max_n: usize) -> f64 {
    let raw = span / max_n.max(1) as f64;
    let mag = 10f64.powf(raw.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|step| span / step <= max_n as f64 + 1e-9)
        .unwrap_or(10.0 * mag)
}

fn ticks(range: (f64, f64), max_n: usize) -> Ticks {
    let (lo, hi) = range;
    let step = nice_step(hi - lo, max_n.max(2));
    let mut values = Vec::new();
    if step.is_finite() && step > 0.0 {
        let first = (lo / step - 1e-9).ceil();
        for k in 0..200 {
            let v = (first + k as f64) * step;
            if v > hi + step * 1e-9 {
                break;
            }
            values.push(if v.abs() < step * 1e-9 { 0.0 } else { v });
        }
    }
    let big = values.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let labels = values
        .iter()
        .map(|&v| {
            if big >= 1e6 || (step < 1e-4 && big > 0.0) {
                minus(&format!("{v:.2e}"))
            } else {
                let decimals = (-(step.log10() + 1e-9).floor()).clamp(0.0, 6.0) as usize;
                minus(&format!("{v:.decimals$}"))
            }
        })
        .collect();
    Ticks { values, labels }
}

/// Typographic minus sign.
fn minus(s: &str) -> String {
    s.replace('-', "\u{2212}")
}

/// Short human number: at most one decimal, trailing zeros dropped.
fn short_num(v: f64) -> String {
    let s = format!("{v:.1}");
    let s = s.strip_suffix(".0").unwrap_or(&s).to_string();
    minus(&s)
}

// ---------------------------------------------------------------------------
// Text metrics (DejaVu Sans-like widths, on the generous side)

fn char_em(c: char) -> f64 {
    match c {
        'i' | 'j' | 'l' | '.' | ',' | ':' | ';' | '\'' | '|' | '!' => 0.30,
        ' ' | 'I' | 'f' | 't' | 'r' | '(' | ')' | '[' | ']' | '-' => 0.40,
        'm' | 'w' | 'M' | 'W' | '%' | '…' => 0.95,
        '−' | '+' | '=' | '×' | '→' => 0.84,
        '0'..='9' => 0.64,
        c if c.is_uppercase() => 0.74,
        _ => 0.62,
    }
}

fn text_w(s: &str, f: Font) -> f64 {
    let k = if f.bold { 1.08 } else { 1.0 };
    s.chars().map(char_em).sum::<f64>() * f.px * k
}

#[derive(Clone, Copy)]
struct Font {
    px: f64,
    color: RGBColor,
    bold: bool,
    italic: bool,
}

impl Font {
    fn color(self, color: RGBColor) -> Self {
        Font { color, ..self }
    }
    fn line_h(&self) -> f64 {
        self.px * 1.25
    }
}

/// Sizes of the one house style, scaled with the canvas.
struct Style {
    s: f64,
}

impl Style {
    fn new(width: u32, height: u32) -> Self {
        let s = (width as f64 / 900.0).min(height as f64 / 600.0);
        Style {
            s: s.clamp(0.6, 3.0),
        }
    }
    fn px(&self, v: f64) -> f64 {
        v * self.s
    }
    fn stroke(&self, v: f64) -> u32 {
        (v * self.s).round().max(1.0) as u32
    }
    fn font(&self, px: f64) -> Font {
        Font {
            px: px * self.s,
            color: TEXT,
            bold: false,
            italic: false,
        }
    }
    fn title(&self) -> Font {
        Font {
            bold: true,
            ..self.font(17.0)
        }
    }
    fn axis(&self) -> Font {
        self.font(13.5)
    }
    fn tick(&self) -> Font {
        self.font(12.0).color(TEXT_SOFT)
    }
    fn legend(&self) -> Font {
        self.font(12.0)
    }
    fn annot(&self) -> Font {
        self.font(11.5)
    }
    fn note(&self) -> Font {
        Font {
            italic: true,
            ..self.font(11.0).color(TEXT_SOFT)
        }
    }
}

// ---------------------------------------------------------------------------
// Drawing surface

struct Canvas<'a> {
    area: DrawingArea<SVGBackend<'a>, Shift>,
    st: Style,
    width: f64,
    height: f64,
}

fn render_err<E: fmt::Display>(e: E) -> PlotError {
    PlotError::Render(e.to_string())
}

fn ipt(p: Pt) -> (i32, i32) {
    let c = |v: f64| v.clamp(-1e6, 1e6).round() as i32;
    (c(p.0), c(p.1))
}

fn stroke(color: RGBColor, width: u32) -> ShapeStyle {
    ShapeStyle {
        color: color.to_rgba(),
        filled: false,
        stroke_width: width,
    }
}

fn fill(color: RGBAColor) -> ShapeStyle {
    ShapeStyle {
        color,
        filled: true,
        stroke_width: 0,
    }
}

impl Canvas<'_> {
    fn line(&self, pts: &[Pt], color: RGBColor, width: u32) -> Res {
        let v: Vec<_> = pts.iter().map(|p| ipt(*p)).collect();
        if v.len() < 2 {
            return Ok(());
        }
        self.area
            .draw(&PathElement::new(v, stroke(color, width)))
            .map_err(render_err)
    }

    fn dashed(&self, a: Pt, b: Pt, color: RGBColor, width: u32, dash: f64) -> Res {
        let len = (b.0 - a.0).hypot(b.1 - a.1);
        let period = self.st.px(dash) * 1.7;
        if !len.is_finite() || len < 1.0 || period <= 0.0 {
            return Ok(());
        }
        let n = ((len / period).ceil() as usize).min(5_000);
        let at = |d: f64| {
            let t = (d / len).min(1.0);
            (a.0 + (b.0 - a.0) * t, a.1 + (b.1 - a.1) * t)
        };
        for k in 0..n {
            let d0 = k as f64 * period;
            self.line(&[at(d0), at(d0 + self.st.px(dash))], color, width)?;
        }
        Ok(())
    }

    fn rect(&self, r: Rect, fill_color: Option<RGBAColor>, edge: Option<(RGBColor, u32)>) -> Res {
        let corners = [ipt((r.x0, r.y0)), ipt((r.x1, r.y1))];
        if let Some(c) = fill_color {
            self.area
                .draw(&Rectangle::new(corners, fill(c)))
                .map_err(render_err)?;
        }
        if let Some((c, w)) = edge {
            self.area
                .draw(&Rectangle::new(corners, stroke(c, w)))
                .map_err(render_err)?;
        }
        Ok(())
    }

    fn polygon(&self, pts: &[Pt], color: RGBColor) -> Res {
        let v: Vec<_> = pts.iter().map(|p| ipt(*p)).collect();
        self.area
            .draw(&Polygon::new(v, fill(color.to_rgba())))
            .map_err(render_err)
    }

    fn circle(&self, c: Pt, r: f64, style: ShapeStyle) -> Res {
        let r = r.round().max(1.0) as i32;
        self.area
            .draw(&Circle::new(ipt(c), r, style))
            .map_err(render_err)
    }

    fn text(&self, s: &str, at: Pt, f: Font, h: HPos, v: VPos) -> Res {
        self.text_t(s, at, f, Pos::new(h, v), FontTransform::None)
    }

    fn text_t(&self, s: &str, at: Pt, f: Font, pos: Pos, tr: FontTransform) -> Res {
        if s.is_empty() {
            return Ok(());
        }
        let fs = if f.bold {
            FontStyle::Bold
        } else if f.italic {
            FontStyle::Italic
        } else {
            FontStyle::Normal
        };
        let desc = FontDesc::new(FontFamily::SansSerif, f.px * 1.24, fs).transform(tr);
        let style = desc.color(&f.color).pos(pos);
        self.area
            .draw(&Text::new(s.to_string(), ipt(at), style))
            .map_err(render_err)
    }

    fn marker(&self, kind: Marker, c: Pt, size: f64, color: RGBColor) -> Res {
        let r = self.st.px(size);
        match kind {
            Marker::Circle => self.circle(c, r, fill(color.to_rgba())),
            Marker::Square => {
                let h = r * 0.9;
                self.rect(
                    Rect::new(c.0 - h, c.1 - h, 2.0 * h, 2.0 * h),
                    Some(color.to_rgba()),
                    None,
                )
            }
            Marker::TriangleUp => self.polygon(
                &[
                    (c.0, c.1 - 1.2 * r),
                    (c.0 + 1.1 * r, c.1 + 0.8 * r),
                    (c.0 - 1.1 * r, c.1 + 0.8 * r),
                ],
                color,
            ),
            Marker::TriangleDown => self.polygon(
                &[
                    (c.0, c.1 + 1.2 * r),
                    (c.0 + 1.1 * r, c.1 - 0.8 * r),
                    (c.0 - 1.1 * r, c.1 - 0.8 * r),
                ],
                color,
            ),
            Marker::Diamond => self.polygon(
                &[
                    (c.0, c.1 - 1.25 * r),
                    (c.0 + 1.0 * r, c.1),
                    (c.0, c.1 + 1.25 * r),
                    (c.0 - 1.0 * r, c.1),
                ],
                color,
            ),
        }
    }

    fn flutter_dot(&self, c: Pt) -> Res {
        let r = self.st.px(5.5);
        self.circle(c, r, fill(FLUTTER.to_rgba()))?;
        self.circle(c, r, stroke(FLUTTER_EDGE, self.st.stroke(1.0)))
    }

    fn divergence_tri(&self, c: Pt) -> Res {
        self.marker(Marker::TriangleUp, c, 5.5, DIVERGENCE)
    }

    fn arrow(&self, tip: Pt, dir: Pt, color: RGBColor) -> Res {
        let (l, hw) = (self.st.px(11.0), self.st.px(5.0));
        let base = (tip.0 - dir.0 * l, tip.1 - dir.1 * l);
        let perp = (-dir.1, dir.0);
        self.polygon(
            &[
                tip,
                (base.0 + perp.0 * hw, base.1 + perp.1 * hw),
                (base.0 + dir.0 * l * 0.25, base.1 + dir.1 * l * 0.25),
                (base.0 - perp.0 * hw, base.1 - perp.1 * hw),
            ],
            color,
        )
    }

    /// Text in a white, lightly framed box whose top-left corner is `r`'s.
    fn boxed_text(&self, s: &str, r: Rect, f: Font) -> Res {
        self.rect(
            r,
            Some(WHITE.mix(0.92)),
            Some((BOX_EDGE, self.st.stroke(1.0))),
        )?;
        self.text(
            s,
            (r.x0 + self.st.px(5.0), 0.5 * (r.y0 + r.y1)),
            f,
            HPos::Left,
            VPos::Center,
        )
    }

    fn boxed_size(&self, s: &str, f: Font) -> (f64, f64) {
        (
            text_w(s, f) + self.st.px(10.0),
            f.line_h() + self.st.px(6.0),
        )
    }
}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Marker {
    Circle,
    Square,
    TriangleUp,
    Diamond,
    TriangleDown,
}

const MARKERS: [Marker; 5] = [
    Marker::Circle,
    Marker::Square,
    Marker::TriangleUp,
    Marker::Diamond,
    Marker::TriangleDown,
];

/// Internal resolution factor: coordinates are integers, so drawing on a canvas this
/// many times larger (and declaring the requested size with a `viewBox`) gives
/// sub-pixel precision.
const OVERSAMPLE: u32 = 2;

/// Creates the SVG document, runs `draw` on it and returns the text.
fn render(width: u32, height: u32, draw: impl FnOnce(&Canvas) -> Res) -> Result<String, PlotError> {
    check_size(width, height)?;
    let (iw, ih) = (width * OVERSAMPLE, height * OVERSAMPLE);
    let mut buf = String::new();
    {
        let area = SVGBackend::with_string(&mut buf, (iw, ih)).into_drawing_area();
        area.fill(&WHITE).map_err(render_err)?;
        let mut st = Style::new(width, height);
        st.s *= OVERSAMPLE as f64;
        let canvas = Canvas {
            area,
            st,
            width: iw as f64,
            height: ih as f64,
        };
        draw(&canvas)?;
        canvas.area.present().map_err(render_err)?;
    }
    let inner = format!("<svg width=\"{iw}\" height=\"{ih}\"");
    if !buf.starts_with(&inner) {
        return Err(PlotError::Render("unexpected SVG header".into()));
    }
    Ok(buf.replacen(
        &inner,
        &format!("<svg width=\"{width}\" height=\"{height}\""),
        1,
    ))
}

// ---------------------------------------------------------------------------
// Frames, axes and layout

#[derive(Clone, Copy)]
struct Frame {
    r: Rect,
    w: Window,
}

impl Frame {
    fn px(&self, p: Pt) -> Pt {
        let (x, y) = (self.w.x, self.w.y);
        (
            self.r.x0 + (p.0 - x.0) / (x.1 - x.0) * self.r.w(),
            self.r.y1 - (p.1 - y.0) / (y.1 - y.0) * self.r.h(),
        )
    }
    fn px_line(&self, line: &[Pt]) -> Vec<Pt> {
        line.iter().map(|p| self.px(*p)).collect()
    }
}

struct Panel {
    f: Frame,
    xt: Ticks,
    yt: Ticks,
}

/// Vertical bands shared by every plot.
struct VLayout {
    title_y: f64,
    plot_top: f64,
    plot_bottom: f64,
}

fn v_layout(c: &Canvas, title: &str) -> VLayout {
    let st = &c.st;
    let title_y = st.px(12.0);
    let title_h = if title.trim().is_empty() {
        0.0
    } else {
        st.title().line_h()
    };
    let plot_top = title_y + title_h + st.px(20.0);
    let x_axis_h = st.px(5.0 + 4.0) + st.tick().line_h() + st.px(8.0) + st.axis().line_h();
    let plot_bottom = c.height - st.px(10.0) - x_axis_h;
    VLayout {
        title_y,
        plot_top,
        plot_bottom: plot_bottom.max(plot_top + 20.0),
    }
}

fn y_ticks_for(c: &Canvas, range: (f64, f64), h: f64) -> Ticks {
    ticks(range, ((h / c.st.px(42.0)) as usize).clamp(2, 12))
}

fn ticks_w(c: &Canvas, t: &Ticks) -> f64 {
    t.labels
        .iter()
        .map(|l| text_w(l, c.st.tick()))
        .fold(0.0, f64::max)
}

fn left_edge(c: &Canvas, y_ticks: &[&Ticks]) -> f64 {
    let st = &c.st;
    let w = y_ticks.iter().map(|t| ticks_w(c, t)).fold(0.0, f64::max);
    st.px(12.0) + st.axis().line_h() + st.px(8.0) + w + st.px(4.0 + 5.0)
}

fn x_ticks_for(c: &Canvas, range: (f64, f64), w: f64) -> Ticks {
    let mut n = ((w / c.st.px(85.0)) as usize).clamp(2, 14);
    loop {
        let t = ticks(range, n);
        let pitch = if t.values.len() > 1 {
            w * (t.values[1] - t.values[0]) / (range.1 - range.0)
        } else {
            w
        };
        if n <= 2 || ticks_w(c, &t) + c.st.px(14.0) <= pitch {
            return t;
        }
        n -= 1;
    }
}

fn draw_title(c: &Canvas, title: &str, lay: &VLayout) -> Res {
    c.text(
        title.trim(),
        (0.5 * c.width, lay.title_y),
        c.st.title(),
        HPos::Center,
        VPos::Top,
    )
}

fn draw_grid(c: &Canvas, p: &Panel) -> Res {
    let w = c.st.stroke(1.0);
    for &x in &p.xt.values {
        let (px, _) = p.f.px((x, 0.0));
        c.line(&[(px, p.f.r.y0), (px, p.f.r.y1)], GRID, w)?;
    }
    for &y in &p.yt.values {
        let (_, py) = p.f.px((0.0, y));
        c.line(&[(p.f.r.x0, py), (p.f.r.x1, py)], GRID, w)?;
    }
    Ok(())
}

/// Frame box, tick marks, tick labels and axis titles.
fn draw_axes(c: &Canvas, p: &Panel, x_desc: Option<&str>, y_desc: &str) -> Res {
    let st = &c.st;
    let r = p.f.r;
    let w = st.stroke(1.0);
    let tick = st.px(5.0);
    c.rect(r, None, Some((AXIS, w)))?;
    for (i, v) in p.xt.values.iter().enumerate() {
        let (px, _) = p.f.px((*v, 0.0));
        c.line(&[(px, r.y1), (px, r.y1 + tick)], AXIS, w)?;
        if let (Some(l), Some(_)) = (p.xt.labels.get(i), x_desc) {
            c.text(
                l,
                (px, r.y1 + tick + st.px(4.0)),
                st.tick(),
                HPos::Center,
                VPos::Top,
            )?;
        }
    }
    for (v, l) in p.yt.values.iter().zip(&p.yt.labels) {
        let (_, py) = p.f.px((0.0, *v));
        c.line(&[(r.x0 - tick, py), (r.x0, py)], AXIS, w)?;
        c.text(
            l,
            (r.x0 - tick - st.px(4.0), py),
            st.tick(),
            HPos::Right,
            VPos::Center,
        )?;
    }
    if let Some(x_desc) = x_desc {
        let y = r.y1 + tick + st.px(4.0) + st.tick().line_h() + st.px(8.0);
        c.text(
            x_desc.trim(),
            (0.5 * (r.x0 + r.x1), y),
            st.axis(),
            HPos::Center,
            VPos::Top,
        )?;
    }
    c.text_t(
        y_desc.trim(),
        (st.px(12.0), 0.5 * (r.y0 + r.y1)),
        st.axis(),
        Pos::new(HPos::Center, VPos::Top),
        FontTransform::Rotate270,
    )
}

fn no_data(c: &Canvas, r: Rect, msg: &str) -> Res {
    let f = Font {
        px: c.st.px(15.0),
        ..c.st.note()
    };
    c.text(
        msg,
        (0.5 * (r.x0 + r.x1), 0.5 * (r.y0 + r.y1)),
        f,
        HPos::Center,
        VPos::Center,
    )
}

// ---------------------------------------------------------------------------
// Legend and label placement

#[derive(Clone, Copy)]
enum Swatch {
    Line(RGBColor),
    LineMarker(RGBColor, Marker),
    Dashed(RGBColor),
    Flutter,
    Divergence,
    Start,
    Arrow,
    None,
}

struct Item {
    label: String,
    swatch: Swatch,
}

struct Legend {
    items: Vec<Item>,
    rows: usize,
    col_w: f64,
    row_h: f64,
    w: f64,
    h: f64,
}

fn legend_layout(c: &Canvas, items: Vec<Item>, max_h: f64) -> Legend {
    let st = &c.st;
    let f = st.legend();
    let row_h = f.line_h() + st.px(4.0);
    let pad = st.px(8.0);
    let n = items.len().max(1);
    let fit_rows = (((max_h - 2.0 * pad) / row_h).floor() as usize).max(1);
    let cols = n.div_ceil(fit_rows).clamp(1, 4);
    let rows = n.div_ceil(cols);
    let label_w = items
        .iter()
        .map(|i| {
            text_w(
                &i.label,
                if matches!(i.swatch, Swatch::None) {
                    st.note()
                } else {
                    f
                },
            )
        })
        .fold(0.0, f64::max);
    let col_w = st.px(28.0) + st.px(6.0) + label_w + st.px(10.0);
    Legend {
        items,
        rows,
        col_w,
        row_h,
        w: cols as f64 * col_w + 2.0 * pad - st.px(10.0),
        h: rows as f64 * row_h + 2.0 * pad - st.px(4.0),
    }
}

fn draw_legend(c: &Canvas, lg: &Legend, at: (f64, f64)) -> Res {
    let st = &c.st;
    if lg.items.is_empty() {
        return Ok(());
    }
    let pad = st.px(8.0);
    c.rect(
        Rect::new(at.0, at.1, lg.w, lg.h),
        Some(WHITE.mix(0.93)),
        Some((BOX_EDGE, st.stroke(1.0))),
    )?;
    let sw = st.px(28.0);
    for (i, item) in lg.items.iter().enumerate() {
        let (col, row) = (i / lg.rows, i % lg.rows);
        let x = at.0 + pad + col as f64 * lg.col_w;
        let y = at.1 + pad + (row as f64 + 0.5) * lg.row_h - st.px(2.0);
        let mid = (x + 0.5 * sw, y);
        let bar = |color: RGBColor| {
            let t = st.px(1.0).max(1.0);
            c.rect(
                Rect::new(x, y - t, sw, 2.0 * t),
                Some(color.to_rgba()),
                None,
            )
        };
        match item.swatch {
            Swatch::Line(col) => bar(col)?,
            Swatch::LineMarker(col, m) => {
                bar(col)?;
                c.marker(m, mid, 4.0, col)?;
            }
            Swatch::Dashed(col) => c.dashed((x, y), (x + sw, y), col, st.stroke(1.0), 4.0)?,
            Swatch::Flutter => c.flutter_dot(mid)?,
            Swatch::Divergence => c.divergence_tri(mid)?,
            Swatch::Start => {
                c.circle(mid, st.px(4.0), fill(WHITE.to_rgba()))?;
                c.circle(mid, st.px(4.0), stroke(TEXT_SOFT, st.stroke(1.5)))?;
            }
            Swatch::Arrow => {
                c.line(
                    &[(x, y), (x + sw - st.px(4.0), y)],
                    TEXT_SOFT,
                    st.stroke(1.5),
                )?;
                c.arrow((x + sw, y), (1.0, 0.0), TEXT_SOFT)?;
            }
            Swatch::None => {}
        }
        let f = if matches!(item.swatch, Swatch::None) {
            st.note()
        } else {
            st.legend()
        };
        c.text(
            &item.label,
            (x + sw + st.px(6.0), y),
            f,
            HPos::Left,
            VPos::Center,
        )?;
    }
    Ok(())
}

/// What a legend or label should not cover.
#[derive(Default)]
struct Obstacles {
    points: Vec<Pt>,
    rects: Vec<Rect>,
}

impl Obstacles {
    fn add_line(&mut self, line_px: &[Pt], step: f64) {
        sample_px(line_px, step, &mut self.points);
    }
    fn score(&self, r: &Rect, slack: f64) -> f64 {
        let grown = r.inflate(slack);
        let hits = self.points.iter().filter(|p| grown.contains(**p)).count() as f64;
        let boxes = self.rects.iter().filter(|o| o.overlaps(&grown)).count() as f64;
        hits + 1000.0 * boxes
    }
}

/// The least-covering candidate that fits in `bounds` (earlier ones win ties).
fn best_spot(cands: &[Rect], bounds: &Rect, obs: &Obstacles, slack: f64) -> Option<(usize, f64)> {
    let mut best: Option<(usize, f64)> = None;
    for (i, r) in cands.iter().enumerate() {
        if !bounds.contains_rect(r) {
            continue;
        }
        let s = obs.score(r, slack);
        if best.is_none_or(|(_, b)| s < b) {
            best = Some((i, s));
        }
    }
    best
}

fn legend_spots(frame: &Rect, lg: &Legend, inset: f64) -> Vec<Rect> {
    let (w, h) = (lg.w, lg.h);
    let (l, r) = (frame.x0 + inset, frame.x1 - inset - w);
    let (t, b) = (frame.y0 + inset, frame.y1 - inset - h);
    let (cx, cy) = (
        0.5 * (frame.x0 + frame.x1 - w),
        0.5 * (frame.y0 + frame.y1 - h),
    );
    [
        (r, t),
        (l, t),
        (r, b),
        (l, b),
        (cx, t),
        (cx, b),
        (r, cy),
        (l, cy),
    ]
    .iter()
    .map(|&(x, y)| Rect::new(x, y, w, h))
    .collect()
}

/// Where the legend goes: inside `frame` if some spot covers (almost) nothing.
enum LegendPlace {
    Inside(Rect),
    Outside,
}

fn place_legend(c: &Canvas, lg: &Legend, frame: &Rect, obs: &Obstacles) -> LegendPlace {
    let spots = legend_spots(frame, lg, c.st.px(8.0));
    match best_spot(&spots, frame, obs, c.st.px(3.0)) {
        Some((i, s)) if s <= 2.0 => LegendPlace::Inside(spots[i]),
        _ => LegendPlace::Outside,
    }
}

/// Candidate boxes around an anchor, nearest first.
fn label_spots(a: Pt, w: f64, h: f64, g: f64) -> Vec<Rect> {
    let far = 2.2 * h + g;
    [
        (a.0 + g, a.1 - g - h),
        (a.0 - g - w, a.1 - g - h),
        (a.0 + g, a.1 + g),
        (a.0 - g - w, a.1 + g),
        (a.0 - 0.5 * w, a.1 - 1.6 * g - h),
        (a.0 - 0.5 * w, a.1 + 1.6 * g),
        (a.0 + g, a.1 - far - h),
        (a.0 - g - w, a.1 - far - h),
        (a.0 + g, a.1 + far),
        (a.0 - g - w, a.1 + far),
        (a.0 + g, a.1 - 2.0 * far - h),
        (a.0 - g - w, a.1 - 2.0 * far - h),
    ]
    .iter()
    .map(|&(x, y)| Rect::new(x, y, w, h))
    .collect()
}

/// Places and draws boxed labels next to their anchors, avoiding `obs` and each other.
fn draw_labels(c: &Canvas, labels: &[(Pt, String)], bounds: &Rect, obs: &mut Obstacles) -> Res {
    let f = c.st.annot();
    let g = c.st.px(9.0);
    for (anchor, text) in labels {
        let text = text.trim();
        if text.is_empty() {
            continue;
        }
        let (w, h) = c.boxed_size(text, f);
        let spots = label_spots(*anchor, w, h, g);
        let (i, r) = match best_spot(&spots, bounds, obs, c.st.px(2.0)) {
            Some((i, _)) => (i, spots[i]),
            None => {
                let x = anchor.0.clamp(bounds.x0, (bounds.x1 - w).max(bounds.x0));
                let y = (anchor.1 - g - h).clamp(bounds.y0, (bounds.y1 - h).max(bounds.y0));
                (usize::MAX, Rect::new(x, y, w, h))
            }
        };
        let to = r.nearest(*anchor);
        let d = (to.0 - anchor.0).hypot(to.1 - anchor.1);
        if i != usize::MAX && d > c.st.px(8.0) {
            let k = c.st.px(6.5) / d;
            let from = (
                anchor.0 + (to.0 - anchor.0) * k,
                anchor.1 + (to.1 - anchor.1) * k,
            );
            c.line(&[from, to], TEXT_SOFT, c.st.stroke(1.0))?;
        }
        c.boxed_text(text, r, f)?;
        obs.rects.push(r);
    }
    Ok(())
}

// ---------------------------------------------------------------------------
// V-g / V-ω

/// Damping axis window for a V-g plot.
///
/// Rule: take the extent of all plottable damping values, intersect it with
/// [[`DAMPING_MIN`], [`DAMPING_MAX`]] = [−1, 0.5], always include g = 0, give it a span
/// of at least 0.05, then pad 6 % on each side. Returns the window and whether
/// some values fall outside it (then a note says so above the panel).
fn damping_window(modes: &[ModeCurve]) -> ((f64, f64), bool) {
    let values = || {
        modes.iter().flat_map(|m| {
            m.x.iter()
                .zip(&m.damping)
                .filter(|(x, _)| ok(**x))
                .map(|(_, g)| *g)
        })
    };
    let (lo, hi) = match extent(values()) {
        Some((lo, hi)) => (lo.clamp(DAMPING_MIN, 0.0), hi.clamp(0.0, DAMPING_MAX)),
        None => (-0.1, 0.05),
    };
    let (lo, hi) = widen(lo, hi, 0.05);
    let pad = 0.06 * (hi - lo);
    let (lo, hi) = (lo - pad, hi + pad);
    let clipped = values().filter(|g| ok(*g)).any(|g| g < lo || g > hi);
    ((lo, hi), clipped)
}

/// Renders a V-g / V-ω plot: damping g (top) and frequency ω (bottom) against x.
///
/// The damping axis spans the plottable damping data limited to [−1, 0.5] and always
/// shows g = 0 (see [`DAMPING_MIN`]); values beyond are clipped at the frame and
/// a note above the panel says the axis is limited. The frequency axis starts at 0
/// when that costs at most half of it. Flutter points are red circles at g = 0 and at
/// their frequency, with their label in the top panel; divergence points are dark
/// triangles. Empty input gives a valid SVG saying "no data".
pub fn vg_svg(plot: &VgPlot, width: u32, height: u32) -> Result<String, PlotError> {
    for (i, m) in plot.modes.iter().enumerate() {
        let name = name_or(&m.name, "mode", i);
        check_len(&name, "damping", m.x.len(), m.damping.len())?;
        check_len(&name, "frequency", m.x.len(), m.frequency.len())?;
    }
    render(width, height, |c| draw_vg(c, plot))
}

/// Mode index, pixel polylines and isolated pixel points.
type Drawn = (usize, Vec<Vec<Pt>>, Vec<Pt>);

fn draw_vg(c: &Canvas, plot: &VgPlot) -> Res {
    let st = &c.st;
    let marks_ok = |v: &[Mark]| -> Vec<Mark> { v.iter().filter(|m| ok(m.x)).cloned().collect() };
    let flutter = marks_ok(&plot.flutter);
    let divergence = marks_ok(&plot.divergence);

    let x_ext = plot.modes.iter().fold(None, |acc, m| {
        let xs =
            m.x.iter()
                .enumerate()
                .filter(|&(i, _)| ok(m.damping[i]) || ok(m.frequency[i]));
        merge(acc, extent(xs.map(|(_, x)| *x)))
    });
    let has_data = x_ext.is_some();
    let x_ext = merge(
        x_ext,
        extent(flutter.iter().chain(&divergence).map(|m| m.x)),
    );
    let xr = axis_window(x_ext, (0.0, 1.0), false, 0.0);
    let (gr, g_clipped) = damping_window(&plot.modes);
    let w_ext = plot.modes.iter().fold(None, |acc, m| {
        let ws =
            m.x.iter()
                .zip(&m.frequency)
                .filter(|(x, _)| ok(**x))
                .map(|(_, w)| *w);
        merge(acc, extent(ws))
    });
    let w_ext = merge(
        w_ext,
        extent(flutter.iter().chain(&divergence).map(|m| m.frequency)),
    );
    let wr = axis_window(w_ext, (0.0, 1.0), true, 0.06);

    let lay = v_layout(c, &plot.title);
    let gap = st.px(14.0);
    let total = lay.plot_bottom - lay.plot_top - gap;
    let top_h = 0.56 * total;
    let (t0, t1) = (lay.plot_top, lay.plot_top + top_h);
    let (b0, b1) = (t1 + gap, lay.plot_bottom);
    let gt = y_ticks_for(c, gr, t1 - t0);
    let wt = y_ticks_for(c, wr, b1 - b0);
    let left = left_edge(c, &[&gt, &wt]);
    let right_full = c.width - st.px(22.0);

    let mut items: Vec<Item> = plot
        .modes
        .iter()
        .enumerate()
        .map(|(i, m)| Item {
            label: name_or(&m.name, "mode", i),
            swatch: Swatch::Line(colour(i)),
        })
        .collect();
    if !flutter.is_empty() {
        items.push(Item {
            label: "flutter".into(),
            swatch: Swatch::Flutter,
        });
    }
    if !divergence.is_empty() {
        items.push(Item {
            label: "divergence".into(),
            swatch: Swatch::Divergence,
        });
    }
    let lg = legend_layout(c, items, t1 - t0 - st.px(16.0));

    let panels = |right: f64| {
        let xt = x_ticks_for(c, xr, right - left);
        let top = Panel {
            f: Frame {
                r: Rect {
                    x0: left,
                    y0: t0,
                    x1: right,
                    y1: t1,
                },
                w: Window { x: xr, y: gr },
            },
            xt: ticks(xr, 2),
            yt: y_ticks_for(c, gr, t1 - t0),
        };
        let bottom = Panel {
            f: Frame {
                r: Rect {
                    x0: left,
                    y0: b0,
                    x1: right,
                    y1: b1,
                },
                w: Window { x: xr, y: wr },
            },
            xt,
            yt: y_ticks_for(c, wr, b1 - b0),
        };
        (top, bottom)
    };
    let curves = |f: &Frame, damping: bool| -> Vec<Drawn> {
        plot.modes
            .iter()
            .enumerate()
            .map(|(i, m)| {
                let ys = if damping { &m.damping } else { &m.frequency };
                let pts: Vec<Pt> = m.x.iter().copied().zip(ys.iter().copied()).collect();
                let (lines, singles) = clip_polyline(&pts, &f.w);
                (
                    i,
                    lines.iter().map(|l| f.px_line(l)).collect(),
                    singles.iter().map(|p| f.px(*p)).collect(),
                )
            })
            .collect()
    };
    let top_obstacles = |f: &Frame, lines: &[Drawn]| {
        let mut obs = Obstacles::default();
        for (_, ls, singles) in lines {
            for l in ls {
                obs.add_line(l, st.px(3.0));
            }
            obs.points.extend(singles);
        }
        for m in flutter.iter().chain(&divergence) {
            let p = f.px((m.x, 0.0));
            if f.r.contains(p) {
                obs.rects
                    .push(Rect::new(p.0, p.1, 0.0, 0.0).inflate(st.px(7.0)));
            }
        }
        obs
    };

    let (mut top, mut bottom) = panels(right_full);
    let mut obs = top_obstacles(&top.f, &curves(&top.f, true));
    let mut legend_at = None;
    if !lg.items.is_empty() {
        match place_legend(c, &lg, &top.f.r, &obs) {
            LegendPlace::Inside(r) => legend_at = Some((r.x0, r.y0)),
            LegendPlace::Outside => {
                let right = (right_full - lg.w - st.px(12.0)).max(left + 0.4 * (right_full - left));
                (top, bottom) = panels(right);
                obs = top_obstacles(&top.f, &curves(&top.f, true));
                legend_at = Some((right + st.px(12.0), t0));
            }
        }
    }
    top.xt = Ticks {
        values: bottom.xt.values.clone(),
        labels: Vec::new(),
    };

    draw_title(c, &plot.title, &lay)?;
    if g_clipped {
        let note = format!(
            "damping axis limited to [{}, {}]; curves leaving it are cut at the frame",
            short_num(DAMPING_MIN),
            short_num(DAMPING_MAX)
        );
        c.text(
            &note,
            (top.f.r.x1, t0 - st.px(4.0)),
            st.note(),
            HPos::Right,
            VPos::Bottom,
        )?;
    }
    for p in [&top, &bottom] {
        draw_grid(c, p)?;
    }
    let zl = (top.f.px((xr.0, 0.0)), top.f.px((xr.1, 0.0)));
    c.dashed(zl.0, zl.1, AXIS, st.stroke(1.0), 6.0)?;
    for (marks, col) in [(&flutter, FLUTTER), (&divergence, DIVERGENCE)] {
        for m in marks.iter() {
            let (x, _) = top.f.px((m.x, 0.0));
            if x >= left && x <= top.f.r.x1 {
                for p in [&top, &bottom] {
                    c.dashed(
                        (x, p.f.r.y0),
                        (x, p.f.r.y1),
                        lighten(col, 0.45),
                        st.stroke(1.0),
                        3.0,
                    )?;
                }
            }
        }
    }
    for (p, damping) in [(&top, true), (&bottom, false)] {
        for (i, lines, singles) in curves(&p.f, damping) {
            draw_series(c, &lines, &singles, colour(i))?;
        }
    }
    let mut labels = Vec::new();
    for (marks, is_flutter) in [(&flutter, true), (&divergence, false)] {
        for m in marks.iter() {
            let pt = top.f.px((m.x, 0.0));
            if top.f.w.inside((m.x, 0.0)) {
                labels.push((pt, m.label.clone()));
                if is_flutter {
                    c.flutter_dot(pt)?
                } else {
                    c.divergence_tri(pt)?
                }
            }
            if ok(m.frequency) && bottom.f.w.inside((m.x, m.frequency)) {
                let pb = bottom.f.px((m.x, m.frequency));
                if is_flutter {
                    c.flutter_dot(pb)?
                } else {
                    c.divergence_tri(pb)?
                }
            }
        }
    }
    let g_label = match plot.damping_label.trim() {
        "" => "Damping g",
        l => l,
    };
    draw_axes(c, &top, None, g_label)?;
    draw_axes(c, &bottom, Some(&plot.x_label), "Frequency ω (rad/s)")?;
    if let Some(at) = legend_at {
        obs.rects.push(Rect::new(at.0, at.1, lg.w, lg.h));
    }
    draw_labels(c, &labels, &top.f.r.inflate(-st.px(3.0)), &mut obs)?;
    if let Some(at) = legend_at {
        draw_legend(c, &lg, at)?;
    }
    if !has_data {
        no_data(c, top.f.r, "no data")?;
    }
    Ok(())
}

// ---------------------------------------------------------------------------
// Single-panel plots

fn single_panel(c: &Canvas, lay: &VLayout, w: Window, right: f64) -> Panel {
    let yt = y_ticks_for(c, w.y, lay.plot_bottom - lay.plot_top);
    let left = left_edge(c, &[&yt]);
    let right = right.max(left + c.st.px(60.0));
    Panel {
        f: Frame {
            r: Rect {
                x0: left,
                y0: lay.plot_top,
                x1: right,
                y1: lay.plot_bottom,
            },
            w,
        },
        xt: x_ticks_for(c, w.x, right - left),
        yt,
    }
}

/// Lays out one panel and its legend: inside where it hides least, else to the right
/// of the frame (beyond `extra_right` px reserved for labels next to the frame).
fn panel_with_legend(
    c: &Canvas,
    lay: &VLayout,
    w: Window,
    extra_right: f64,
    lg: &Legend,
    obstacles: impl Fn(&Frame) -> Obstacles,
) -> (Panel, Option<Pt>, Obstacles) {
    let st = &c.st;
    let right_full = c.width - st.px(22.0) - extra_right;
    let panel = single_panel(c, lay, w, right_full);
    let obs = obstacles(&panel.f);
    if lg.items.is_empty() {
        return (panel, None, obs);
    }
    match place_legend(c, lg, &panel.f.r, &obs) {
        LegendPlace::Inside(r) => (panel, Some((r.x0, r.y0)), obs),
        LegendPlace::Outside => {
            let right = right_full - lg.w - st.px(12.0);
            let panel = single_panel(c, lay, w, right);
            let obs = obstacles(&panel.f);
            let at = (panel.f.r.x1 + extra_right + st.px(12.0), panel.f.r.y0);
            (panel, Some(at), obs)
        }
    }
}

/// Draws pixel polylines, with a dot for isolated points and for lines too short to see.
fn draw_series(c: &Canvas, lines: &[Vec<Pt>], singles: &[Pt], col: RGBColor) -> Res {
    let dot = |p: Pt| c.circle(p, c.st.px(2.5), fill(col.to_rgba()));
    for l in lines {
        c.line(l, col, c.st.stroke(2.0))?;
        let tiny = |e: Option<(f64, f64)>| e.is_none_or(|(a, b)| b - a < c.st.px(2.0));
        if tiny(extent(l.iter().map(|p| p.0))) && tiny(extent(l.iter().map(|p| p.1))) {
            dot(l[0])?;
        }
    }
    singles.iter().try_for_each(|p| dot(*p))
}

/// Pixel polylines and isolated pixel points of a data series inside a frame.
fn series_px(points: &[Pt], f: &Frame) -> (Vec<Vec<Pt>>, Vec<Pt>) {
    let (lines, singles) = clip_polyline(points, &f.w);
    (
        lines.iter().map(|l| f.px_line(l)).collect(),
        singles.iter().map(|p| f.px(*p)).collect(),
    )
}

fn finish(c: &Canvas, lg: &Legend, at: Option<Pt>) -> Res {
    match at {
        Some(at) => draw_legend(c, lg, at),
        None => Ok(()),
    }
}

// ---------------------------------------------------------------------------
// Fan diagram

const RPM_TO_RAD_S: f64 = 2.0 * std::f64::consts::PI / 60.0;

/// Renders a fan (Campbell) diagram: mode frequencies (rad/s) against rotor speed (rpm).
///
/// Both axes start at 0 when that costs at most half of the axis. The per-rev lines
/// n·Ω (Ω = rpm·2π/60) are dashed grey and labelled "1P", "2P", … where they leave the
/// frame (a label that would collide with another is left out); the nominal speed is a
/// dashed vertical line labelled "Ω0 = … rpm". Empty input gives a valid SVG saying "no data".
pub fn fan_svg(plot: &FanPlot, width: u32, height: u32) -> Result<String, PlotError> {
    for (i, (name, f)) in plot.modes.iter().enumerate() {
        check_len(
            &name_or(name, "mode", i),
            "frequency",
            plot.rpm.len(),
            f.len(),
        )?;
    }
    render(width, height, |c| draw_fan(c, plot))
}

fn draw_fan(c: &Canvas, plot: &FanPlot) -> Res {
    let st = &c.st;
    let nominal = plot.nominal_rpm.filter(|v| ok(*v));
    let modes: Vec<Vec<Pt>> = plot
        .modes
        .iter()
        .map(|(_, f)| plot.rpm.iter().copied().zip(f.iter().copied()).collect())
        .collect();
    let good = |p: &&Pt| ok(p.0) && ok(p.1);
    let pts = || modes.iter().flatten().filter(good);
    let has_data = pts().next().is_some();
    let x_ext = if has_data {
        extent(pts().map(|p| p.0))
    } else {
        extent(plot.rpm.iter().copied())
    };
    let xr = axis_window(merge(x_ext, nominal.map(|v| (v, v))), (0.0, 1.0), true, 0.0);
    let n_lines = plot.per_rev.min(MAX_PER_REV);
    let y_ext = extent(pts().map(|p| p.1))
        .or_else(|| (n_lines > 0).then(|| (0.0, n_lines as f64 * RPM_TO_RAD_S * xr.1.abs())));
    let yr = axis_window(y_ext, (0.0, 1.0), true, 0.08);
    let w = Window { x: xr, y: yr };

    let rev_font = st.annot().color(TEXT_SOFT);
    let rev_w = if n_lines > 0 {
        text_w(&format!("{n_lines}P"), rev_font) + st.px(8.0)
    } else {
        0.0
    };
    let mut items: Vec<Item> = plot
        .modes
        .iter()
        .enumerate()
        .map(|(i, (name, _))| Item {
            label: name_or(name, "mode", i),
            swatch: Swatch::Line(colour(i)),
        })
        .collect();
    if n_lines > 0 {
        items.push(Item {
            label: "per-rev n·Ω".into(),
            swatch: Swatch::Dashed(GUIDE),
        });
    }
    let lay = v_layout(c, &plot.title);
    let lg = legend_layout(c, items, lay.plot_bottom - lay.plot_top - st.px(16.0));
    let rev_lines = |f: &Frame| -> Vec<(usize, Vec<Pt>)> {
        (1..=n_lines)
            .filter_map(|n| {
                let k = n as f64 * RPM_TO_RAD_S;
                let (a, b) = ((xr.0, k * xr.0), (xr.1, k * xr.1));
                let (t0, t1) = clip_segment(a, b, &f.w)?;
                let at = |t: f64| (a.0 + (b.0 - a.0) * t, a.1 + (b.1 - a.1) * t);
                (t1 > t0).then(|| (n, vec![at(t0), at(t1)]))
            })
            .collect()
    };
    let obstacles = |f: &Frame| {
        let mut obs = Obstacles::default();
        for m in &modes {
            let (lines, singles) = series_px(m, f);
            for l in &lines {
                obs.add_line(l, st.px(3.0));
            }
            obs.points.extend(singles);
        }
        for (_, l) in rev_lines(f) {
            obs.add_line(&f.px_line(&l), st.px(12.0));
        }
        obs
    };
    let (panel, legend_at, mut obs) = panel_with_legend(c, &lay, w, rev_w, &lg, obstacles);
    let f = panel.f;

    draw_title(c, &plot.title, &lay)?;
    draw_grid(c, &panel)?;
    let mut placed: Vec<Rect> = Vec::new();
    for (n, l) in rev_lines(&f) {
        let (mut a, b) = (f.px(l[0]), f.px(l[1]));
        if l[0] == (0.0, 0.0) {
            let len = (b.0 - a.0).hypot(b.1 - a.1);
            let skip = st.px(18.0).min(len / 3.0) / len.max(1e-9);
            a = (a.0 + (b.0 - a.0) * skip, a.1 + (b.1 - a.1) * skip);
        }
        c.dashed(a, b, GUIDE, st.stroke(1.0), 5.0)?;
        let label = format!("{n}P");
        let (tw, th) = (text_w(&label, rev_font), rev_font.line_h());
        let on_right = (l[1].0 - xr.1).abs() <= 1e-9 * (xr.1 - xr.0);
        let (at, h, v, r) = if on_right {
            let x = f.r.x1 + st.px(4.0);
            (
                (x, b.1),
                HPos::Left,
                VPos::Center,
                Rect::new(x, b.1 - 0.5 * th, tw, th),
            )
        } else {
            let y = f.r.y0 - st.px(3.0);
            (
                (b.0, y),
                HPos::Center,
                VPos::Bottom,
                Rect::new(b.0 - 0.5 * tw, y - th, tw, th),
            )
        };
        if !placed.iter().any(|p| p.overlaps(&r.inflate(st.px(1.5)))) {
            c.text(&label, at, rev_font, h, v)?;
            placed.push(r);
        }
    }
    if let Some(rpm) = nominal {
        let (x, _) = f.px((rpm, 0.0));
        c.dashed((x, f.r.y0), (x, f.r.y1), TEXT, st.stroke(1.5), 7.0)?;
    }
    for (i, m) in modes.iter().enumerate() {
        let (lines, singles) = series_px(m, &f);
        draw_series(c, &lines, &singles, colour(i))?;
    }
    draw_axes(
        c,
        &panel,
        Some("Rotor speed Ω (rpm)"),
        "Frequency ω (rad/s)",
    )?;
    if let Some(at) = legend_at {
        obs.rects.push(Rect::new(at.0, at.1, lg.w, lg.h));
    }
    if let Some(rpm) = nominal {
        let text = format!("Ω0 = {} rpm", short_num(rpm));
        let (tw, th) = c.boxed_size(&text, st.annot());
        let (x, _) = f.px((rpm, 0.0));
        let g = st.px(6.0);
        let (top, bottom) = (f.r.y0 + g, f.r.y1 - g - th);
        let mid = 0.5 * (top + bottom);
        let spots: Vec<Rect> = [
            (x + g, top),
            (x - g - tw, top),
            (x + g, bottom),
            (x - g - tw, bottom),
            (x + g, mid),
            (x - g - tw, mid),
        ]
        .iter()
        .map(|&(x, y)| Rect::new(x, y, tw, th))
        .collect();
        if let Some((i, _)) = best_spot(&spots, &f.r, &obs, st.px(2.0)) {
            c.boxed_text(&text, spots[i], st.annot())?;
        }
    }
    finish(c, &lg, legend_at)?;
    if !has_data {
        no_data(c, f.r, "no data")?;
    }
    Ok(())
}

// ---------------------------------------------------------------------------
// Root locus

/// Renders a root locus: ω (rad/s) against σ (1/s), with the unstable half-plane σ > 0
/// lightly tinted behind a vertical zero line. Each curve starts with a hollow circle
/// (lowest speed) and carries arrowheads pointing towards increasing speed. Empty input
/// gives a valid SVG saying "no data".
pub fn locus_svg(plot: &RootLocus, width: u32, height: u32) -> Result<String, PlotError> {
    for (i, cv) in plot.curves.iter().enumerate() {
        check_len(
            &name_or(&cv.name, "root", i),
            "omega",
            cv.sigma.len(),
            cv.omega.len(),
        )?;
    }
    render(width, height, |c| draw_locus(c, plot))
}

/// Points and unit directions at the given fractions of the total length of `lines`.
fn along(lines: &[Vec<Pt>], fracs: &[f64]) -> Vec<(Pt, Pt)> {
    let seg_len = |a: Pt, b: Pt| (b.0 - a.0).hypot(b.1 - a.1);
    let total: f64 = lines
        .iter()
        .flat_map(|l| l.windows(2))
        .map(|s| seg_len(s[0], s[1]))
        .sum();
    let mut out = Vec::new();
    for &fr in fracs {
        let mut left = fr * total;
        'find: for l in lines {
            for s in l.windows(2) {
                let d = seg_len(s[0], s[1]);
                if d > 0.0 && left <= d {
                    let dir = ((s[1].0 - s[0].0) / d, (s[1].1 - s[0].1) / d);
                    let t = left / d;
                    out.push((
                        (
                            s[0].0 + (s[1].0 - s[0].0) * t,
                            s[0].1 + (s[1].1 - s[0].1) * t,
                        ),
                        dir,
                    ));
                    break 'find;
                }
                left -= d;
            }
        }
    }
    out
}

fn draw_locus(c: &Canvas, plot: &RootLocus) -> Res {
    let st = &c.st;
    let curves: Vec<Vec<Pt>> = plot
        .curves
        .iter()
        .map(|cv| {
            cv.sigma
                .iter()
                .copied()
                .zip(cv.omega.iter().copied())
                .collect()
        })
        .collect();
    let good = |p: &&Pt| ok(p.0) && ok(p.1);
    let pts = || curves.iter().flatten().filter(good);
    let has_data = pts().next().is_some();
    let (sx0, sx1) = extent(pts().map(|p| p.0)).unwrap_or((-1.0, 0.0));
    let (sx0, sx1) = widen(sx0.min(0.0), sx1.max(0.0), 1e-3);
    let pad = 0.06 * (sx1 - sx0);
    let xr = (sx0 - pad, sx1 + pad);
    let yr = axis_window(extent(pts().map(|p| p.1)), (0.0, 1.0), true, 0.06);
    let w = Window { x: xr, y: yr };

    let mut items: Vec<Item> = plot
        .curves
        .iter()
        .enumerate()
        .map(|(i, cv)| Item {
            label: name_or(&cv.name, "root", i),
            swatch: Swatch::Line(colour(i)),
        })
        .collect();
    if has_data {
        items.push(Item {
            label: "lowest speed".into(),
            swatch: Swatch::Start,
        });
        items.push(Item {
            label: "increasing speed".into(),
            swatch: Swatch::Arrow,
        });
    }
    let lay = v_layout(c, &plot.title);
    let lg = legend_layout(c, items, lay.plot_bottom - lay.plot_top - st.px(16.0));
    let start = |cv: &[Pt]| cv.iter().copied().find(|p| ok(p.0) && ok(p.1));
    let obstacles = |f: &Frame| {
        let mut obs = Obstacles::default();
        for cv in &curves {
            let (lines, singles) = series_px(cv, f);
            for l in &lines {
                obs.add_line(l, st.px(3.0));
            }
            obs.points.extend(singles);
            if let Some(p) = start(cv).filter(|p| f.w.inside(*p)) {
                let p = f.px(p);
                obs.rects
                    .push(Rect::new(p.0, p.1, 0.0, 0.0).inflate(st.px(5.0)));
            }
        }
        obs
    };
    let (panel, legend_at, mut obs) = panel_with_legend(c, &lay, w, 0.0, &lg, obstacles);
    let f = panel.f;

    draw_title(c, &plot.title, &lay)?;
    let (zx, _) = f.px((0.0, 0.0));
    c.rect(Rect { x0: zx, ..f.r }, Some(FLUTTER.mix(0.06)), None)?;
    draw_grid(c, &panel)?;
    c.line(&[(zx, f.r.y0), (zx, f.r.y1)], AXIS, st.stroke(1.5))?;
    for (i, cv) in curves.iter().enumerate() {
        let col = colour(i);
        let (lines, singles) = series_px(cv, &f);
        draw_series(c, &lines, &singles, col)?;
        let total: f64 = lines
            .iter()
            .flat_map(|l| l.windows(2))
            .map(|s| (s[1].0 - s[0].0).hypot(s[1].1 - s[0].1))
            .sum();
        let fracs: &[f64] = if total > st.px(240.0) {
            &[0.2, 0.5, 0.8]
        } else if total > st.px(24.0) {
            &[0.55]
        } else {
            &[]
        };
        for (p, d) in along(&lines, fracs) {
            let tip = (p.0 + d.0 * st.px(5.0), p.1 + d.1 * st.px(5.0));
            c.arrow(tip, d, col)?;
        }
        if let Some(p) = start(cv).filter(|p| f.w.inside(*p)) {
            let p = f.px(p);
            c.circle(p, st.px(4.0), fill(WHITE.to_rgba()))?;
            c.circle(p, st.px(4.0), stroke(col, st.stroke(1.5)))?;
        }
    }
    draw_axes(
        c,
        &panel,
        Some("Real part σ (1/s)"),
        "Imaginary part ω (rad/s)",
    )?;
    if let Some(at) = legend_at {
        obs.rects.push(Rect::new(at.0, at.1, lg.w, lg.h));
    }
    let note = "unstable σ > 0";
    let nf = st.note().color(FLUTTER_EDGE);
    let (tw, th) = (text_w(note, nf), nf.line_h());
    let g = st.px(5.0);
    let spots = [
        Rect::new(f.r.x1 - g - tw, f.r.y0 + g, tw, th),
        Rect::new(f.r.x1 - g - tw, f.r.y1 - g - th, tw, th),
    ];
    let tint = Rect { x0: zx + g, ..f.r };
    if let Some((i, _)) = best_spot(&spots, &tint, &obs, st.px(2.0)) {
        let r = spots[i];
        c.text(
            note,
            (r.x0, 0.5 * (r.y0 + r.y1)),
            nf,
            HPos::Left,
            VPos::Center,
        )?;
    }
    finish(c, &lg, legend_at)?;
    if !has_data {
        no_data(c, f.r, "no data")?;
    }
    Ok(())
}

// ---------------------------------------------------------------------------
// Sweep

/// Renders a parameter sweep: one curve per method, a marker at each point, and a gap
/// wherever the result is `None` (no flutter). With no result at all the SVG says
/// "no flutter found in the swept range" (or "no data" when there are no x values).
pub fn sweep_svg(plot: &SweepPlot, width: u32, height: u32) -> Result<String, PlotError> {
    for (i, cv) in plot.curves.iter().enumerate() {
        check_len(&name_or(&cv.name, "method", i), "y", cv.x.len(), cv.y.len())?;
    }
    render(width, height, |c| draw_sweep(c, plot))
}

fn draw_sweep(c: &Canvas, plot: &SweepPlot) -> Res {
    let st = &c.st;
    let curves: Vec<Vec<Pt>> = plot
        .curves
        .iter()
        .map(|cv| {
            cv.x.iter()
                .zip(&cv.y)
                .map(|(x, y)| (*x, y.unwrap_or(f64::NAN)))
                .collect()
        })
        .collect();
    let good = |p: &&Pt| ok(p.0) && ok(p.1);
    let x_ext = extent(curves.iter().flatten().map(|p| p.0));
    let y_ext = extent(curves.iter().flatten().filter(good).map(|p| p.1));
    let gaps = curves.iter().flatten().any(|p| ok(p.0) && !ok(p.1));
    let w = Window {
        x: axis_window(x_ext, (0.0, 1.0), false, 0.04),
        y: axis_window(y_ext, (0.0, 1.0), false, 0.08),
    };
    let mut items: Vec<Item> = plot
        .curves
        .iter()
        .enumerate()
        .map(|(i, cv)| Item {
            label: name_or(&cv.name, "method", i),
            swatch: Swatch::LineMarker(colour(i), MARKERS[i % MARKERS.len()]),
        })
        .collect();
    if gaps && y_ext.is_some() {
        items.push(Item {
            label: "gap: no flutter found".into(),
            swatch: Swatch::None,
        });
    }
    let lay = v_layout(c, &plot.title);
    let lg = legend_layout(c, items, lay.plot_bottom - lay.plot_top - st.px(16.0));
    let markers = |cv: &[Pt], f: &Frame| -> Vec<Pt> {
        cv.iter()
            .filter(|p| ok(p.0) && ok(p.1) && f.w.inside(**p))
            .map(|p| f.px(*p))
            .collect()
    };
    let obstacles = |f: &Frame| {
        let mut obs = Obstacles::default();
        for cv in &curves {
            let (lines, _) = series_px(cv, f);
            for l in &lines {
                obs.add_line(l, st.px(3.0));
            }
            for p in markers(cv, f) {
                obs.rects
                    .push(Rect::new(p.0, p.1, 0.0, 0.0).inflate(st.px(5.0)));
            }
        }
        obs
    };
    let (panel, legend_at, _) = panel_with_legend(c, &lay, w, 0.0, &lg, obstacles);
    let f = panel.f;

    draw_title(c, &plot.title, &lay)?;
    draw_grid(c, &panel)?;
    for (i, cv) in curves.iter().enumerate() {
        let col = colour(i);
        let (lines, _) = series_px(cv, &f);
        for l in &lines {
            c.line(l, col, st.stroke(2.0))?;
        }
        for p in markers(cv, &f) {
            c.marker(MARKERS[i % MARKERS.len()], p, 4.5, col)?;
        }
    }
    draw_axes(c, &panel, Some(&plot.x_label), &plot.y_label)?;
    finish(c, &lg, legend_at)?;
    if y_ext.is_none() {
        let msg = if x_ext.is_some() {
            "no flutter found in the swept range"
        } else {
            "no data"
        };
        no_data(c, f.r, msg)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn hex(c: RGBColor) -> String {
        format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2)
    }

    fn assert_svg(svg: &str) {
        assert!(svg.starts_with("<svg"), "does not start with <svg");
        assert!(
            svg.trim_end().ends_with("</svg>"),
            "does not end with </svg>"
        );
        assert_eq!(svg.matches("<svg").count(), 1);
        for bad in ["NaN", "inf"] {
            if let Some(i) = svg.find(bad) {
                let from = svg[..i].rfind('<').unwrap_or(0);
                panic!(
                    "non-finite number in SVG: {}",
                    &svg[from..(i + 10).min(svg.len())]
                );
            }
        }
    }

    /// Polylines stroked in `c` (the data curves; legend swatches are rects).
    fn polylines(svg: &str, c: RGBColor) -> usize {
        let key = format!("stroke=\"{}\"", hex(c));
        svg.split("<polyline")
            .skip(1)
            .filter(|p| p.split("/>").next().is_some_and(|e| e.contains(&key)))
            .count()
    }

    fn speeds() -> Vec<f64> {
        (0..=44).map(|i| i as f64 * 5.0).collect()
    }

    /// Typical section: bending and torsion coalesce, torsion goes unstable at 170 m/s,
    /// the second bending mode is heavily damped (beyond the damping window).
    pub(super) fn vg_example() -> VgPlot {
        let u = speeds();
        let r = |u: f64| u / 170.0;
        let bend_w = |u: f64| {
            let r = r(u);
            if r <= 1.0 {
                50.0 + 18.0 * r * r
            } else {
                68.0 + 6.0 * (r - 1.0)
            }
        };
        let tors_w = |u: f64| {
            let r = r(u);
            if r <= 1.0 {
                100.0 - 28.0 * r * r
            } else {
                72.0 - 10.0 * (r - 1.0)
            }
        };
        let mode = |name: &str, g: &dyn Fn(f64) -> f64, w: &dyn Fn(f64) -> f64| ModeCurve {
            name: name.into(),
            x: u.clone(),
            damping: u.iter().map(|&u| g(u)).collect(),
            frequency: u.iter().map(|&u| w(u)).collect(),
        };
        VgPlot {
            title: "V-g / V-ω, typical section, sea level".into(),
            x_label: "Airspeed U (m/s)".into(),
            damping_label: "Damping g".into(),
            modes: vec![
                mode("mode 1 (bending)", &|u| -0.07 * r(u).powf(1.5), &bend_w),
                mode(
                    "mode 2 (torsion)",
                    &|u| -0.08 * r(u) * (1.0 - r(u).powi(4)),
                    &tors_w,
                ),
                mode(
                    "mode 3 (2nd bending)",
                    &|u| -0.12 * r(u) - 0.9 * r(u).powi(4),
                    &|u| 160.0 + 4.0 * r(u),
                ),
            ],
            flutter: vec![Mark {
                x: 170.0,
                frequency: 72.0,
                label: "flutter 170.0 m/s, 72.0 rad/s".into(),
            }],
            divergence: vec![Mark {
                x: 212.0,
                frequency: 0.0,
                label: "divergence 212.0 m/s".into(),
            }],
        }
    }

    pub(super) fn fan_example() -> FanPlot {
        let rpm: Vec<f64> = (0..=40).map(|i| i as f64 * 10.0).collect();
        let mode = |name: &str, w0: f64, k: f64| {
            let f = rpm
                .iter()
                .map(|r| (w0 * w0 + k * (r * RPM_TO_RAD_S).powi(2)).sqrt())
                .collect();
            (name.to_string(), f)
        };
        FanPlot {
            title: "Fan diagram, hingeless rotor blade".into(),
            modes: vec![
                mode("1st lag", 8.0, 0.3),
                mode("1st flap", 12.0, 1.1),
                mode("2nd flap", 60.0, 7.5),
                mode("1st torsion", 170.0, 1.2),
                mode("3rd flap", 150.0, 20.0),
            ],
            rpm,
            per_rev: 8,
            nominal_rpm: Some(320.0),
        }
    }

    pub(super) fn locus_example() -> RootLocus {
        let vg = vg_example();
        let curves = vg
            .modes
            .iter()
            .map(|m| {
                let mild = m.name.contains("mode 3");
                let sigma = m
                    .damping
                    .iter()
                    .zip(&m.frequency)
                    .zip(&m.x)
                    .map(|((g, w), u)| {
                        let g = if mild { -0.12 * u / 170.0 } else { *g };
                        0.5 * g * w
                    })
                    .collect();
                LocusCurve {
                    name: m.name.clone(),
                    sigma,
                    omega: m.frequency.clone(),
                }
            })
            .collect();
        RootLocus {
            title: "Root locus, U = 0 … 220 m/s".into(),
            curves,
        }
    }

    pub(super) fn sweep_example() -> SweepPlot {
        let x: Vec<f64> = (0..=8).map(|i| -0.4 + 0.1 * i as f64).collect();
        let f = |shift: f64, none_from: f64| -> Vec<Option<f64>> {
            x.iter()
                .map(|&a| (a < none_from).then_some(170.0 + 60.0 * a + 40.0 * a * a + shift))
                .collect()
        };
        let mut k = f(-4.0, 0.35);
        k[2] = None;
        SweepPlot {
            title: "Flutter speed vs elastic-axis position".into(),
            x_label: "Elastic axis position a (semichords)".into(),
            y_label: "Flutter speed U_F (m/s)".into(),
            curves: vec![
                SweepCurve {
                    name: "p-k".into(),
                    x: x.clone(),
                    y: f(0.0, 1.0),
                },
                SweepCurve {
                    name: "k (V-g)".into(),
                    x: x.clone(),
                    y: k,
                },
                SweepCurve {
                    name: "p (state space)".into(),
                    x: x.clone(),
                    y: f(3.0, 0.25),
                },
            ],
        }
    }

    #[test]
    fn vg_renders_labels_curves_and_marks() {
        let plot = vg_example();
        let svg = vg_svg(&plot, 900, 760).unwrap();
        assert_svg(&svg);
        for s in [
            "Airspeed U (m/s)",
            "Damping g",
            "Frequency ω (rad/s)",
            "flutter 170.0 m/s, 72.0 rad/s",
            "divergence 212.0 m/s",
            "mode 1 (bending)",
            "mode 2 (torsion)",
            "mode 3 (2nd bending)",
            "damping axis limited",
        ] {
            assert!(svg.contains(s), "missing {s:?}");
        }
        for i in 0..plot.modes.len() {
            assert_eq!(
                polylines(&svg, colour(i)),
                2,
                "mode {i}: one line per panel"
            );
        }
        assert!(svg.contains(&format!("fill=\"{}\"", hex(FLUTTER))));
    }

    #[test]
    fn vg_nan_breaks_the_line() {
        let mut plot = vg_example();
        plot.modes[0].damping[10] = f64::NAN;
        plot.modes[0].frequency[20] = f64::INFINITY;
        plot.modes[1].x[5] = f64::NAN;
        plot.flutter.push(Mark {
            x: f64::NAN,
            frequency: 1.0,
            label: "bad".into(),
        });
        let svg = vg_svg(&plot, 900, 760).unwrap();
        assert_svg(&svg);
        assert_eq!(polylines(&svg, colour(0)), 4);
        assert_eq!(polylines(&svg, colour(1)), 4);
        assert!(!svg.contains(">bad<"));
    }

    #[test]
    fn vg_empty_and_degenerate_inputs_give_valid_svg() {
        let empty = VgPlot::default();
        let svg = vg_svg(&empty, 800, 600).unwrap();
        assert_svg(&svg);
        assert!(svg.contains("no data"));

        let nan = VgPlot {
            modes: vec![ModeCurve {
                name: "all NaN".into(),
                x: vec![f64::NAN; 3],
                damping: vec![f64::NAN; 3],
                frequency: vec![f64::NAN; 3],
            }],
            ..VgPlot::default()
        };
        assert!(vg_svg(&nan, 800, 600).unwrap().contains("no data"));

        let one = VgPlot {
            modes: vec![ModeCurve {
                name: "one".into(),
                x: vec![100.0],
                damping: vec![0.0],
                frequency: vec![50.0],
            }],
            flutter: vec![Mark {
                x: 100.0,
                frequency: 50.0,
                label: "f".into(),
            }],
            ..VgPlot::default()
        };
        assert_svg(&vg_svg(&one, 800, 600).unwrap());

        let flat = VgPlot {
            modes: vec![ModeCurve {
                name: "flat".into(),
                x: vec![5.0; 4],
                damping: vec![1e300, -1e300, 0.0, 0.0],
                frequency: vec![7.0; 4],
            }],
            ..VgPlot::default()
        };
        assert_svg(&vg_svg(&flat, 800, 600).unwrap());
    }

    #[test]
    fn damping_window_follows_the_rule() {
        let plot = vg_example();
        let ((lo, hi), clipped) = damping_window(&plot.modes);
        assert!(clipped);
        let g_max = plot
            .modes
            .iter()
            .flat_map(|m| m.damping.iter())
            .fold(f64::MIN, |a, &b| a.max(b));
        let span = g_max - DAMPING_MIN;
        assert!((lo - (DAMPING_MIN - 0.06 * span)).abs() < 1e-9, "lo = {lo}");
        assert!((hi - (g_max + 0.06 * span)).abs() < 1e-9, "hi = {hi}");

        let small = ModeCurve {
            name: "m".into(),
            x: vec![0.0, 1.0],
            damping: vec![-0.02, 0.01],
            frequency: vec![1.0, 1.0],
        };
        let ((lo, hi), clipped) = damping_window(&[small]);
        assert!(!clipped);
        assert!(
            lo < -0.02 && lo > -0.05 && hi > 0.01 && hi < 0.04,
            "{lo} {hi}"
        );

        let positive = ModeCurve {
            name: "m".into(),
            x: vec![0.0, 1.0],
            damping: vec![0.2, 0.3],
            frequency: vec![1.0, 1.0],
        };
        let ((lo, _), _) = damping_window(&[positive]);
        assert!(lo < 0.0, "zero stays visible");
    }

    #[test]
    fn fan_renders_per_rev_lines_and_nominal() {
        let plot = fan_example();
        let svg = fan_svg(&plot, 900, 600).unwrap();
        assert_svg(&svg);
        for s in [
            "Rotor speed Ω (rpm)",
            "Frequency ω (rad/s)",
            "1P",
            "2P",
            "Ω0 = 320 rpm",
        ] {
            assert!(svg.contains(s), "missing {s:?}");
        }
        for (i, (name, _)) in plot.modes.iter().enumerate() {
            assert!(svg.contains(name.as_str()));
            assert_eq!(polylines(&svg, colour(i)), 1, "{name}");
        }
        assert!(polylines(&svg, GUIDE) > 8, "dashed per-rev lines");
    }

    #[test]
    fn fan_odd_inputs() {
        let mut plot = fan_example();
        plot.per_rev = usize::MAX;
        plot.nominal_rpm = Some(f64::NAN);
        assert_svg(&fan_svg(&plot, 900, 600).unwrap());
        let empty = FanPlot {
            per_rev: 4,
            nominal_rpm: Some(300.0),
            ..FanPlot::default()
        };
        let svg = fan_svg(&empty, 900, 600).unwrap();
        assert_svg(&svg);
        assert!(svg.contains("no data"));
        let same = FanPlot {
            rpm: vec![300.0; 3],
            modes: vec![("m".into(), vec![20.0; 3])],
            per_rev: 3,
            ..FanPlot::default()
        };
        assert_svg(&fan_svg(&same, 900, 600).unwrap());
        let bad = FanPlot {
            rpm: vec![1.0, 2.0],
            modes: vec![("short".into(), vec![1.0])],
            ..FanPlot::default()
        };
        let err = fan_svg(&bad, 900, 600).unwrap_err();
        assert!(matches!(err, PlotError::Length { .. }));
        assert!(err.to_string().contains("\"short\""));
    }

    #[test]
    fn locus_renders_curves_and_arrows() {
        let plot = locus_example();
        let svg = locus_svg(&plot, 900, 600).unwrap();
        assert_svg(&svg);
        for s in [
            "Real part σ (1/s)",
            "Imaginary part ω (rad/s)",
            "increasing speed",
        ] {
            assert!(svg.contains(s), "missing {s:?}");
        }
        for (i, cv) in plot.curves.iter().enumerate() {
            assert!(svg.contains(cv.name.as_str()));
            assert_eq!(polylines(&svg, colour(i)), 1, "{}", cv.name);
            let arrow = format!("<polygon opacity=\"1\" fill=\"{}\"", hex(colour(i)));
            assert!(svg.matches(&arrow).count() >= 1, "arrows of {}", cv.name);
        }
    }

    #[test]
    fn locus_odd_inputs() {
        let empty = RootLocus::default();
        assert!(locus_svg(&empty, 900, 600).unwrap().contains("no data"));
        let odd = RootLocus {
            title: String::new(),
            curves: vec![
                LocusCurve {
                    name: String::new(),
                    sigma: vec![0.0],
                    omega: vec![0.0],
                },
                LocusCurve {
                    name: "nan".into(),
                    sigma: vec![f64::NAN, 1.0, f64::NEG_INFINITY],
                    omega: vec![1.0, f64::NAN, 3.0],
                },
            ],
        };
        let svg = locus_svg(&odd, 900, 600).unwrap();
        assert_svg(&svg);
        assert!(svg.contains("root 1"));
    }

    #[test]
    fn sweep_renders_gaps_and_markers() {
        let plot = sweep_example();
        let svg = sweep_svg(&plot, 900, 600).unwrap();
        assert_svg(&svg);
        for s in [
            "Elastic axis position a (semichords)",
            "Flutter speed U_F (m/s)",
            "p-k",
            "k (V-g)",
            "p (state space)",
            "gap: no flutter found",
        ] {
            assert!(svg.contains(s), "missing {s:?}");
        }
        assert_eq!(polylines(&svg, colour(0)), 1);
        assert_eq!(polylines(&svg, colour(1)), 2);
        assert_eq!(polylines(&svg, colour(2)), 1);
        assert!(svg.matches(&format!("fill=\"{}\"", hex(colour(0)))).count() >= 9);
    }

    #[test]
    fn sweep_without_flutter_says_so() {
        let plot = SweepPlot {
            curves: vec![SweepCurve {
                name: "p-k".into(),
                x: vec![1.0, 2.0],
                y: vec![None, Some(f64::NAN)],
            }],
            ..SweepPlot::default()
        };
        let svg = sweep_svg(&plot, 900, 600).unwrap();
        assert_svg(&svg);
        assert!(svg.contains("no flutter found in the swept range"));
        assert!(sweep_svg(&SweepPlot::default(), 900, 600)
            .unwrap()
            .contains("no data"));
    }

    #[test]
    fn bad_sizes_and_lengths_are_errors() {
        let plot = vg_example();
        let err = vg_svg(&plot, 10, 600).unwrap_err();
        assert!(matches!(err, PlotError::Size { width: 10, .. }));
        assert!(err.to_string().contains("10×600"));
        assert!(locus_svg(&RootLocus::default(), 600, u32::MAX).is_err());
        let mut bad = plot.clone();
        bad.modes[1].frequency.pop();
        let err = vg_svg(&bad, 900, 700).unwrap_err();
        assert_eq!(
            err.to_string(),
            "series \"mode 2 (torsion)\" has 45 abscissa values but 44 frequency values"
        );
    }

    #[test]
    fn text_is_escaped() {
        let mut plot = sweep_example();
        plot.title = "a < b & \"c\"".into();
        let svg = sweep_svg(&plot, 900, 600).unwrap();
        assert!(svg.contains("a &lt; b &amp; &quot;c&quot;"));
    }

    /// Ten modes with long names: the legend has to go beside the panels.
    pub(super) fn many_modes() -> VgPlot {
        let mut plot = vg_example();
        plot.title = "V-g, ten modes".into();
        for i in 0..7 {
            let mut m = plot.modes[i % 3].clone();
            let k = 1.0 + 0.15 * (i + 1) as f64;
            m.damping
                .iter_mut()
                .for_each(|g| *g = (*g * k + 0.01 * i as f64).min(0.4));
            m.frequency.iter_mut().for_each(|w| *w *= k);
            m.name = format!("mode {} (a longer descriptive name)", i + 4);
            plot.modes.push(m);
        }
        plot
    }

    /// NaN gaps, a one-point mode, a flat mode and two close flutter points.
    pub(super) fn gappy() -> VgPlot {
        let x: Vec<f64> = (0..20).map(|i| i as f64 * 10.0).collect();
        let g = |i: usize| -0.01 * i as f64 + 0.0005 * (i * i) as f64;
        let mark = |x: f64, frequency: f64, label: &str| Mark {
            x,
            frequency,
            label: label.into(),
        };
        VgPlot {
            title: "V-g with gaps, a single point and a flat mode".into(),
            x_label: "Airspeed U (m/s)".into(),
            damping_label: "Damping g".into(),
            modes: vec![
                ModeCurve {
                    name: "gappy".into(),
                    damping: (0..20)
                        .map(|i| if i % 7 == 3 { f64::NAN } else { g(i) })
                        .collect(),
                    frequency: (0..20)
                        .map(|i| if i == 9 { f64::NAN } else { 40.0 + i as f64 })
                        .collect(),
                    x,
                },
                ModeCurve {
                    name: "single".into(),
                    x: vec![100.0],
                    damping: vec![0.02],
                    frequency: vec![30.0],
                },
                ModeCurve {
                    name: "flat".into(),
                    x: vec![0.0, 190.0],
                    damping: vec![-0.05, -0.05],
                    frequency: vec![80.0, 80.0],
                },
            ],
            flutter: vec![
                mark(150.0, 55.0, "flutter 150 m/s"),
                mark(160.0, 56.0, "flutter 160 m/s (second root)"),
            ],
            divergence: Vec::new(),
        }
    }

    #[test]
    fn gaps_and_close_labels() {
        let svg = vg_svg(&gappy(), 900, 760).unwrap();
        assert_svg(&svg);
        assert!(polylines(&svg, colour(0)) >= 5);
        assert!(svg.contains("flutter 150 m/s") && svg.contains("(second root)"));
    }

    #[test]
    fn many_modes_and_small_canvas() {
        let plot = many_modes();
        let svg = vg_svg(&plot, 900, 760).unwrap();
        for i in 0..plot.modes.len() {
            assert!(polylines(&svg, colour(i)) >= 2);
        }
        assert_svg(&vg_svg(&plot, MIN_SIZE, MIN_SIZE).unwrap());
        assert_svg(&fan_svg(&fan_example(), MIN_SIZE, MIN_SIZE).unwrap());
    }

    #[test]
    fn clip_polyline_cuts_at_the_frame() {
        let w = Window {
            x: (0.0, 10.0),
            y: (0.0, 1.0),
        };
        let pts = [
            (0.0, 0.5),
            (2.0, 0.5),
            (4.0, 5.0),
            (6.0, 0.5),
            (8.0, f64::NAN),
            (9.0, 0.2),
        ];
        let (lines, singles) = clip_polyline(&pts, &w);
        assert_eq!(lines.len(), 2);
        assert_eq!(lines[0].first(), Some(&(0.0, 0.5)));
        assert!((lines[0].last().unwrap().1 - 1.0).abs() < 1e-12);
        assert!((lines[1][0].1 - 1.0).abs() < 1e-12);
        assert_eq!(lines[1].last(), Some(&(6.0, 0.5)));
        assert_eq!(singles, vec![(9.0, 0.2)]);
    }

    #[test]
    fn ticks_are_round() {
        let t = ticks((0.0, 220.0), 8);
        assert_eq!(t.labels.first().map(String::as_str), Some("0"));
        assert!(t.labels.contains(&"200".to_string()));
        let t = ticks((-0.27, 0.21), 6);
        assert!(
            t.labels.contains(&"\u{2212}0.2".to_string()),
            "{:?}",
            t.labels
        );
        assert!(t.labels.contains(&"0.0".to_string()));
    }

    #[test]
    fn write_svg_is_atomic_and_names_the_path() {
        let dir = std::env::temp_dir().join(format!("aeroflutter-plot-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("vg.svg");
        let svg = vg_svg(&vg_example(), 900, 760).unwrap();
        write_svg(&path, &svg).unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), svg);
        let leftovers = std::fs::read_dir(&dir).unwrap().count();
        assert_eq!(leftovers, 1, "no temporary file left behind");
        std::fs::remove_dir_all(&dir).unwrap();
        let missing = dir.join("no/such/dir/vg.svg");
        let err = write_svg(&missing, &svg).unwrap_err();
        assert!(err.to_string().contains(&missing.display().to_string()));
    }

    /// Writes the example plots to `$AEROFLUTTER_PLOT_OUT` when it is set.
    #[test]
    fn example_files() {
        let plots = [
            ("vg.svg", vg_svg(&vg_example(), 900, 760)),
            ("fan.svg", fan_svg(&fan_example(), 900, 600)),
            ("locus.svg", locus_svg(&locus_example(), 900, 600)),
            ("sweep.svg", sweep_svg(&sweep_example(), 900, 600)),
            ("vg_empty.svg", vg_svg(&VgPlot::default(), 900, 760)),
            ("vg_many.svg", vg_svg(&many_modes(), 900, 760)),
            ("vg_gaps.svg", vg_svg(&gappy(), 900, 760)),
            ("fan_small.svg", fan_svg(&fan_example(), 600, 400)),
        ];
        let out = std::env::var_os("AEROFLUTTER_PLOT_OUT").map(PathBuf::from);
        for (name, svg) in plots {
            let svg = svg.unwrap();
            assert_svg(&svg);
            if let Some(dir) = &out {
                std::fs::create_dir_all(dir).unwrap();
                write_svg(&dir.join(name), &svg).unwrap();
            }
        }
    }
}
