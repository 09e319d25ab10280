use gwimpact::quasi_static::works;
use gwimpact::surface::*;
fn main() {
    for s in builtin_surfaces() {
        let g = s.groups();
        println!("{}", s.name);
        for k in 0..=24 { let h = -3.0 + 0.25*k as f64; let w = works(&g, h); println!("h={h:5.2} wd1={:.4e} wd2={:.4e} wd={:.4e} wl={:.4e} wr={:.4e} e={:.5}", w.wd1,w.wd2,w.wd,w.wl,w.wr,w.e); }
        for h in [5.0, 10.0, 20.0, 50.0] { let w = works(&g,h); println!("h={h} e={:.12} wd={:e}", w.e, w.wd);}
    }
}
