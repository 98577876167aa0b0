//! The library part of the packaging tool: the co-simulation master of the default mission
//! and the README's generated blocks, used by `cargo run -p fmu` and by the tests in
//! `fmu/tests/`.

pub mod mission;
pub mod readme;
