//! The default mission's signals, its summary figures and its CSV.

use super::ssd::{SystemStructure, Value};
use super::Record;
use std::fmt::Write as _;
use std::path::Path;

/// The signals the mission records (`component.variable` of the SSP components).
pub const SIGNALS: [&str; 35] = [
    "HypersonicVehicle.flight.Mach",
    "HypersonicVehicle.flight.altitude",
    "HypersonicVehicle.flight.velocity",
    "HypersonicVehicle.flight.dynamicPressure",
    "HypersonicVehicle.flight.flightPathAngle",
    "HypersonicVehicle.flight.angleOfAttack",
    "HypersonicVehicle.control.throttle",
    "HypersonicVehicle.aero.drag",
    "HypersonicVehicle.propulsion.thrust",
    "HypersonicVehicle.vehicle.mass",
    "HypersonicVehicle.vehicle.fuelBurned",
    "HypersonicVehicle.guidance.phase",
    "TbccEngine.thrust.installed",
    "TbccEngine.thrust.net",
    "TbccEngine.thrust.gross",
    "TbccEngine.drag.spillage",
    "TbccEngine.drag.bleed",
    "TbccEngine.drag.bypass",
    "TbccEngine.drag.base",
    "TbccEngine.drag.total",
    "TbccEngine.fuel.massFlow",
    "TbccEngine.fuel.turbofan",
    "TbccEngine.fuel.ramjet",
    "TbccEngine.airflow.captured",
    "TbccEngine.airflow.turbofan",
    "TbccEngine.airflow.ramjet",
    "TbccEngine.performance.ispInstalled",
    "TbccEngine.inlet.recovery",
    "TbccEngine.inlet.Tt2",
    "TbccEngine.inlet.unstarted",
    "TbccEngine.turbofan.N1",
    "TbccEngine.turbofan.surgeMargin",
    "TbccEngine.mode.current",
    "TbccEngine.transition.fraction",
    "TbccEngine.limits.overTemperature",
];

/// The vehicle's Mach number, which ends the mission at `guidance.targetMach`.
pub const MACH: &str = "HypersonicVehicle.flight.Mach";

/// The mission ends at the first communication point at or above the vehicle's
/// `guidance.targetMach`, given in the SSP (or the default experiment's stop time, if
/// earlier): the speed hold that follows is not part of the climb.
pub fn target_mach(system: &SystemStructure) -> Result<f64, String> {
    system
        .component("HypersonicVehicle")
        .and_then(|c| c.parameters.iter().find(|p| p.0 == "guidance.targetMach"))
        .and_then(|p| match p.1 {
            Value::Real(x) => Some(x),
            _ => None,
        })
        .ok_or_else(|| "the SSP gives no Real guidance.targetMach for the vehicle".into())
}

/// mode.current of the engine while the turbofan hands over to the ramjet, and once it has.
const MODE_TRANSITION: f64 = 1.0;
const MODE_RAMJET: f64 = 2.0;
/// mode.current while the turbofan runs alone.
const MODE_TURBOFAN: f64 = 0.0;

/// The mission in a few numbers.
#[derive(Clone, Debug)]
pub struct Summary {
    /// First time at Mach 4 [s] (linear between communication points).
    pub time_to_mach4: Option<f64>,
    /// Fuel burned by the first time at Mach 4 [kg] (linear between communication points).
    pub fuel_to_mach4: Option<f64>,
    /// Fuel burned by the end [kg] (vehicle.fuelBurned).
    pub fuel_burned: f64,
    /// Mach number and time where mode.current first is "transition".
    pub transition_start: Option<(f64, f64)>,
    /// Mach number and time where mode.current first is "ramjet" after that.
    pub transition_end: Option<(f64, f64)>,
    /// Installed thrust at the transition start [N per engine].
    pub thrust_at_transition: Option<f64>,
    /// Largest |F − F_start| / F_start of the installed thrust from the start to the end
    /// of the transition (to the end of the run if it does not end).
    pub thrust_deviation: Option<f64>,
    /// Largest engine-face total temperature before the transition starts (over the whole
    /// run if it does not) [K].
    pub tt2_max_before_transition: f64,
    /// Smallest surge margin of the turbofan while it runs (turbofan and transition modes).
    pub surge_margin_min: Option<f64>,
    /// limits.overTemperature was set at some communication point.
    pub over_temperature: bool,
    pub final_time: f64,
    pub final_mach: f64,
    pub final_altitude: f64,
}

impl Summary {
    pub fn of(record: &Record) -> Result<Self, String> {
        let t = &record.time;
        let mach = record.column("HypersonicVehicle.flight.Mach")?;
        let mode = record.column("TbccEngine.mode.current")?;
        let thrust = record.column("TbccEngine.thrust.installed")?;
        let altitude = record.column("HypersonicVehicle.flight.altitude")?;
        let fuel = record.column("HypersonicVehicle.vehicle.fuelBurned")?;
        // Linear between the communication points around the first at Mach 4.
        let at_mach4 = |x: &[f64]| {
            (1..t.len()).find(|&i| mach[i] >= 4.0).map(|i| {
                let s = (4.0 - mach[i - 1]) / (mach[i] - mach[i - 1]);
                x[i - 1] + s * (x[i] - x[i - 1])
            })
        };
        let time_to_mach4 = at_mach4(t);
        let fuel_to_mach4 = at_mach4(&fuel);
        let start = mode.iter().position(|&m| m == MODE_TRANSITION);
        let end = start.and_then(|s| (s..t.len()).find(|&i| mode[i] == MODE_RAMJET));
        let (thrust_at_transition, thrust_deviation) = match start {
            Some(s) => {
                let f0 = thrust[s];
                let last = end.unwrap_or(t.len() - 1);
                let worst = thrust[s..=last]
                    .iter()
                    .map(|f| ((f - f0) / f0).abs())
                    .fold(0.0, f64::max);
                (Some(f0), Some(worst))
            }
            None => (None, None),
        };
        let tt2 = record.column("TbccEngine.inlet.Tt2")?;
        let before = start.unwrap_or(t.len());
        let tt2_max_before_transition = tt2[..before.max(1)]
            .iter()
            .copied()
            .fold(f64::NEG_INFINITY, f64::max);
        let margin = record.column("TbccEngine.turbofan.surgeMargin")?;
        let surge_margin_min = mode
            .iter()
            .zip(&margin)
            .filter(|(&m, _)| m == MODE_TURBOFAN || m == MODE_TRANSITION)
            .map(|(_, &sm)| sm)
            .reduce(f64::min);
        let over_temperature = record
            .column("TbccEngine.limits.overTemperature")?
            .iter()
            .any(|&x| x != 0.0);
        let last = t.len() - 1;
        Ok(Summary {
            time_to_mach4,
            fuel_to_mach4,
            fuel_burned: fuel[last],
            transition_start: start.map(|i| (mach[i], t[i])),
            transition_end: end.map(|i| (mach[i], t[i])),
            thrust_at_transition,
            thrust_deviation,
            tt2_max_before_transition,
            surge_margin_min,
            over_temperature,
            final_time: t[last],
            final_mach: mach[last],
            final_altitude: altitude[last],
        })
    }

    /// The figures as a flat JSON object (null where not reached), for the tests.
    pub fn json(&self) -> String {
        let number = |x: Option<f64>| x.map_or("null".to_string(), |x| format!("{x}"));
        let fields = [
            ("time_to_mach4", number(self.time_to_mach4)),
            ("fuel_to_mach4", number(self.fuel_to_mach4)),
            ("fuel_burned", number(Some(self.fuel_burned))),
            (
                "transition_start_mach",
                number(self.transition_start.map(|p| p.0)),
            ),
            (
                "transition_start_time",
                number(self.transition_start.map(|p| p.1)),
            ),
            (
                "transition_end_mach",
                number(self.transition_end.map(|p| p.0)),
            ),
            (
                "transition_end_time",
                number(self.transition_end.map(|p| p.1)),
            ),
            ("thrust_at_transition", number(self.thrust_at_transition)),
            ("thrust_deviation", number(self.thrust_deviation)),
            (
                "tt2_max_before_transition",
                number(Some(self.tt2_max_before_transition)),
            ),
            ("surge_margin_min", number(self.surge_margin_min)),
            ("over_temperature", self.over_temperature.to_string()),
            ("final_time", number(Some(self.final_time))),
            ("final_mach", number(Some(self.final_mach))),
            ("final_altitude", number(Some(self.final_altitude))),
        ];
        let body: Vec<String> = fields
            .iter()
            .map(|(k, v)| format!("  \"{k}\": {v}"))
            .collect();
        format!("{{\n{}\n}}\n", body.join(",\n"))
    }

    /// The figures as the Markdown table of the README.
    pub fn markdown(&self) -> String {
        let or_none = |x: Option<String>| x.unwrap_or_else(|| "not reached".into());
        let rows = [
            (
                "time to Mach 4",
                or_none(self.time_to_mach4.map(|t| format!("{t:.2} s"))),
            ),
            (
                "fuel burned",
                format!(
                    "{:.0} kg (to the end at t = {:.2} s)",
                    self.fuel_burned, self.final_time
                ),
            ),
            (
                "mode transition starts",
                or_none(
                    self.transition_start
                        .map(|(m, t)| format!("Mach {m:.4} (t = {t:.2} s)")),
                ),
            ),
            (
                "mode transition ends (ramjet only)",
                or_none(
                    self.transition_end
                        .map(|(m, t)| format!("Mach {m:.4} (t = {t:.2} s)")),
                ),
            ),
            (
                "installed thrust at the transition start",
                or_none(
                    self.thrust_at_transition
                        .map(|f| format!("{:.2} kN per engine", f / 1000.0)),
                ),
            ),
            (
                "largest deviation from it through the transition",
                or_none(self.thrust_deviation.map(|d| format!("{:.2} %", 100.0 * d))),
            ),
            (
                "end",
                format!(
                    "Mach {:.4} at {:.0} m",
                    self.final_mach, self.final_altitude
                ),
            ),
        ];
        let mut s = String::from("| figure | default mission |\n|---|---|\n");
        for (name, value) in rows {
            let _ = writeln!(s, "| {name} | {value} |");
        }
        s
    }

    pub fn text(&self) -> String {
        let mut s = String::new();
        let or_none = |x: Option<String>| x.unwrap_or_else(|| "not reached".into());
        let _ = writeln!(
            s,
            "  time to Mach 4          {}",
            or_none(self.time_to_mach4.map(|t| format!("{t:.1} s")))
        );
        let _ = writeln!(
            s,
            "  fuel burned             {:.0} kg in {:.0} s",
            self.fuel_burned, self.final_time
        );
        let _ = writeln!(
            s,
            "  transition              {}",
            or_none(self.transition_start.map(|(m, t)| {
                let end = self.transition_end.map_or("does not end".into(), |(m, t)| {
                    format!("ends at Mach {m:.3} (t = {t:.1} s)")
                });
                format!("starts at Mach {m:.3} (t = {t:.1} s), {end}")
            }))
        );
        let _ =
            writeln!(
                s,
                "  thrust through it       {}",
                or_none(self.thrust_deviation.zip(self.thrust_at_transition).map(
                    |(d, f)| format!(
                        "largest deviation {:.2} % of the {:.1} kN per engine at its start",
                        100.0 * d,
                        f / 1000.0
                    )
                ))
            );
        let _ = write!(
            s,
            "  end                     Mach {:.3} at {:.0} m, t = {:.0} s",
            self.final_mach, self.final_altitude, self.final_time
        );
        s
    }
}

/// Writes every `every`-th communication point (and the last) as CSV with the shortest
/// decimal text that reads back to the same number.
pub fn write_csv(record: &Record, every: usize, path: &Path) -> Result<(), String> {
    let mut out = String::from("time");
    for name in &record.names {
        out.push(',');
        out.push_str(name);
    }
    out.push('\n');
    let last = record.time.len() - 1;
    for (i, (t, row)) in record.time.iter().zip(&record.rows).enumerate() {
        if i % every != 0 && i != last {
            continue;
        }
        let _ = write!(out, "{t}");
        for x in row {
            let _ = write!(out, ",{x}");
        }
        out.push('\n');
    }
    std::fs::write(path, out).map_err(|e| format!("{}: {e}", path.display()))
}

/// The README with the summary table between its markers replaced by `summary`'s.
pub fn with_readme_table(readme: &str, summary: &Summary) -> Result<String, String> {
    crate::readme::with_block(readme, "mission:summary", &summary.markdown())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn summary() -> Summary {
        Summary {
            time_to_mach4: Some(250.0),
            fuel_to_mach4: Some(1.8e4),
            fuel_burned: 2.0e4,
            transition_start: Some((2.5, 200.0)),
            transition_end: None,
            thrust_at_transition: Some(2.5e5),
            thrust_deviation: Some(0.05),
            tt2_max_before_transition: 560.0,
            surge_margin_min: Some(0.12),
            over_temperature: false,
            final_time: 270.0,
            final_mach: 4.5,
            final_altitude: 22_900.0,
        }
    }

    #[test]
    fn the_readme_table_is_replaced_between_its_markers_only() {
        let (begin, end) = (
            "<!-- mission:summary:begin -->",
            "<!-- mission:summary:end -->",
        );
        let readme = format!("intro\n{begin}\nold\n{end}\nrest\n");
        let out = with_readme_table(&readme, &summary()).unwrap();
        assert!(out.starts_with(&format!("intro\n{begin}\n| figure |")));
        assert!(out.ends_with(&format!("|\n{end}\nrest\n")));
        assert!(out.contains("| largest deviation from it through the transition | 5.00 % |"));
        assert!(out.contains("| mode transition ends (ramjet only) | not reached |"));
        assert!(!out.contains("old"));
        assert_eq!(with_readme_table(&out, &summary()).unwrap(), out);
        assert!(with_readme_table("no markers", &summary()).is_err());
    }
}
