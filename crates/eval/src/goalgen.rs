//! An independent generator of reaching test cases: a table scene, a requested grasp-frame pose
//! around the goal object and a start configuration, each case qualified by an IK solution on a
//! reference robot.
//!
//! **Independence.** The cases are meant to test the planner's own grasp list, so nothing here
//! comes from it: the goal poses are not drawn from the scenario's grasp definition (approach
//! angles, grasp height, finger clearance), nor from the scene crate's grasp candidates, random
//! scenes or reachability, nor from the planner's or the ingest's code. Only the robot model
//! (kinematics, IK, collision checks) and the scenario's table, voxel space, object catalog,
//! condition ranges and obstacle list are used.
//!
//! One case ([`draw`], seed `s`, every random choice from one [`ChaCha8Rng`] seeded from `s` and
//! the set):
//! 1. **The scene.** The goal object ([`Scenario::goal_object`]) stands upright on the table top
//!    (TABLE frame, z up). [`ReachSet::Condition1`] / [`ReachSet::Condition2`]: its x, y and yaw
//!    uniform in the condition's ranges, and the scenario's obstacle list
//!    ([`scene::scenario::PlacementSpec::obstacles`]) placed around it. [`ReachSet::Anywhere`]: x
//!    and y uniform over the voxel space's footprint and yaw uniform in [−π, π], redrawn until its
//!    footprint circle is inside the voxel space's footprint and its centre is within
//!    [`REACH_RADIUS`] horizontally of the left shoulder (`LARM_JOINT0_Link` at `home`); then 2–6
//!    obstacles, each a catalog obstacle or a random box. Every obstacle is placed uniformly with
//!    its footprint circle inside the voxel space's footprint, a uniform yaw, and at least the
//!    placement's clearance from every object already placed (footprint circles), with
//!    [`PLACEMENT_ATTEMPTS`] tries per obstacle before the whole scene is redrawn.
//! 2. **The start.** `home`, or (Anywhere, odd seeds) a random configuration at least
//!    [`START_CLEARANCE`] from the obstacles and the whole goal object (self pairs included).
//! 3. **The goal.** A grasp-frame pose on the axis of the goal object's first part (its body, a
//!    cylinder) at a uniform height within the body's middle 60 %, approaching the axis
//!    horizontally from a uniform direction of the full circle, tilted by a uniform angle in
//!    ±[`MAX_TILT`], the closing direction turned by a uniform angle in ±[`MAX_TURN`] from
//!    horizontal (either of the two horizontal closing directions, by a fair coin).
//! 4. **The filter.** IK on the reference robot ([`IK_RESTARTS`] seeded restarts) against the
//!    obstacles and the goal object's other parts; the first solution that clears the obstacles,
//!    the other parts and itself by `min_clearance` ([`CollisionWorld::is_clear_by`]) and does
//!    not touch the body qualifies the goal. Up to [`GOALS_PER_SCENE`] goals per scene, up to
//!    [`SCENES_PER_CASE`] scenes per case.
//!
//! Cases are independent of each other: case `i` of `draw(.., first_seed, ..)` is case 0 of
//! `draw(.., first_seed + i, 1, ..)`; [`ReachCase::seed`] reproduces it.

use std::f64::consts::PI;
use std::sync::Arc;

use nalgebra::{Matrix3, Point3, Rotation3, Translation3, UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use robot::ik::{IkOptions, solve};
use robot::model::Primitive;
use robot::{CollisionWorld, Environment, Iso, Obstacle, Pose, Robot, SolidPrimitive};
use scene::Scenario;
use scene::scenario::Role;

use crate::EvalError;

/// Scenes drawn for one case before [`draw`] gives up ([`EvalError::Exhausted`]).
pub const SCENES_PER_CASE: usize = 200;
/// Goals drawn in one scene before the scene is redrawn.
pub const GOALS_PER_SCENE: usize = 50;
/// IK restarts per goal.
pub const IK_RESTARTS: usize = 64;
/// Restarts per IK call: the restarts run in chunks so that the first qualifying solution ends
/// the search early.
const IK_CHUNK: usize = 8;
/// Accepted IK position error (m): tighter than the 1e-4 m a case is checked against.
pub const IK_POSITION_TOLERANCE: f64 = 2e-5;
/// Accepted IK orientation error (rad): tighter than the 1e-3 rad a case is checked against.
pub const IK_ORIENTATION_TOLERANCE: f64 = 2e-4;
/// Tries to place one obstacle before the scene is redrawn.
pub const PLACEMENT_ATTEMPTS: usize = 100;
/// Tries to place the goal object of an [`ReachSet::Anywhere`] scene.
pub const GOAL_PLACEMENT_ATTEMPTS: usize = 10_000;
/// An [`ReachSet::Anywhere`] goal object's centre is at most this far (m, horizontally) from the
/// left shoulder (`LARM_JOINT0_Link`'s origin at `home`).
pub const REACH_RADIUS: f64 = 0.55;
/// The link whose origin at `home` is the centre of [`REACH_RADIUS`].
pub const SHOULDER_LINK: &str = "LARM_JOINT0_Link";
/// A random start is at least this far (m) from the obstacles, the goal object and itself.
pub const START_CLEARANCE: f64 = 0.02;
/// Random configurations tried for a start before the scene is redrawn.
pub const START_ATTEMPTS: usize = 2_000;
/// The gap between footprints when the scenario's placement clearance is not a distance ≥ 0.
pub const FALLBACK_GAP: f64 = 0.02;
/// [`ReachSet::Anywhere`]: fewest obstacles per scene.
pub const MIN_OBSTACLES: usize = 2;
/// [`ReachSet::Anywhere`]: most obstacles per scene.
pub const MAX_OBSTACLES: usize = 6;
/// [`ReachSet::Anywhere`] random boxes: range of the footprint sides (m).
pub const BOX_SIDE: [f64; 2] = [0.03, 0.15];
/// [`ReachSet::Anywhere`] random boxes: range of the height (m).
pub const BOX_HEIGHT: [f64; 2] = [0.03, 0.25];
/// Largest tilt of the approach direction from horizontal (rad), either way: 25°.
pub const MAX_TILT: f64 = 25.0 * PI / 180.0;
/// Largest turn of the closing direction about the approach from horizontal (rad): 30°.
pub const MAX_TURN: f64 = 30.0 * PI / 180.0;
/// The grasp frame's height on the body's axis is within this middle fraction of the body.
pub const HEIGHT_FRACTION: f64 = 0.6;

/// Mixed into every case's seed, so that these cases' random streams share nothing with other
/// generators that use the same small seeds.
const SALT: u64 = 0x676f_616c_6765_6e31; // "goalgen1"

/// Which kind of scene a case is drawn from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum ReachSet {
    /// The scenario's condition `"1"`: goal object pose from its ranges, the scenario's obstacles,
    /// start at `home`.
    Condition1,
    /// The scenario's condition `"2"`: goal object pose from its ranges, the scenario's obstacles,
    /// start at `home`.
    Condition2,
    /// The goal object anywhere within the left arm's reach over the voxel space, 2–6 catalog
    /// obstacles or random boxes, start alternately `home` (even seeds) and random (odd seeds).
    Anywhere,
}

impl ReachSet {
    /// The scenario's condition name (`"1"`, `"2"`), `None` for [`ReachSet::Anywhere`].
    pub fn condition(self) -> Option<&'static str> {
        match self {
            ReachSet::Condition1 => Some("1"),
            ReachSet::Condition2 => Some("2"),
            ReachSet::Anywhere => None,
        }
    }

    /// A number of its own per set, mixed into the seeds.
    fn tag(self) -> u64 {
        match self {
            ReachSet::Condition1 => 1,
            ReachSet::Condition2 => 2,
            ReachSet::Anywhere => 3,
        }
    }
}

/// One test case: a scene, a requested grasp-frame pose and a start, with the reference
/// robot's solution that qualified the goal. Every pose is in the robot's root frame (WAIST).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ReachCase {
    /// The set it was drawn from.
    pub set: ReachSet,
    /// The case's own seed: `draw(sc, reference, set, seed, 1, min_clearance)` gives this case
    /// again.
    pub seed: u64,
    /// The table top and every obstacle (not the goal object). An obstacle object's part is
    /// named `<object>#<k>` (`<object>#<k>.<part>` for an object of several parts), `k` counting
    /// the scene's obstacle objects from 0; the table is `table`.
    pub obstacles: Vec<robot::Obstacle>,
    /// The goal object's parts in the catalog's order (the first is the body the goal grasps),
    /// named `<object>.<part>`.
    pub goal_object: Vec<robot::Obstacle>,
    /// The goal object's placement on the table: x, y (m) and yaw (rad) in the TABLE frame.
    pub goal_placement: [f64; 3],
    /// The requested grasp-frame pose.
    pub goal: robot::Iso,
    /// The planning group's start configuration.
    pub start: Vec<f64>,
    /// The reference robot's IK solution that qualified the goal.
    pub reference_solution: Vec<f64>,
    /// That solution's smallest distance (m) over every pair the qualifying world checks — the
    /// robot against the obstacles and the goal object's parts but the body, and against itself —
    /// on the reference robot ([`CollisionWorld::distance`]); at least the `min_clearance` of
    /// [`draw`].
    pub clearance: f64,
    /// How many scenes were drawn for this case (the last one is the case's).
    pub scenes_drawn: usize,
    /// How many goals were drawn for this case, over all its scenes (the last one is the case's).
    pub goals_drawn: usize,
}

/// Draws `count` cases of `set` with seeds `first_seed`, `first_seed + 1`, ... (see the module
/// documentation), qualified on `reference` with `min_clearance` (m). The same arguments give the
/// same cases (cases are drawn in parallel, each from its own random stream).
///
/// Errors: a condition the scenario does not define, a goal object whose first part is not a
/// cylinder, a `min_clearance` that is not a finite distance ≥ 0, a robot without a `home` pose
/// or a `LARM_JOINT0_Link` (Anywhere) ([`EvalError::Invalid`]); a case for which no qualifying
/// goal was found within [`SCENES_PER_CASE`] scenes ([`EvalError::Exhausted`]).
pub fn draw(
    sc: &Scenario,
    reference: &Arc<Robot>,
    set: ReachSet,
    first_seed: u64,
    count: usize,
    min_clearance: f64,
) -> Result<Vec<ReachCase>, EvalError> {
    if !(min_clearance.is_finite() && min_clearance >= 0.0) {
        return Err(invalid(
            "min_clearance",
            format!("need a finite distance >= 0, got {min_clearance}"),
        ));
    }
    let setup = Setup::new(sc, reference, set)?;
    (0..count)
        .into_par_iter()
        .map(|i| setup.case(first_seed.wrapping_add(i as u64), min_clearance))
        .collect()
}

fn invalid(field: &str, message: String) -> EvalError {
    EvalError::Invalid {
        field: field.into(),
        message,
    }
}

/// SplitMix64's finaliser: a well-mixed 64-bit function of `x`.
fn mix(mut x: u64) -> u64 {
    x = x.wrapping_add(0x9e37_79b9_7f4a_7c15);
    x = (x ^ (x >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    x = (x ^ (x >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    x ^ (x >> 31)
}

/// The first IK solution of `goal` that qualifies (step 4 of the module documentation): free of
/// `handles` (obstacles and the goal object's other parts) by `min_clearance`, self included,
/// and free of `full` (with the body). Its distance in `handles`.
fn first_qualifying(
    robot: &Robot,
    goal: &Iso,
    seed: u64,
    handles: &CollisionWorld,
    full: &CollisionWorld,
    min_clearance: f64,
) -> Result<Option<(Vec<f64>, f64)>, EvalError> {
    for chunk in 0..IK_RESTARTS.div_ceil(IK_CHUNK) {
        let attempts = IK_CHUNK.min(IK_RESTARTS - chunk * IK_CHUNK);
        let opts = IkOptions {
            max_solutions: attempts,
            attempts,
            position_tolerance: IK_POSITION_TOLERANCE,
            orientation_tolerance: IK_ORIENTATION_TOLERANCE,
            seed: mix(seed ^ chunk as u64),
            ..IkOptions::default()
        };
        for sol in solve(robot, goal, &opts, Some(handles))? {
            let q = sol.joints;
            if handles.is_clear_by(&q, min_clearance)? && full.is_valid(&q)? {
                let d = handles.distance(&q)?.distance;
                return Ok(Some((q, d)));
            }
        }
    }
    Ok(None)
}

/// Qualifies another goal in `case`'s scene by the rule its own goal passed (step 4 of the module
/// documentation, IK seeded from `seed`): the qualifying solution on `reference` and its
/// clearance, `None` when `goal` has none. For test sets whose goals come from elsewhere (the
/// scenario's grasp list) but whose scenes and qualification come from here.
pub fn qualify(
    reference: &Arc<Robot>,
    case: &ReachCase,
    goal: &Iso,
    seed: u64,
    min_clearance: f64,
) -> Result<Option<(Vec<f64>, f64)>, EvalError> {
    let world = |extra: &[Obstacle]| {
        let mut obstacles = case.obstacles.clone();
        obstacles.extend_from_slice(extra);
        CollisionWorld::new(Arc::clone(reference), &Environment { obstacles })
    };
    let handles = world(case.goal_object.get(1..).unwrap_or_default())?;
    let full = world(&case.goal_object)?;
    first_qualifying(
        reference,
        goal,
        mix(seed ^ SALT),
        &handles,
        &full,
        min_clearance,
    )
}

/// A catalog object: its name and parts (object frame).
#[derive(Clone, Debug)]
struct Object {
    name: String,
    parts: Vec<(Primitive, [f64; 3])>,
    /// Radius of the footprint circle about the object's origin.
    radius: f64,
}

impl Object {
    fn from_catalog(sc: &Scenario, name: &str) -> Result<Object, EvalError> {
        Ok(Object {
            name: name.to_string(),
            parts: sc.parts(name)?,
            radius: sc.footprint_radius(name)?,
        })
    }

    /// The parts as obstacles for the object at `pose` (root frame), named `<prefix>` (one part)
    /// or `<prefix>.<i>`.
    fn obstacles(&self, prefix: &str, pose: &Iso, always_index: bool) -> Vec<Obstacle> {
        let many = always_index || self.parts.len() > 1;
        self.parts
            .iter()
            .enumerate()
            .map(|(i, (prim, at))| Obstacle {
                name: if many {
                    format!("{prefix}.{i}")
                } else {
                    prefix.to_string()
                },
                shape: solid(prim),
                pose: Pose::from_iso(&(pose * Translation3::new(at[0], at[1], at[2]))),
            })
            .collect()
    }
}

/// The MoveIt primitive of a catalog part (the scenario's parts are boxes, spheres and
/// cylinders: [`SolidPrimitive::to_primitive`] made them).
fn solid(p: &Primitive) -> SolidPrimitive {
    match *p {
        Primitive::Box { size } => SolidPrimitive::cuboid(size[0], size[1], size[2]),
        Primitive::Sphere { radius } => SolidPrimitive::sphere(radius),
        Primitive::Cylinder { radius, length } => SolidPrimitive::cylinder(length, radius),
        // Not produced by the scenario; its enclosing cylinder.
        Primitive::Capsule { radius, length } => {
            SolidPrimitive::cylinder(length + 2.0 * radius, radius)
        }
    }
}

/// Everything a case needs that does not depend on its seed.
struct Setup<'a> {
    sc: &'a Scenario,
    robot: &'a Arc<Robot>,
    set: ReachSet,
    table: Iso,
    /// The voxel space's footprint in the TABLE frame: `[x_min, x_max]`, `[y_min, y_max]`.
    footprint: [[f64; 2]; 2],
    goal: Object,
    /// Height and radius of the goal object's body.
    body: (f64, f64),
    /// The obstacles of a condition's scene, in the scenario's order.
    listed: Vec<Object>,
    /// The catalog's obstacle objects (Anywhere).
    catalog: Vec<Object>,
    /// Gap between footprint circles.
    gap: f64,
    home: Vec<f64>,
    /// The left shoulder's horizontal position (root frame) at `home`.
    shoulder: [f64; 2],
}

/// One drawn scene.
struct Layout {
    placement: [f64; 3],
    obstacles: Vec<Obstacle>,
    goal_object: Vec<Obstacle>,
    /// The body's pose (root frame).
    body_pose: Iso,
}

impl<'a> Setup<'a> {
    fn new(sc: &'a Scenario, robot: &'a Arc<Robot>, set: ReachSet) -> Result<Self, EvalError> {
        if let Some(c) = set.condition()
            && !sc.conditions.contains_key(c)
        {
            return Err(invalid(
                "set",
                format!("the scenario defines no condition `{c}`"),
            ));
        }
        let goal_name = sc.goal_object();
        if goal_name.is_empty() {
            return Err(invalid("scenario", "no goal object".into()));
        }
        let goal = Object::from_catalog(sc, goal_name)?;
        let body = match goal.parts.first() {
            Some((Primitive::Cylinder { radius, length }, _)) => (*length, *radius),
            _ => {
                return Err(invalid(
                    &format!("objects.{goal_name}.parts[0]"),
                    "the goal object's first part (its body) must be a cylinder".into(),
                ));
            }
        };
        let listed = sc
            .placement
            .obstacles
            .iter()
            .map(|n| Object::from_catalog(sc, n))
            .collect::<Result<Vec<_>, _>>()?;
        let catalog = sc
            .objects
            .iter()
            .filter(|(_, o)| o.role == Role::Obstacle)
            .map(|(n, _)| Object::from_catalog(sc, n))
            .collect::<Result<Vec<_>, _>>()?;
        let v = &sc.voxels;
        let footprint = [
            [v.origin[0], v.origin[0] + f64::from(v.dims[0]) * v.voxel],
            [v.origin[1], v.origin[1] + f64::from(v.dims[1]) * v.voxel],
        ];
        let gap = if sc.placement.clearance.is_finite() && sc.placement.clearance >= 0.0 {
            sc.placement.clearance
        } else {
            FALLBACK_GAP
        };
        let home = robot
            .named_pose("home")
            .ok_or_else(|| invalid("robot", "the robot has no named pose `home`".into()))?
            .to_vec();
        let shoulder = match set {
            ReachSet::Anywhere => {
                let id = robot
                    .model()
                    .link_id(SHOULDER_LINK)
                    .map_err(|e| invalid("robot", e.to_string()))?;
                let t = robot.fk(&home)?[id].translation.vector;
                [t.x, t.y]
            }
            _ => [0.0; 2],
        };
        Ok(Setup {
            sc,
            robot,
            set,
            table: sc.table_pose(),
            footprint,
            goal,
            body,
            listed,
            catalog,
            gap,
            home,
            shoulder,
        })
    }

    /// The object frame (root frame) of an object at `(x, y, yaw)` on the table.
    fn object_pose(&self, x: f64, y: f64, yaw: f64) -> Iso {
        self.table
            * Iso::from_parts(
                Translation3::new(x, y, 0.0),
                UnitQuaternion::from_euler_angles(0.0, 0.0, yaw),
            )
    }

    /// Whether the circle of radius `r` about `(x, y)` (TABLE frame) is inside the voxel space's
    /// footprint.
    fn inside(&self, x: f64, y: f64, r: f64) -> bool {
        let [fx, fy] = self.footprint;
        x - r >= fx[0] && x + r <= fx[1] && y - r >= fy[0] && y + r <= fy[1]
    }

    /// Draws the goal object's placement `(x, y, yaw)`, TABLE frame.
    fn goal_placement(&self, rng: &mut ChaCha8Rng) -> Option<[f64; 3]> {
        let uniform = |rng: &mut ChaCha8Rng, r: [f64; 2]| {
            if r[0] < r[1] {
                rng.random_range(r[0]..=r[1])
            } else {
                r[0]
            }
        };
        match self.set.condition() {
            Some(c) => {
                let spec = &self.sc.conditions[c];
                let x = uniform(rng, spec.goal_x);
                let y = uniform(rng, spec.goal_y);
                let yaw = uniform(rng, spec.goal_yaw);
                Some([x, y, yaw])
            }
            None => {
                for _ in 0..GOAL_PLACEMENT_ATTEMPTS {
                    let x = uniform(rng, self.footprint[0]);
                    let y = uniform(rng, self.footprint[1]);
                    let yaw = rng.random_range(-PI..=PI);
                    let c = self.table * Point3::new(x, y, 0.0);
                    let reach = (c.x - self.shoulder[0]).hypot(c.y - self.shoulder[1]);
                    if reach <= REACH_RADIUS && self.inside(x, y, self.goal.radius) {
                        return Some([x, y, yaw]);
                    }
                }
                None
            }
        }
    }

    /// A random box obstacle (Anywhere).
    fn random_box(rng: &mut ChaCha8Rng) -> Object {
        let sx = rng.random_range(BOX_SIDE[0]..=BOX_SIDE[1]);
        let sy = rng.random_range(BOX_SIDE[0]..=BOX_SIDE[1]);
        let h = rng.random_range(BOX_HEIGHT[0]..=BOX_HEIGHT[1]);
        Object {
            name: "box".into(),
            parts: vec![(Primitive::Box { size: [sx, sy, h] }, [0.0, 0.0, 0.5 * h])],
            radius: 0.5 * sx.hypot(sy),
        }
    }

    /// Draws a scene; `None` when an obstacle found no place (the caller redraws).
    fn layout(&self, rng: &mut ChaCha8Rng) -> Option<Layout> {
        let placement = self.goal_placement(rng)?;
        let [gx, gy, gyaw] = placement;
        let goal_pose = self.object_pose(gx, gy, gyaw);
        let goal_object = self.goal.obstacles(&self.goal.name, &goal_pose, true);
        let at = self.goal.parts[0].1;
        let body_pose = goal_pose * Translation3::new(at[0], at[1], at[2]);
        let objects: Vec<Object> = match self.set {
            ReachSet::Anywhere => {
                let n = rng.random_range(MIN_OBSTACLES..=MAX_OBSTACLES);
                (0..n)
                    .map(|_| {
                        if self.catalog.is_empty() || rng.random_bool(0.5) {
                            Self::random_box(rng)
                        } else {
                            self.catalog[rng.random_range(0..self.catalog.len())].clone()
                        }
                    })
                    .collect()
            }
            _ => self.listed.clone(),
        };
        let mut circles = vec![(gx, gy, self.goal.radius)];
        let mut obstacles = vec![self.sc.table_obstacle()];
        for (k, o) in objects.iter().enumerate() {
            let r = o.radius;
            let [fx, fy] = self.footprint;
            if fx[0] + r > fx[1] - r || fy[0] + r > fy[1] - r {
                return None;
            }
            let mut placed = None;
            for _ in 0..PLACEMENT_ATTEMPTS {
                let x = rng.random_range(fx[0] + r..=fx[1] - r);
                let y = rng.random_range(fy[0] + r..=fy[1] - r);
                let yaw = rng.random_range(-PI..=PI);
                if circles
                    .iter()
                    .all(|&(cx, cy, cr)| (x - cx).hypot(y - cy) >= r + cr + self.gap)
                {
                    placed = Some((x, y, yaw));
                    break;
                }
            }
            let (x, y, yaw) = placed?;
            circles.push((x, y, r));
            obstacles.extend(o.obstacles(
                &format!("{}#{k}", o.name),
                &self.object_pose(x, y, yaw),
                false,
            ));
        }
        Some(Layout {
            placement,
            obstacles,
            goal_object,
            body_pose,
        })
    }

    /// A grasp-frame pose around the body at `body` (root frame; the body's centre, axis +z).
    fn goal_pose(&self, rng: &mut ChaCha8Rng, body: &Iso) -> Iso {
        let (length, _) = self.body;
        let half = 0.5 * HEIGHT_FRACTION * length;
        let h = rng.random_range(-half..=half);
        let azimuth = rng.random_range(-PI..=PI);
        let tilt = rng.random_range(-MAX_TILT..=MAX_TILT);
        let turn = rng.random_range(-MAX_TURN..=MAX_TURN);
        let flip = rng.random_bool(0.5);
        // In the body's frame: the hand comes from `azimuth` and moves towards the axis, tilted
        // by `tilt` (positive: moving downwards, the hand above the grasp point).
        let up = Vector3::z();
        let inward = -Vector3::new(azimuth.cos(), azimuth.sin(), 0.0);
        let z = (inward * tilt.cos() - up * tilt.sin()).normalize();
        // The closing direction horizontal (either way), then turned about z.
        let y0 = up.cross(&z).normalize() * if flip { -1.0 } else { 1.0 };
        let x0 = y0.cross(&z);
        let y = y0 * turn.cos() + x0 * turn.sin();
        let x = y.cross(&z);
        let r = Rotation3::from_matrix_unchecked(Matrix3::from_columns(&[x, y, z]));
        body * Iso::from_parts(
            Translation3::new(0.0, 0.0, h),
            UnitQuaternion::from_rotation_matrix(&r),
        )
    }

    /// The start of a case in a scene, `None` when none was found (the caller redraws).
    fn start(
        &self,
        seed: u64,
        rng: &mut ChaCha8Rng,
        full: &CollisionWorld,
    ) -> Result<Option<Vec<f64>>, EvalError> {
        if self.set != ReachSet::Anywhere || seed.is_multiple_of(2) {
            return Ok(full.is_valid(&self.home)?.then(|| self.home.clone()));
        }
        for _ in 0..START_ATTEMPTS {
            let q = self.robot.random_configuration(rng);
            if full.is_clear_by(&q, START_CLEARANCE)? {
                return Ok(Some(q));
            }
        }
        Ok(None)
    }

    /// The case of `seed`.
    fn case(&self, seed: u64, min_clearance: f64) -> Result<ReachCase, EvalError> {
        let mut rng = ChaCha8Rng::seed_from_u64(mix(mix(seed ^ SALT) ^ self.set.tag()));
        let mut goals_drawn = 0;
        for scene in 1..=SCENES_PER_CASE {
            let Some(layout) = self.layout(&mut rng) else {
                continue;
            };
            let world = |extra: &[Obstacle]| {
                let mut obstacles = layout.obstacles.clone();
                obstacles.extend_from_slice(extra);
                CollisionWorld::new(Arc::clone(self.robot), &Environment { obstacles })
            };
            let handles = world(&layout.goal_object[1..])?;
            let full = world(&layout.goal_object)?;
            let Some(start) = self.start(seed, &mut rng, &full)? else {
                continue;
            };
            for _ in 0..GOALS_PER_SCENE {
                goals_drawn += 1;
                let goal = self.goal_pose(&mut rng, &layout.body_pose);
                let ik_seed = rng.random::<u64>();
                if let Some((q, clearance)) =
                    first_qualifying(self.robot, &goal, ik_seed, &handles, &full, min_clearance)?
                {
                    return Ok(ReachCase {
                        set: self.set,
                        seed,
                        obstacles: layout.obstacles,
                        goal_object: layout.goal_object,
                        goal_placement: layout.placement,
                        goal,
                        start,
                        reference_solution: q,
                        clearance,
                        scenes_drawn: scene,
                        goals_drawn,
                    });
                }
            }
        }
        Err(EvalError::Exhausted {
            what: format!("a {:?} case", self.set),
            seed,
            attempts: SCENES_PER_CASE,
        })
    }
}

#[cfg(test)]
mod tests {
    use std::path::Path;

    use super::*;

    fn assets() -> &'static Path {
        Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../../assets"))
    }

    fn setup() -> (Scenario, Arc<Robot>) {
        let sc = Scenario::from_assets(assets()).unwrap();
        let robot = Arc::new(Robot::hiro(assets()).unwrap());
        (sc, robot)
    }

    const MIN_CLEARANCE: f64 = 0.01;

    /// Every property a case promises, checked on the robot it was drawn for.
    fn check(sc: &Scenario, robot: &Arc<Robot>, case: &ReachCase, min_clearance: f64) {
        let q = &case.reference_solution;
        let pose = robot.grasp_pose(q).unwrap();
        let dp = (pose.translation.vector - case.goal.translation.vector).norm();
        let dr = pose.rotation.angle_to(&case.goal.rotation);
        assert!(dp <= 1e-4, "seed {}: position error {dp}", case.seed);
        assert!(dr <= 1e-3, "seed {}: orientation error {dr}", case.seed);
        let world = |extra: &[Obstacle]| {
            let mut obstacles = case.obstacles.clone();
            obstacles.extend_from_slice(extra);
            CollisionWorld::new(Arc::clone(robot), &Environment { obstacles }).unwrap()
        };
        let handles = world(&case.goal_object[1..]);
        assert!(
            handles.is_clear_by(q, min_clearance).unwrap(),
            "seed {}",
            case.seed
        );
        assert!(case.clearance >= min_clearance - 1e-6, "seed {}", case.seed);
        let d = handles.distance(q).unwrap().distance;
        assert!((d - case.clearance).abs() <= 1e-9);
        let full = world(&case.goal_object);
        assert!(
            full.is_valid(q).unwrap(),
            "seed {}: touches the body",
            case.seed
        );
        assert!(
            full.is_valid(&case.start).unwrap(),
            "seed {}: start",
            case.seed
        );
        assert_eq!(case.obstacles[0].name, "table");
        assert_eq!(
            case.goal_object.len(),
            sc.parts(sc.goal_object()).unwrap().len()
        );
        // The grasp frame's origin is on the body's axis, within its middle 60 %, and the approach
        // is within the tilt of horizontal.
        let body = case.goal_object[0].pose.to_iso("body").unwrap();
        let local = body.inverse() * pose;
        let t = local.translation.vector;
        assert!(t.x.hypot(t.y) <= 2e-4, "seed {}: off the axis", case.seed);
        assert!(
            t.z.abs() <= 0.3 * 0.090 + 2e-4,
            "seed {}: height {}",
            case.seed,
            t.z
        );
        let approach = local.rotation * Vector3::z();
        assert!(
            approach.z.abs() <= MAX_TILT.sin() + 1e-3,
            "seed {}",
            case.seed
        );
        // The placement is where the goal object is.
        let [x, y, yaw] = case.goal_placement;
        let c = sc.table_pose().inverse() * body;
        assert!((c.translation.x - x).abs() < 1e-9 && (c.translation.y - y).abs() < 1e-9);
        let (_, _, body_yaw) = c.rotation.euler_angles();
        let dyaw = (body_yaw - yaw + PI).rem_euclid(2.0 * PI) - PI;
        assert!(dyaw.abs() < 1e-9, "yaw {body_yaw} vs {yaw}");
    }

    #[test]
    fn conditions_give_qualified_cases_in_their_ranges_deterministically() {
        let (sc, robot) = setup();
        for (set, name) in [(ReachSet::Condition1, "1"), (ReachSet::Condition2, "2")] {
            let cases = draw(&sc, &robot, set, 100, 3, MIN_CLEARANCE).unwrap();
            assert_eq!(cases.len(), 3);
            let again = draw(&sc, &robot, set, 100, 3, MIN_CLEARANCE).unwrap();
            assert_eq!(cases, again, "{set:?}: not deterministic");
            let spec = &sc.conditions[name];
            let home = robot.named_pose("home").unwrap();
            for (i, case) in cases.iter().enumerate() {
                assert_eq!(case.seed, 100 + i as u64);
                assert_eq!(case.set, set);
                check(&sc, &robot, case, MIN_CLEARANCE);
                assert_eq!(case.start, home);
                let [x, y, yaw] = case.goal_placement;
                assert!(x >= spec.goal_x[0] && x <= spec.goal_x[1], "x {x}");
                assert!(y >= spec.goal_y[0] && y <= spec.goal_y[1], "y {y}");
                assert!(
                    yaw >= spec.goal_yaw[0] && yaw <= spec.goal_yaw[1],
                    "yaw {yaw}"
                );
                // The table and the scenario's obstacle list.
                assert_eq!(case.obstacles.len(), 1 + sc.placement.obstacles.len());
            }
            // A case is reproduced by its own seed.
            let one = draw(&sc, &robot, set, cases[1].seed, 1, MIN_CLEARANCE).unwrap();
            assert_eq!(one[0], cases[1]);
            // Another seed, another case.
            let other = draw(&sc, &robot, set, 200, 1, MIN_CLEARANCE).unwrap();
            assert_ne!(other[0].goal, cases[0].goal);
        }
    }

    #[test]
    fn anywhere_cases_have_two_to_six_obstacles_and_half_random_starts() {
        let (sc, robot) = setup();
        let cases = draw(&sc, &robot, ReachSet::Anywhere, 7, 4, MIN_CLEARANCE).unwrap();
        let again = draw(&sc, &robot, ReachSet::Anywhere, 7, 4, MIN_CLEARANCE).unwrap();
        assert_eq!(cases, again);
        let home = robot.named_pose("home").unwrap();
        let world_shoulder = {
            let id = robot.model().link_id(SHOULDER_LINK).unwrap();
            robot.fk(home).unwrap()[id].translation.vector
        };
        let mut random_starts = 0;
        for case in &cases {
            check(&sc, &robot, case, MIN_CLEARANCE);
            let objects: std::collections::BTreeSet<&str> = case
                .obstacles
                .iter()
                .filter(|o| o.name != "table")
                .map(|o| o.name.split('.').next().unwrap())
                .collect();
            assert!(
                (MIN_OBSTACLES..=MAX_OBSTACLES).contains(&objects.len()),
                "{} obstacles",
                objects.len()
            );
            if case.start != home {
                random_starts += 1;
                let mut obstacles = case.obstacles.clone();
                obstacles.extend_from_slice(&case.goal_object);
                let full =
                    CollisionWorld::new(Arc::clone(&robot), &Environment { obstacles }).unwrap();
                assert!(full.is_clear_by(&case.start, START_CLEARANCE).unwrap());
            }
            // Within reach and over the voxel space.
            let body = case.goal_object[0].pose.position;
            let reach = (body[0] - world_shoulder.x).hypot(body[1] - world_shoulder.y);
            assert!(reach <= REACH_RADIUS + 1e-9, "reach {reach}");
            let [x, y, _] = case.goal_placement;
            let v = &sc.voxels;
            assert!(x >= v.origin[0] && x <= v.origin[0] + f64::from(v.dims[0]) * v.voxel);
            assert!(y >= v.origin[1] && y <= v.origin[1] + f64::from(v.dims[1]) * v.voxel);
        }
        assert_eq!(random_starts, cases.len() / 2);
    }

    #[test]
    fn bad_inputs_are_errors() {
        let (mut sc, robot) = setup();
        for bad in [f64::NAN, -0.01, f64::INFINITY] {
            assert!(matches!(
                draw(&sc, &robot, ReachSet::Anywhere, 0, 1, bad),
                Err(EvalError::Invalid { .. })
            ));
        }
        assert!(
            draw(&sc, &robot, ReachSet::Condition1, 0, 0, 0.01)
                .unwrap()
                .is_empty()
        );
        sc.conditions.remove("2");
        assert!(matches!(
            draw(&sc, &robot, ReachSet::Condition2, 0, 1, 0.01),
            Err(EvalError::Invalid { .. })
        ));
    }

    /// The acceptance rates: `cargo test -p eval --lib goalgen::tests::acceptance -- --ignored
    /// --nocapture`.
    #[test]
    #[ignore = "a measurement, not a check"]
    fn acceptance() {
        let (sc, robot) = setup();
        for set in [
            ReachSet::Condition1,
            ReachSet::Condition2,
            ReachSet::Anywhere,
        ] {
            let t = std::time::Instant::now();
            let cases = draw(&sc, &robot, set, 1000, 20, MIN_CLEARANCE).unwrap();
            let goals: usize = cases.iter().map(|c| c.goals_drawn).sum();
            let scenes: usize = cases.iter().map(|c| c.scenes_drawn).sum();
            let clearance =
                crate::Stats::of(&cases.iter().map(|c| c.clearance).collect::<Vec<_>>());
            println!(
                "{set:?}: {} cases, {:.2} goals and {:.2} scenes per case, clearance median {:.4} m, {:.1} s",
                cases.len(),
                goals as f64 / cases.len() as f64,
                scenes as f64 / cases.len() as f64,
                clearance.median,
                t.elapsed().as_secs_f64()
            );
        }
    }
}
