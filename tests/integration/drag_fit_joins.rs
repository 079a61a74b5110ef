//! Parachute steps across the joins of the drag fit (docs/algorithm.md §2):
//! the crossing step is split on the join, and the simulated trajectory and
//! its gradients stay smooth as the crossing moves through the RK4 stages.

use edlopt::case::Case;
use edlopt::dynamics::{Environment, Phase, air_data};
use edlopt::model::aero::DragFitPiece;
use edlopt::simulator::drag_fit_joins::{DragFit, crossing_step, join_distance};
use edlopt::simulator::{AlphaSchedule, ControlLaw, Design, SimConfig, Trajectory, simulate};

fn case(name: &str) -> Case {
    let path = format!("{}/examples/{name}.json", env!("CARGO_MANIFEST_DIR"));
    Case::from_json(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn design(d0: f64) -> Design {
    Design {
        cone_half_angle_rad: 19.2f64.to_radians(),
        parachute_diameter_m: d0,
        // Near the coupled optimum's deployment: Mach 1.37 (supersonic).
        switch_s: 34.4,
        ..Default::default()
    }
}

fn alpha() -> AlphaSchedule {
    AlphaSchedule {
        points: vec![
            (-150.0, 35f64.to_radians()),
            (-60.0, 5f64.to_radians()),
            (0.0, 15f64.to_radians()),
        ],
    }
}

fn fly(cfg: &SimConfig, d0: f64) -> Trajectory {
    simulate(cfg, &design(d0), ControlLaw::Alpha(&alpha())).unwrap()
}

#[test]
fn the_step_across_a_join_is_split_on_it() {
    let cfg = SimConfig::from_case(&case("glide_parachute_baseline"));
    let traj = fly(&cfg, 13.7);
    let vehicle = cfg.vehicle_of(&traj.design);
    let mut env = Environment::new(
        &vehicle,
        traj.design.cone_half_angle_rad,
        &cfg.wind,
        &cfg.bounds,
    );
    let mut joins = Vec::new();
    for (k, seg) in traj.segments.iter().enumerate() {
        let mach = |x| air_data(x, &cfg.wind).mach;
        match (seg.phase, seg.drag_fit) {
            (Phase::Parachute, Some(DragFit::On(piece))) => {
                // A whole step stays on its piece at both ends.
                for x in [&traj.x[k], &traj.x[k + 1]] {
                    let m = mach(x);
                    assert!(
                        DragFitPiece::of_mach(m) == piece
                            || piece
                                .join_with(DragFitPiece::of_mach(m))
                                .is_some_and(|j| (m - j).abs() < 1e-12),
                        "step {k} on {piece:?} reaches Mach {m}"
                    );
                }
            }
            (
                Phase::Parachute,
                Some(DragFit::Crossing {
                    before,
                    after,
                    split_h,
                }),
            ) => {
                assert!(split_h > 0.0 && split_h < seg.h, "{split_h} of {}", seg.h);
                let join = before.join_with(after).expect("adjacent pieces");
                let (x_out, _, x_mid) = crossing_step(
                    &traj.x[k],
                    0.0,
                    seg.s_start,
                    seg.h,
                    split_h,
                    before,
                    after,
                    &mut env,
                );
                let miss = join_distance(&x_mid, &cfg.wind, join);
                assert!(miss.abs() < 1e-12, "split {miss:e} off the join");
                assert_eq!(x_out, traj.x[k + 1], "the stored step is the split one");
                assert_eq!(DragFitPiece::of_mach(mach(&traj.x[k])), before);
                assert_eq!(DragFitPiece::of_mach(mach(&traj.x[k + 1])), after);
                joins.push(join);
            }
            (Phase::Parachute, None) => panic!("parachute step {k} without its drag fit"),
            (_, fit) => assert_eq!(fit, None, "step {k}"),
        }
    }
    // Backward from the landing state the parachute speeds up through both
    // joins to its supersonic deployment.
    assert_eq!(joins, vec![0.80563, 1.01123], "joins crossed");
}

/// The state at deployment (it depends on the parachute phase alone) as a
/// D0 sweep moves the kink's crossing through the stages of its step: its
/// second differences in D0 vary smoothly. Without the split, each stage
/// that crossed the kink was a jump of the map's derivative, a spike of the
/// second differences.
#[test]
fn the_parachute_phase_stays_smooth_while_the_kink_moves_through_the_stages() {
    let mut c = case("glide_parachute_baseline");
    c.solver.step_s = Some(0.1);
    let cfg = SimConfig::from_case(&c);
    // Where the Mach number passes the kink, between the nodes around it.
    let kink_time = |t: &Trajectory| {
        let mach = |k: usize| air_data(&t.x[k], &cfg.wind).mach - 1.01123;
        (0..t.s.len() - 1)
            .find(|&k| t.phase[k] == Phase::Parachute && mach(k) * mach(k + 1) <= 0.0)
            .map(|k| t.s[k] + (t.s[k + 1] - t.s[k]) * mach(k) / (mach(k) - mach(k + 1)))
            .expect("the parachute phase passes the kink")
    };
    let (d_lo, d_hi, points) = (13.6, 13.8, 41);
    let mut deployment = Vec::new();
    let mut crossings = Vec::new();
    for i in 0..points {
        let d0 = d_lo + (d_hi - d_lo) * i as f64 / (points - 1) as f64;
        let traj = fly(&cfg, d0);
        crossings.push(kink_time(&traj));
        deployment.push(traj.x[traj.switch_node.expect("deployed")]);
    }
    // The sweep must carry the crossing across several stages (h / 2 apart).
    let travel = (crossings[points - 1] - crossings[0]).abs();
    assert!(travel > 2.0 * cfg.step_s, "crossing moved {travel} s");
    for i in 0..4 {
        let v: Vec<f64> = deployment.iter().map(|x| x[i]).collect();
        let second: Vec<f64> = v.windows(3).map(|w| w[0] - 2.0 * w[1] + w[2]).collect();
        let third = second
            .windows(2)
            .map(|w| (w[1] - w[0]).abs())
            .fold(0.0f64, f64::max);
        let scale = second.iter().fold(0.0f64, |m, d| m.max(d.abs()));
        assert!(
            third < 0.05 * scale,
            "state {i}: second differences jump by {third:e} (largest {scale:e})"
        );
    }
}
