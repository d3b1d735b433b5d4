//! Fan (Campbell) diagram: mode frequencies against rotor speed, with per-rev lines.

use plotters::style::text_anchor::{HPos, VPos};

use super::axes::{
    draw_axes, draw_grid, draw_title, no_data, series_px, short_num, v_layout, Frame,
};
use super::canvas::{draw_series, render, Canvas};
use super::error::{check_len, PlotError, Res};
use super::geom::{axis_window, clip_segment, extent, merge, ok, Pt, Rect, Window};
use super::legend::{
    best_spot, finish, legend_layout, name_or, panel_with_legend, Item, Obstacles, Swatch,
};
use super::style::{colour, text_w, GUIDE, TEXT, TEXT_SOFT};

/// At most this many per-rev lines are drawn on a fan plot.
pub const MAX_PER_REV: usize = 48;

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

pub(super) const RPM_TO_RAD_S: f64 = 2.0 * std::f64::consts::PI / 60.0;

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
        // From the origin (ω = nΩ passes through it), where the window holds it.
        let (a, b) = (f.px(l[0]), f.px(l[1]));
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::plot::test_util::*;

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

    /// Issue 26: the per-rev lines ω = nΩ began some pixels out, at about
    /// 7 rpm; they start at the origin, all at one point.
    #[test]
    fn per_rev_lines_start_at_the_origin() {
        let plot = fan_example();
        let svg = fan_svg(&plot, 900, 600).unwrap();
        let key = format!("stroke=\"{}\"", hex(GUIDE));
        let mut starts: Vec<String> = svg
            .split("<polyline")
            .skip(1)
            .filter_map(|p| p.split("/>").next())
            .filter(|e| e.contains(&key))
            .filter_map(|e| {
                let pts = e.split("points=\"").nth(1)?;
                pts.split_whitespace().next().map(str::to_string)
            })
            .collect();
        starts.sort();
        let most = starts
            .chunk_by(|a, b| a == b)
            .map(<[String]>::len)
            .max()
            .unwrap_or(0);
        assert!(most >= 4, "per-rev lines from one point: {most}");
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
}
