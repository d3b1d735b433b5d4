//! Root locus: ω against σ of each root as the speed increases.

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};

use super::axes::{draw_axes, draw_grid, draw_title, no_data, series_px, v_layout, Frame};
use super::canvas::{draw_series, fill, render, stroke, Canvas};
use super::error::{check_len, PlotError, Res};
use super::geom::{axis_window, extent, ok, widen, Pt, Rect, Window};
use super::legend::{
    best_spot, finish, legend_layout, name_or, panel_with_legend, Item, Obstacles, Swatch,
};
use super::style::{colour, text_w, AXIS, FLUTTER, FLUTTER_EDGE};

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
pub(super) fn along(lines: &[Vec<Pt>], fracs: &[f64]) -> Vec<(Pt, Pt)> {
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::plot::test_util::*;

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
}
