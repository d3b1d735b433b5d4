//! Legend layout and drawing, and placing legends and labels where they hide least
//! (plotters has fixed legend spots only and no label placement).

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};

use super::axes::{single_panel, Frame, Panel, VLayout};
use super::canvas::{fill, stroke, Canvas};
use super::error::Res;
use super::geom::{sample_px, Pt, Rect, Window};
use super::style::{text_w, Marker, BOX_EDGE, TEXT_SOFT};

/// Legend name of series `i`: `name` trimmed and cut at 48 characters, or "`kind` i+1".
pub(super) fn name_or(name: &str, kind: &str, i: usize) -> String {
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

#[derive(Clone, Copy)]
pub(super) enum Swatch {
    Line(RGBColor),
    LineMarker(RGBColor, Marker),
    Dashed(RGBColor),
    Flutter,
    Divergence,
    Start,
    Arrow,
    None,
}

pub(super) struct Item {
    pub(super) label: String,
    pub(super) swatch: Swatch,
}

pub(super) struct Legend {
    pub(super) items: Vec<Item>,
    rows: usize,
    col_w: f64,
    row_h: f64,
    pub(super) w: f64,
    pub(super) h: f64,
}

/// Legend size in up to four columns. Hand-written, not `configure_series_labels`:
/// plotters' legend is one column at fixed spots, sized by a 0.7-em text estimate.
pub(super) fn legend_layout(c: &Canvas, items: Vec<Item>, max_h: f64) -> Legend {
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

/// Draws the legend with its top-left corner at `at`.
pub(super) fn draw_legend(c: &Canvas, lg: &Legend, at: (f64, f64)) -> Res {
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
pub(super) struct Obstacles {
    pub(super) points: Vec<Pt>,
    pub(super) rects: Vec<Rect>,
}

impl Obstacles {
    pub(super) fn add_line(&mut self, line_px: &[Pt], step: f64) {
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
pub(super) fn best_spot(
    cands: &[Rect],
    bounds: &Rect,
    obs: &Obstacles,
    slack: f64,
) -> Option<(usize, f64)> {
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
pub(super) enum LegendPlace {
    Inside(Rect),
    Outside,
}

pub(super) fn place_legend(c: &Canvas, lg: &Legend, frame: &Rect, obs: &Obstacles) -> LegendPlace {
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
pub(super) fn draw_labels(
    c: &Canvas,
    labels: &[(Pt, String)],
    bounds: &Rect,
    obs: &mut Obstacles,
) -> Res {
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

/// Lays out one panel and its legend: inside where it hides least, else to the right
/// of the frame (beyond `extra_right` px reserved for labels next to the frame).
pub(super) fn panel_with_legend(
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

pub(super) fn finish(c: &Canvas, lg: &Legend, at: Option<Pt>) -> Res {
    match at {
        Some(at) => draw_legend(c, lg, at),
        None => Ok(()),
    }
}
