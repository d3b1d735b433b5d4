//! Geometry in data and pixel space: rectangles, axis windows and clipping.

pub(super) type Pt = (f64, f64);

pub(super) fn ok(v: f64) -> bool {
    v.is_finite() && v.abs() < 1e100
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Rect {
    pub(super) x0: f64,
    pub(super) y0: f64,
    pub(super) x1: f64,
    pub(super) y1: f64,
}

impl Rect {
    pub(super) fn new(x: f64, y: f64, w: f64, h: f64) -> Self {
        Rect {
            x0: x,
            y0: y,
            x1: x + w,
            y1: y + h,
        }
    }
    pub(super) fn w(&self) -> f64 {
        self.x1 - self.x0
    }
    pub(super) fn h(&self) -> f64 {
        self.y1 - self.y0
    }
    pub(super) fn inflate(&self, d: f64) -> Self {
        Rect {
            x0: self.x0 - d,
            y0: self.y0 - d,
            x1: self.x1 + d,
            y1: self.y1 + d,
        }
    }
    pub(super) fn contains(&self, p: Pt) -> bool {
        p.0 >= self.x0 && p.0 <= self.x1 && p.1 >= self.y0 && p.1 <= self.y1
    }
    pub(super) fn contains_rect(&self, o: &Rect) -> bool {
        o.x0 >= self.x0 - 0.5
            && o.x1 <= self.x1 + 0.5
            && o.y0 >= self.y0 - 0.5
            && o.y1 <= self.y1 + 0.5
    }
    pub(super) fn overlaps(&self, o: &Rect) -> bool {
        self.x0 < o.x1 && o.x0 < self.x1 && self.y0 < o.y1 && o.y0 < self.y1
    }
    pub(super) fn nearest(&self, p: Pt) -> Pt {
        (p.0.clamp(self.x0, self.x1), p.1.clamp(self.y0, self.y1))
    }
}

/// Min and max of the plottable values.
pub(super) fn extent(values: impl IntoIterator<Item = f64>) -> Option<(f64, f64)> {
    values
        .into_iter()
        .filter(|v| ok(*v))
        .fold(None, |acc, v| match acc {
            None => Some((v, v)),
            Some((lo, hi)) => Some((lo.min(v), hi.max(v))),
        })
}

pub(super) fn merge(a: Option<(f64, f64)>, b: Option<(f64, f64)>) -> Option<(f64, f64)> {
    match (a, b) {
        (Some(a), Some(b)) => Some((a.0.min(b.0), a.1.max(b.1))),
        (a, None) => a,
        (None, b) => b,
    }
}

/// Widens a degenerate range so that it has a usable, finite span.
pub(super) fn widen(lo: f64, hi: f64, min_span: f64) -> (f64, f64) {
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
pub(super) fn axis_window(
    ext: Option<(f64, f64)>,
    fallback: (f64, f64),
    zero: bool,
    pad: f64,
) -> (f64, f64) {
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
pub(super) struct Window {
    pub(super) x: (f64, f64),
    pub(super) y: (f64, f64),
}

impl Window {
    pub(super) fn inside(&self, p: Pt) -> bool {
        p.0 >= self.x.0 && p.0 <= self.x.1 && p.1 >= self.y.0 && p.1 <= self.y.1
    }
}

/// Liang–Barsky: the part of segment a→b inside the window, as parameters (t0, t1).
pub(super) fn clip_segment(a: Pt, b: Pt, w: &Window) -> Option<(f64, f64)> {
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
/// points that have no neighbour to join to. Plotters does not clip series at the
/// plotting area, so this is done here.
pub(super) fn clip_polyline(points: &[Pt], w: &Window) -> (Vec<Vec<Pt>>, Vec<Pt>) {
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
pub(super) fn sample_px(line: &[Pt], step: f64, out: &mut Vec<Pt>) {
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

#[cfg(test)]
mod tests {
    use super::*;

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
}
