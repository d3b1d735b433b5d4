//! Parameter sweep: flutter speed (or any result) against a swept parameter.

use super::axes::{draw_axes, draw_grid, draw_title, no_data, series_px, v_layout, Frame};
use super::canvas::{render, Canvas};
use super::error::{check_len, PlotError, Res};
use super::geom::{axis_window, extent, ok, Pt, Rect, Window};
use super::legend::{finish, legend_layout, name_or, panel_with_legend, Item, Obstacles, Swatch};
use super::style::{colour, MARKERS};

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
    use crate::report::plot::test_util::*;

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
}
