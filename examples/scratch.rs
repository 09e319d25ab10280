use gwimpact::scene::*;
use gwimpact::surface::*;
use gwimpact::impact::simulate;
use gwimpact::exact;
fn main() {
    for s in builtin_surfaces() {
        let mut spec = SceneSpec::default();
        let sc = Scene::new(&s, &spec).unwrap();
        let law = sc.force_law();
        let en = law.energy();
        for v in [0.005, 0.01, 0.02, 0.03, 0.05, 0.1, 1.0] {
            spec.velocity = v;
            let sc = Scene::new(&s, &spec).unwrap();
            let t = std::time::Instant::now();
            let r = simulate(&sc, &law, None).unwrap();
            let el = t.elapsed();
            let x = exact::solve(&en, &sc.dimless(), sc.max_reversals);
            println!("{} v={v} {} e={:.10} ee={:.10} ep={:?} hmin={:.6} rev={} | exact {} e={:.10} hmin={:.6} rev={} | de={:.2e} {:?} {}", s.name, r.outcome, r.e, r.e_energy, r.e_paper, r.h_min, r.reversals, x.outcome, x.e, x.h_min, x.reversals, r.e-x.e, el, r.stats);
        }
    }
}
