//! Ticks, number formatting, frames, axes, grid and the vertical layout.

use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::FontTransform;

use super::canvas::Canvas;
use super::error::Res;
use super::geom::{clip_polyline, Pt, Rect, Window};
use super::style::{text_w, Font, AXIS, GRID};

pub(super) struct Ticks {
    pub(super) values: Vec<f64>,
    pub(super) labels: Vec<String>,
    /// Where the range is tiny against its values, the labels are the
    /// difference from this value (the axis title says so).
    pub(super) offset: Option<String>,
}

impl Ticks {
    /// An axis title with the offset of its labels, if they have one.
    pub(super) fn title(&self, desc: &str) -> String {
        match &self.offset {
            Some(o) => format!("{} − {o}", desc.trim()),
            None => desc.trim().to_string(),
        }
    }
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

/// Decimals that show a step of `step`.
fn decimals_of(step: f64) -> usize {
    (-(step.log10() + 1e-9).floor()).clamp(0.0, 12.0) as usize
}

/// Tick steps below this fraction of the values' size are labelled from an
/// offset: 124.1232, 124.1234, … would all read "124.12" otherwise, or
/// show digits that hide how small the range is.
const OFFSET_BELOW: f64 = 1e-4;

/// Round tick values and labels; computed before the frame exists, since the layout
/// measures the labels. Labels are distinct: a range tiny against its values
/// (a flutter speed that moves by 3 ppm) is labelled from an offset.
pub(super) fn ticks(range: (f64, f64), max_n: usize) -> Ticks {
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
    if big > 0.0 && step < OFFSET_BELOW * big {
        let base = values[0];
        let d = decimals_of(step);
        let labels = values
            .iter()
            .map(|&v| {
                let r = v - base;
                if r.abs() < 0.5 * step {
                    "0".to_string()
                } else {
                    minus(&format!("{r:+.d$}"))
                }
            })
            .collect();
        let offset = Some(minus(&format!("{base:.d$}")));
        return Ticks {
            values,
            labels,
            offset,
        };
    }
    let labels = if big >= 1e6 || (big > 0.0 && big < 1e-3) {
        // Scientific, with the fewest digits that keep the labels distinct.
        (2..=8)
            .map(|p| {
                values
                    .iter()
                    .map(|&v| minus(&format!("{v:.p$e}")))
                    .collect::<Vec<_>>()
            })
            .find(|l| distinct(l))
            .unwrap_or_default()
    } else {
        let d = decimals_of(step);
        values.iter().map(|&v| minus(&format!("{v:.d$}"))).collect()
    };
    Ticks {
        values,
        labels,
        offset: None,
    }
}

fn distinct(labels: &[String]) -> bool {
    labels.windows(2).all(|w| w[0] != w[1])
}

/// Typographic minus sign.
fn minus(s: &str) -> String {
    s.replace('-', "\u{2212}")
}

/// Short human number: at most one decimal, trailing zeros dropped.
pub(super) fn short_num(v: f64) -> String {
    let s = format!("{v:.1}");
    let s = s.strip_suffix(".0").unwrap_or(&s).to_string();
    minus(&s)
}

#[derive(Clone, Copy)]
pub(super) struct Frame {
    pub(super) r: Rect,
    pub(super) w: Window,
}

impl Frame {
    pub(super) fn px(&self, p: Pt) -> Pt {
        let (x, y) = (self.w.x, self.w.y);
        (
            self.r.x0 + (p.0 - x.0) / (x.1 - x.0) * self.r.w(),
            self.r.y1 - (p.1 - y.0) / (y.1 - y.0) * self.r.h(),
        )
    }
    pub(super) fn px_line(&self, line: &[Pt]) -> Vec<Pt> {
        line.iter().map(|p| self.px(*p)).collect()
    }
}

pub(super) struct Panel {
    pub(super) f: Frame,
    pub(super) xt: Ticks,
    pub(super) yt: Ticks,
}

/// Vertical bands shared by every plot.
pub(super) struct VLayout {
    title_y: f64,
    pub(super) plot_top: f64,
    pub(super) plot_bottom: f64,
}

pub(super) fn v_layout(c: &Canvas, title: &str) -> VLayout {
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

pub(super) fn y_ticks_for(c: &Canvas, range: (f64, f64), h: f64) -> Ticks {
    ticks(range, ((h / c.st.px(42.0)) as usize).clamp(2, 12))
}

fn ticks_w(c: &Canvas, t: &Ticks) -> f64 {
    t.labels
        .iter()
        .map(|l| text_w(l, c.st.tick()))
        .fold(0.0, f64::max)
}

pub(super) fn left_edge(c: &Canvas, y_ticks: &[&Ticks]) -> f64 {
    let st = &c.st;
    let w = y_ticks.iter().map(|t| ticks_w(c, t)).fold(0.0, f64::max);
    st.px(12.0) + st.axis().line_h() + st.px(8.0) + w + st.px(4.0 + 5.0)
}

pub(super) fn x_ticks_for(c: &Canvas, range: (f64, f64), w: f64) -> Ticks {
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

/// The x ticks of [`x_ticks_for`] with the range widened to the ticks just
/// outside it, so that both ends of the axis carry a label; the new range.
pub(super) fn x_ticks_to_ends(c: &Canvas, range: (f64, f64), w: f64) -> ((f64, f64), Ticks) {
    to_ends(range, x_ticks_for(c, range, w))
}

/// `range` widened to the multiples of the step of `t` just outside it, and its ticks.
fn to_ends(range: (f64, f64), t: Ticks) -> ((f64, f64), Ticks) {
    let [a, b, ..] = t.values[..] else {
        return (range, t);
    };
    let step = b - a;
    let lo = (range.0 / step + 1e-9).floor() * step;
    let hi = (range.1 / step - 1e-9).ceil() * step;
    let n = ((hi - lo) / step).round() as usize;
    ((lo, hi), ticks((lo, hi), n))
}

pub(super) fn draw_title(c: &Canvas, title: &str, lay: &VLayout) -> Res {
    c.text(
        title.trim(),
        (0.5 * c.width, lay.title_y),
        c.st.title(),
        HPos::Center,
        VPos::Top,
    )
}

/// Grid lines by hand, not `configure_mesh`: the mesh draws `<line>`s on a whole-pixel
/// frame, which changes the picture.
pub(super) fn draw_grid(c: &Canvas, p: &Panel) -> Res {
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

/// Frame box, tick marks, tick labels and axis titles; by hand, as [`draw_grid`].
pub(super) fn draw_axes(c: &Canvas, p: &Panel, x_desc: Option<&str>, y_desc: &str) -> Res {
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
            &p.xt.title(x_desc),
            (0.5 * (r.x0 + r.x1), y),
            st.axis(),
            HPos::Center,
            VPos::Top,
        )?;
    }
    c.text_t(
        &p.yt.title(y_desc),
        (st.px(12.0), 0.5 * (r.y0 + r.y1)),
        st.axis(),
        Pos::new(HPos::Center, VPos::Top),
        FontTransform::Rotate270,
    )
}

pub(super) fn no_data(c: &Canvas, r: Rect, msg: &str) -> Res {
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

pub(super) fn single_panel(c: &Canvas, lay: &VLayout, w: Window, right: f64) -> Panel {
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

/// Pixel polylines and isolated pixel points of a data series inside a frame.
pub(super) fn series_px(points: &[Pt], f: &Frame) -> (Vec<Vec<Pt>>, Vec<Pt>) {
    let (lines, singles) = clip_polyline(points, &f.w);
    (
        lines.iter().map(|l| f.px_line(l)).collect(),
        singles.iter().map(|p| f.px(*p)).collect(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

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

    /// Issue 26: Goland's 50..250 m/s had ticks 60..240 and no label at
    /// either end; the axis now runs from tick to tick.
    #[test]
    fn the_axis_ends_carry_ticks() {
        let ((lo, hi), t) = to_ends((50.0, 250.0), ticks((50.0, 250.0), 12));
        assert!(lo <= 50.0 && hi >= 250.0 && hi - lo < 250.0, "{lo}..{hi}");
        assert_eq!(t.values.first(), Some(&lo));
        assert_eq!(t.values.last(), Some(&hi));
        let ((lo, hi), t) = to_ends((0.0, 1.0), ticks((0.0, 1.0), 5));
        assert_eq!((lo, hi), (0.0, 1.0));
        assert_eq!(t.labels.last().map(String::as_str), Some("1.0"));
    }

    /// Issue 26: a sweep of torsion terms moves U_F by 4e-4 m/s at 124 m/s;
    /// every label read "1.24e2". The labels are distinct and relative to
    /// an offset that the title shows.
    #[test]
    fn a_tiny_range_is_labelled_from_an_offset() {
        let t = ticks((124.12318, 124.12362), 6);
        assert!(t.values.len() >= 3, "{:?}", t.values);
        assert!(distinct(&t.labels), "{:?}", t.labels);
        assert_eq!(t.labels[0], "0");
        assert!(t.labels[1].starts_with('+'), "{:?}", t.labels);
        let offset = t.offset.clone().expect("an offset");
        assert!(offset.starts_with("124.123"), "{offset}");
        assert_eq!(t.title(" U_F (m/s) "), format!("U_F (m/s) − {offset}"));
        // The labels plus the offset are the tick values.
        for (v, l) in t.values.iter().zip(&t.labels) {
            let rel: f64 = l.replace('\u{2212}', "-").replace('+', "").parse().unwrap();
            let base: f64 = offset.parse().unwrap();
            assert!((base + rel - v).abs() < 1e-9, "{l} + {offset} against {v}");
        }
        // Ordinary ranges keep plain labels, huge and tiny values distinct ones.
        assert!(ticks((0.0, 250.0), 6).offset.is_none());
        for range in [(1.0e7, 1.0001e7), (1.0e-5, 1.0004e-5), (3.0e-7, 9.0e-7)] {
            let t = ticks(range, 6);
            assert!(distinct(&t.labels), "{range:?}: {:?}", t.labels);
        }
    }
}
