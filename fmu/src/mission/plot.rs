//! PNG plots of the mission with plotters' bitmap backend. Text is drawn with DejaVu Sans,
//! shipped in `fmu/assets/` (its licence beside it) and registered with plotters' ab_glyph
//! font backend, so that no system font is needed.

use super::Record;
use plotters::prelude::*;
use std::ops::Range;
use std::path::{Path, PathBuf};

const FONT: &[u8] = include_bytes!("../../assets/DejaVuSans.ttf");
const SIZE: (u32, u32) = (1200, 800);
/// Every how many communication points a plotted line takes a point.
const THIN: usize = 10;

const COLOURS: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(90, 90, 90),
];

fn register_font() -> Result<(), String> {
    static REGISTERED: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    let ok = *REGISTERED.get_or_init(|| {
        plotters::style::register_font("sans-serif", FontStyle::Normal, FONT).is_ok()
    });
    ok.then_some(())
        .ok_or_else(|| "the plot font cannot be read".into())
}

/// A panel: title, x label, y label and lines.
type Panel<'a> = (&'a str, &'a str, &'a str, Vec<Line>);

/// One line of a panel: its legend and points.
struct Line {
    label: String,
    points: Vec<(f64, f64)>,
}

fn line(record: &Record, x: &str, y: &str, scale: f64, label: &str) -> Result<Line, String> {
    let xs = record.column(x)?;
    let ys = record.column(y)?;
    Ok(Line {
        label: label.into(),
        points: xs
            .iter()
            .zip(&ys)
            .step_by(THIN)
            .map(|(&a, &b)| (a, b * scale))
            .collect(),
    })
}

fn range(values: impl Iterator<Item = f64>) -> Range<f64> {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    });
    let pad = if hi > lo { 0.05 * (hi - lo) } else { 1.0 };
    (lo - pad)..(hi + pad)
}

fn panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    (title, x_label, y_label, lines): &Panel,
    band: Option<(f64, f64)>,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| format!("plot {title}: {e}");
    let xs = range(lines.iter().flat_map(|l| l.points.iter().map(|p| p.0)));
    let ys = range(lines.iter().flat_map(|l| l.points.iter().map(|p| p.1)));
    let (y_low, y_high) = (ys.start, ys.end);
    let mut chart = ChartBuilder::on(area)
        .caption(*title, ("sans-serif", 22))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(75)
        .build_cartesian_2d(xs, ys)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc(*x_label)
        .y_desc(*y_label)
        .label_style(("sans-serif", 15))
        .draw()
        .map_err(err)?;
    if let Some((start, end)) = band {
        let shade = RGBColor(255, 190, 60).mix(0.25).filled();
        chart
            .draw_series(std::iter::once(Rectangle::new(
                [(start, y_low), (end, y_high)],
                shade,
            )))
            .map_err(err)?
            .label("mode transition")
            .legend(move |(x, y)| Rectangle::new([(x, y - 6), (x + 24, y + 6)], shade));
    }
    for (l, colour) in lines.iter().zip(COLOURS.iter().cycle()) {
        let style = colour.stroke_width(2);
        chart
            .draw_series(LineSeries::new(l.points.iter().copied(), style))
            .map_err(err)?
            .label(l.label.as_str())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], style));
    }
    if lines.len() > 1 || band.is_some() {
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperLeft)
            .label_font(("sans-serif", 15))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()
            .map_err(err)?;
    }
    Ok(())
}

/// A PNG of panels stacked from top to bottom, with `band` shaded on each.
fn figure(path: &Path, panels: &[Panel], band: Option<(f64, f64)>) -> Result<(), String> {
    let root = BitMapBackend::new(path, SIZE).into_drawing_area();
    let err = |e: DrawingAreaErrorKind<_>| format!("{}: {e}", path.display());
    root.fill(&WHITE).map_err(err)?;
    let areas = root.split_evenly((panels.len(), 1));
    for (area, p) in areas.iter().zip(panels) {
        panel(area, p, band)?;
    }
    root.present().map_err(err)
}

/// Writes the mission's plots into `dir`, returning their paths; `transition` (start and end
/// time) is shaded on the plots versus time.
pub fn plots(
    record: &Record,
    transition: Option<(f64, f64)>,
    dir: &Path,
) -> Result<Vec<PathBuf>, String> {
    register_font()?;
    let t = "time";
    let time = "time [s]";
    let kn = 1e-3;
    let mut time_record = Record {
        names: record.names.clone(),
        time: record.time.clone(),
        rows: record.rows.clone(),
    };
    // The time as a signal too, so that every axis is read the same way.
    time_record.names.push(t.into());
    for (row, &ti) in time_record.rows.iter_mut().zip(&record.time) {
        row.push(ti);
    }
    let r = &time_record;
    let figures: Vec<(&str, Vec<Panel>)> = vec![
        (
            "mach_altitude.png",
            vec![
                (
                    "Mach number",
                    time,
                    "Mach",
                    vec![line(r, t, "HypersonicVehicle.flight.Mach", 1.0, "Mach")?],
                ),
                (
                    "Altitude",
                    time,
                    "altitude [km]",
                    vec![line(
                        r,
                        t,
                        "HypersonicVehicle.flight.altitude",
                        kn,
                        "altitude",
                    )?],
                ),
            ],
        ),
        (
            "thrust_drag.png",
            vec![(
                "Installed thrust and installation drag, per engine",
                time,
                "force [kN]",
                vec![
                    line(r, t, "TbccEngine.thrust.installed", kn, "installed thrust")?,
                    line(r, t, "TbccEngine.drag.spillage", kn, "spillage drag")?,
                    line(r, t, "TbccEngine.drag.bleed", kn, "bleed drag")?,
                    line(r, t, "TbccEngine.drag.bypass", kn, "bypass drag")?,
                    line(r, t, "TbccEngine.drag.base", kn, "base drag")?,
                    line(r, t, "TbccEngine.drag.total", kn, "total installation drag")?,
                ],
            )],
        ),
        (
            "fuel_isp.png",
            vec![
                (
                    "Fuel flow, per engine",
                    time,
                    "fuel flow [kg/s]",
                    vec![
                        line(r, t, "TbccEngine.fuel.massFlow", 1.0, "total")?,
                        line(r, t, "TbccEngine.fuel.turbofan", 1.0, "turbofan")?,
                        line(r, t, "TbccEngine.fuel.ramjet", 1.0, "ramjet")?,
                    ],
                ),
                (
                    "Installed specific impulse",
                    time,
                    "Isp [s]",
                    vec![line(
                        r,
                        t,
                        "TbccEngine.performance.ispInstalled",
                        1.0,
                        "Isp",
                    )?],
                ),
            ],
        ),
        (
            "mode_transition.png",
            vec![
                (
                    "Engine mode (0 turbofan, 1 transition, 2 ramjet, 3 shut down)",
                    time,
                    "mode",
                    vec![line(r, t, "TbccEngine.mode.current", 1.0, "mode")?],
                ),
                (
                    "Transition fraction",
                    time,
                    "fraction",
                    vec![line(
                        r,
                        t,
                        "TbccEngine.transition.fraction",
                        1.0,
                        "fraction",
                    )?],
                ),
            ],
        ),
        (
            "thrust_mach.png",
            vec![(
                "Installed thrust per engine along the climb",
                "Mach",
                "installed thrust [kN]",
                vec![line(
                    r,
                    "HypersonicVehicle.flight.Mach",
                    "TbccEngine.thrust.installed",
                    kn,
                    "installed thrust",
                )?],
            )],
        ),
    ];
    let mut written = Vec::new();
    for (name, panels) in figures {
        let path = dir.join(name);
        let versus_time = panels.iter().all(|p| p.1 == time);
        figure(&path, &panels, transition.filter(|_| versus_time))?;
        written.push(path);
    }
    Ok(written)
}

/// One sample of the engine along a climb: flight Mach number, installed thrust (N) and
/// installed specific impulse (s).
pub type ClimbSample = (f64, f64, f64);

/// A PNG of installed thrust and installed Isp versus flight Mach number along a climb, with
/// the Mach range of the mode transition shaded (`scripts/tbcc_climb_figure`).
pub fn climb_figure(
    path: &Path,
    samples: &[ClimbSample],
    transition: Option<(f64, f64)>,
) -> Result<(), String> {
    register_font()?;
    let series = |pick: fn(&ClimbSample) -> f64, label: &str| Line {
        label: label.into(),
        points: samples.iter().map(|s| (s.0, pick(s))).collect(),
    };
    figure(
        path,
        &[
            (
                "Installed thrust along the 50 kPa climb (one engine, scale 1)",
                "flight Mach number",
                "kN",
                vec![series(|s| s.1 * 1e-3, "installed thrust")],
            ),
            (
                "Installed specific impulse",
                "flight Mach number",
                "s",
                vec![series(|s| s.2, "installed Isp")],
            ),
        ],
        transition,
    )
}
