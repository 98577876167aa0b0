//! The Newton solver allocates nothing per iteration: a counting global allocator
//! (counting on the calling thread only) watches a warm-started solve, which must not
//! allocate at all, and a cold solve, which may allocate only for the LU factor of
//! each finite-difference Jacobian (nalgebra's factor matrix and pivot sequence). The
//! cycle elements allocate nothing either: one evaluation of the turbofan's off-design
//! residuals (flight state, the whole element chain on the scaled maps) is watched too.

use nalgebra::DVector;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use tbcc::resources;
use tbcc::solver::{NewtonOptions, NewtonSolver};
use tbcc::turbofan::{EngineDefinition, Turbofan};

struct CountingAllocator;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.with(|count| count.set(count.get() + 1));
        // SAFETY: forwarded unchanged to the system allocator.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: `ptr` came from `System.alloc` with this layout.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}

/// Moré, Garbow & Hillstrom (1981) problem 30, Broyden tridiagonal.
fn broyden_tridiagonal(x: &DVector<f64>, f: &mut DVector<f64>) -> Result<(), ()> {
    let n = x.len();
    for i in 0..n {
        let before = if i > 0 { x[i - 1] } else { 0.0 };
        let after = if i + 1 < n { x[i + 1] } else { 0.0 };
        f[i] = (3.0 - 2.0 * x[i]) * x[i] - before - 2.0 * after + 1.0;
    }
    Ok(())
}

#[test]
fn iterations_do_not_allocate() {
    let n = 10;
    let mut solver = NewtonSolver::new(n, NewtonOptions::default());
    let mut x = DVector::from_element(n, -1.0);
    let before = allocations();
    let cold = solver.solve(broyden_tridiagonal, &mut x).unwrap();
    let cold_allocations = allocations() - before;
    println!("cold: {cold:?}, {cold_allocations} allocations");
    assert!(cold_allocations <= 2 * cold.jacobian_evaluations);
    x.add_scalar_mut(1e-4);
    let before = allocations();
    let warm = solver.solve(broyden_tridiagonal, &mut x).unwrap();
    let warm_allocations = allocations() - before;
    println!("warm: {warm:?}, {warm_allocations} allocations");
    assert_eq!(warm.jacobian_evaluations, 0);
    assert_eq!(warm_allocations, 0);
}

#[test]
fn cycle_element_chain_does_not_allocate() {
    let path = resources::repository().join("engines/pycycle_mixedflow.json");
    let engine = Turbofan::design(EngineDefinition::from_json_path(path).unwrap()).unwrap();
    let (point, design) = (engine.design_point(), *engine.design_unknowns());
    for statics in [true, false] {
        let before = allocations();
        engine
            .off_design_residuals(&point, &design, statics)
            .unwrap();
        assert_eq!(allocations() - before, 0, "statics {statics}");
    }
}
