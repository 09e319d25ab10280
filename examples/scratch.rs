use gwimpact::scene::*;
use gwimpact::surface::*;
use gwimpact::impact::simulate;
use gwimpact::exact;
fn main() {
    let s = &builtin_surfaces()[0];
    for v in [0.0360368, 0.0360370, 0.0360373, 0.0360376, 0.036038] {
        let mut spec = SceneSpec::default();
        spec.terms.preload = Some(0.05);
        spec.velocity = v;
        let sc = Scene::new(s, &spec).unwrap();
        let law = sc.force_law();
        let r = simulate(&sc, &law, None).unwrap();
        let x = exact::solve(&law.energy(), &sc.dimless(), sc.max_reversals);
        println!("v={v} ode {} e={:.8} ee={:.8} hmin={:.8} rev={} hf={:.5} | exact {} e={:.8} hmin={:.8} rev={} hf={:.5}", r.outcome, r.e, r.e_energy, r.h_min, r.reversals, r.h_final, x.outcome, x.e, x.h_min, x.reversals, x.h_final);
    }
}
