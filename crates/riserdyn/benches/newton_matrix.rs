//! The implicit integrator's linear algebra: `cargo bench -p riserdyn --bench newton_matrix`.
//!
//! The Newton matrix S = M + γ' h C + β' h² K of the paper's riser (T2 contents, h =
//! 0.02 s) at its static state, for 80 and 640 elements, factorised and solved by
//! riserdyn's band LU ([`riserdyn::banded`]) and by faer's general sparse LU with the
//! symbolic analysis done once and reused, as the integrator would.

use faer::linalg::solvers::SolveCore;
use faer::sparse::linalg::solvers::{Lu, SymbolicLu};
use faer::sparse::{SparseColMat, Triplet};
use faer::{Conj, Mat};
use riserdyn::assembly::Workspace;
use riserdyn::banded::BandMatrix;
use riserdyn::stiffness::{add_tangent, BlockSink, FreeNodes, TangentWeights, FREE_NODE_BANDWIDTH};
use riserdyn::{Simulation, Vec2};

#[path = "../tests/common/mod.rs"]
mod common;

fn main() {
    divan::main();
}

/// The Newton matrix of the paper's riser with `elements` elements.
fn newton_matrix(elements: usize) -> BandMatrix {
    let mut case = common::paper_case();
    case.riser.mesh = riserdyn::model::Mesh::Uniform { elements };
    case.contents = common::steady(700.0);
    let sim = Simulation::new(&case).unwrap();
    let system = sim.system();
    let pos = sim.initial_positions();
    let vel = vec![Vec2::ZERO; elements + 1];
    let mut ws = Workspace::new(elements);
    system.evaluate(0.0, pos, &vel, &mut ws);
    let dofs = 2 * (elements - 1);
    let mut m = BandMatrix::zeros(dofs, FREE_NODE_BANDWIDTH, FREE_NODE_BANDWIDTH);
    let mut sink = FreeNodes {
        matrix: &mut m,
        elements,
    };
    for i in 1..elements {
        let s = ws.mass[i];
        sink.add_block(i, i, [[s.xx, s.xy], [s.xy, s.yy]]);
    }
    let h: f64 = 0.02;
    let weights = TangentWeights {
        stiffness: 0.3 * h * h,
        damping: 0.6 * h,
    };
    add_tangent(system, pos, &vel, &ws, weights, &mut sink);
    m
}

#[divan::bench(args = [80, 640])]
fn band_lu_factor_and_solve(bencher: divan::Bencher, elements: usize) {
    let m = newton_matrix(elements);
    let mut lu = m.factorize().unwrap();
    let mut b = vec![1.0; m.order()];
    bencher.bench_local(|| {
        lu.refactorize(&m).unwrap();
        lu.solve_in_place(&mut b);
        divan::black_box(&b);
    });
}

#[divan::bench(args = [80, 640])]
fn band_lu_solve(bencher: divan::Bencher, elements: usize) {
    let m = newton_matrix(elements);
    let lu = m.factorize().unwrap();
    let mut b = vec![1.0; m.order()];
    bencher.bench_local(|| {
        lu.solve_in_place(&mut b);
        divan::black_box(&b);
    });
}

/// The band matrix as a faer sparse matrix (every entry of the band).
fn sparse(m: &BandMatrix) -> SparseColMat<usize, f64> {
    let n = m.order();
    let w = FREE_NODE_BANDWIDTH;
    let triplets: Vec<Triplet<usize, usize, f64>> = (0..n)
        .flat_map(|i| (i.saturating_sub(w)..(i + w + 1).min(n)).map(move |j| (i, j)))
        .map(|(i, j)| Triplet::new(i, j, m.get(i, j)))
        .collect();
    SparseColMat::try_new_from_triplets(n, n, &triplets).unwrap()
}

#[divan::bench(args = [80, 640])]
fn faer_sparse_lu_factor_and_solve(bencher: divan::Bencher, elements: usize) {
    let s = sparse(&newton_matrix(elements));
    let symbolic = SymbolicLu::try_new(s.symbolic()).unwrap();
    let mut b = Mat::<f64>::from_fn(s.nrows(), 1, |_, _| 1.0);
    bencher.bench_local(|| {
        let lu = Lu::try_new_with_symbolic(symbolic.clone(), s.as_ref()).unwrap();
        lu.solve_in_place_with_conj(Conj::No, b.as_mut());
        divan::black_box(&b);
    });
}

#[divan::bench(args = [80, 640])]
fn faer_sparse_lu_solve(bencher: divan::Bencher, elements: usize) {
    let s = sparse(&newton_matrix(elements));
    let symbolic = SymbolicLu::try_new(s.symbolic()).unwrap();
    let lu = Lu::try_new_with_symbolic(symbolic, s.as_ref()).unwrap();
    let mut b = Mat::<f64>::from_fn(s.nrows(), 1, |_, _| 1.0);
    bencher.bench_local(|| {
        lu.solve_in_place_with_conj(Conj::No, b.as_mut());
        divan::black_box(&b);
    });
}
