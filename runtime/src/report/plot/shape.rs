//! Mode shapes: bending (top) and torsion (bottom) of each natural mode along the span.

use super::axes::{
    draw_axes, draw_grid, draw_title, left_edge, no_data, series_px, v_layout, x_ticks_for,
    y_ticks_for, Frame, Panel, Ticks,
};
use super::canvas::{draw_series, render, Canvas};
use super::error::{check_len, PlotError, Res};
use super::geom::{axis_window, extent, merge, ok, Pt, Rect, Window};
use super::legend::{draw_legend, legend_layout, name_or, Item, Swatch};
use super::style::{colour, AXIS};

/// One mode's shape; `r`, `bending` and `torsion` have equal lengths.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ShapeCurve {
    /// Legend name, e.g. "mode 1 (flap, 2.2 Hz)".
    pub name: String,
    /// Radius or spanwise station, m.
    pub r: Vec<f64>,
    /// Bending deflection, normalised; non-finite = not drawn.
    pub bending: Vec<f64>,
    /// Twist, normalised; non-finite = not drawn.
    pub torsion: Vec<f64>,
}

/// Two stacked panels, bending and torsion against the span, one colour per mode.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ShapePlot {
    /// Title above the plot.
    pub title: String,
    /// Shared x-axis label with unit.
    pub x_label: String,
    /// Bending-axis label.
    pub bending_label: String,
    /// Torsion-axis label.
    pub torsion_label: String,
    /// The modes.
    pub curves: Vec<ShapeCurve>,
}

/// Renders mode shapes: bending (top) and torsion (bottom) panels against the span,
/// with a dashed zero line in each and the legend to the right. A component that is
/// not finite is left out of its panel (a pure torsion mode draws no bending curve).
pub fn shape_svg(plot: &ShapePlot, width: u32, height: u32) -> Result<String, PlotError> {
    for (i, cv) in plot.curves.iter().enumerate() {
        let name = name_or(&cv.name, "mode", i);
        check_len(&name, "bending", cv.r.len(), cv.bending.len())?;
        check_len(&name, "torsion", cv.r.len(), cv.torsion.len())?;
    }
    render(width, height, |c| draw_shapes(c, plot))
}

fn draw_shapes(c: &Canvas, plot: &ShapePlot) -> Res {
    let st = &c.st;
    let series = |pick: fn(&ShapeCurve) -> &Vec<f64>| -> Vec<Vec<Pt>> {
        plot.curves
            .iter()
            .map(|cv| cv.r.iter().copied().zip(pick(cv).iter().copied()).collect())
            .collect()
    };
    let (bending, torsion) = (series(|c| &c.bending), series(|c| &c.torsion));
    let good = |p: &&Pt| ok(p.0) && ok(p.1);
    let x_ext = extent(
        bending
            .iter()
            .chain(&torsion)
            .flatten()
            .filter(good)
            .map(|p| p.0),
    );
    let y_window = |s: &[Vec<Pt>]| {
        let e = extent(s.iter().flatten().filter(good).map(|p| p.1));
        axis_window(merge(e, Some((0.0, 0.0))), (-1.0, 1.0), false, 0.08)
    };
    let xr = axis_window(x_ext, (0.0, 1.0), false, 0.0);
    let (br, tr) = (y_window(&bending), y_window(&torsion));

    let lay = v_layout(c, &plot.title);
    let gap = st.px(14.0);
    let half = 0.5 * (lay.plot_bottom - lay.plot_top - gap);
    let (t0, t1) = (lay.plot_top, lay.plot_top + half);
    let (b0, b1) = (t1 + gap, lay.plot_bottom);
    let (bt, tt) = (y_ticks_for(c, br, t1 - t0), y_ticks_for(c, tr, b1 - b0));
    let left = left_edge(c, &[&bt, &tt]);
    let items = plot
        .curves
        .iter()
        .enumerate()
        .map(|(i, cv)| Item {
            label: name_or(&cv.name, "mode", i),
            swatch: Swatch::Line(colour(i)),
        })
        .collect();
    let lg = legend_layout(c, items, lay.plot_bottom - lay.plot_top);
    let right_full = c.width - st.px(22.0);
    let right = if lg.items.is_empty() {
        right_full
    } else {
        (right_full - lg.w - st.px(12.0)).max(left + 0.4 * (right_full - left))
    };
    let frame = |y0: f64, y1: f64, y: (f64, f64)| Frame {
        r: Rect {
            x0: left,
            y0,
            x1: right,
            y1,
        },
        w: Window { x: xr, y },
    };
    let xt = x_ticks_for(c, xr, right - left);
    let top = Panel {
        f: frame(t0, t1, br),
        xt: Ticks {
            values: xt.values.clone(),
            labels: Vec::new(),
            offset: None,
        },
        yt: bt,
    };
    let bottom = Panel {
        f: frame(b0, b1, tr),
        xt,
        yt: tt,
    };

    draw_title(c, &plot.title, &lay)?;
    for (p, s) in [(&top, &bending), (&bottom, &torsion)] {
        draw_grid(c, p)?;
        let zero = (p.f.px((xr.0, 0.0)), p.f.px((xr.1, 0.0)));
        c.dashed(zero.0, zero.1, AXIS, st.stroke(1.0), 6.0)?;
        for (i, pts) in s.iter().enumerate() {
            let (lines, singles) = series_px(pts, &p.f);
            draw_series(c, &lines, &singles, colour(i))?;
        }
    }
    draw_axes(c, &top, None, &plot.bending_label)?;
    draw_axes(c, &bottom, Some(&plot.x_label), &plot.torsion_label)?;
    if !lg.items.is_empty() {
        draw_legend(c, &lg, (right + st.px(12.0), t0))?;
    }
    if x_ext.is_none() {
        no_data(c, top.f.r, "no data")?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::plot::test_util::*;

    fn example() -> ShapePlot {
        let r: Vec<f64> = (0..=20).map(|i| i as f64 * 0.5).collect();
        let x = |r: f64| r / 10.0;
        ShapePlot {
            title: "Mode shapes".into(),
            x_label: "Span r (m)".into(),
            bending_label: "Bending h (normalised)".into(),
            torsion_label: "Torsion θ (normalised)".into(),
            curves: vec![
                ShapeCurve {
                    name: "mode 1 (flap)".into(),
                    bending: r.iter().map(|&r| x(r) * x(r)).collect(),
                    torsion: r.iter().map(|&r| 0.1 * x(r)).collect(),
                    r: r.clone(),
                },
                ShapeCurve {
                    name: "mode 2 (torsion)".into(),
                    bending: vec![f64::NAN; r.len()],
                    torsion: r
                        .iter()
                        .map(|&r| (std::f64::consts::FRAC_PI_2 * x(r)).sin())
                        .collect(),
                    r,
                },
            ],
        }
    }

    #[test]
    fn shapes_draw_each_finite_component_once() {
        let plot = example();
        let svg = shape_svg(&plot, 900, 700).unwrap();
        assert_svg(&svg);
        for s in [
            "Span r (m)",
            "Bending h (normalised)",
            "Torsion θ (normalised)",
            "mode 1 (flap)",
            "mode 2 (torsion)",
        ] {
            assert!(svg.contains(s), "missing {s:?}");
        }
        assert_eq!(polylines(&svg, colour(0)), 2, "bending and torsion");
        assert_eq!(polylines(&svg, colour(1)), 1, "torsion only");
    }

    #[test]
    fn shapes_check_lengths_and_say_no_data() {
        let mut bad = example();
        bad.curves[0].torsion.pop();
        assert!(shape_svg(&bad, 900, 700).is_err());
        let svg = shape_svg(&ShapePlot::default(), 900, 700).unwrap();
        assert_svg(&svg);
        assert!(svg.contains("no data"));
    }
}
