use boomsim::design::Design;
use boomsim::sim::{simulate, SimConfig, Preset};
fn main() {
    for name in ["classic2d", "tri3", "hex6"] {
        let d = Design::builtin(name).unwrap();
        let b = d.boomerang();
        let m = b.mass;
        println!("{name}: M={:.2} g I3={:.0} A={:.1} Rg={:.2} R={:.2} I1={:.0} I2={:.0} ang={:.2}", m.mass_kg*1e3, m.i3_kg_m2*1e7, m.area_m2*1e4, m.radius_of_gyration_m*100.0, m.radius_m*100.0, m.i1_kg_m2*1e7, m.i2_kg_m2*1e7, m.principal_angle_rad.to_degrees());
        for p in [Preset::Coarse, Preset::Fine] {
        let f = simulate(&b, &d.throw.unwrap(), &SimConfig::preset(p));
        let s = f.summary;
        println!("  {:?} range {:.1} at {:.1}s height {:.1} time {:.2} {:?} land {:?} catch {:?} spin {:.2} minstand {:.1} dir {:.0}", p, s.range_m, s.range_t_s, s.max_height_m, s.flight_time_s, s.stop, s.landing_distance_m, s.catch.map(|c| c.distance_m), s.spin_left_fraction, s.min_stand_up_deg, f.samples.last().unwrap().direction_deg);
        }
    }
}
