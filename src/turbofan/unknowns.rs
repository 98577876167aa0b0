//! The named unknowns and residuals of the turbofan's three balances (design, off-design,
//! and the transient's flow balance), and the one spool-pair type.
//!
//! The Newton solver ([`crate::solver`]) sees a plain vector; each balance's values are a
//! struct with named fields, laid out into that vector and read back by [`Layout`], which
//! `balance_values!` derives from the field list: the field order is the vector order,
//! stated once. The structs are generic over the leaf so that one definition serves the
//! values (`f64`) and their names (`&'static str`), and a struct literal of the bounds or
//! the names must list every field, so a new unknown cannot be left without them.
//!
//! The vector orders are those of pyCycle's `mixedflow_turbofan` balances as this model
//! has always solved them (off-design: W, BPR, N1, N2, the fan, LPC and HPC R-lines, the
//! HPT and LPT pressure ratios), so the solver's iterates are unchanged: nesting the flow
//! unknowns inside the off-design ones would move N1 and N2 to the end of the vector, and
//! that permutation alone shifts the fixed climb of `tests/tbcc_regression.rs` by 2e-9
//! (round-off through the LU pivots and Broyden updates), beyond its 1e-9 record.
//! [`OffDesignUnknowns::flow`] and [`OffDesignUnknowns::from_flow`] convert between the two;
//! a field missing from either is a compile error.

use nalgebra::DVector;

use crate::solver::{NewtonOptions, NewtonSolver, SolveError};
use serde::{Deserialize, Serialize};

/// A leaf of a balance struct: a value or a name.
pub trait Leaf: Copy + Default {}
impl Leaf for f64 {}
impl Leaf for &'static str {}

/// A balance struct laid out as (a part of) the solver's vector.
pub trait Layout<T: Leaf>: Sized {
    /// Number of vector entries.
    const LEN: usize;
    /// Writes the entries into `out` (of length [`Layout::LEN`]) in layout order.
    fn write(&self, out: &mut [T]);
    /// Reads the entries from `values` (of length [`Layout::LEN`]).
    fn read(values: &[T]) -> Self;
}

impl<T: Leaf> Layout<T> for T {
    const LEN: usize = 1;
    fn write(&self, out: &mut [T]) {
        out[0] = *self;
    }
    fn read(values: &[T]) -> Self {
        values[0]
    }
}

/// The entries of a balance struct as a list, in layout order (its names, its bounds).
pub fn entries<T: Leaf, L: Layout<T>>(values: &L) -> Vec<T> {
    let mut out = vec![T::default(); L::LEN];
    values.write(&mut out);
    out
}

/// A balance struct as the Newton solver's vector, and back.
pub trait SolverVector: Layout<f64> {
    /// The values as a solver vector.
    fn to_vector(&self) -> DVector<f64> {
        DVector::from_vec(entries(self))
    }

    /// The values of a solver vector (of length [`Layout::LEN`]).
    fn from_vector(vector: &DVector<f64>) -> Self {
        Self::read(vector.as_slice())
    }
}

impl<L: Layout<f64>> SolverVector for L {}

/// Defines a generic balance struct and its [`Layout`]: the fields in vector order.
macro_rules! balance_values {
    (
        $(#[$meta:meta])*
        pub struct $name:ident<T> {
            $($(#[$field_meta:meta])* pub $field:ident: $field_type:ty,)*
        }
    ) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
        pub struct $name<T> {
            $($(#[$field_meta])* pub $field: $field_type,)*
        }

        impl<T: Leaf> Layout<T> for $name<T> {
            const LEN: usize = 0 $(+ <$field_type as Layout<T>>::LEN)*;

            fn write(&self, out: &mut [T]) {
                let mut at = 0;
                $(
                    let end = at + <$field_type as Layout<T>>::LEN;
                    self.$field.write(&mut out[at..end]);
                    at = end;
                )*
                debug_assert_eq!(at, out.len());
            }

            fn read(values: &[T]) -> Self {
                let mut at = 0;
                $(
                    let end = at + <$field_type as Layout<T>>::LEN;
                    let $field = <$field_type as Layout<T>>::read(&values[at..end]);
                    at = end;
                )*
                debug_assert_eq!(at, values.len());
                $name { $($field,)* }
            }
        }
    };
}

balance_values! {
    /// One value per spool of the two-spool engine.
    pub struct SpoolPair<T> {
        /// Low-pressure spool (fan, LPC, LPT; speed N1).
        pub low: T,
        /// High-pressure spool (HPC, HPT; speed N2).
        pub high: T,
    }
}

impl<T> SpoolPair<T> {
    /// The pair with `f` applied to each spool's value.
    pub fn map<U>(self, mut f: impl FnMut(T) -> U) -> SpoolPair<U> {
        SpoolPair {
            low: f(self.low),
            high: f(self.high),
        }
    }

    /// The pair of `f` applied to each spool's values of `self` and `other`.
    pub fn zip<U, V>(self, other: SpoolPair<U>, mut f: impl FnMut(T, U) -> V) -> SpoolPair<V> {
        SpoolPair {
            low: f(self.low, other.low),
            high: f(self.high, other.high),
        }
    }
}

balance_values! {
    /// One value per compressor, in flow order.
    pub struct CompressorSet<T> {
        pub fan: T,
        pub lpc: T,
        pub hpc: T,
    }
}

impl<T> CompressorSet<T> {
    /// The values in flow order.
    pub fn iter(&self) -> impl Iterator<Item = &T> {
        [&self.fan, &self.lpc, &self.hpc].into_iter()
    }
}

balance_values! {
    /// One value per turbine, in flow order.
    pub struct TurbineSet<T> {
        pub hpt: T,
        pub lpt: T,
    }
}

balance_values! {
    /// Unknowns of the design balance.
    pub struct DesignUnknowns<T> {
        /// Engine airflow W, kg/s.
        pub airflow: T,
        pub bypass_ratio: T,
        pub turbine_pressure_ratios: TurbineSet<T>,
    }
}

balance_values! {
    /// Residuals of the design balance (each normalised).
    pub struct DesignResiduals<T> {
        /// Net thrust against its target, or the airflow against the given one.
        pub airflow_sizing: T,
        /// Mixer extraction ratio against its target, or the bypass ratio against the
        /// given one.
        pub bypass_sizing: T,
        pub high_spool_power: T,
        pub low_spool_power: T,
    }
}

balance_values! {
    /// Unknowns of the off-design balance.
    pub struct OffDesignUnknowns<T> {
        /// Engine airflow W, kg/s.
        pub airflow: T,
        pub bypass_ratio: T,
        /// Spool speeds N1 (low) and N2 (high), rpm.
        pub speeds: SpoolPair<T>,
        pub rlines: CompressorSet<T>,
        pub turbine_pressure_ratios: TurbineSet<T>,
    }
}

balance_values! {
    /// Unknowns of the transient's flow balance: the off-design unknowns less the spool
    /// speeds, which the transient integrates.
    pub struct FlowUnknowns<T> {
        /// Engine airflow W, kg/s.
        pub airflow: T,
        pub bypass_ratio: T,
        pub rlines: CompressorSet<T>,
        pub turbine_pressure_ratios: TurbineSet<T>,
    }
}

balance_values! {
    /// Residuals of the flow balance (each normalised): the off-design residuals less the
    /// spool power balances.
    pub struct FlowResiduals<T> {
        /// Nozzle throat area required for the flow against the scheduled throat.
        pub nozzle_throat: T,
        /// Mixer static-pressure match.
        pub mixer_static_pressure: T,
        /// Each compressor's map corrected flow against the actual one.
        pub compressor_flows: CompressorSet<T>,
        /// Each turbine's map flow parameter against the actual one.
        pub turbine_flows: TurbineSet<T>,
    }
}

balance_values! {
    /// Residuals of the off-design balance (each normalised).
    pub struct OffDesignResiduals<T> {
        pub flow: FlowResiduals<T>,
        pub high_spool_power: T,
        pub low_spool_power: T,
    }
}

impl<T: Copy> OffDesignUnknowns<T> {
    /// The flow unknowns (all but the speeds).
    pub fn flow(&self) -> FlowUnknowns<T> {
        FlowUnknowns {
            airflow: self.airflow,
            bypass_ratio: self.bypass_ratio,
            rlines: self.rlines,
            turbine_pressure_ratios: self.turbine_pressure_ratios,
        }
    }

    /// The off-design unknowns of `flow` at `speeds`.
    pub fn from_flow(flow: FlowUnknowns<T>, speeds: SpoolPair<T>) -> Self {
        OffDesignUnknowns {
            airflow: flow.airflow,
            bypass_ratio: flow.bypass_ratio,
            speeds,
            rlines: flow.rlines,
            turbine_pressure_ratios: flow.turbine_pressure_ratios,
        }
    }
}

/// The names of the off-design unknowns (in error messages and reports).
pub const OFF_DESIGN_UNKNOWN_NAMES: OffDesignUnknowns<&str> = OffDesignUnknowns {
    airflow: "airflow W, kg/s",
    bypass_ratio: "bypass ratio",
    speeds: SpoolPair {
        low: "N1, rpm",
        high: "N2, rpm",
    },
    rlines: CompressorSet {
        fan: "fan R-line",
        lpc: "LPC R-line",
        hpc: "HPC R-line",
    },
    turbine_pressure_ratios: TurbineSet {
        hpt: "HPT pressure ratio",
        lpt: "LPT pressure ratio",
    },
};

/// Bounds and typical magnitudes of a balance's unknowns.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounds<L> {
    pub lower: L,
    pub upper: L,
    /// Typical magnitudes (the scale of the solver's finite-difference steps and step
    /// limits).
    pub typical: L,
}

impl<L> Bounds<L> {
    /// The bounds with `f` applied to each of lower, upper and typical.
    pub fn map<M>(self, f: impl Fn(L) -> M) -> Bounds<M> {
        Bounds {
            lower: f(self.lower),
            upper: f(self.upper),
            typical: f(self.typical),
        }
    }
}

impl<L: Layout<f64>> Bounds<L> {
    /// A Newton solver for this balance with `options` and these bounds (an error if
    /// the bounds are not finite and ordered).
    pub fn solver<E>(&self, options: NewtonOptions) -> Result<NewtonSolver, SolveError<E>> {
        let mut newton = NewtonSolver::new(L::LEN, options);
        self.set_on(&mut newton)?;
        Ok(newton)
    }

    /// Sets these bounds on `newton` (a solver of this balance's dimension).
    pub fn set_on<E>(&self, newton: &mut NewtonSolver) -> Result<(), SolveError<E>> {
        newton.set_limits(
            &entries(&self.lower),
            &entries(&self.upper),
            &entries(&self.typical),
        )
    }
}
