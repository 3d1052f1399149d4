//! A small dependency-free SVG line-plot writer: stacked panels, axes with
//! "nice" ticks, tick labels, axis labels, a legend, solid or dashed lines.

use std::fmt::Write as _;

/// Line style of a series.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dash {
    Solid,
    Dashed,
}

/// One line.
#[derive(Debug, Clone)]
pub struct Series {
    pub label: String,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub color: String,
    pub dash: Dash,
}

impl Series {
    pub fn new(label: impl Into<String>, x: Vec<f64>, y: Vec<f64>, color: &str) -> Self {
        Self {
            label: label.into(),
            x,
            y,
            color: color.to_owned(),
            dash: Dash::Solid,
        }
    }

    pub fn dashed(mut self) -> Self {
        self.dash = Dash::Dashed;
        self
    }

    /// A horizontal line y = value over [x0, x1].
    pub fn hline(label: impl Into<String>, value: f64, x0: f64, x1: f64, color: &str) -> Self {
        Self::new(label, vec![x0, x1], vec![value, value], color).dashed()
    }
}

/// One plot panel (own axes).
#[derive(Debug, Clone, Default)]
pub struct Panel {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<Series>,
    /// Fixed y range; `None` = from the data.
    pub y_range: Option<(f64, f64)>,
}

/// Panels stacked vertically in one SVG.
#[derive(Debug, Clone)]
pub struct Figure {
    pub title: String,
    pub width: f64,
    pub panel_height: f64,
    pub panels: Vec<Panel>,
}

/// Matplotlib's default colour cycle.
pub const COLORS: [&str; 10] = [
    "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
    "#bcbd22", "#17becf",
];

/// "Nice" tick positions covering [lo, hi] with about `target` ticks.
pub fn nice_ticks(lo: f64, hi: f64, target: usize) -> Vec<f64> {
    if !(lo.is_finite() && hi.is_finite()) || hi <= lo {
        return vec![lo];
    }
    let raw = (hi - lo) / target.max(1) as f64;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 2.5, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * mag);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last).map(|i| i as f64 * step).collect()
}

fn fmt_tick(v: f64, step: f64) -> String {
    let v = if v.abs() < step * 1e-9 { 0.0 } else { v };
    let decimals = if step >= 1.0 {
        0
    } else {
        (-step.log10()).ceil().clamp(0.0, 8.0) as usize
    };
    let s = format!("{v:.decimals$}");
    if s.len() > 8 { format!("{v:.2e}") } else { s }
}

/// Text content of the SVG (titles, labels, legends): quick-xml's escaper (`&`, `<`,
/// `>`, `"`, `'`), after the characters XML 1.0 cannot carry at all (the C0 controls
/// but tab, newline and carriage return) are replaced by U+FFFD, so a scenario name
/// or a label from a file cannot break the figure.
fn esc(s: &str) -> String {
    let legal: String = s
        .chars()
        .map(|c| {
            if c.is_control() && c < '\u{20}' && !matches!(c, '\t' | '\n' | '\r') {
                '\u{fffd}'
            } else {
                c
            }
        })
        .collect();
    quick_xml::escape::escape(&legal).into_owned()
}

impl Figure {
    pub fn new(title: impl Into<String>) -> Self {
        Self {
            title: title.into(),
            width: 900.0,
            panel_height: 260.0,
            panels: Vec::new(),
        }
    }

    /// Render to an SVG document.
    pub fn to_svg(&self) -> String {
        let (ml, mr, mt, mb) = (80.0, 170.0, 34.0, 48.0);
        let title_h = if self.title.is_empty() { 0.0 } else { 30.0 };
        let h = title_h + self.panels.len() as f64 * self.panel_height;
        let mut s = String::new();
        let _ = writeln!(
            s,
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="sans-serif" font-size="12">"#,
            w = self.width
        );
        let _ = writeln!(s, r#"<rect width="100%" height="100%" fill="white"/>"#);
        if title_h > 0.0 {
            let _ = writeln!(
                s,
                r#"<text x="{}" y="20" text-anchor="middle" font-size="15" font-weight="bold">{}</text>"#,
                self.width / 2.0,
                esc(&self.title)
            );
        }
        for (pi, p) in self.panels.iter().enumerate() {
            let top = title_h + pi as f64 * self.panel_height;
            let (x0, x1) = (ml, self.width - mr);
            let (y0, y1) = (top + mt, top + self.panel_height - mb);
            self.panel(&mut s, p, x0, x1, y0, y1);
        }
        s.push_str("</svg>\n");
        s
    }

    fn panel(&self, s: &mut String, p: &Panel, x0: f64, x1: f64, y0: f64, y1: f64) {
        let finite = |v: &&f64| v.is_finite();
        let xs = p.series.iter().flat_map(|se| se.x.iter()).filter(finite);
        let (mut xmin, mut xmax) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(*v), b.max(*v))
        });
        let (mut ymin, mut ymax) = match p.y_range {
            Some(r) => r,
            None => p
                .series
                .iter()
                .flat_map(|se| se.y.iter())
                .filter(finite)
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                    (a.min(*v), b.max(*v))
                }),
        };
        if !xmin.is_finite() {
            (xmin, xmax) = (0.0, 1.0);
        }
        if !ymin.is_finite() {
            (ymin, ymax) = (0.0, 1.0);
        }
        if xmax <= xmin {
            xmax = xmin + 1.0;
        }
        if ymax <= ymin {
            let d = if ymin == 0.0 { 1.0 } else { ymin.abs() * 0.1 };
            (ymin, ymax) = (ymin - d, ymax + d);
        } else if p.y_range.is_none() {
            let pad = 0.05 * (ymax - ymin);
            (ymin, ymax) = (ymin - pad, ymax + pad);
        }
        let sx = |x: f64| x0 + (x - xmin) / (xmax - xmin) * (x1 - x0);
        let sy = |y: f64| y1 - (y.clamp(ymin, ymax) - ymin) / (ymax - ymin) * (y1 - y0);

        let _ = writeln!(
            s,
            r#"<text x="{}" y="{}" text-anchor="middle" font-size="13">{}</text>"#,
            (x0 + x1) / 2.0,
            y0 - 10.0,
            esc(&p.title)
        );
        // grid + ticks
        let xt = nice_ticks(xmin, xmax, 8);
        let xstep = if xt.len() > 1 { xt[1] - xt[0] } else { 1.0 };
        for t in &xt {
            let x = sx(*t);
            let _ = writeln!(
                s,
                r##"<line x1="{x:.1}" y1="{y0:.1}" x2="{x:.1}" y2="{y1:.1}" stroke="#e6e6e6"/><line x1="{x:.1}" y1="{y1:.1}" x2="{x:.1}" y2="{:.1}" stroke="black"/><text x="{x:.1}" y="{:.1}" text-anchor="middle">{}</text>"##,
                y1 + 5.0,
                y1 + 18.0,
                fmt_tick(*t, xstep)
            );
        }
        let yt = nice_ticks(ymin, ymax, 6);
        let ystep = if yt.len() > 1 { yt[1] - yt[0] } else { 1.0 };
        for t in &yt {
            let y = sy(*t);
            let _ = writeln!(
                s,
                r##"<line x1="{x0:.1}" y1="{y:.1}" x2="{x1:.1}" y2="{y:.1}" stroke="#e6e6e6"/><line x1="{:.1}" y1="{y:.1}" x2="{x0:.1}" y2="{y:.1}" stroke="black"/><text x="{:.1}" y="{:.1}" text-anchor="end">{}</text>"##,
                x0 - 5.0,
                x0 - 8.0,
                y + 4.0,
                fmt_tick(*t, ystep)
            );
        }
        let _ = writeln!(
            s,
            r#"<rect x="{x0:.1}" y="{y0:.1}" width="{:.1}" height="{:.1}" fill="none" stroke="black"/>"#,
            x1 - x0,
            y1 - y0
        );
        let _ = writeln!(
            s,
            r#"<text x="{:.1}" y="{:.1}" text-anchor="middle">{}</text>"#,
            (x0 + x1) / 2.0,
            y1 + 36.0,
            esc(&p.x_label)
        );
        let yc = (y0 + y1) / 2.0;
        let _ = writeln!(
            s,
            r#"<text x="{:.1}" y="{yc:.1}" text-anchor="middle" transform="rotate(-90 {:.1} {yc:.1})">{}</text>"#,
            x0 - 58.0,
            x0 - 58.0,
            esc(&p.y_label)
        );
        // lines, clipped to the axes
        let clip = format!("clip{}", (y0 * 10.0) as i64);
        let _ = writeln!(
            s,
            r#"<clipPath id="{clip}"><rect x="{x0:.1}" y="{y0:.1}" width="{:.1}" height="{:.1}"/></clipPath>"#,
            x1 - x0,
            y1 - y0
        );
        for se in &p.series {
            let mut d = String::new();
            let mut pen_down = false;
            let mut last = (f64::NAN, f64::NAN);
            for (x, y) in se.x.iter().zip(&se.y) {
                if !(x.is_finite() && y.is_finite()) {
                    pen_down = false;
                    continue;
                }
                let (px, py) = (sx(*x), sy(*y));
                // skip points closer than 0.25 px to the last drawn one
                if pen_down && (px - last.0).abs() < 0.25 && (py - last.1).abs() < 0.25 {
                    continue;
                }
                let _ = write!(d, "{}{px:.2},{py:.2}", if pen_down { " L" } else { " M" });
                pen_down = true;
                last = (px, py);
            }
            let dash = match se.dash {
                Dash::Solid => "",
                Dash::Dashed => r#" stroke-dasharray="7,4""#,
            };
            let _ = writeln!(
                s,
                r#"<path d="{}" fill="none" stroke="{}" stroke-width="1.4"{dash} clip-path="url(#{clip})"/>"#,
                d.trim(),
                se.color
            );
        }
        // legend (a series without a label, e.g. the second line of a ± bound, has none)
        for (i, se) in p
            .series
            .iter()
            .filter(|se| !se.label.is_empty())
            .enumerate()
        {
            let ly = y0 + 12.0 + i as f64 * 17.0;
            let lx = x1 + 12.0;
            let dash = match se.dash {
                Dash::Solid => "",
                Dash::Dashed => r#" stroke-dasharray="7,4""#,
            };
            let _ = writeln!(
                s,
                r#"<line x1="{lx:.1}" y1="{ly:.1}" x2="{:.1}" y2="{ly:.1}" stroke="{}" stroke-width="2"{dash}/><text x="{:.1}" y="{:.1}">{}</text>"#,
                lx + 26.0,
                se.color,
                lx + 32.0,
                ly + 4.0,
                esc(&se.label)
            );
        }
    }

    pub fn write(&self, path: &std::path::Path) -> std::io::Result<()> {
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir)?;
        }
        std::fs::write(path, self.to_svg())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nice_ticks_are_round() {
        assert_eq!(
            nice_ticks(0.0, 15.0, 8),
            vec![0.0, 2.0, 4.0, 6.0, 8.0, 10.0, 12.0, 14.0]
        );
        let t = nice_ticks(-0.013, 0.021, 6);
        assert!(t.iter().all(|v| (-0.013..=0.021).contains(v)));
        assert!(t.len() >= 3);
    }

    #[test]
    fn renders_axes_legend_and_dashes() {
        let mut f = Figure::new("β <test>");
        f.panels.push(Panel {
            title: "panel".into(),
            x_label: "t [s]".into(),
            y_label: "β".into(),
            series: vec![
                Series::new(
                    "c1",
                    vec![0.0, 1.0, 2.0],
                    vec![0.1, 0.5, f64::NAN],
                    COLORS[0],
                ),
                Series::hline("μ", 0.9, 0.0, 2.0, "black"),
                Series::hline("", -0.9, 0.0, 2.0, "black"),
            ],
            y_range: None,
        });
        let svg = f.to_svg();
        // three lines drawn; the unlabelled one has no legend entry
        assert_eq!(svg.matches("<path").count(), 3);
        assert!(!svg.contains("></text>"), "an empty legend label");
        assert!(svg.starts_with("<svg"));
        assert!(svg.contains("stroke-dasharray"));
        assert!(svg.contains("&lt;test&gt;"));
        assert!(svg.contains(">c1</text>"));
        assert!(svg.trim_end().ends_with("</svg>"));
    }

    #[test]
    fn hostile_labels_stay_text() {
        let e = esc("</script><!-- \"a\" 'b' &amp; \u{1}\u{1b}\t");
        assert_eq!(
            e,
            "&lt;/script&gt;&lt;!-- &quot;a&quot; &apos;b&apos; &amp;amp; \u{fffd}\u{fffd}\t"
        );
        let mut f = Figure::new("x\u{0}y </text><!--");
        f.panels.push(Panel {
            title: "p".into(),
            x_label: "t".into(),
            y_label: "y".into(),
            series: vec![Series::new(
                "'\"",
                vec![0.0, 1.0],
                vec![0.0, 1.0],
                COLORS[0],
            )],
            y_range: None,
        });
        let svg = f.to_svg();
        assert!(svg.contains("x\u{fffd}y &lt;/text&gt;&lt;!--"), "{svg}");
        assert!(svg.contains(">&apos;&quot;</text>"), "{svg}");
        assert!(!svg.contains('\u{0}') && !svg.contains("<!--"));
    }
}
