//! PNG plots of a sweep: per mode, the count of each outcome against the number of entries in
//! the colours of the paper's Fig. 7 (success blue, bump into an obstacle red, bump into the goal
//! object yellow, no usable sample green); and the time per request of every mode against the
//! number of entries (log scale) beside BiRRT's mean and median from scratch.
//!
//! Text is drawn with a font compiled into the binary (`epaint_default_fonts`), so the plots need
//! no installed fonts.

use std::path::{Path, PathBuf};
use std::sync::Once;

use plotters::prelude::*;
use plotters::style::FontStyle;
use retrieval::Mode;

use crate::EvalError;
use crate::simulate::Outcome;
use crate::sweep::SweepResult;

const FAMILY: &str = "sans-serif";
const SIZE: (u32, u32) = (960, 600);

fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // The font is valid (it ships with egui); a failure would only leave text out.
        let _ = plotters::style::register_font(
            FAMILY,
            FontStyle::Normal,
            epaint_default_fonts::UBUNTU_LIGHT,
        );
    });
}

fn err(path: &Path, e: impl std::fmt::Display) -> EvalError {
    EvalError::Output {
        path: path.display().to_string(),
        message: format!("plot: {e}"),
    }
}

/// The colour of an outcome (Fig. 7).
fn colour(o: Outcome) -> RGBColor {
    match o {
        Outcome::Success => RGBColor(31, 90, 200),
        Outcome::BumpObstacle => RGBColor(215, 40, 40),
        Outcome::BumpGoal => RGBColor(225, 175, 0),
        Outcome::NoUsableSample => RGBColor(40, 160, 60),
    }
}

fn label(o: Outcome) -> &'static str {
    match o {
        Outcome::Success => "success",
        Outcome::BumpObstacle => "bump into an obstacle",
        Outcome::BumpGoal => "bump into the goal object",
        Outcome::NoUsableSample => "no usable sample",
    }
}

/// Draws every plot of `result` into `dir`; returns the files.
pub fn draw_all(dir: &Path, prefix: &str, result: &SweepResult) -> Result<Vec<PathBuf>, EvalError> {
    register_font();
    let mut out = Vec::new();
    for &mode in &result.config.modes {
        let p = dir.join(format!("{prefix}-{}.png", mode.name()));
        outcomes(&p, result, mode).map_err(|e| err(&p, e))?;
        out.push(p);
    }
    let p = dir.join(format!("{prefix}-time.png"));
    times(&p, result).map_err(|e| err(&p, e))?;
    out.push(p);
    Ok(out)
}

type DrawResult = Result<(), Box<dyn std::error::Error>>;

fn x_range(result: &SweepResult) -> std::ops::Range<f64> {
    let max = *result.config.sizes.last().unwrap_or(&1) as f64;
    0.0..max * 1.04
}

fn outcomes(path: &Path, result: &SweepResult, mode: Mode) -> DrawResult {
    let n = result.birrt.len().max(1) as f64;
    let root = BitMapBackend::new(path, SIZE).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            format!(
                "Condition {}, mode {}: outcomes of {} runs",
                result.config.condition,
                mode.name(),
                result.birrt.len()
            ),
            (FAMILY, 24),
        )
        .margin(16)
        .x_label_area_size(48)
        .y_label_area_size(56)
        .build_cartesian_2d(x_range(result), 0.0..n * 1.05)?;
    chart
        .configure_mesh()
        .x_desc("entries in the Accumulated Action Data")
        .y_desc("runs")
        .x_label_formatter(&|x| format!("{x:.0}"))
        .y_label_formatter(&|y| format!("{y:.0}"))
        .label_style((FAMILY, 16))
        .axis_desc_style((FAMILY, 18))
        .draw()?;
    for (i, &o) in Outcome::ALL.iter().enumerate() {
        let pts: Vec<(f64, f64)> = result
            .rows
            .iter()
            .filter(|r| r.mode == mode)
            .map(|r| (r.size as f64, r.counts[i] as f64))
            .collect();
        let c = colour(o);
        chart
            .draw_series(LineSeries::new(pts.clone(), c.stroke_width(2)))?
            .label(label(o))
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], c.stroke_width(3)));
        chart.draw_series(pts.iter().map(|&p| Circle::new(p, 4, c.filled())))?;
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::MiddleRight)
        .label_font((FAMILY, 16))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()?;
    root.present()?;
    Ok(())
}

fn mode_colour(m: Mode) -> RGBColor {
    match m {
        Mode::Paper => RGBColor(31, 90, 200),
        Mode::Swept => RGBColor(225, 120, 0),
        Mode::Verified => RGBColor(40, 160, 60),
    }
}

fn times(path: &Path, result: &SweepResult) -> DrawResult {
    let modes = &result.config.modes;
    let mut lo = f64::INFINITY;
    let mut hi: f64 = 0.0;
    for r in &result.rows {
        for v in [r.answer_ms.median, r.answer_ms.mean] {
            if v.is_finite() && v > 0.0 {
                lo = lo.min(v);
                hi = hi.max(v);
            }
        }
    }
    for v in [result.birrt_ms.median, result.birrt_ms.mean] {
        if v.is_finite() && v > 0.0 {
            lo = lo.min(v);
            hi = hi.max(v);
        }
    }
    if !lo.is_finite() {
        (lo, hi) = (0.01, 1.0);
    }
    // Room above the data for the legend.
    let y = (lo / 3.0)..(hi * 40.0);
    let root = BitMapBackend::new(path, SIZE).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            format!(
                "Condition {}: time per request ({} test scenes) against BiRRT from scratch",
                result.config.condition,
                result.birrt.len()
            ),
            (FAMILY, 22),
        )
        .margin(16)
        .x_label_area_size(48)
        .y_label_area_size(64)
        .build_cartesian_2d(x_range(result), y.log_scale())?;
    chart
        .configure_mesh()
        .x_desc("entries in the Accumulated Action Data")
        .y_desc("milliseconds (log scale)")
        .x_label_formatter(&|x| format!("{x:.0}"))
        .y_label_formatter(&|y| {
            let t = format!("{y:.3}");
            t.trim_end_matches('0').trim_end_matches('.').to_string()
        })
        .label_style((FAMILY, 16))
        .axis_desc_style((FAMILY, 18))
        .draw()?;
    let x = x_range(result);
    for (name, v, w) in [
        ("BiRRT from scratch, mean", result.birrt_ms.mean, 3),
        ("BiRRT from scratch, median", result.birrt_ms.median, 1),
    ] {
        if v.is_finite() && v > 0.0 {
            chart
                .draw_series(DashedLineSeries::new(
                    vec![(x.start, v), (x.end, v)],
                    10,
                    6,
                    BLACK.stroke_width(w),
                ))?
                .label(name)
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 24, y)], BLACK.stroke_width(w))
                });
        }
    }
    for &m in modes {
        let c = mode_colour(m);
        for (stat, w) in [("mean", 3u32), ("median", 1u32)] {
            let pts: Vec<(f64, f64)> = result
                .rows
                .iter()
                .filter(|r| r.mode == m)
                .map(|r| {
                    let v = if stat == "mean" {
                        r.answer_ms.mean
                    } else {
                        r.answer_ms.median
                    };
                    (r.size as f64, v)
                })
                .filter(|(_, v)| v.is_finite() && *v > 0.0)
                .collect();
            chart
                .draw_series(LineSeries::new(pts.clone(), c.stroke_width(w)))?
                .label(format!("{} {stat}", m.name()))
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 24, y)], c.stroke_width(w))
                });
            chart.draw_series(pts.iter().map(|&p| Circle::new(p, 3, c.filled())))?;
        }
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .label_font((FAMILY, 15))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()?;
    root.present()?;
    Ok(())
}
