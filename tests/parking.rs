//! Parking maneuvers (spec ch. 2 §4, §5, §7 items 11–17): every preset is solved and checked
//! independently of the planner's own verification.

use kinolab::eta::EtaSpline;
use kinolab::geometry::{wrap_angle, DVec2};
use kinolab::parking::{self, maneuver, presets, Car, Config, GoalMode, Plan, Pattern, Request, WarmStart};
use kinolab::{ErrorKind, Path};
use std::collections::HashMap;
use std::f64::consts::PI;
use std::sync::OnceLock;

#[path = "parking/reference.rs"]
mod reference;

/// Each preset planned once (cold search), shared by the tests.
fn solved() -> &'static HashMap<&'static str, (Request, Plan)> {
    static CELL: OnceLock<HashMap<&'static str, (Request, Plan)>> = OnceLock::new();
    CELL.get_or_init(|| {
        presets::all()
            .into_iter()
            .map(|p| {
                let m = parking::plan(&p.request).unwrap_or_else(|e| panic!("{}: {e}", p.id));
                (p.id, (p.request, m))
            })
            .collect()
    })
}

fn heading(sp: &EtaSpline, u: f64, direction: f64) -> f64 {
    sp.at_u(u).theta + if direction < 0.0 { PI } else { 0.0 }
}

#[test]
fn presets_connect_start_cusps_and_goal_exactly() {
    for (id, (r, m)) in solved() {
        let car = &r.car;
        let l = car.wheelbase;
        let h = m.splines.len();
        assert_eq!(h, m.pattern.h);
        assert_eq!(m.z.len(), 8 * h - 4, "{id}: dim Z = 8h − 4");
        let dirs = m.pattern.directions();
        // Start: car pose and steering.
        let s0 = m.splines[0].at_u(0.0);
        assert!((s0.x - r.start.x).abs() < 1e-9 && (s0.y - r.start.y).abs() < 1e-9, "{id}: start position");
        assert!(wrap_angle(heading(&m.splines[0], 0.0, dirs[0]) - r.start.theta).abs() < 1e-9, "{id}: start heading");
        assert!((car.steer_of(s0.kappa, dirs[0]) - r.start.delta).abs() < 1e-9, "{id}: start steering");
        // Goal.
        let g = m.splines[h - 1].at_u(1.0);
        assert!((g.x - r.goal.x).abs() < 1e-9 && (g.y - r.goal.y).abs() < 1e-9, "{id}: goal position");
        assert!(wrap_angle(heading(&m.splines[h - 1], 1.0, dirs[h - 1]) - r.goal.theta).abs() < 1e-9, "{id}: goal heading");
        assert!((dirs[h - 1] * (l * g.kappa).atan() - r.goal.delta).abs() < 1e-9, "{id}: goal steering");
        assert!(r.goal_mode.allows(dirs[h - 1]), "{id}: goal mode");
        // Cusps: same position and car heading, tangent jump π, κ flips, same steering, and the
        // directions alternate.
        for i in 0..h - 1 {
            assert_eq!(dirs[i], -dirs[i + 1]);
            let a = m.splines[i].at_u(1.0);
            let b = m.splines[i + 1].at_u(0.0);
            assert!((a.x - b.x).abs() < 1e-9 && (a.y - b.y).abs() < 1e-9, "{id}: cusp {i} position");
            assert!((wrap_angle(b.theta - a.theta).abs() - PI).abs() < 1e-9, "{id}: cusp {i} tangent jump");
            assert!((a.kappa + b.kappa).abs() < 1e-9, "{id}: cusp {i} curvature flip");
            let (da, db) = (car.steer_of(a.kappa, dirs[i]), car.steer_of(b.kappa, dirs[i + 1]));
            assert!((da - db).abs() < 1e-9, "{id}: cusp {i} steering held ({da} vs {db})");
            assert!(wrap_angle(heading(&m.splines[i], 1.0, dirs[i]) - heading(&m.splines[i + 1], 0.0, dirs[i + 1])).abs() < 1e-9);
            // And the cusps reported match.
            let c = m.cusps(car)[i];
            assert!((c.x - a.x).abs() < 1e-12 && (c.delta - da).abs() < 1e-12);
        }
        // The returned splines are the z of Table 2.1 rebuilt.
        let data = maneuver::path_data(car, &r.start, &r.goal, &m.pattern, &m.z);
        for (d, sp) in data.iter().zip(&m.splines) {
            assert_eq!(sp.eta()[..2], d.eta);
            assert_eq!(*sp.start(), d.start);
        }
    }
}

#[test]
fn presets_respect_curvature_and_rate_bounds_on_a_dense_resampling() {
    for (id, (r, m)) in solved() {
        let (km, dkm) = (r.car.max_curvature(), r.car.max_curvature_rate);
        let (mut kmax, mut dkmax, mut len) = (0.0_f64, 0.0_f64, 0.0);
        for sp in &m.splines {
            assert!(sp.is_regular(), "{id}: irregular spline");
            let s = sp.sample(20_000).unwrap();
            kmax = s.path.kappa.iter().fold(kmax, |a, k| a.max(k.abs()));
            dkmax = s.path.dkappa.iter().fold(dkmax, |a, k| a.max(k.abs()));
            len += sp.length();
        }
        assert!(kmax <= km * (1.0 + 1e-9), "{id}: max |κ| {kmax} > κM {km}");
        assert!(dkmax <= dkm * (1.0 + 1e-9), "{id}: max |κ̇| {dkmax} > κ̇M {dkm}");
        // The reported indices agree with the resampling.
        assert!((m.kappa_max - kmax).abs() <= 1e-4 * kmax, "{id}: κ_max {} vs {kmax}", m.kappa_max);
        assert!((m.dkappa_max - dkmax).abs() <= 1e-3 * dkmax, "{id}: κ̇_max {} vs {dkmax}", m.dkappa_max);
        assert!((m.total_length - len).abs() < 1e-9 * len);
        let j = r.weights[0] * m.kappa_max + r.weights[1] * m.dkappa_max + r.weights[2] * m.total_length;
        assert!((m.cost - j).abs() < 1e-12 * j.max(1.0));
    }
}

/// Does the convex quadrilateral `a` intersect the polygon `b`? Edge crossings or one inside
/// the other: written independently of the planner's separating-axis test.
fn overlaps(a: &[DVec2], b: &[DVec2]) -> bool {
    let cross = |o: DVec2, p: DVec2, q: DVec2| (p - o).perp_dot(q - o);
    let seg = |p1: DVec2, p2: DVec2, q1: DVec2, q2: DVec2| {
        let d1 = cross(q1, q2, p1);
        let d2 = cross(q1, q2, p2);
        let d3 = cross(p1, p2, q1);
        let d4 = cross(p1, p2, q2);
        (d1 > 0.0) != (d2 > 0.0) && (d3 > 0.0) != (d4 > 0.0)
    };
    let inside = |p: DVec2, poly: &[DVec2]| {
        // Even–odd ray casting.
        let mut c = false;
        for i in 0..poly.len() {
            let (u, v) = (poly[i], poly[(i + 1) % poly.len()]);
            if (u.y > p.y) != (v.y > p.y) && p.x < u.x + (p.y - u.y) / (v.y - u.y) * (v.x - u.x) {
                c = !c;
            }
        }
        c
    };
    for i in 0..a.len() {
        for j in 0..b.len() {
            if seg(a[i], a[(i + 1) % a.len()], b[j], b[(j + 1) % b.len()]) {
                return true;
            }
        }
    }
    inside(a[0], b) || inside(b[0], a)
}

fn body(car: &Car, x: f64, y: f64, heading: f64) -> Vec<DVec2> {
    let (s, c) = heading.sin_cos();
    let f = DVec2::new(c, s);
    let n = DVec2::new(-s, c);
    let p = DVec2::new(x, y);
    let (r, fr, w) = (car.rear_overhang, car.wheelbase + car.front_overhang, car.width / 2.0);
    vec![p - f * r - n * w, p + f * fr - n * w, p + f * fr + n * w, p - f * r + n * w]
}

#[test]
fn presets_are_collision_free_on_an_independent_dense_check() {
    for (id, (r, m)) in solved() {
        let obstacles: Vec<Vec<DVec2>> = r.obstacles.iter().map(|o| o.iter().map(|p| DVec2::new(p[0], p[1])).collect()).collect();
        for (i, sp) in m.splines.iter().enumerate() {
            // ≥ 10× the optimiser's sampling (its cap is 400 per path), uniform in arc length
            // (the planner samples uniformly in u), headings from the sampled tangent.
            let n = 4000.max(2 * m.verify_samples[i]);
            let dir = m.pattern.direction(i);
            let s = sp.sample(n).unwrap();
            for k in 0..n {
                let hd = s.path.theta[k] + if dir < 0.0 { PI } else { 0.0 };
                let b = body(&r.car, s.path.x[k], s.path.y[k], hd);
                for (j, o) in obstacles.iter().enumerate() {
                    assert!(!overlaps(&b, o), "{id}: path {i} sample {k} hits obstacle {}", j + 1);
                }
            }
        }
        assert!(m.clearance.is_some_and(|c| c > 0.0), "{id}: clearance {:?}", m.clearance);
        // #10: no NaN (or infinite) cost in the attempts, a verified cost for every feasible one.
        for a in &m.attempts {
            assert_eq!(a.feasible, a.cost.is_some(), "{id}: {a:?}");
            assert!(a.cost.map_or(true, f64::is_finite), "{id}: {a:?}");
        }
        assert!(m.verify_eps <= r.verify_eps + 1e-12, "{id}: verification step {}", m.verify_eps);
    }
}

#[test]
fn backward_paths_use_the_car_heading_not_the_tangent() {
    // On the thesis garage the first path is backward: the car at the start must face 3π/4,
    // i.e. its tangent is 3π/4 + π, and the body drawn with the tangent heading would be the
    // mirror image about the rear axle (spec §9.4).
    let (r, m) = &solved()["thesis-garage"];
    assert_eq!(m.pattern, Pattern::new(2, -1), "thesis example 1 finds {{p⁻₁, p⁺₂}}");
    let t0 = m.splines[0].at_u(0.0).theta;
    assert!(wrap_angle(t0 - (r.start.theta + PI)).abs() < 1e-9);
    assert!(m.timing.trajectory.v.iter().filter(|&&v| v != 0.0).take(5).all(|&v| v < 0.0), "backward first");
}

#[test]
fn thesis_examples_sequences_and_indices() {
    let (_, m1) = &solved()["thesis-garage"];
    let (_, m2) = &solved()["thesis-parallel"];
    // The thesis reports (placeholder geometry here, so only the sequences must agree):
    // Ex. 1 {p⁻₁, p⁺₂}: κ_max 0.143, κ̇_max 0.260, s 22.8, J 6.9635;
    // Ex. 2 {p⁺₁, p⁻₂, p⁺₃}: κ_max 0.165, κ̇_max 0.551, s 17.9, J 9.1097.
    for (name, m, thesis) in [("example 1", m1, [0.143, 0.260, 22.8, 6.9635]), ("example 2", m2, [0.165, 0.551, 17.9, 9.1097])] {
        println!(
            "{name}: {} κ_max {:.4} (thesis {}), κ̇_max {:.4} ({}), s_tot {:.3} ({}), J {:.4} ({})",
            m.pattern.label(),
            m.kappa_max,
            thesis[0],
            m.dkappa_max,
            thesis[1],
            m.total_length,
            thesis[2],
            m.cost,
            thesis[3]
        );
    }
    assert_eq!(m1.pattern.label(), "− +");
    assert_eq!(m2.pattern.label(), "+ − +");
    // The winner's attempt reports the cost returned (after the restarts from it).
    for m in [m1, m2] {
        let a = m.attempts.iter().rfind(|a| a.feasible && a.sequence == m.pattern.label()).unwrap();
        assert_eq!(a.cost, Some(m.cost));
    }
    // Ex. 1: the placeholder garage is less cramped than the thesis' scene; the optimum is
    // cheaper than the spec's §5.3 prototype (J = 6.3447).
    assert!(m1.cost < 6.3447, "J = {}", m1.cost);
}

#[test]
fn spec_fixture_p1_reproduces_its_metrics() {
    // Spec §5.3 / §7 item 16: that garage, that z.
    let p = presets::thesis_garage();
    let r = &p.request;
    let z = [
        0.63781, 0.71746, -0.035234, 0.013356, 6.9598, 6.3670, 7.7701, 18.931, 11.292, -8.7287, -0.79209, 0.00062665,
    ];
    let pat = Pattern::new(2, -1);
    let data = maneuver::path_data(&r.car, &r.start, &r.goal, &pat, &z);
    let (mut km, mut dkm, mut len) = (0.0_f64, 0.0_f64, 0.0);
    for d in &data {
        let sp = EtaSpline::eta3(d.start, d.end, &d.eta).unwrap();
        for k in 0..=5000 {
            let q = sp.at_u(k as f64 / 5000.0);
            km = km.max(q.kappa.abs());
            dkm = dkm.max(q.dkappa.abs());
        }
        len += sp.length();
    }
    let j = 0.5 * km + 0.2 * dkm + 0.3 * len;
    assert!((km - 0.21652).abs() < 1e-3, "κ_max {km}");
    assert!((dkm - 0.71746).abs() < 1e-3, "κ̇_max {dkm}");
    assert!((len - 20.3099).abs() < 1e-3, "s_tot {len}");
    assert!((j - 6.3447).abs() < 1e-3, "J {j}");
    // The planner's own dense verification accepts it as collision-free.
    let scene = parking::Scene::new(&r.obstacles, None).unwrap();
    let s = parking::evaluate::Sampling { eps: 0.2, min_n: 16, max_n: 400, buffer: 0.0 };
    let v = parking::evaluate::verify(&r.car, &scene, &data, &s, 10, 0.02);
    assert!(v.clearance > 0.0, "clearance {}", v.clearance);
}

#[test]
fn timing_stops_at_every_cusp_and_steers_continuously() {
    for (id, (r, m)) in solved() {
        let (t, tr) = (&m.timing, &m.timing.trajectory);
        tr.check(id, 0.5).unwrap();
        assert_eq!(t.durations.len(), m.splines.len());
        assert!(tr.t.windows(2).all(|w| w[1] > w[0]), "{id}: time increases");
        let total: f64 = t.durations.iter().sum();
        assert!((tr.t[tr.t.len() - 1] - total).abs() < 1e-9);
        assert!((t.s[t.s.len() - 1] - m.total_length).abs() < 1e-6, "{id}: distance travelled");
        // v = 0 at the start, at each cusp and at the end; the sign of v is the direction.
        let mut tc = 0.0;
        for (i, d) in t.durations.iter().enumerate() {
            tc += d;
            let k = tr.t.iter().position(|&x| (x - tc).abs() < 1e-9).expect("a sample at each cusp");
            assert!(tr.v[k].abs() < 1e-9, "{id}: stops at the end of path {i}");
        }
        assert!(tr.v[0].abs() < 1e-12);
        for k in 0..tr.t.len() {
            let dir = m.pattern.direction(t.path[k]);
            assert!(tr.v[k] * dir >= -1e-9, "{id}: speed sign follows the direction");
            assert!(tr.v[k].abs() <= r.speed.v_max * (1.0 + 1e-9));
            assert!(t.delta[k].abs() <= r.car.max_steer + 1e-9, "{id}: |δ| ≤ δM");
        }
        // δ(t) has no jumps (it is held through each cusp): |dδ/ds| = l|κ̇|/(1 + l²κ²) ≤ l κ̇M.
        let rate = r.car.wheelbase * r.car.max_curvature_rate;
        for k in 1..tr.t.len() {
            let ds = t.s[k] - t.s[k - 1];
            assert!((t.delta[k] - t.delta[k - 1]).abs() <= rate * ds * 1.01 + 1e-9, "{id}: δ jumps at sample {k}");
        }
        let last = tr.x.len() - 1;
        assert!((tr.x[last] - r.goal.x).abs() < 1e-6 && (tr.y[last] - r.goal.y).abs() < 1e-6);
        assert!(wrap_angle(tr.theta[last] - r.goal.theta).abs() < 1e-6);
    }
}

#[test]
fn warm_start_after_a_small_drag_stays_verified() {
    let (r, m) = &solved()["thesis-garage"];
    let mut r2 = r.clone();
    r2.start.x += 0.3;
    r2.start.theta += 0.05;
    r2.warm_start = Some(m.warm_start());
    let w = parking::plan(&r2).unwrap();
    assert!(w.warm_started, "{:?}", w.attempts);
    assert_eq!(w.pattern, m.pattern);
    assert!((w.splines[0].at_u(0.0).x - r2.start.x).abs() < 1e-9);
    assert!(w.clearance.is_some_and(|c| c > 0.0) && w.kappa_max <= r2.car.max_curvature() * (1.0 + 1e-9));
    assert!(w.evaluations < m.evaluations / 5, "warm {} vs cold {}", w.evaluations, m.evaluations);
    // Deterministic.
    let w2 = parking::plan(&r2).unwrap();
    assert_eq!(w.z, w2.z);
}

#[test]
fn goal_inside_an_obstacle_is_reported() {
    let mut r = presets::thesis_garage().request;
    r.obstacles.push(presets::rect(-1.0, 0.0, -0.5, 0.5));
    let e = parking::plan(&r).unwrap_err();
    assert_eq!(e.kind(), ErrorKind::Infeasible);
    assert_eq!(e.message(), "no collision-free maneuver with 3 paths or fewer: the goal pose overlaps obstacle 4");
    // The start too.
    let mut r = presets::thesis_garage().request;
    r.obstacles.insert(0, presets::rect(6.0, 8.0, -7.0, -5.0));
    r.max_paths = 2;
    let e = parking::plan(&r).unwrap_err();
    assert_eq!(e.message(), "no collision-free maneuver with 2 paths or fewer: the start pose overlaps obstacle 1");
}

#[test]
fn slot_narrower_than_the_car_is_reported() {
    // A bay 1.5 m wide for a 1.6 m car.
    let mut r = presets::perpendicular_bay().request;
    r.obstacles[0] = presets::rect(-3.55, -0.75, -0.3, 4.2);
    r.obstacles[1] = presets::rect(0.75, 3.55, -0.3, 4.2);
    let e = parking::plan(&r).unwrap_err();
    assert_eq!(e.kind(), ErrorKind::Infeasible);
    assert!(e.message().starts_with("no collision-free maneuver with 3 paths or fewer: the goal pose overlaps obstacle"), "{e}");
}

#[test]
fn a_blocked_scene_says_what_blocked_it() {
    // A wall across the garage mouth (not touching the goal body): nothing gets in.
    let mut r = presets::thesis_garage().request;
    r.obstacles.push(presets::rect(2.2, 2.6, -1.7, 1.7));
    r.max_paths = 2;
    r.effort.short_runs = 2;
    r.effort.polish_evals = 1500;
    let e = parking::plan(&r).unwrap_err();
    assert_eq!(e.kind(), ErrorKind::Infeasible);
    assert!(e.message().starts_with("no collision-free maneuver with 2 paths or fewer was found (best candidate"), "{e}");
}

#[test]
fn bad_input_gets_clear_errors() {
    let base = presets::thesis_garage().request;
    type Edit = Box<dyn Fn(&mut Request)>;
    let cases: Vec<(Edit, &str)> = vec![
        (Box::new(|r| r.start.x = f64::NAN), "start.x must be finite (got NaN)"),
        (Box::new(|r| r.car.width = -1.0), "car.width must be > 0 (got -1)"),
        (Box::new(|r| r.car.max_steer = 1.6), "car.maxSteer must be < 1.5 rad (got 1.6)"),
        (Box::new(|r| r.weights = [0.0; 3]), "weights: at least one of λ1, λ2, λ3 must be > 0"),
        (Box::new(|r| r.weights[1] = -0.2), "weights[1] must be >= 0 (got -0.2)"),
        (Box::new(|r| r.max_paths = 4), "maxPaths must be between 1 and 3 (got 4)"),
        (Box::new(|r| r.max_paths = 0), "maxPaths must be between 1 and 3 (got 0)"),
        (Box::new(|r| r.goal.delta = 0.6), "goal.delta must be within ±maxSteer = ±0.464 rad (got 0.6)"),
        (Box::new(|r| r.obstacles.push(vec![[0.0, 5.0], [1.0, 5.0]])), "obstacle 4 must have between 3 and 200 vertices (got 2)"),
        (Box::new(|r| r.obstacles.push(vec![[0.0, 5.0], [1.0, 5.0], [2.0, 5.0]])), "obstacle 4 has no area (its vertices are collinear or repeated)"),
        (
            Box::new(|r| r.obstacles.push(vec![[0.0, 5.0], [1.0, 6.0], [1.0, 5.0], [0.0, 6.0]])),
            "obstacle 4 intersects itself: give a simple polygon",
        ),
        (Box::new(|r| r.obstacles[0][1][0] = f64::INFINITY), "obstacle 1, vertex 2 x must be finite (got inf)"),
        (Box::new(|r| r.goal = r.start), "the start and goal configurations coincide: there is nothing to plan"),
        (
            Box::new(|r| r.warm_start = Some(WarmStart { directions: vec![1.0, -1.0], z: vec![0.0; 5] })),
            "warmStart.z must have 8h − 4 = 12 entries (got 5)",
        ),
        (
            Box::new(|r| r.warm_start = Some(WarmStart { directions: vec![1.0, 1.0], z: vec![0.0; 12] })),
            "warmStart.directions must alternate (+1, -1, …)",
        ),
    ];
    for (edit, msg) in cases {
        let mut r = base.clone();
        edit(&mut r);
        let e = parking::plan(&r).unwrap_err();
        assert_eq!(e.kind(), ErrorKind::InvalidInput, "{msg}");
        assert_eq!(e.message(), msg);
    }
}

#[test]
fn non_convex_obstacles_are_split_and_avoided() {
    // The garage as one U-shaped (non-convex) polygon instead of three walls.
    let mut r = presets::thesis_garage().request;
    r.obstacles = vec![vec![
        [-3.2, -1.7],
        [1.9, -1.7],
        [1.9, -1.3],
        [-2.8, -1.3],
        [-2.8, 1.3],
        [1.9, 1.3],
        [1.9, 1.7],
        [-3.2, 1.7],
    ]];
    let m = parking::plan(&r).unwrap();
    let o: Vec<DVec2> = r.obstacles[0].iter().map(|p| DVec2::new(p[0], p[1])).collect();
    for (i, sp) in m.splines.iter().enumerate() {
        let s = sp.sample(4000).unwrap();
        let dir = m.pattern.direction(i);
        for k in 0..s.path.len() {
            let b = body(&r.car, s.path.x[k], s.path.y[k], s.path.theta[k] + if dir < 0.0 { PI } else { 0.0 });
            assert!(!overlaps(&b, &o));
        }
    }
}

#[test]
fn goal_mode_restricts_the_last_direction() {
    let mut r = presets::thesis_parallel().request;
    r.goal_mode = GoalMode::Backward;
    r.max_paths = 2;
    match parking::plan(&r) {
        Ok(m) => assert!(m.pattern.last() < 0.0),
        Err(e) => assert_eq!(e.kind(), ErrorKind::Infeasible),
    }
    // A single path honours the mode too: start right in front of a free goal.
    let r = Request {
        start: Config::new(-8.0, 0.0, 0.0, 0.0),
        goal: Config::new(0.0, 1.0, 0.0, 0.0),
        goal_mode: GoalMode::Forward,
        max_paths: 1,
        ..Request::default()
    };
    let m = parking::plan(&r).unwrap();
    assert_eq!(m.pattern, Pattern::new(1, 1));
    assert!(m.timing.trajectory.v.iter().all(|&v| v >= -1e-9));
}

#[test]
fn degenerate_cars_are_rejected_fast() {
    // #10: a wheelbase of 1e-6 took 20–34 s before "infeasible"; now a clear error up front.
    let base = presets::thesis_garage().request;
    type Edit = Box<dyn Fn(&mut Car)>;
    let cases: Vec<(Edit, &str)> = vec![
        (Box::new(|c| c.wheelbase = 1e-6), "car.wheelbase must be between 0.1 and 100 m (got 0.000001)"),
        (Box::new(|c| c.width = 0.01), "car.width must be between 0.1 and 100 m (got 0.01)"),
        (Box::new(|c| c.max_steer = 1e-4), "car.maxSteer must be between 0.05 and 1.5 rad (got 0.0001)"),
        (Box::new(|c| c.max_curvature_rate = 1e-9), "car.maxCurvatureRate must be between 0.001 and 1000 1/m² (got 0.000000001)"),
    ];
    for (edit, msg) in cases {
        let mut r = base.clone();
        edit(&mut r.car);
        let e = parking::plan(&r).unwrap_err();
        assert_eq!(e.kind(), ErrorKind::InvalidInput);
        assert_eq!(e.message(), msg);
    }
    let mut r = base.clone();
    r.goal.x = 500.0;
    assert_eq!(
        parking::plan(&r).unwrap_err().message(),
        "the start and goal are 493 m apart: a parking maneuver is planned within 200 m"
    );
}

#[test]
fn scene_builders_check_their_sizes() {
    use parking::scenes::{build, Family};
    let car = Car::midsize();
    let e = build(&car, Family::Parallel { gap: 3.0 }, 0.0).unwrap_err();
    assert_eq!(e.message(), "gap must be between 4.50 and 17.60 m for this car (got 3)");
    let e = build(&car, Family::Garage { width: 2.6, street: f64::NAN }, 0.0).unwrap_err();
    assert_eq!(e.message(), "street must be finite (got NaN)");
    let e = build(&car, Family::ThreePointTurn { street: 8.0 }, 1e3).unwrap_err();
    assert_eq!(e.kind(), ErrorKind::InvalidInput);
    // The goal body fits its slot with the stated margins.
    let r = build(&car, Family::Garage { width: 2.6, street: 6.0 }, -6.0).unwrap();
    let scene = parking::Scene::new(&r.obstacles, r.bounds).unwrap();
    let b = r.car.body(DVec2::new(r.goal.x, r.goal.y), kinolab::geometry::unit(r.goal.theta));
    let (g, _) = scene.gap(&b, b.radius(), f64::INFINITY);
    assert!((g - 0.3).abs() < 1e-9, "0.4 m each side and 0.3 m to the back wall: gap {g}");
}

#[test]
fn the_search_honours_its_budget_and_a_cancel() {
    let p = presets::thesis_garage();
    // A tiny evaluation budget: the search stops (a best-so-far maneuver or a clear error).
    let mut r = p.request.clone();
    r.effort.max_evaluations = 300;
    match parking::plan(&r) {
        Ok(m) => assert!(m.evaluations <= 300 + 1, "{}", m.evaluations),
        Err(e) => {
            assert_eq!(e.kind(), ErrorKind::Infeasible);
            assert!(e.message().starts_with("the search was stopped"), "{e}");
        }
    }
    // Progress is reported with growing fractions, and a `false` answer cancels.
    let mut seen: Vec<f64> = Vec::new();
    let mut cb = |pr: &parking::Progress| {
        seen.push(pr.fraction);
        seen.len() < 4
    };
    let res = parking::plan_with_progress(&p.request, Some(&mut cb));
    assert_eq!(seen.len(), 4, "stopped at the 4th report");
    assert!(seen.windows(2).all(|w| w[1] >= w[0]) && seen.iter().all(|f| (0.0..=1.0).contains(f)), "{seen:?}");
    if let Err(e) = res {
        assert!(e.message().starts_with("the search was stopped"), "{e}");
    }
}

/// A large car (5 m long, wheelbase 3 m, turning radius 5.5 m) reversing into perpendicular
/// bays 0.71–0.87 m wider than itself: the 0.95 κM seed lattice finds no "+ −" (nor the
/// reference's lattices). In the first two bays the "− + −" refinements end over κM and the
/// default used to report no maneuver; in the third it returned a "− + −" of J 12.2. The
/// full-curvature lattice ([`parking::SeedSettings::tight`]) seeds the "+ −" that the
/// reference's random multistart found (J 7.2463, 7.3363 and 7.6426), and their probe, right
/// after the 2-path patterns, finds it within 0.6 of the work cap (it used to wait for the 3-path
/// search: 0.79–0.90 of the cap).
#[test]
fn a_large_car_reverses_into_a_bay_at_full_lock() {
    use kinolab::parking::scenes::{build, Family};
    let car = Car { wheelbase: 3.0, max_steer: 0.5, max_curvature_rate: 2.0, rear_overhang: 1.0, front_overhang: 1.0, width: 1.95 };
    let bays = [(2.6581615344377703, -4.6156754956372605, 7.2463), (2.706718674748629, -4.227188317548338, 7.3363), (2.8188933989789264, -6.62422328658878, 7.6426)];
    for (bay, offset, best) in bays {
        let r = build(&car, Family::Perpendicular { bay }, offset).unwrap();
        let m = parking::plan(&r).unwrap_or_else(|e| panic!("bay {bay}: {e}"));
        assert_eq!(m.pattern.label(), "+ −", "bay {bay}: {:?}", m.attempts);
        assert!(m.clearance.is_some_and(|c| c > 0.0) && m.kappa_max <= car.max_curvature() * (1.0 + 1e-9), "bay {bay}");
        assert!(m.cost < 1.1 * best, "bay {bay}: J {} vs the reference's {best}", m.cost);
        // Counted work, not time: the same on every machine.
        assert!(m.work as f64 <= 0.7 * r.effort.max_work as f64, "bay {bay}: {:.2} of the work cap", m.work as f64 / r.effort.max_work as f64);
    }
}

#[test]
fn the_progress_bar_keeps_room_for_the_restarts() {
    // The thesis' examples, a 2-path and a 3-path winner, and a 2-path winner whose spread
    // guesses run (parallel-two-cars): the restarts from the winner move the bar on from where
    // its h ended (at most 85 %) instead of holding it at 100 %, and the fractions never go back.
    for (id, label) in [("thesis-garage", "− +"), ("thesis-parallel", "+ − +"), ("parallel-two-cars", "− +")] {
        let p = presets::all().into_iter().find(|p| p.id == id).expect("preset");
        let mut seen: Vec<(f64, String)> = Vec::new();
        let mut cb = |pr: &parking::Progress| {
            seen.push((pr.fraction, pr.stage.clone()));
            true
        };
        let m = parking::plan_with_progress(&p.request, Some(&mut cb)).unwrap();
        assert_eq!(m.pattern.label(), label);
        assert!(seen.windows(2).all(|w| w[1].0 >= w[0].0) && seen.iter().all(|f| (0.0..=1.0).contains(&f.0)), "{id}: {seen:?}");
        let restarts: Vec<f64> = seen.iter().filter(|s| s.1.starts_with("restarts")).map(|s| s.0).collect();
        assert!(restarts.len() > 1, "{id}: the restarts report progress: {seen:?}");
        assert!(restarts[0] <= 0.85 + 1e-12, "{id}: the restarts start at 85 % or below: {restarts:?}");
        assert!(restarts[restarts.len() - 1] > restarts[0], "{id}: and move the bar: {restarts:?}");
        // The winner's spread guesses move it too, before the restarts.
        let spread: Vec<f64> = seen.iter().filter(|s| s.1.starts_with("spread guesses")).map(|s| s.0).collect();
        if id == "parallel-two-cars" {
            assert!(spread.len() > 1 && spread[spread.len() - 1] > spread[0] && spread[spread.len() - 1] <= restarts[0], "{id}: {spread:?} {restarts:?}");
        }
    }
}

#[test]
fn a_stage_cut_short_by_its_caps_resumes_but_a_cancel_stays_a_stop() {
    use kinolab::parking::evaluate::Sampling;
    use kinolab::parking::search::Context;
    let r = presets::thesis_garage().request;
    let scene = parking::Scene::new(&r.obstacles, r.bounds).unwrap();
    let sampling = Sampling { eps: r.eps, min_n: 16, max_n: 400, buffer: 0.5 * r.verify_eps };
    let mut cancel = |_: &parking::Progress| false;
    let mut ctx = Context::new(&r.car, &scene, r.start, r.goal, r.weights, sampling);
    let p = Pattern::new(2, -1);
    let z = ctx.guesses(&p).remove(0);
    // A stage of 10 evaluations stops at its cap; a stopped context evaluates nothing.
    ctx.resume(10, u64::MAX);
    for _ in 0..10 {
        assert!(ctx.penalised(&p, &z).0 < f64::MAX);
    }
    assert!(ctx.stopped);
    assert_eq!(ctx.penalised(&p, &z).0, f64::MAX);
    assert_eq!(ctx.evaluations, 10);
    // The next stage's caps let it go on; a cap already spent stops it at once.
    ctx.resume(20, u64::MAX);
    assert!(!ctx.stopped);
    assert!(ctx.penalised(&p, &z).0 < f64::MAX);
    assert_eq!(ctx.evaluations, 11);
    ctx.resume(20, ctx.work);
    assert!(ctx.stopped);
    // A cancel by the progress callback survives any later caps.
    ctx.resume(20, u64::MAX);
    ctx.progress = Some(&mut cancel);
    ctx.report();
    assert!(ctx.stopped && ctx.cancelled);
    ctx.resume(usize::MAX, u64::MAX);
    assert!(ctx.stopped);
}

#[test]
fn the_work_budget_is_a_hard_deterministic_bound() {
    // A verification grid 200 times denser than the default (verifyEps 1e-4: 200 000 body
    // placements a path) and 60 far obstacles: each candidate's verification alone costs
    // millions of work units. The search stops inside it at the cap, and the same request stops
    // at the same point (the meter counts work, it does not time it).
    let mut r = presets::thesis_garage().request;
    r.verify_eps = 1e-4;
    for k in 0..60 {
        let x = 40.0 + 2.0 * k as f64;
        r.obstacles.push(presets::rect(x, x + 1.0, 40.0, 41.0));
    }
    r.effort.max_work = 3_000_000;
    let a = parking::plan(&r);
    match &a {
        Ok(m) => assert!(m.work <= r.effort.max_work, "work {}", m.work),
        Err(e) => {
            assert_eq!(e.kind(), ErrorKind::Infeasible);
            assert!(e.message().starts_with("the search was stopped (its budget spent"), "{e}");
        }
    }
    let b = parking::plan(&r);
    assert_eq!(a.map(|m| m.z).map_err(|e| e.message().to_string()), b.map(|m| m.z).map_err(|e| e.message().to_string()));
    // A default search stays within the default cap and reports what it spent.
    let (_, m) = &solved()["thesis-garage"];
    assert!(m.work > 0 && m.work <= parking::search::MAX_WORK, "work {}", m.work);
}

/// The randomised campaign of issue #14: seeded variations of each scene family over realistic
/// sizes (mid-size car 4.4 m × 1.8 m). Default: 3 variations per family, each must be planned
/// (three-point turns in 8–10 m streets, the first the 8 m). `KINOLAB_LONG=1`: 50 per
/// family (`KINOLAB_CAMPAIGN_N` to change, `KINOLAB_CAMPAIGN_FROM` the first index), each also
/// searched by the independent reference (`parking/reference.rs`, cached: resumable and
/// parallel-safe; `KINOLAB_CAMPAIGN_REF_ONLY=1` only fills the cache, `KINOLAB_CAMPAIGN_CACHED_ONLY=1`
/// skips the variations whose reference is not cached yet); wherever that finds a
/// maneuver, the default one must exist and (same
/// number of paths, the thesis' rule: fewest paths first) cost at most 10 % more than the best
/// known (the lower of the two). Prints success rates and cost ratios.
mod campaign {
    use super::*;
    use kinolab::parking::scenes::{build, Family};
    use rand::{rngs::SmallRng, Rng, SeedableRng};

    fn variation(family: usize, k: u64) -> (String, Request) {
        let mut rng = SmallRng::seed_from_u64(1000 * family as u64 + k);
        let car = Car::midsize();
        let (len, w) = (car.length(), car.width);
        let (f, off) = match family {
            0 => (Family::Parallel { gap: rng.gen_range(1.5..2.2) * len }, rng.gen_range(-1.0..2.0)),
            1 => (Family::Perpendicular { bay: rng.gen_range(2.4..3.0) }, rng.gen_range(-8.0..-4.0)),
            2 => (Family::Garage { width: w + rng.gen_range(0.6..1.2), street: rng.gen_range(6.0..8.0) }, rng.gen_range(-8.0..-4.0)),
            // The default run draws 8–10 m (the issue's own 8 m case included: a three-point
            // turn exists there); the long campaign the full 7–10 m, where the narrowest
            // streets have no three-point turn at all (the long search finds none either).
            _ => {
                let lo = if long() { 7.0 } else { 8.0 };
                let street = rng.gen_range(lo..10.0);
                (Family::ThreePointTurn { street: if !long() && k == 0 { 8.0 } else { street } }, rng.gen_range(-1.0..1.0))
            }
        };
        (format!("{f:?} offset {off:.2}"), build(&car, f, off).unwrap())
    }

    /// The reference of variation `k` of `family`, cached in `KINOLAB_CAMPAIGN_DIR` (default
    /// `target/tmp/parking-campaign`) under the reference's version: a long campaign is
    /// resumable (finished references are read back) and several runs can share the work (a
    /// variation another live process is computing is skipped: `None`).
    fn cached_reference(family: usize, k: u64, r: &Request) -> Option<Option<reference::Best>> {
        use std::io::Write;
        let dir = std::env::var("KINOLAB_CAMPAIGN_DIR").unwrap_or_else(|_| format!("{}/parking-campaign", env!("CARGO_TARGET_TMPDIR")));
        std::fs::create_dir_all(&dir).ok()?;
        let stem = format!("{dir}/{}-{family}-{k}", reference::VERSION);
        let read = |path: &str| -> Option<Option<reference::Best>> {
            let t = std::fs::read_to_string(path).ok()?;
            let f: Vec<&str> = t.trim().split('\t').collect();
            match f.as_slice() {
                ["none"] => Some(None),
                [label, h, cost] => Some(Some(reference::Best { label: label.to_string(), h: h.parse().ok()?, cost: cost.parse().ok()? })),
                _ => None,
            }
        };
        let result = format!("{stem}.txt");
        if let Some(b) = read(&result) {
            return Some(b);
        }
        if std::env::var("KINOLAB_CAMPAIGN_CACHED_ONLY").is_ok_and(|v| v == "1") {
            return None;
        }
        let lock = format!("{stem}.lock");
        let claim = || std::fs::OpenOptions::new().write(true).create_new(true).open(&lock);
        let mut f = match claim() {
            Ok(f) => f,
            Err(_) => {
                // Another run holds it: skip, unless that process is gone (a stale lock).
                let pid = std::fs::read_to_string(&lock).unwrap_or_default();
                if std::path::Path::new(&format!("/proc/{}", pid.trim())).exists() {
                    return None;
                }
                std::fs::remove_file(&lock).ok()?;
                claim().ok()?
            }
        };
        write!(f, "{}", std::process::id()).ok()?;
        drop(f);
        let b = reference::reference(r);
        let text = match &b {
            Some(b) => format!("{}\t{}\t{}\n", b.label, b.h, b.cost),
            None => "none\n".to_string(),
        };
        let tmp = format!("{stem}.tmp{}", std::process::id());
        std::fs::write(&tmp, text).ok()?;
        std::fs::rename(&tmp, &result).ok()?;
        std::fs::remove_file(&lock).ok();
        Some(b)
    }

    fn long() -> bool {
        std::env::var("KINOLAB_LONG").is_ok_and(|v| v == "1")
    }

    fn run(family: usize, name: &str) {
        let n: u64 = std::env::var("KINOLAB_CAMPAIGN_N").ok().and_then(|v| v.parse().ok()).unwrap_or(if long() { 50 } else { 3 });
        let (mut ok, mut ref_ok, mut ratios, mut failures) = (0, 0, Vec::new(), Vec::new());
        let (mut pending, mut beats) = (0, 0);
        // What the default searches spent (planned or not): evaluations and work units.
        let (mut evaluations, mut work) = (0usize, 0u64);
        let from: u64 = std::env::var("KINOLAB_CAMPAIGN_FROM").ok().and_then(|v| v.parse().ok()).unwrap_or(0);
        let ref_only = long() && std::env::var("KINOLAB_CAMPAIGN_REF_ONLY").is_ok_and(|v| v == "1");
        for k in from..from + n {
            let (what, r) = variation(family, k);
            if ref_only {
                let b = cached_reference(family, k, &r);
                println!("  {name} {k}: {what}: reference {b:?}");
                continue;
            }
            // The reference first (cached, or computed here): a variation another run is
            // computing is left to that run.
            let cached = if long() { cached_reference(family, k, &r) } else { Some(None) };
            let Some(reference) = cached else {
                pending += 1;
                continue;
            };
            let m = parking::plan(&r);
            if let Ok(m) = &m {
                evaluations += m.evaluations;
                work += m.work;
                ok += 1;
                assert!(m.clearance.is_some_and(|c| c > 0.0) && m.kappa_max <= r.car.max_curvature() * (1.0 + 1e-9), "{what}");
            }
            // Default run: the long search only where the default found nothing (a failure
            // counts only if the long search finds a maneuver there).
            if !long() {
                if let Err(e) = &m {
                    failures.push(format!("{what}: {e}"));
                }
                continue;
            }
            println!(
                "  {name} {k}: {what}: default {}, reference {}",
                m.as_ref().map_or_else(
                    |e| format!("error ({e})"),
                    |m| format!("{} J {:.4} ({} evaluations, {:.2} of the work cap)", m.pattern.label(), m.cost, m.evaluations, m.work as f64 / r.effort.max_work as f64)
                ),
                reference.as_ref().map_or_else(|| "none".to_string(), |b| format!("{} J {:.4}", b.label, b.cost)),
            );
            if let (Ok(m), true) = (&m, std::env::var("KINOLAB_CAMPAIGN_VERBOSE").is_ok_and(|v| v == "1")) {
                for a in &m.attempts {
                    println!("    {} feasible {} cost {:?} {}", a.sequence, a.feasible, a.cost, a.reason);
                }
            }
            if reference.is_none() && m.is_err() {
                println!("  {what}: neither the default nor the reference finds a maneuver");
            }
            if let Some(b) = &reference {
                ref_ok += 1;
                match &m {
                    Err(e) => failures.push(format!("{what}: the reference finds {} (J {:.3}), the default does not: {e}", b.label, b.cost)),
                    Ok(m) if m.pattern.h > b.h => failures.push(format!("{what}: default {} paths, the reference {}", m.pattern.h, b.h)),
                    Ok(m) if m.pattern.h == b.h => {
                        let ratio = m.cost / b.cost.min(m.cost);
                        if m.cost < b.cost {
                            beats += 1;
                        }
                        ratios.push(ratio);
                        if ratio > 1.1 {
                            failures.push(format!("{what}: J {:.3} vs best known {:.3} ({ratio:.3})", m.cost, b.cost));
                        }
                    }
                    Ok(_) => ratios.push(1.0), // fewer paths than the reference found: better by the rule
                }
            }
        }
        ratios.sort_by(f64::total_cmp);
        let med = ratios.get(ratios.len() / 2).copied().unwrap_or(f64::NAN);
        let max = ratios.last().copied().unwrap_or(f64::NAN);
        let within = ratios.iter().filter(|&&q| q <= 1.1).count();
        println!(
            "campaign {name}: {n} variations, default planned {ok}/{n}{}; cost ratio default/best median {med:.4} max {max:.4}, within 10 % {within}/{}; planned searches spent {evaluations} evaluations, {work} work units",
            if long() {
                format!(", reference {ref_ok}/{} ({pending} pending in another run), default cheaper than the reference {beats}", n - pending)
            } else {
                String::new()
            },
            ratios.len()
        );
        assert!(failures.is_empty(), "{name}: {} failures:\n{}", failures.len(), failures.join("\n"));
    }

    /// Wide garages (car + 1.1 m) from 7.5–7.8 m streets, where the lattice's seeds of the
    /// 2-path "− +" end in infeasible minima (κ up to 1.7–2 κM) and the default used to return
    /// a 3-path maneuver: variation 11, whose "− +" the spread guesses find (they need the
    /// budget that the repair of the seeds' far near miss used to take first), and variation
    /// 38, whose "− +" only the wide-simplex runs of a third seed reach (the long reference
    /// found it from 1 of its 20 starts).
    #[test]
    fn a_wide_garage_is_entered_in_two_paths() {
        within_of_best(2, "− +", &[(11, 7.8384), (38, 7.3383)]);
    }

    /// Long parallel gaps (2.06 car lengths), where the seeds' cusp is steeper than the best one
    /// and their basin's "+ −" costs 11–14 % more than the reference's (J 7.54 and 7.34): the
    /// spread guesses of the 2-path winner reach a cusp nearly parallel to the kerb.
    #[test]
    fn a_long_parallel_gap_gets_the_flatter_cusp() {
        within_of_best(0, "+ −", &[(96, 6.5974), (108, 6.6064)]);
    }

    /// A narrow garage (car + 0.67 m, 7.45 m street), where the seeds of the greedy lattices
    /// lead to a "+ − +" of J 5.24, 1.12 × the reference's 4.67 (which its shortest-path lattice
    /// seeded): the same lattice's seeds, probed with the work the search has left
    /// ([`parking::Effort::shortest_seed`]), give J 5.01.
    #[test]
    fn a_narrow_garage_gets_the_shortest_path_seeds() {
        within_of_best(2, "+ − +", &[(124, 4.6688)]);
    }

    /// The default plans variations `cases` (index, the reference's best J) of `family` as
    /// `label`, collision-free, within κM, within 10 % of the reference's J or better.
    fn within_of_best(family: usize, label: &str, cases: &[(u64, f64)]) {
        for &(k, best) in cases {
            let (what, r) = variation(family, k);
            let m = parking::plan(&r).unwrap();
            assert_eq!(m.pattern.label(), label, "{what}: J {}", m.cost);
            assert!(m.clearance.is_some_and(|c| c > 0.0) && m.kappa_max <= r.car.max_curvature() * (1.0 + 1e-9));
            assert!(m.cost < 1.1 * best, "{what}: J {}", m.cost);
        }
    }

    /// The same wide garage as variation 38 with `Prefer::LowestCost`: the thesis' rule keeps
    /// its "− +" (J 7.6), the lowest J over every h is a "+ − +" at about 0.6× that, and the
    /// attempts show both.
    #[test]
    fn lowest_cost_may_take_one_more_cusp() {
        let (what, r) = variation(2, 38);
        let fewest = parking::plan(&r).unwrap();
        let lowest = parking::plan(&Request { prefer: parking::Prefer::LowestCost, ..r.clone() }).unwrap();
        assert_eq!(fewest.pattern.h, 2, "{what}");
        assert_eq!(lowest.pattern.h, 3, "{what}: {:?}", lowest.attempts);
        assert!(lowest.cost < 0.75 * fewest.cost, "{what}: J {} vs {}", lowest.cost, fewest.cost);
        assert!(lowest.clearance.is_some_and(|c| c > 0.0) && lowest.kappa_max <= r.car.max_curvature() * (1.0 + 1e-9));
        let feasible: Vec<&str> = lowest.attempts.iter().filter(|a| a.feasible).map(|a| a.sequence.as_str()).collect();
        assert!(feasible.contains(&"− +") && feasible.contains(&lowest.pattern.label().as_str()), "{feasible:?}");
        // Every feasible attempt's cost is at least the returned one.
        assert!(lowest.attempts.iter().filter_map(|a| a.cost).all(|c| c >= lowest.cost - 1e-12), "{:?}", lowest.attempts);
    }

    #[test]
    fn parallel() {
        run(0, "parallel");
    }
    #[test]
    fn perpendicular() {
        run(1, "perpendicular");
    }
    #[test]
    fn garage() {
        run(2, "garage");
    }
    #[test]
    fn three_point_turn() {
        run(3, "three-point turn");
    }
}

/// `KINOLAB_LONG=1`: the independent reference (fewest paths first, then J) on every preset,
/// next to the default plan.
#[test]
fn reference_on_the_presets() {
    if !std::env::var("KINOLAB_LONG").is_ok_and(|v| v == "1") {
        return;
    }
    for p in presets::all() {
        let only = std::env::var("KINOLAB_PRESET").unwrap_or_default();
        if !only.is_empty() && only != p.id {
            continue;
        }
        let b = reference::reference(&p.request);
        let (_, m) = &solved()[p.id];
        println!("{}: default {} J {:.4}; reference {b:?}", p.id, m.pattern.label(), m.cost);
    }
}
