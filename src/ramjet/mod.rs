//! Subsonic-combustion ramjet of the parallel TBCC (Wang et al., Journal of Propulsion
//! Technology 32(3), 2011: ramjet duct fed by the shared inlet, variable-geometry
//! convergent-divergent nozzle), one-dimensional with the gas models of [`crate::gas`].
//!
//! Stations (SAE AS755 style for the ramjet duct): 2 ramjet-duct entry (the inlet's
//! engine face), 3 combustor entry (diffuser exit, ahead of the flame holders),
//! 4 combustor exit, 8 nozzle throat, 9 nozzle exit.
//!
//! * Diffuser 2-3: total-pressure ratio `pi_diffuser` (default 0.98, an assumed value
//!   for the short duct from the splitter to the flame holders; the inlet's own
//!   subsonic diffuser is in its recovery), then the combustor of fixed area `A3`; the
//!   entry Mach number is the subsonic solution of the flow on `A3`.
//! * Flame holders: cold loss of `K_fh` entry dynamic heads, `pt3' = pt3 - K_fh q3`,
//!   `q3 = rho3 V3^2 / 2` (the usual bluff-body loss model, e.g. Mattingly, Heiser &
//!   Pratt, *Aircraft Engine Design*, 2nd ed., 2002, for afterburner flame holders; default
//!   `K_fh = 1.2`, an assumed value for V-gutters of moderate blockage).
//! * Fuel by equivalence ratio `phi`: `f = phi f_st`, accepted between a lean limit
//!   (default 0.3, assumed lean blow-out of kerosene flame holders) and a rich limit
//!   (default and at most 1.0: the gas model carries lean products only).
//! * Combustion: energy balance of [`crate::gas::Burner`] with combustion efficiency
//!   `eta_b` (default 0.95), products frozen at `f`; the heat is added in the
//!   constant-area combustor along the Rayleigh line of the products
//!   ([`crate::gas::duct::rayleigh_heat_addition`]: the fuel is taken as mixed at entry,
//!   at the entry total pressure and enthalpy, and the heat release
//!   `q = h_t4 - h_t3,mix` added to that stream). More heat than brings the exit to
//!   Mach 1 is thermal choking: [`RamjetError::ThermalChoking`] with the limit. With
//!   equilibrium chemistry the burner's balance is the equilibrium one and the line is
//!   that of the reacting gas, in chemical equilibrium at every static state from the
//!   same entry (mass flux and impulse), to the burner's exit enthalpy; it chokes at the
//!   equilibrium Mach number 1
//!   ([`crate::gas::equilibrium::reacting_rayleigh_heat_addition`]), and the exit
//!   station carries equilibrium chemistry.
//! * Variable convergent-divergent nozzle 4-9: throat set to pass the flow choked at
//!   station 4, exit area for full expansion to ambient pressure up to a largest area
//!   ratio (default 12), [`crate::gas::Nozzle`] with gross thrust coefficient `C_fg`
//!   (default 0.98); sized and solved with shifting equilibrium when the gas model's
//!   chemistry is equilibrium ([`crate::gas::Isentrope`]).
//! * Thrust: `F = F_g - W_0 V_0`, fuel consumption `TSFC = W_f / F`, specific impulse
//!   `I_sp = F / (W_f g0)` (Mattingly, *Elements of Propulsion*, AIAA 2006, ramjet cycle analysis, the
//!   non-ideal ramjet cycle these are tested against).

use crate::error::RangeError;
use crate::gas::duct::{rayleigh_choking_heat, rayleigh_heat_addition, MIN_DUCT_INLET_MACH};
use crate::gas::equilibrium::{reacting_rayleigh_heat_addition, ReactingRayleighExit};
use crate::gas::{
    Burner, Chemistry, FlowBranch, FlowStation, GasError, GasModel, Isentrope, Nozzle,
    NozzleSolution, StaticState,
};

/// Standard gravity for specific impulse, m/s^2.
pub const STANDARD_GRAVITY: f64 = 9.80665;

/// Why a ramjet operating point could not be computed.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum RamjetError {
    /// A gas-dynamics relation failed.
    #[error(transparent)]
    Gas(#[from] GasError),
    /// The heat release would choke the combustor.
    #[error("thermal choking: heat release {heat_added} J/kg exceeds the choking limit {choking_heat_addition} J/kg at combustor entry Mach {entry_mach}")]
    ThermalChoking {
        /// Heat release asked for, J/kg of products.
        heat_added: f64,
        /// Heat release that brings the combustor exit to Mach 1, J/kg.
        choking_heat_addition: f64,
        /// Combustor entry Mach number (behind the flame holders).
        entry_mach: f64,
    },
    /// The combustor's air flow is too small for the Rayleigh relations (the air valve
    /// just opening the ramjet duct).
    #[error("combustor entry Mach number {entry_mach} is below the lowest the combustor is modelled at ({MIN_DUCT_INLET_MACH}): too little air for the ramjet")]
    TooLittleAir {
        /// Combustor entry Mach number with the fuel mixed in.
        entry_mach: f64,
    },
    /// An input lies outside its valid range.
    #[error(transparent)]
    OutOfRange(#[from] RangeError),
}

/// Ramjet geometry and component figures.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RamjetParameters {
    /// Combustor flow area A3 = A4, m^2.
    pub combustor_area: f64,
    /// Diffuser total-pressure ratio pt3/pt2.
    pub diffuser_recovery: f64,
    /// Flame-holder loss in entry dynamic heads.
    pub flame_holder_loss_coefficient: f64,
    /// Combustion efficiency.
    pub combustion_efficiency: f64,
    /// Lowest equivalence ratio that burns.
    pub lean_limit: f64,
    /// Highest equivalence ratio accepted (at most 1).
    pub rich_limit: f64,
    /// Nozzle gross thrust coefficient.
    pub nozzle_gross_thrust_coefficient: f64,
    /// Largest nozzle exit-to-throat area ratio.
    pub max_nozzle_area_ratio: f64,
}

impl RamjetParameters {
    /// Default figures (module notes) with combustor area `combustor_area` (m^2).
    pub fn with_combustor_area(combustor_area: f64) -> RamjetParameters {
        RamjetParameters {
            combustor_area,
            diffuser_recovery: 0.98,
            flame_holder_loss_coefficient: 1.2,
            combustion_efficiency: 0.95,
            lean_limit: 0.3,
            rich_limit: 1.0,
            nozzle_gross_thrust_coefficient: 0.98,
            max_nozzle_area_ratio: 12.0,
        }
    }
}

/// A ramjet: gas model and parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ramjet {
    gas_model: GasModel,
    parameters: RamjetParameters,
    burner: Burner,
}

/// Ramjet operating point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RamjetSolution {
    /// Combustor entry (station 3) after the diffuser.
    pub combustor_entry: FlowStation,
    /// Static state at combustor entry.
    pub combustor_entry_static: StaticState,
    /// Total state behind the flame holders (air only).
    pub flame_holder_exit: FlowStation,
    /// Equivalence ratio.
    pub equivalence_ratio: f64,
    /// Fuel-air ratio.
    pub fuel_air_ratio: f64,
    /// Fuel flow, kg/s.
    pub fuel_flow: f64,
    /// Heat released into the products, J/kg of products.
    pub heat_added: f64,
    /// Heat release that would choke the combustor, J/kg of products; `None` when the
    /// sonic point of the Rayleigh line lies beyond the gas model's temperature range
    /// (low entry Mach number: no choking is possible within it).
    pub choking_heat_addition: Option<f64>,
    /// Combustor exit (station 4).
    pub combustor_exit: FlowStation,
    /// Static state at combustor exit.
    pub combustor_exit_static: StaticState,
    /// Total-pressure ratio pt4/pt2 of diffuser, flame holders and heat addition.
    pub total_pressure_ratio: f64,
    /// Nozzle throat area A8, m^2.
    pub nozzle_throat_area: f64,
    /// Nozzle exit area A9, m^2.
    pub nozzle_exit_area: f64,
    /// Nozzle solution.
    pub nozzle: NozzleSolution,
    /// Ram drag of the ramjet's air, W0 V0, N.
    pub ram_drag: f64,
    /// Net (uninstalled) thrust, N.
    pub net_thrust: f64,
    /// Thrust-specific fuel consumption, kg/(N s) (0 without thrust).
    pub thrust_specific_fuel_consumption: f64,
    /// Specific impulse on fuel, s (0 without fuel).
    pub specific_impulse: f64,
}

impl Ramjet {
    /// Ramjet burning the fuel of `gas_model` with `parameters`.
    pub fn new(gas_model: GasModel, parameters: RamjetParameters) -> Result<Ramjet, RamjetError> {
        let p = &parameters;
        RangeError::check("combustor area, m^2", p.combustor_area, 1e-6, 1e4)?;
        RangeError::check("ramjet diffuser recovery", p.diffuser_recovery, 0.5, 1.0)?;
        RangeError::check(
            "flame-holder loss coefficient",
            p.flame_holder_loss_coefficient,
            0.0,
            10.0,
        )?;
        RangeError::check("combustion efficiency", p.combustion_efficiency, 0.01, 1.0)?;
        RangeError::check("lean equivalence-ratio limit", p.lean_limit, 0.0, 1.0)?;
        RangeError::check(
            "rich equivalence-ratio limit",
            p.rich_limit,
            p.lean_limit,
            1.0,
        )?;
        RangeError::check(
            "nozzle gross thrust coefficient",
            p.nozzle_gross_thrust_coefficient,
            0.5,
            1.0,
        )?;
        RangeError::check(
            "largest nozzle area ratio",
            p.max_nozzle_area_ratio,
            1.0,
            100.0,
        )?;
        Ok(Ramjet {
            gas_model,
            parameters,
            burner: Burner::new(p.combustion_efficiency)?,
        })
    }

    /// Parameters of this ramjet.
    pub fn parameters(&self) -> &RamjetParameters {
        &self.parameters
    }

    /// Operating point for the air stream `entry` (station 2: the inlet's engine-face
    /// station of the ramjet duct), flight speed `flight_velocity` (m/s), ambient
    /// pressure `ambient_pressure` (Pa) and equivalence ratio `equivalence_ratio`.
    pub fn solve(
        &self,
        entry: &FlowStation,
        flight_velocity: f64,
        ambient_pressure: f64,
        equivalence_ratio: f64,
    ) -> Result<RamjetSolution, RamjetError> {
        let p = &self.parameters;
        RangeError::check("flight velocity, m/s", flight_velocity, 0.0, 1e4)?;
        RangeError::check("ambient pressure, Pa", ambient_pressure, 1e-3, 1e7)?;
        RangeError::check(
            "equivalence ratio",
            equivalence_ratio,
            p.lean_limit,
            p.rich_limit,
        )?;
        RangeError::check("ramjet air flow, kg/s", entry.mass_flow(), 1e-9, 1e5)?;
        let air_flow = entry.mass_flow();
        let combustor_entry =
            entry.with_total_pressure(entry.total_pressure() * p.diffuser_recovery)?;
        let combustor_entry_static =
            combustor_entry.static_from_area(p.combustor_area, FlowBranch::Subsonic)?;
        let dynamic_pressure =
            0.5 * combustor_entry_static.density * combustor_entry_static.velocity.powi(2);
        let flame_holder_exit = combustor_entry.with_total_pressure(
            combustor_entry.total_pressure() - p.flame_holder_loss_coefficient * dynamic_pressure,
        )?;
        let fuel_air_ratio = equivalence_ratio * self.gas_model.stoichiometric_fuel_air_ratio();
        let fuel_flow = fuel_air_ratio * air_flow;
        let burnt =
            self.burner
                .exit_for_fuel_flow(&self.gas_model, &flame_holder_exit, fuel_flow)?;
        // Fuel mixed at entry: the products' gas at the entry total state.
        let mixed = FlowStation::from_total_enthalpy(
            *burnt.gas(),
            burnt.mass_flow(),
            flame_holder_exit.total_pressure(),
            (air_flow * flame_holder_exit.total_enthalpy()) / burnt.mass_flow(),
        )?;
        let mixed_entry = mixed.static_from_area(p.combustor_area, FlowBranch::Subsonic)?;
        // NaN fails too, as in the Rayleigh relation's own check.
        if mixed_entry.mach.is_nan() || mixed_entry.mach < MIN_DUCT_INLET_MACH {
            return Err(RamjetError::TooLittleAir {
                entry_mach: mixed_entry.mach,
            });
        }
        let heat_addition = self.heat_addition(&mixed, &mixed_entry, &burnt)?;
        let combustor_exit = heat_addition.exit;
        let chemistry = self.gas_model.chemistry();
        let isentrope = Isentrope::new(&combustor_exit, chemistry)?;
        let sonic = isentrope.sonic_state()?;
        let nozzle_throat_area = sonic.flow_area(combustor_exit.mass_flow())?;
        let back_pressure = ambient_pressure.min(combustor_exit.total_pressure());
        let full_expansion = isentrope.static_from_pressure(back_pressure)?;
        let area_ratio = if full_expansion.mach > 1.0 {
            (sonic.mass_flux / full_expansion.mass_flux).min(p.max_nozzle_area_ratio)
        } else {
            1.0
        };
        let nozzle_exit_area = nozzle_throat_area * area_ratio;
        let nozzle = Nozzle::new(
            nozzle_throat_area,
            nozzle_exit_area,
            p.nozzle_gross_thrust_coefficient,
        )?
        .with_chemistry(chemistry)
        .solve_along(&isentrope, &combustor_exit, back_pressure)?;
        let ram_drag = air_flow * flight_velocity;
        let net_thrust = nozzle.gross_thrust - ram_drag;
        let (thrust_specific_fuel_consumption, specific_impulse) =
            if net_thrust > 0.0 && fuel_flow > 0.0 {
                (
                    fuel_flow / net_thrust,
                    net_thrust / (fuel_flow * STANDARD_GRAVITY),
                )
            } else {
                (0.0, 0.0)
            };
        Ok(RamjetSolution {
            combustor_entry,
            combustor_entry_static,
            flame_holder_exit,
            equivalence_ratio,
            fuel_air_ratio,
            fuel_flow,
            heat_added: heat_addition.heat_added,
            choking_heat_addition: heat_addition.choking_heat_addition,
            combustor_exit,
            combustor_exit_static: heat_addition.exit_static,
            total_pressure_ratio: combustor_exit.total_pressure() / entry.total_pressure(),
            nozzle_throat_area,
            nozzle_exit_area,
            nozzle,
            ram_drag,
            net_thrust,
            thrust_specific_fuel_consumption,
            specific_impulse,
        })
    }

    /// Heat addition along the Rayleigh line from the fuel-mixed entry `mixed` (static
    /// state `entry` on the combustor area) to the burner's exit enthalpy `burnt`: frozen
    /// products, or the reacting gas at equilibrium with the gas model's equilibrium
    /// chemistry ([`reacting_rayleigh_heat_addition`]).
    fn heat_addition(
        &self,
        mixed: &FlowStation,
        entry: &StaticState,
        burnt: &FlowStation,
    ) -> Result<ReactingRayleighExit, RamjetError> {
        let choking = |error: GasError| match error {
            GasError::ThermalChoking {
                heat_added,
                choking_heat_addition,
            } => RamjetError::ThermalChoking {
                heat_added,
                choking_heat_addition,
                entry_mach: entry.mach,
            },
            other => other.into(),
        };
        if self.gas_model.chemistry() == Chemistry::Equilibrium {
            let exit_enthalpy = burnt.in_chemistry(Chemistry::Equilibrium)?.total_enthalpy();
            return reacting_rayleigh_heat_addition(mixed, entry, exit_enthalpy).map_err(choking);
        }
        let heat_added = (burnt.total_enthalpy() - mixed.total_enthalpy()).max(0.0);
        let duct = rayleigh_heat_addition(mixed, entry.mach, heat_added).map_err(choking)?;
        let choking_heat_addition = match rayleigh_choking_heat(mixed, entry.mach) {
            Ok(heat) => Some(heat),
            // Mach 1 lies beyond the gas model's temperature range: no choking within it.
            Err(GasError::OutOfRange(_)) => None,
            Err(other) => return Err(other.into()),
        };
        Ok(ReactingRayleighExit {
            exit: duct.exit,
            exit_static: duct.exit_static,
            heat_added,
            choking_heat_addition,
        })
    }
}
