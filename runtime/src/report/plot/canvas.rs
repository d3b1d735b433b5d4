//! The drawing surface: plotters' SVG backend with primitives in f64 pixels.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{FontDesc, FontFamily, FontStyle, FontTransform};
use std::fmt;

use super::error::{check_size, PlotError, Res};
use super::geom::{extent, Pt, Rect};
use super::style::{text_w, Font, Marker, Style, BOX_EDGE, DIVERGENCE, FLUTTER, FLUTTER_EDGE};

/// A plotters drawing area plus the house style. Plots draw on it directly, not through
/// `ChartBuilder`: frames have fractional pixel edges, while plotters' `Cartesian2d` maps
/// onto a whole-pixel area with `floor`, which would move every line by up to a pixel.
pub(super) struct Canvas<'a> {
    area: DrawingArea<SVGBackend<'a>, Shift>,
    pub(super) st: Style,
    pub(super) width: f64,
    pub(super) height: f64,
}

fn render_err<E: fmt::Display>(e: E) -> PlotError {
    PlotError::Render(e.to_string())
}

fn ipt(p: Pt) -> (i32, i32) {
    let c = |v: f64| v.clamp(-1e6, 1e6).round() as i32;
    (c(p.0), c(p.1))
}

pub(super) fn stroke(color: RGBColor, width: u32) -> ShapeStyle {
    ShapeStyle {
        color: color.to_rgba(),
        filled: false,
        stroke_width: width,
    }
}

pub(super) fn fill(color: RGBAColor) -> ShapeStyle {
    ShapeStyle {
        color,
        filled: true,
        stroke_width: 0,
    }
}

impl Canvas<'_> {
    pub(super) fn line(&self, pts: &[Pt], color: RGBColor, width: u32) -> Res {
        let v: Vec<_> = pts.iter().map(|p| ipt(*p)).collect();
        if v.len() < 2 {
            return Ok(());
        }
        self.area
            .draw(&PathElement::new(v, stroke(color, width)))
            .map_err(render_err)
    }

    /// Dashes by hand: plotters' `DashedPathElement` works from whole-pixel ends and sizes.
    pub(super) fn dashed(&self, a: Pt, b: Pt, color: RGBColor, width: u32, dash: f64) -> Res {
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

    pub(super) fn rect(
        &self,
        r: Rect,
        fill_color: Option<RGBAColor>,
        edge: Option<(RGBColor, u32)>,
    ) -> Res {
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

    pub(super) fn circle(&self, c: Pt, r: f64, style: ShapeStyle) -> Res {
        let r = r.round().max(1.0) as i32;
        self.area
            .draw(&Circle::new(ipt(c), r, style))
            .map_err(render_err)
    }

    pub(super) fn text(&self, s: &str, at: Pt, f: Font, h: HPos, v: VPos) -> Res {
        self.text_t(s, at, f, Pos::new(h, v), FontTransform::None)
    }

    pub(super) fn text_t(&self, s: &str, at: Pt, f: Font, pos: Pos, tr: FontTransform) -> Res {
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

    pub(super) fn marker(&self, kind: Marker, c: Pt, size: f64, color: RGBColor) -> Res {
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

    pub(super) fn flutter_dot(&self, c: Pt) -> Res {
        let r = self.st.px(5.5);
        self.circle(c, r, fill(FLUTTER.to_rgba()))?;
        self.circle(c, r, stroke(FLUTTER_EDGE, self.st.stroke(1.0)))
    }

    pub(super) fn divergence_tri(&self, c: Pt) -> Res {
        self.marker(Marker::TriangleUp, c, 5.5, DIVERGENCE)
    }

    pub(super) fn arrow(&self, tip: Pt, dir: Pt, color: RGBColor) -> Res {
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
    pub(super) fn boxed_text(&self, s: &str, r: Rect, f: Font) -> Res {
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

    pub(super) fn boxed_size(&self, s: &str, f: Font) -> (f64, f64) {
        (
            text_w(s, f) + self.st.px(10.0),
            f.line_h() + self.st.px(6.0),
        )
    }
}

/// Internal resolution factor: coordinates are integers, so drawing on a canvas this
/// many times larger (and declaring the requested size with a `viewBox`) gives
/// sub-pixel precision.
const OVERSAMPLE: u32 = 2;

/// Creates the SVG document, runs `draw` on it and returns the text.
pub(super) fn render(
    width: u32,
    height: u32,
    draw: impl FnOnce(&Canvas) -> Res,
) -> Result<String, PlotError> {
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

/// Draws pixel polylines, with a dot for isolated points and for lines too short to see.
pub(super) fn draw_series(c: &Canvas, lines: &[Vec<Pt>], singles: &[Pt], col: RGBColor) -> Res {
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
