use gwimpact::scene::*;
use gwimpact::surface::*;
use std::hint::black_box;
fn main() { parts();
    let s = &builtin_surfaces()[0];
    let sc = Scene::new(s, &SceneSpec::default()).unwrap();
    let law = sc.force_law();
    let n = 20_000_000;
    let hs: Vec<f64> = (0..1024).map(|k| -8.0 + 30.0 * (k as f64) / 1024.0).collect();
    for _ in 0..3 {
    let t = std::time::Instant::now(); let mut acc = 0.0;
    for k in 0..n { acc += law.load(black_box(hs[k & 1023])); }
    println!("load {:.2} ns {acc}", t.elapsed().as_nanos() as f64 / n as f64);
    let t = std::time::Instant::now(); let mut acc = 0.0;
    for k in 0..n { acc += law.unload(black_box(hs[k & 1023])); }
    println!("unload {:.2} ns {acc}", t.elapsed().as_nanos() as f64 / n as f64);
    }
    let t = std::time::Instant::now();
    for _ in 0..1000 { black_box(gwimpact::impact::simulate(&sc, &law, None).unwrap()); }
    println!("simulate {:?}", t.elapsed() / 1000);
}
#[allow(dead_code)]
fn parts() {
    let s = &builtin_surfaces()[0];
    let sc = Scene::new(s, &SceneSpec::default()).unwrap();
    let law = sc.force_law();
    let sim = gwimpact::simulate::Simulator { law: &law, scene: sc.dimless(), solver: sc.solver, max_reversals: 1000 };
    let t = std::time::Instant::now();
    for _ in 0..1000 { black_box(sim.run(None).unwrap()); }
    println!("run {:?} {}", t.elapsed() / 1000, sim.run(None).unwrap().stats);
    let g = s.groups();
    let t = std::time::Instant::now();
    for _ in 0..1000 { black_box(gwimpact::quasi_static::works(&g, black_box(-6.0))); }
    println!("works {:?}", t.elapsed() / 1000);
    let t = std::time::Instant::now();
    for _ in 0..1000 { black_box(gwimpact::impact::stored_and_returned(&law, black_box(-6.0), 26.4, 0.0)); }
    println!("W {:?}", t.elapsed() / 1000);
}
