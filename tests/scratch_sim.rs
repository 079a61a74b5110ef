use edlopt::case::Case;
use edlopt::simulator::*;
use edlopt::adjoint::*;
#[test]
fn scratch() {
    for file in ["glide_baseline", "glide_parachute_baseline"] {
        let text = std::fs::read_to_string(format!("examples/{file}.json")).unwrap();
        let case = Case::from_json(&text).unwrap();
        let cfg = SimConfig::from_case(&case);
        let design = Design { cone_half_angle_rad: 23f64.to_radians(), parachute_diameter_m: 17.0, switch_s: 17.7 };
        let sched = AlphaSchedule { points: vec![(-100.0, 30f64.to_radians()), (0.0, 10f64.to_radians())] };
        let t0 = simulate(&cfg, &design, ControlLaw::Alpha(&sched)).unwrap();
        let pitch = t0.pitch.clone();
        let t = simulate(&cfg, &design, ControlLaw::Pitch(&pitch)).unwrap();
        let g = gradients(&cfg, &design, &t);
        let j0 = t.cost(); let p0 = t.psi(&cfg.entry);
        println!("J {j0} psi {p0:?} S {}", t.duration_s());
        let eps = [1e-7, 1e-6, 1e-6];
        for i in 0..3 {
            let mut dp = design; let mut dm = design;
            match i { 0 => {dp.cone_half_angle_rad += eps[0]; dm.cone_half_angle_rad -= eps[0];}, 1 => {dp.parachute_diameter_m += eps[1]; dm.parachute_diameter_m -= eps[1];}, _ => {dp.switch_s -= eps[2]; dm.switch_s += eps[2];} }
            let a = simulate(&cfg, &dp, ControlLaw::Pitch(&pitch)).unwrap();
            let b = simulate(&cfg, &dm, ControlLaw::Pitch(&pitch)).unwrap();
            let fdj = (a.cost()-b.cost())/(2.0*eps[i]);
            let pa = a.psi(&cfg.entry); let pb = b.psi(&cfg.entry);
            println!("p{i}: J {:.8e} vs {:.8e}; psi {:?} vs {:?}", g.cost_design[i], fdj, g.psi_design.iter().map(|r| r[i]).collect::<Vec<_>>(), (0..3).map(|q| (pa[q]-pb[q])/(2.0*eps[i])).collect::<Vec<_>>());
        }
        for node in [10usize, 200, 600, 1000] {
            let e = 1e-6;
            let mut a = pitch.clone(); a.theta_rad[node] += e;
            let mut b = pitch.clone(); b.theta_rad[node] -= e;
            let ta = simulate(&cfg, &design, ControlLaw::Pitch(&a)).unwrap();
            let tb = simulate(&cfg, &design, ControlLaw::Pitch(&b)).unwrap();
            let pa = ta.psi(&cfg.entry); let pb = tb.psi(&cfg.entry);
            println!("theta{node}: J {:.8e} vs {:.8e}; psi0 {:.8e} vs {:.8e}; psi1 {:.8e} vs {:.8e}", g.cost_theta[node], (ta.cost()-tb.cost())/(2.0*e), g.psi_theta[0][node], (pa[0]-pb[0])/(2.0*e), g.psi_theta[1][node], (pa[1]-pb[1])/(2.0*e));
        }
    }
}
