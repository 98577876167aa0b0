//! Variable LPC geometry as scheduled map modifiers (`variable_geometry` of a compressor
//! in the engine definition) on the high-Mach turbofan `tbcc_turbofan.json`: a schedule
//! of factors 1 reproduces fixed geometry, opening the LPC's vanes above the design
//! corrected speed (more map flow) moves its take-off operating point away from the
//! choke side to a lower R-line, and a schedule that would move the design point is
//! refused when the definition is read.

use tbcc::resources;
use tbcc::turbofan::paths::constant_q_flight;
use tbcc::turbofan::variable_geometry::GeometryPoint;
use tbcc::turbofan::{EngineDefinition, OffDesignSolution, PowerSetting, Turbofan};

fn definition() -> EngineDefinition {
    EngineDefinition::from_json_path(resources::repository().join("engines/tbcc_turbofan.json"))
        .unwrap()
}

/// Map-flow factor of the opened vanes at 120 % corrected speed.
const OPENED: f64 = 1.05;

fn schedule(flow_at_120_percent: f64) -> Vec<GeometryPoint> {
    [(1.0, 1.0), (1.2, flow_at_120_percent)]
        .into_iter()
        .map(|(n, flow)| GeometryPoint {
            relative_corrected_speed: n,
            flow,
            pressure_rise: 1.0,
            efficiency: 1.0,
        })
        .collect()
}

fn with_lpc_schedule(points: Vec<GeometryPoint>) -> Result<EngineDefinition, String> {
    let mut json = serde_json::to_value(definition()).unwrap();
    json["lpc"]["variable_geometry"] = serde_json::to_value(points).unwrap();
    EngineDefinition::from_json_str(&json.to_string()).map_err(|e| e.to_string())
}

/// Take-off (Mach 0, sea level) at Tt4 1290 K, where the fixed LPC runs near its choke
/// side (map speed 1.12, R-line 2.8 of 1 to 3.2).
fn take_off(engine: &Turbofan, label: &str) -> OffDesignSolution {
    let flight = constant_q_flight(50_000.0, 0.0).unwrap();
    let mut point = engine
        .operating_point(
            flight,
            PowerSetting {
                throttle: 0.15,
                afterburner: 0.0,
            },
        )
        .unwrap();
    point.tt4_k = 1290.0;
    engine
        .solve_continued(&mut engine.off_design_solver(), &point)
        .unwrap_or_else(|e| panic!("{label}: {e}"))
}

#[test]
fn unit_factors_reproduce_fixed_geometry_and_opened_vanes_lower_the_lpc_rline() {
    let fixed = take_off(&Turbofan::design(definition()).unwrap(), "fixed");
    let unit = take_off(
        &Turbofan::design(with_lpc_schedule(schedule(1.0)).unwrap()).unwrap(),
        "unit",
    );
    let opened = take_off(
        &Turbofan::design(with_lpc_schedule(schedule(OPENED)).unwrap()).unwrap(),
        "opened",
    );
    for (name, f, u) in [
        (
            "net thrust",
            fixed.performance.net_thrust_n,
            unit.performance.net_thrust_n,
        ),
        (
            "airflow",
            fixed.performance.airflow_kg_s,
            unit.performance.airflow_kg_s,
        ),
        ("LPC R-line", fixed.lpc.rline, unit.lpc.rline),
    ] {
        assert!(
            (u / f - 1.0).abs() < 1e-9,
            "{name}: fixed {f}, unit schedule {u}"
        );
    }
    println!(
        "take-off, Tt4 {:.0} K: LPC map speed {:.3}, R-line fixed {:.3} -> opened (flow x{OPENED} at \
         120 %) {:.3}; airflow {:.2} -> {:.2} kg/s, net thrust {:.0} -> {:.0} N",
        fixed.performance.tt4_k,
        fixed.lpc.map_speed,
        fixed.lpc.rline,
        opened.lpc.rline,
        fixed.performance.airflow_kg_s,
        opened.performance.airflow_kg_s,
        fixed.performance.net_thrust_n,
        opened.performance.net_thrust_n
    );
    assert!(
        opened.lpc.rline < fixed.lpc.rline - 0.1,
        "opened {} fixed {}",
        opened.lpc.rline,
        fixed.lpc.rline
    );
}

#[test]
fn a_schedule_that_moves_the_design_point_is_refused() {
    let mut moved = schedule(1.1);
    moved[0].flow = 1.05;
    let error = with_lpc_schedule(moved).unwrap_err();
    assert!(error.contains("design speed"), "{error}");
}
