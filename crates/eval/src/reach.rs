//! The reach benchmark (issue 15, part 4): the retrieval engine on goals it did not choose.
//!
//! Cases come from [`crate::goalgen`], a generator that shares nothing with the planner's grasp
//! list or the scene generator's reachability: random grasp-frame poses about the goal object's
//! body that the *reference* robot (HiroNX.urdf's meshes from `../shared`, or our own model when
//! it is absent — the report says which) reaches with a collision-free IK solution clear by
//! `min_clearance`. Each case is asked in every mode against a database of the scenario's own
//! trajectories (built by the ingest pipeline, as the paper's sweep does), and every returned
//! trajectory is executed at 1 mm on our model and on the reference.

use std::collections::BTreeMap;
use std::path::Path;
use std::sync::Arc;
use std::time::{Duration, Instant};

use retrieval::{Engine, Index, Mode, QueryOptions, Request, VerifyOptions};
use robot::{CollisionWorld, Environment, Robot};
use scene::{Scenario, Solid};
use serde::Serialize;

use crate::EvalError;
use crate::goalgen::{ReachCase, ReachSet};
use crate::simulate::{Outcome, execute_trajectory};

/// What one case gave in one mode.
#[derive(Clone, Debug, Serialize)]
pub struct ReachRun {
    /// The case's seed.
    pub seed: u64,
    /// The reference solution's clearance (m).
    pub clearance: f64,
    /// Without a trajectory: the engine's message (why IK or the approach failed).
    pub detail: Option<String>,
    /// For `approach_blocked`: how far (m, in 5 mm steps up to the 5 cm asked) the grasp frame
    /// backs out along its −z from the reference's own solution with the reference robot free
    /// of the exact obstacles ([`reference_approach`]).
    pub reference_approach: Option<f64>,
    /// The reference solution's distance (m) to the goal object's body (the part it grasps),
    /// which the clearance leaves out: how tight the hand is around it.
    pub body_clearance: f64,
    /// `solved`, `collided`, or the engine's failure code.
    pub outcome: String,
    /// Where the answer came from (on success).
    pub provenance: Option<String>,
    /// Executed on our model at 1 mm: free.
    pub free_ours: Option<bool>,
    /// Executed on the reference at 1 mm: free.
    pub free_reference: Option<bool>,
    /// The contacts at the first colliding state on our model (`link|object`, `;`-separated),
    /// when the answer collides there.
    pub contacts_ours: Option<String>,
    /// The same on the reference.
    pub contacts_reference: Option<String>,
    /// The answer's swept voxels that meet the request's map (`swept`, `verified`).
    pub swept_overlap: Option<usize>,
    /// The engine's time (ms).
    pub answer_ms: f64,
    /// When no trajectory came back: what our exact model (no margin) says of the reference's
    /// own solution — the colliding pairs (`a|b`), empty when it is free there.
    pub ours_at_reference: Option<Vec<String>>,
    /// When no trajectory came back: the reference's solution itself (group joint values), to
    /// look into the failure (`pairdiag --configs`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reference_solution: Option<Vec<f64>>,
    /// When no trajectory came back: the engine's diagnostics (as the server returns them).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub diagnostics: Option<serde_json::Value>,
}

/// One set in one mode.
#[derive(Clone, Debug, Serialize)]
pub struct ReachRow {
    /// The set.
    pub set: ReachSet,
    /// The mode.
    pub mode: &'static str,
    /// Entries in the database asked.
    pub entries: usize,
    /// Cases asked.
    pub cases: usize,
    /// Returned and free on both models.
    pub solved: usize,
    /// Returned, but touching something on our model or on the reference.
    pub collided: usize,
    /// Of those, touching on our model.
    pub collided_ours: usize,
    /// Of those, touching on the reference.
    pub collided_reference: usize,
    /// The collided answers by what they touch first ([`hit_kind`]; our model's contacts, the
    /// reference's where ours has none).
    pub collided_by: BTreeMap<String, usize>,
    /// The collided answers whose swept voxels met the request's map (the engine knew that no
    /// candidate was clear of the mapped obstacles).
    pub collided_overlapping: usize,
    /// No trajectory, by the engine's failure code.
    pub failures: BTreeMap<String, usize>,
    /// Median engine time (ms).
    pub median_ms: f64,
    /// Cases whose reference clearance is below 5 mm (reported apart), and how many of them
    /// were solved.
    pub low_clearance: (usize, usize),
    /// Cases whose reference hand keeps at least [`BODY_SPLIT`] from the grasped body, and how
    /// many of them were solved.
    pub body_clear: (usize, usize),
    /// Cases without a trajectory whose reference solution collides in our exact model, and the
    /// pairs most often named there (link or obstacle names, counted once per case).
    pub ours_refuses_reference: usize,
    /// Those pairs.
    pub refusing_pairs: BTreeMap<String, usize>,
}

/// The hand–body distance (m) above which a case counts as clear of the body in
/// [`ReachRow::body_clear`]: 2 mm (twice the approach margin the planner had when the benchmark was
/// written; it grows obstacles by 0.5 mm now).
pub const BODY_SPLIT: f64 = 0.002;

/// Builds the index of the first `entries` entries of the database at `db`.
pub fn index_of(
    sc: &Scenario,
    robot: &Arc<Robot>,
    db: &Path,
    entries: usize,
) -> Result<Index, EvalError> {
    let st = store::Store::open(db)?;
    let mut index = ingest::index::new_index(sc, robot)?;
    while index.len() < entries {
        let page = st.load_page(index.last_id(), (entries - index.len()).min(1024))?;
        if page.is_empty() {
            return Err(EvalError::Invalid {
                field: "entries".into(),
                message: format!("{} holds only {} entries", db.display(), index.len()),
            });
        }
        for e in &page {
            let entry = ingest::index::index_entry(e).map_err(|message| EvalError::Invalid {
                field: "database".into(),
                message,
            })?;
            index.insert(entry)?;
        }
    }
    Ok(index)
}

/// The scene of a case as the engine receives it: the arrangement map (obstacles, not the table
/// or the goal object, in the TABLE frame) and the exact obstacles (the goal object's parts
/// named `goal/…`, as a scene's are).
pub fn inputs(
    sc: &Scenario,
    case: &ReachCase,
) -> Result<(scene::VoxelMap, Environment), EvalError> {
    let table = sc.table_pose();
    let inv = table.inverse();
    let mut solids = Vec::new();
    for o in case.obstacles.iter().filter(|o| o.name != "table") {
        let primitive = o.shape.to_primitive(&o.name)?;
        let pose = o.pose.to_iso(&o.name)?;
        solids.push(Solid {
            primitive,
            pose: inv * pose,
        });
    }
    let map = scene::rasterize(sc.grid()?, &solids);
    let mut env = Environment {
        obstacles: case.obstacles.clone(),
    };
    env.obstacles
        .extend(case.goal_object.iter().map(|o| robot::Obstacle {
            name: format!("{}{}", scene::GOAL_PREFIX, o.name),
            ..o.clone()
        }));
    Ok((map, env))
}

/// Where a case's goals come from.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Goals {
    /// The generator's random grasp-frame poses ([`crate::goalgen`]).
    #[default]
    Random,
    /// The scenario's grasp list at the generator's scene ([`grasp_list_case`]): the goals the
    /// stored trajectories end at, so that `paper` and `swept` can match them; the held-out test
    /// of those modes.
    GraspList,
}

impl std::str::FromStr for Goals {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "random" => Ok(Goals::Random),
            "grasp-list" => Ok(Goals::GraspList),
            _ => Err(format!("`{s}`: want random or grasp-list")),
        }
    }
}

/// `case` with its goal replaced by one of the scenario's grasp candidates for the goal object
/// where the generator put it ([`scene::Scene::grasp_candidates`] of `robot`'s hand: the list the
/// database's trajectories were planned to), or `None` when no candidate qualifies. The
/// candidates are tried in an order shuffled by the case's seed, and the first that the
/// generator's rule qualifies on `reference` ([`crate::goalgen::qualify`]: an IK solution clear
/// of the obstacles, the goal object's other parts and itself by `min_clearance`, not touching
/// the body) is the goal, with that solution as the case's reference solution. So the scene and
/// the choice among the candidates are the generator's and the reference's, not the planner's or
/// the grasp filter's of our own sweep.
pub fn grasp_list_case(
    sc: &Scenario,
    robot: &Robot,
    reference: &Arc<Robot>,
    case: &ReachCase,
    min_clearance: f64,
) -> Result<Option<ReachCase>, EvalError> {
    use rand::SeedableRng;
    use rand::seq::SliceRandom;
    let [x, y, yaw] = case.goal_placement;
    let scene = scene::Scene {
        condition: None,
        seed: Some(case.seed),
        goal: scene::Placed {
            object: sc.goal_object().to_string(),
            x,
            y,
            yaw,
        },
        obstacles: Vec::new(),
    };
    let mut candidates = scene.grasp_candidates(sc, robot)?;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(case.seed ^ 0x6772_6173_702d_6c73);
    candidates.shuffle(&mut rng);
    for (k, g) in candidates.iter().enumerate() {
        let seed = case.seed.wrapping_mul(31).wrapping_add(k as u64);
        if let Some((q, clearance)) =
            crate::goalgen::qualify(reference, case, &g.pose, seed, min_clearance)?
        {
            return Ok(Some(ReachCase {
                goal: g.pose,
                reference_solution: q,
                clearance,
                ..case.clone()
            }));
        }
    }
    Ok(None)
}

/// The goal object's grasped part (its first), alone.
fn case_body(c: &ReachCase) -> Vec<robot::Obstacle> {
    c.goal_object.iter().take(1).cloned().collect()
}

/// Asks every case in `mode` and executes every answer on `ours` and `reference`. With
/// `approach_min`, each request carries a `pre_grasp_approach` of the scenario's 5 cm along the
/// grasp frame's +z that may be shortened down to that many metres (MoveIt's `min_distance`);
/// without, the fixed approach of every stored trajectory. `max_swept_overlap` bounds `swept`
/// mode's overlap ([`QueryOptions::max_swept_overlap`]).
#[allow(clippy::too_many_arguments)]
pub fn ask(
    sc: &Scenario,
    engine: &Engine,
    reference: &Arc<Robot>,
    index: &Index,
    cases: &[ReachCase],
    mode: Mode,
    deadline: Duration,
    approach_min: Option<f64>,
    max_swept_overlap: Option<usize>,
) -> Result<Vec<ReachRun>, EvalError> {
    let opts = QueryOptions {
        mode,
        max_swept_overlap,
        ..QueryOptions::default()
    };
    let mut out = Vec::with_capacity(cases.len());
    for c in cases {
        let (map, env) = inputs(sc, c)?;
        let body = Environment {
            obstacles: case_body(c),
        };
        let body_clearance = CollisionWorld::new(reference.clone(), &body)?
            .obstacle_distance(&c.reference_solution)?
            .distance;
        let req = Request {
            map: &map,
            environment: Some(&env),
            goal: c.goal,
            start: Some(&c.start),
        };
        let defaults = VerifyOptions::default();
        let verify = VerifyOptions {
            seed: c.seed,
            deadline,
            approach: approach_min.map(|min| planner::goal::Approach {
                min_distance: min.min(defaults.grasp.pregrasp_distance),
                ..planner::goal::Approach::straight(defaults.grasp.pregrasp_distance)
            }),
            ..defaults
        };
        let t = Instant::now();
        let (answer, diagnostics) = engine.plan(index, &req, &opts, &verify)?;
        let answer_ms = 1e3 * t.elapsed().as_secs_f64();
        let run = match answer {
            Ok(p) => {
                let ours = CollisionWorld::new(engine.robot().clone(), &env)?;
                let theirs = CollisionWorld::new(reference.clone(), &env)?;
                let on_ours = execute_trajectory(&ours, &p.trajectory)?;
                let on_reference = execute_trajectory(&theirs, &p.trajectory)?;
                let free_ours = on_ours.outcome == Outcome::Success;
                let free_reference = on_reference.outcome == Outcome::Success;
                ReachRun {
                    seed: c.seed,
                    clearance: c.clearance,
                    detail: None,
                    reference_approach: None,
                    body_clearance,
                    outcome: if free_ours && free_reference {
                        "solved"
                    } else {
                        "collided"
                    }
                    .into(),
                    provenance: serde_json::to_value(p.provenance)
                        .ok()
                        .and_then(|v| v.as_str().map(str::to_string)),
                    free_ours: Some(free_ours),
                    free_reference: Some(free_reference),
                    contacts_ours: (!free_ours).then_some(on_ours.contacts),
                    contacts_reference: (!free_reference).then_some(on_reference.contacts),
                    swept_overlap: p.swept_overlap,
                    answer_ms,
                    ours_at_reference: None,
                    reference_solution: None,
                    diagnostics: None,
                }
            }
            Err(f) => ReachRun {
                reference_solution: Some(c.reference_solution.clone()),
                diagnostics: serde_json::to_value(&diagnostics).ok(),
                ours_at_reference: Some({
                    let exact = CollisionWorld::new(engine.robot().clone(), &env)?;
                    let mut pairs: Vec<String> = exact
                        .contacts(&c.reference_solution)?
                        .iter()
                        .map(|k| {
                            // Obstacles by kind (`pet_bottle#0` → `pet_bottle`, `goal/mug.0`).
                            let b = k.b.split('#').next().unwrap_or(&k.b);
                            format!("{}|{b}", k.a)
                        })
                        .collect();
                    pairs.sort();
                    pairs.dedup();
                    pairs
                }),
                seed: c.seed,
                clearance: c.clearance,
                reference_approach: if f.cause() == "approach_blocked" {
                    Some(reference_approach(
                        engine.robot(),
                        &CollisionWorld::new(reference.clone(), &env)?,
                        &c.reference_solution,
                    )?)
                } else {
                    None
                },
                detail: Some(f.to_string()),
                body_clearance,
                outcome: f.cause().to_string(),
                provenance: None,
                free_ours: None,
                free_reference: None,
                contacts_ours: None,
                contacts_reference: None,
                swept_overlap: None,
                answer_ms,
            },
        };
        out.push(run);
    }
    Ok(out)
}

/// What a collided run touches first: `obstacle` (an obstacle, with or without anything else),
/// else `table` (the table, with or without the goal object or the robot itself), else `goal
/// object` (only the goal object's parts), `self` (only the robot itself) or `goal object + self`,
/// from an [`crate::simulate::Execution`]'s contacts.
pub fn hit_kind(contacts: &str) -> &'static str {
    let others: Vec<&str> = contacts
        .split(';')
        .filter_map(|c| c.split_once('|').map(|(_, b)| b))
        .collect();
    let goal = |b: &&str| b.starts_with(scene::GOAL_PREFIX);
    let own = |b: &&str| b.starts_with("self:");
    if others.is_empty() {
        "unknown"
    } else if others.iter().any(|b| !goal(b) && !own(b) && *b != "table") {
        "obstacle"
    } else if others.contains(&"table") {
        "table"
    } else if others.iter().all(goal) {
        "goal object"
    } else if others.iter().all(own) {
        "self"
    } else {
        "goal object + self"
    }
}

/// The row of `runs`.
pub fn row(set: ReachSet, mode: Mode, entries: usize, runs: &[ReachRun]) -> ReachRow {
    let mut failures = BTreeMap::new();
    for r in runs.iter().filter(|r| r.free_ours.is_none()) {
        *failures.entry(r.outcome.clone()).or_default() += 1;
    }
    let mut ms: Vec<f64> = runs.iter().map(|r| r.answer_ms).collect();
    ms.sort_by(f64::total_cmp);
    let low: Vec<&ReachRun> = runs.iter().filter(|r| r.clearance < 0.005).collect();
    let mut collided_by = BTreeMap::new();
    for r in runs.iter().filter(|r| r.outcome == "collided") {
        let c = r
            .contacts_ours
            .as_deref()
            .or(r.contacts_reference.as_deref())
            .unwrap_or("");
        *collided_by.entry(hit_kind(c).to_string()).or_default() += 1;
    }
    let mut refusing_pairs = BTreeMap::new();
    let mut ours_refuses_reference = 0;
    for r in runs {
        if let Some(p) = r.ours_at_reference.as_ref().filter(|p| !p.is_empty()) {
            ours_refuses_reference += 1;
            for x in p {
                *refusing_pairs.entry(x.clone()).or_default() += 1;
            }
        }
    }
    ReachRow {
        set,
        mode: mode.name(),
        entries,
        cases: runs.len(),
        solved: runs.iter().filter(|r| r.outcome == "solved").count(),
        collided: runs.iter().filter(|r| r.outcome == "collided").count(),
        collided_ours: runs.iter().filter(|r| r.free_ours == Some(false)).count(),
        collided_reference: runs
            .iter()
            .filter(|r| r.free_reference == Some(false))
            .count(),
        collided_by,
        collided_overlapping: runs
            .iter()
            .filter(|r| r.outcome == "collided" && r.swept_overlap.is_some_and(|o| o > 0))
            .count(),
        failures,
        median_ms: ms.get(ms.len() / 2).copied().unwrap_or(f64::NAN),
        low_clearance: (
            low.len(),
            low.iter().filter(|r| r.outcome == "solved").count(),
        ),
        body_clear: (
            runs.iter()
                .filter(|r| r.body_clearance >= BODY_SPLIT)
                .count(),
            runs.iter()
                .filter(|r| r.body_clearance >= BODY_SPLIT && r.outcome == "solved")
                .count(),
        ),
        ours_refuses_reference,
        refusing_pairs,
    }
}

/// A Markdown table of `rows`.
pub fn markdown(
    rows: &[ReachRow],
    reference: &str,
    left_out: &BTreeMap<String, BTreeMap<String, usize>>,
) -> String {
    let mut s = format!("Executed on our model and on {reference} at 1 mm.\n\n");
    for (set, pairs) in left_out {
        let n: usize = pairs.values().sum();
        let by: Vec<String> = pairs.iter().map(|(p, k)| format!("{p} {k}")).collect();
        s.push_str(&format!(
            "{set}: {n} drawn cases left out: the pairs named, a pair the SRDF disables as \
             \"Never\" whose meshes the reference solution (or, marked, the start) brings closer \
             than the clearance; with grasp-list goals, also the cases where no candidate \
             qualifies ({}).\n\n",
            if by.is_empty() {
                "none".to_string()
            } else {
                by.join(", ")
            }
        ));
    }
    s.push_str(
        "| set | mode | entries | cases | \
         solved | collided (ours / reference) | collided: first touching, answers with swept \
         overlap | no trajectory, by code | median ms | hand ≥ 2 mm from the body: solved / cases \
         |\n| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n",
    );
    for r in rows {
        let fails: Vec<String> = r.failures.iter().map(|(k, v)| format!("{k} {v}")).collect();
        let by: Vec<String> = r
            .collided_by
            .iter()
            .map(|(k, v)| format!("{k} {v}"))
            .collect();
        s.push_str(&format!(
            "| {:?} | {} | {} | {} | **{}** ({:.1} %) | {} ({} / {}) | {} | {} | {:.2} | {} / {} |\n",
            r.set,
            r.mode,
            r.entries,
            r.cases,
            r.solved,
            100.0 * r.solved as f64 / r.cases.max(1) as f64,
            r.collided,
            r.collided_ours,
            r.collided_reference,
            if by.is_empty() {
                "—".into()
            } else if r.mode == Mode::Paper.name() {
                by.join(", ")
            } else {
                format!("{}; overlap {}", by.join(", "), r.collided_overlapping)
            },
            if fails.is_empty() {
                "—".into()
            } else {
                fails.join(", ")
            },
            r.median_ms,
            r.body_clear.1,
            r.body_clear.0
        ));
    }
    s
}

/// The reference HIRO from `../shared` (HiroNX.urdf with its meshes as convex parts, its own
/// SRDF's disabled pairs as the allowed-collision matrix, our grasp frames adopted), parts
/// cached in `cache`; `None` when the files are absent.
pub fn reference_robot(
    shared: &Path,
    assets: &Path,
    cache: &Path,
) -> Result<Option<Arc<Robot>>, EvalError> {
    let models = shared.join("reference/hiro/rtmros_hironx/hironx_moveit_config");
    let urdf = models.join("models/HiroNX.urdf");
    let srdf = models.join("config/HiroNX.srdf");
    if !urdf.exists() || !srdf.exists() {
        return Ok(None);
    }
    let opts = robot::mesh::MeshOptions {
        package_path: robot::mesh::PackagePath::new(vec![
            shared.join("reference/hiro/rtmros_hironx"),
        ]),
        cache_dir: Some(cache.to_path_buf()),
        ..robot::mesh::MeshOptions::default()
    };
    let (mut model, _) = robot::RobotModel::from_urdf_file_with_meshes(&urdf, &opts)?;
    model.adopt_frames(&robot::RobotModel::from_urdf_file(
        &assets.join("hiro/hiro.urdf"),
    )?);
    let text = std::fs::read_to_string(&srdf).map_err(|e| EvalError::Output {
        path: srdf.display().to_string(),
        message: e.to_string(),
    })?;
    let attr = |tag: &str, name: &str| -> Option<String> {
        let k = format!("{name}=\"");
        let i = tag.find(&k)? + k.len();
        Some(tag[i..i + tag[i..].find('"')?].to_string())
    };
    let mut acm = robot::Acm::empty();
    for tag in text.split("<disable_collisions").skip(1) {
        let (Some(a), Some(b)) = (attr(tag, "link1"), attr(tag, "link2")) else {
            continue;
        };
        let reason = match attr(tag, "reason").as_deref() {
            Some("Adjacent") => robot::acm::Reason::Adjacent,
            Some("Default" | "Always") => robot::acm::Reason::Always,
            _ => robot::acm::Reason::Never,
        };
        acm.allow(&a, &b, reason);
    }
    let config = robot::RobotConfig::from_file(&assets.join("hiro/robot.toml"))?;
    Ok(Some(Arc::new(Robot::from_parts(model, &config, acm)?)))
}

/// The raw reference meshes of the link pairs the reference's SRDF disables as "Never" although
/// a group joint moves them apart (the chest against the upper arm and elbow, ...): MoveIt never
/// checks them, so the reference robot's own check ([`reference_robot`]) does not either, but
/// their meshes do meet (in 128 of 2,000 random configurations for the chest and the left upper
/// arm, `assets/hiro/README.md`). A goal whose reference solution brings such a pair within the
/// benchmark's clearance is not one the real robot reaches clear of itself.
pub struct NeverPairs {
    meshes: Vec<Option<parry3d::shape::TriMesh>>,
    pairs: Vec<(usize, usize)>,
}

impl NeverPairs {
    /// The meshes of `reference` (from [`reference_robot`]) read from `shared`, and its "Never"
    /// pairs on different frames of the group; `None` without the reference files.
    pub fn load(shared: &Path, reference: &Robot) -> Result<Option<NeverPairs>, EvalError> {
        let models = shared.join("reference/hiro/rtmros_hironx/hironx_moveit_config");
        let urdf = models.join("models/HiroNX.urdf");
        if !urdf.exists() {
            return Ok(None);
        }
        let model = robot::RobotModel::from_urdf_file(&urdf)?;
        let packages =
            robot::mesh::PackagePath::new(vec![shared.join("reference/hiro/rtmros_hironx")]);
        let dir = urdf.parent().unwrap_or(Path::new("."));
        let links = reference.model().links();
        let mut meshes = Vec::with_capacity(links.len());
        for l in links {
            meshes.push(match model.link_id(&l.name) {
                Ok(r) => model
                    .mesh_triangles(r, dir, &packages)?
                    .and_then(|t| robot::mesh::parry_trimesh(&t)),
                Err(_) => None,
            });
        }
        let chain = reference.chain();
        let mut pairs = Vec::new();
        for (a, b, reason) in reference.acm().entries() {
            if reason != robot::acm::Reason::Never || a.1.is_some() || b.1.is_some() {
                continue;
            }
            let (Ok(x), Ok(y)) = (
                reference.model().link_id(&a.0),
                reference.model().link_id(&b.0),
            ) else {
                continue;
            };
            if chain.link_frame(x) != chain.link_frame(y)
                && meshes[x].is_some()
                && meshes[y].is_some()
            {
                pairs.push((x, y));
            }
        }
        Ok(Some(NeverPairs { meshes, pairs }))
    }

    /// The smallest distance (m) between the meshes of those pairs at `q`, and the pair.
    pub fn closest(&self, reference: &Robot, q: &[f64]) -> Result<(f64, String), EvalError> {
        let poses = reference.fk(q)?;
        let links = reference.model().links();
        let mut best = (f64::INFINITY, String::new());
        for &(a, b) in &self.pairs {
            let (Some(ma), Some(mb)) = (&self.meshes[a], &self.meshes[b]) else {
                continue;
            };
            let d = parry3d::query::distance(&poses[a].cast(), ma, &poses[b].cast(), mb)
                .map(f64::from)
                .unwrap_or(0.0);
            if d < best.0 {
                best = (d, format!("{} / {}", links[a].name, links[b].name));
            }
        }
        Ok(best)
    }
}

/// How far the grasp frame backs out along its −z (the approach asked, reversed) from `q`, in
/// 5 mm steps up to 5 cm, with every state (IK seeded with the previous one, as the planner
/// walks an approach) and every 1 mm of joint motion between them free in `world`: the
/// reference robot among the exact obstacles. 0 when the first step is blocked or IK loses the
/// line (a joint jumps more than 0.2 rad).
pub fn reference_approach(
    robot: &Robot,
    world: &CollisionWorld,
    q: &[f64],
) -> Result<f64, EvalError> {
    const STEP: f64 = 0.005;
    let grasp = robot.grasp_pose(q)?;
    let mut prev = q.to_vec();
    let mut free = 0.0;
    for k in 1..=10 {
        let d = STEP * f64::from(k);
        let target = grasp * nalgebra::Translation3::new(0.0, 0.0, -d);
        let ik = robot::ik::IkOptions {
            max_solutions: 1,
            attempts: 1,
            initial: Some(prev.clone()),
            ..robot::ik::IkOptions::default()
        };
        let Some(sol) = robot::ik::solve(robot, &target, &ik, None)?
            .into_iter()
            .next()
        else {
            break;
        };
        let jump = sol
            .joints
            .iter()
            .zip(&prev)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        if jump > 0.2 || !world.check_motion_with(&prev, &sol.joints, 0.001)?.valid {
            break;
        }
        prev = sol.joints;
        free = d;
    }
    Ok(free)
}

#[cfg(test)]
mod tests {
    use super::hit_kind;

    #[test]
    fn hit_kinds_name_the_first_touched() {
        assert_eq!(hit_kind("LARM_JOINT4_Link|dish#3"), "obstacle");
        assert_eq!(hit_kind("A|goal/mug.0;B|bowl#1"), "obstacle");
        assert_eq!(hit_kind("A|table;B|goal/mug.1"), "table");
        assert_eq!(hit_kind("A|goal/mug.0;B|goal/mug.1"), "goal object");
        assert_eq!(hit_kind("A|self:CHEST_JOINT0_Link"), "self");
        assert_eq!(hit_kind("A|goal/mug.0;B|self:C"), "goal object + self");
        assert_eq!(hit_kind(""), "unknown");
    }
}
