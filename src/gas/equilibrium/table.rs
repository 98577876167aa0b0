//! Tabulated equilibrium properties (placeholder, replaced below).
