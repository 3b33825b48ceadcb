//! Graded meshes ([[riser.sections]]): a mesh of sections with one element length is
//! the uniform mesh, and a mesh refined only around the touchdown gives the statics of
//! a uniformly fine one.

mod common;

use common::{paper_case, paper_seabed, slug, steady};
use riserdyn::assembly::{RiserSystem, Workspace};
use riserdyn::model::*;
use riserdyn::statics::{solve_statics, static_case, StaticSolution, StaticsOptions};
use riserdyn::{Simulation, Vec2};

fn sections(list: &[(f64, f64)]) -> Mesh {
    Mesh::Sections(
        list.iter()
            .map(|&(length, element_length)| Section {
                length,
                element_length,
            })
            .collect(),
    )
}

/// The static solution of `case` from its catenary.
fn statics(case: &Case) -> (Simulation, StaticSolution) {
    let sim = Simulation::new(case).unwrap();
    let s = solve_statics(case, sim.initial_positions(), StaticsOptions::default()).unwrap();
    (sim, s)
}

/// The loads at rest on the static shape (the static case): element effective
/// tensions and nodal moments.
fn loads(case: &Case, pos: &[Vec2]) -> Workspace {
    let c = static_case(case);
    let system = RiserSystem::new(&c, pos);
    let n = system.elements();
    let mut ws = Workspace::new(n);
    system.evaluate(0.0, pos, &vec![Vec2::ZERO; n + 1], &mut ws);
    ws
}

#[test]
fn sections_of_one_element_length_are_the_uniform_mesh() {
    let mut uniform = paper_case();
    uniform.contents = steady(700.0);
    let mut graded = uniform.clone();
    graded.riser.mesh = sections(&[(350.0, 17.5), (700.0, 17.5), (350.0, 17.5)]);
    assert_eq!(graded.riser.element_count(), 80);
    let (_, a) = statics(&uniform);
    let (_, b) = statics(&graded);
    for (p, q) in a.positions.iter().zip(&b.positions) {
        assert!((*p - *q).norm() < 1e-9, "{p:?} vs {q:?}");
    }
    // The slug flow's loads too (contents per element, at the nodes' arc lengths).
    for case in [&mut uniform, &mut graded] {
        case.contents = slug(5.12);
    }
    let (mut wa, mut wb) = (Workspace::new(80), Workspace::new(80));
    let vel = vec![Vec2::new(0.1, -0.2); 81];
    RiserSystem::new(&uniform, &a.positions).evaluate(1.3, &a.positions, &vel, &mut wa);
    RiserSystem::new(&graded, &a.positions).evaluate(1.3, &a.positions, &vel, &mut wb);
    for (f, g) in wa.force.iter().zip(&wb.force) {
        assert!(
            (*f - *g).norm() < 1e-9 * f.norm().max(1.0),
            "{f:?} vs {g:?}"
        );
    }
}

/// Touchdown (m of unstretched arc length from the lower pin) of a static shape on the
/// seabed at y = −555: where the penetration, interpolated linearly between nodes,
/// ends.
fn touchdown(pos: &[Vec2], arc: &[f64]) -> f64 {
    let pen = |i: usize| -555.0 - pos[i].y;
    let i = (1..pos.len()).find(|&i| pen(i) <= 0.0).unwrap();
    arc[i - 1] + (arc[i] - arc[i - 1]) * pen(i - 1) / (pen(i - 1) - pen(i))
}

#[test]
fn refining_only_around_the_touchdown_matches_a_uniformly_fine_mesh() {
    let mut fine = paper_case();
    fine.seabed = Some(paper_seabed());
    fine.riser.mesh = Mesh::Uniform { elements: 700 };
    let (sim, f) = statics(&fine);
    let arc_f = sim.arc_lengths();
    let td_f = touchdown(&f.positions, &arc_f);
    // 2 m elements over 100 m around the touchdown, on the fine mesh's nodes; 17.5 m
    // elsewhere.
    let start = 2.0 * ((td_f - 50.0) / 2.0).floor();
    let mut graded = fine.clone();
    graded.riser.mesh = sections(&[(start, 17.5), (100.0, 2.0), (1300.0 - start, 17.5)]);
    let (sim, g) = statics(&graded);
    let arc_g = sim.arc_lengths();
    let td_g = touchdown(&g.positions, &arc_g);
    eprintln!(
        "{} against 700 elements: touchdown {td_g:.2} vs {td_f:.2} m",
        graded.riser.element_count()
    );
    assert!((td_g / td_f - 1.0).abs() < 0.01);
    assert!(
        td_g > start + 10.0 && td_g < start + 90.0,
        "in the refined section"
    );

    let (wf, wg) = (loads(&fine, &f.positions), loads(&graded, &g.positions));
    let ends = |ws: &Workspace| {
        let t = &ws.tension_effective;
        (t[0], t[t.len() - 1])
    };
    let ((bf, tf), (bg, tg)) = (ends(&wf), ends(&wg));
    eprintln!("bottom tension {bg:.1} vs {bf:.1} N, top {tg:.1} vs {tf:.1} N");
    assert!((bg / bf - 1.0).abs() < 0.01 && (tg / tf - 1.0).abs() < 0.01);
    // The peak bending moment within 50 m of the touchdown.
    let peak = |ws: &Workspace, arc: &[f64], td: f64| {
        arc.iter()
            .zip(&ws.moment)
            .filter(|(s, _)| (**s - td).abs() < 50.0)
            .map(|(_, m)| m.abs())
            .fold(0.0, f64::max)
    };
    let (mf, mg) = (peak(&wf, &arc_f, td_f), peak(&wg, &arc_g, td_g));
    eprintln!("peak moment near the touchdown {mg:.2} vs {mf:.2} N m");
    assert!(mf > 0.0 && (mg / mf - 1.0).abs() < 0.01);
}

#[test]
fn a_case_built_in_code_has_its_sections_checked() {
    let mut case = paper_case();
    case.riser.mesh = sections(&[(1000.0, 17.5), (399.0, 0.0)]);
    let problems = case.validate().unwrap_err();
    let keys: Vec<&str> = problems.iter().map(|p| p.key.as_str()).collect();
    assert_eq!(keys, ["riser.sections[1].element_length", "riser.sections"]);
    assert!(problems[1].value.contains("1399"), "{:?}", problems[1]);
    case.riser.mesh = Mesh::Sections(Vec::new());
    assert!(Simulation::new(&case).is_err());
    // 1.1 / 0.1 is 11.000000000000002 in floating point: 11 elements, not 12.
    let s = Section {
        length: 1.1,
        element_length: 0.1,
    };
    assert_eq!(s.elements(), 11);
}
