//! One sweep: a condition, a list of database sizes, the test set, BiRRT from scratch, and every
//! retrieval mode at every size, each answer executed in the simulator.

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::sync::Arc;
use std::time::{Duration, Instant};

use planner::{GraspOptions, GraspPlanner};
use retrieval::{Engine, Index, Mode, QueryOptions, Request, VerifyOptions};
use robot::{Iso, Robot};
use scene::Scenario;
use serde::Serialize;
use store::Store;

use crate::simulate::{Outcome, execute_trajectory, no_usable_sample};
use crate::testset::{GraspFilter, TestCase, TestSet};
use crate::{EvalError, Stats};

/// What a sweep does.
#[derive(Clone, Debug, Serialize)]
pub struct SweepConfig {
    /// The paper's condition (`1` or `2`).
    pub condition: String,
    /// Database sizes (entries), increasing.
    pub sizes: Vec<u64>,
    /// The retrieval modes to evaluate.
    pub modes: Vec<Mode>,
    /// Number of test scenes (the paper: 300).
    pub scenes: usize,
    /// First seed of the database's generator run.
    pub db_seed: u64,
    /// First seed of the test scenes (apart from the database's seeds).
    pub test_seed: u64,
    /// How the robot picks its grasp in a test scene.
    pub grasp_filter: GraspFilter,
    /// Where the databases live (`c{condition}-s{db_seed}.sqlite`).
    pub data_dir: PathBuf,
    /// `k` of the k-NN step (the paper's first extraction step).
    pub k: usize,
    /// Databases smaller than this skip the k-NN step: every trajectory of the goal's class
    /// goes to the pose filter (the paper: below 50,000 entries, and always in condition 1).
    pub knn_from: u64,
    /// `swept` mode's bound on the swept overlap ([`QueryOptions::max_swept_overlap`]; `None`:
    /// the fewest, however many).
    pub max_swept_overlap: Option<usize>,
    /// Deadline of one request in mode `verified`.
    #[serde(serialize_with = "retrieval::seconds")]
    pub verify_deadline: Duration,
    /// Deadline of one BiRRT plan from scratch.
    #[serde(serialize_with = "retrieval::seconds")]
    pub birrt_deadline: Duration,
}

impl SweepConfig {
    /// The defaults for `condition` with `sizes`: every mode, 300 scenes, database seed 0, test
    /// seeds from 1,000,000,000 (the generator tries seeds upward from 0 and needs fewer than
    /// 1.5 per entry), k = 64 from 50,000 entries (the paper's rule), 1 s per `verified` request,
    /// 10 s per BiRRT plan.
    pub fn new(condition: &str, sizes: Vec<u64>, data_dir: PathBuf) -> SweepConfig {
        SweepConfig {
            condition: condition.to_string(),
            sizes,
            modes: vec![Mode::Paper, Mode::Swept, Mode::Verified],
            scenes: 300,
            db_seed: 0,
            test_seed: 1_000_000_000,
            grasp_filter: GraspFilter::Approach,
            data_dir,
            k: QueryOptions::default().k,
            knn_from: 50_000,
            max_swept_overlap: None,
            verify_deadline: Duration::from_secs(1),
            birrt_deadline: Duration::from_secs(10),
        }
    }

    /// The database file.
    pub fn database(&self) -> PathBuf {
        self.data_dir
            .join(format!("c{}-s{}.sqlite", self.condition, self.db_seed))
    }

    fn validate(&self) -> Result<(), EvalError> {
        let bad = |field: &str, message: &str| {
            Err(EvalError::Invalid {
                field: field.into(),
                message: message.into(),
            })
        };
        if self.sizes.is_empty() || self.sizes.windows(2).any(|w| w[1] <= w[0]) {
            return bad("sizes", "need at least one size, increasing");
        }
        if self.sizes[0] == 0 {
            return bad("sizes", "a size must be positive");
        }
        if self.modes.is_empty() {
            return bad("modes", "need at least one mode");
        }
        if self.scenes == 0 {
            return bad("scenes", "need at least one test scene");
        }
        if self.k == 0 {
            return bad("k", "must be positive");
        }
        let max = *self.sizes.last().unwrap_or(&0);
        // The generator needs fewer than 1.5 seeds per entry; keep the ranges apart.
        if self.test_seed < self.db_seed.saturating_add(max.saturating_mul(4))
            && self.test_seed.saturating_add(self.scenes as u64 * 4) > self.db_seed
        {
            return bad(
                "test_seed",
                "the test seeds overlap the database's seeds (keep them apart)",
            );
        }
        Ok(())
    }

    /// The k of the k-NN step at `size` entries (`usize::MAX`: skipped).
    pub fn k_at(&self, size: u64) -> usize {
        if size < self.knn_from {
            usize::MAX
        } else {
            self.k
        }
    }
}

/// One request answered and executed.
#[derive(Clone, Debug, Serialize)]
pub struct Run {
    /// Database size.
    pub size: u64,
    /// Mode.
    pub mode: Mode,
    /// Test scene seed.
    pub seed: u64,
    /// The class.
    pub outcome: Outcome,
    /// `verified`: the answer's provenance or the failure code; otherwise `retrieved` or the
    /// failure code.
    pub detail: String,
    /// Contacts at the first colliding state.
    pub contacts: String,
    /// The stored entry used.
    pub entry: Option<i64>,
    /// Its similarity S.
    pub similarity: Option<f64>,
    /// Its swept voxels that meet the scene's map (`swept`, `verified` on a stored trajectory).
    pub swept_overlap: Option<usize>,
    /// The engine's whole answer (milliseconds).
    pub answer_ms: f64,
    /// The index's stages alone: smoothing, selection, scoring (milliseconds).
    pub retrieval_ms: f64,
    /// Distance of the trajectory's end from the requested grasp (millimetres).
    pub end_error_mm: Option<f64>,
    /// Angle of the trajectory's end from the requested grasp (degrees).
    pub end_error_deg: Option<f64>,
}

/// One test scene planned by BiRRT from scratch.
#[derive(Clone, Debug, Serialize)]
pub struct BirrtRun {
    /// Test scene seed.
    pub seed: u64,
    /// `planned` or the planner's failure code.
    pub result: String,
    /// The plan executed in the simulator (`no_usable_sample` when there is none).
    pub outcome: Outcome,
    /// Contacts at the first colliding state.
    pub contacts: String,
    /// Building the planner's collision worlds and planning (IK, approach, RRT-Connect,
    /// shortcutting, timing), milliseconds.
    pub total_ms: f64,
    /// RRT-Connect alone.
    pub rrt_ms: f64,
    /// Single-configuration collision checks.
    pub collision_checks: usize,
}

/// The counts and times of one mode at one size.
#[derive(Clone, Debug, Serialize)]
pub struct Row {
    /// Database size.
    pub size: u64,
    /// Mode.
    pub mode: Mode,
    /// The k-NN step's k (`None`: skipped).
    pub k: Option<usize>,
    /// Runs per outcome, in [`Outcome::ALL`] order.
    pub counts: [usize; 4],
    /// Runs per detail (provenance or failure code).
    pub details: BTreeMap<String, usize>,
    /// The engine's answer time (milliseconds).
    pub answer_ms: Stats,
    /// The index's stages (milliseconds).
    pub retrieval_ms: Stats,
}

impl Row {
    /// The count of `o`.
    pub fn count(&self, o: Outcome) -> usize {
        self.counts[Outcome::ALL.iter().position(|&x| x == o).unwrap_or(0)]
    }
}

/// Everything a sweep measured.
#[derive(Clone, Debug, Serialize)]
pub struct SweepResult {
    /// The settings.
    pub config: SweepConfig,
    /// The database's generator run name.
    pub run: String,
    /// Seeds tried by the generator for the largest size.
    pub database_scenes_tried: u64,
    /// Seconds spent building the database in this sweep (0 when it was reused).
    pub database_build_s: f64,
    /// Test seeds skipped (no grasp candidate passes the grasp filter).
    pub skipped_test_seeds: Vec<u64>,
    /// Last test seed used.
    pub last_test_seed: u64,
    /// BiRRT per test scene.
    pub birrt: Vec<BirrtRun>,
    /// BiRRT total time over every test scene (milliseconds).
    pub birrt_ms: Stats,
    /// BiRRT total time over the scenes it solved (milliseconds).
    pub birrt_solved_ms: Stats,
    /// One row per size and mode.
    pub rows: Vec<Row>,
    /// Every run.
    pub runs: Vec<Run>,
    /// Wall time of the sweep (seconds).
    pub elapsed_s: f64,
}

/// Runs a sweep, calling `progress` with a line of text after each step.
pub fn run(
    sc: &Scenario,
    robot: &Arc<Robot>,
    cfg: &SweepConfig,
    mut progress: impl FnMut(&str),
) -> Result<SweepResult, EvalError> {
    cfg.validate()?;
    let t0 = Instant::now();
    let max = *cfg.sizes.last().unwrap_or(&0);
    // 1. The database.
    std::fs::create_dir_all(&cfg.data_dir).map_err(|e| EvalError::Output {
        path: cfg.data_dir.display().to_string(),
        message: e.to_string(),
    })?;
    let db = cfg.database();
    let mut st = Store::open(&db)?;
    let spec = ingest::GenerateSpec {
        condition: cfg.condition.clone(),
        count: max,
        seed: cfg.db_seed,
        batch: 64,
    };
    let run_name = ingest::generate::run_name(&spec);
    let tb = Instant::now();
    let mut last_line = Instant::now();
    let built = ingest::generate(&mut st, sc, robot, &GraspOptions::default(), &spec, |p| {
        if last_line.elapsed() > Duration::from_secs(10) {
            last_line = Instant::now();
            progress(&format!(
                "database {}: {}/{} entries",
                db.display(),
                p.entries,
                p.count
            ));
        }
    })?;
    let database_build_s = if built.new_entries > 0 {
        tb.elapsed().as_secs_f64()
    } else {
        0.0
    };
    progress(&format!(
        "database {}: {} entries from {} scenes ({} new, {:.0} s)",
        db.display(),
        built.entries,
        built.scenes,
        built.new_entries,
        database_build_s
    ));
    // 2. The test set.
    let set = crate::testset::draw(
        sc,
        robot,
        &cfg.condition,
        cfg.test_seed,
        cfg.scenes,
        cfg.grasp_filter,
    )?;
    progress(&format!(
        "test set: {} scenes from seed {} ({} seeds skipped: no grasp candidate passes the {:?} filter)",
        set.cases.len(),
        cfg.test_seed,
        set.skipped.len(),
        cfg.grasp_filter
    ));
    // 3. BiRRT from scratch.
    let birrt = birrt_runs(sc, robot, cfg, &set)?;
    let birrt_ms = Stats::of(&birrt.iter().map(|b| b.total_ms).collect::<Vec<_>>());
    let birrt_solved_ms = Stats::of(
        &birrt
            .iter()
            .filter(|b| b.outcome == Outcome::Success)
            .map(|b| b.total_ms)
            .collect::<Vec<_>>(),
    );
    progress(&format!(
        "BiRRT from scratch: {} of {} executed without contact; median {:.2} ms, mean {:.2} ms",
        birrt
            .iter()
            .filter(|b| b.outcome == Outcome::Success)
            .count(),
        birrt.len(),
        birrt_ms.median,
        birrt_ms.mean
    ));
    // 4–5. Every size, every mode.
    let engine = Engine::new(robot.clone())?;
    let mut index = ingest::index::new_index(sc, robot)?;
    let mut rows = Vec::new();
    let mut runs = Vec::new();
    for &size in &cfg.sizes {
        grow(&mut index, &st, size, &run_name)?;
        for &mode in &cfg.modes {
            let mode_runs = ask(&engine, &index, cfg, mode, size, &set.cases)?;
            let mut row = row(size, mode, &mode_runs);
            row.k = Some(cfg.k_at(size)).filter(|&k| k != usize::MAX);
            progress(&format!(
                "{size} entries · {:<8} success {:>3} · obstacle {:>3} · goal {:>3} · no sample {:>3} · answer median {:.3} ms",
                mode.name(),
                row.counts[0],
                row.counts[1],
                row.counts[2],
                row.counts[3],
                row.answer_ms.median
            ));
            rows.push(row);
            runs.extend(mode_runs);
        }
    }
    Ok(SweepResult {
        config: cfg.clone(),
        run: run_name,
        database_scenes_tried: built.scenes,
        database_build_s,
        skipped_test_seeds: set.skipped.clone(),
        last_test_seed: set.cases.last().map_or(cfg.test_seed, |c| c.seed),
        birrt,
        birrt_ms,
        birrt_solved_ms,
        rows,
        runs,
        elapsed_s: t0.elapsed().as_secs_f64(),
    })
}

/// Inserts the database's next entries into `index` until it holds `size`.
fn grow(index: &mut Index, st: &Store, size: u64, run_name: &str) -> Result<(), EvalError> {
    while (index.len() as u64) < size {
        let want = (size - index.len() as u64).min(1024) as usize;
        let page = st.load_page(index.last_id(), want)?;
        if page.is_empty() {
            return Err(EvalError::Invalid {
                field: "sizes".into(),
                message: format!("the database holds only {} entries", index.len()),
            });
        }
        for e in &page {
            if e.source.id != run_name {
                return Err(EvalError::Invalid {
                    field: "data_dir".into(),
                    message: format!(
                        "entry {} comes from `{}`, not from `{run_name}`: use a database of this run only",
                        e.id, e.source.id
                    ),
                });
            }
            let entry = ingest::index::index_entry(e).map_err(|message| EvalError::Invalid {
                field: "database".into(),
                message,
            })?;
            index.insert(entry)?;
        }
    }
    Ok(())
}

/// The distance (mm) and angle (degrees) between the grasp frame at `q` and `goal`.
fn end_error(robot: &Robot, q: &[f64], goal: &Iso) -> Result<(f64, f64), EvalError> {
    let end = robot.grasp_pose(q)?;
    Ok((
        1e3 * (end.translation.vector - goal.translation.vector).norm(),
        end.rotation.angle_to(&goal.rotation).to_degrees(),
    ))
}

/// BiRRT (the grasp planner: IK, pre-grasp approach, RRT-Connect, shortcutting, timing) from
/// `home` on every test scene, one after the other on one thread.
fn birrt_runs(
    sc: &Scenario,
    robot: &Arc<Robot>,
    cfg: &SweepConfig,
    set: &TestSet,
) -> Result<Vec<BirrtRun>, EvalError> {
    let home = crate::home(robot)?;
    let mut opts = crate::grasp_options(sc);
    opts.plan.timeout = cfg.birrt_deadline;
    let mut out = Vec::with_capacity(set.cases.len());
    for c in &set.cases {
        let t = Instant::now();
        let planner = GraspPlanner::new(robot.clone(), &c.environment, &home, opts.clone())?;
        let attempt = planner.plan(&c.goal, c.seed)?;
        let total_ms = 1e3 * t.elapsed().as_secs_f64();
        let (result, exec) = match &attempt.result {
            Ok(p) => (
                "planned".to_string(),
                execute_trajectory(&c.world, &p.trajectory)?,
            ),
            Err(f) => (f.code().to_string(), no_usable_sample()),
        };
        out.push(BirrtRun {
            seed: c.seed,
            result,
            outcome: exec.outcome,
            contacts: exec.contacts,
            total_ms,
            rrt_ms: 1e3 * attempt.stats.rrt_time.as_secs_f64(),
            collision_checks: attempt.stats.collision_checks,
        });
    }
    Ok(out)
}

/// Every test scene asked in `mode` at `size` entries, one after the other on one thread.
fn ask(
    engine: &Engine,
    index: &Index,
    cfg: &SweepConfig,
    mode: Mode,
    size: u64,
    cases: &[TestCase],
) -> Result<Vec<Run>, EvalError> {
    let opts = QueryOptions {
        mode,
        k: cfg.k_at(size),
        max_swept_overlap: cfg.max_swept_overlap,
        ..QueryOptions::default()
    };
    let robot = engine.robot();
    let mut out = Vec::with_capacity(cases.len());
    for c in cases {
        let verify = VerifyOptions {
            seed: c.seed,
            deadline: cfg.verify_deadline,
            ..VerifyOptions::default()
        };
        let req = Request {
            map: &c.map,
            environment: Some(&c.environment),
            goal: c.goal,
            start: None,
        };
        let (answer, d) = engine.plan(index, &req, &opts, &verify)?;
        let r = &d.retrieval;
        let retrieval_ms = 1e3 * (r.smooth_time + r.select_time + r.score_time).as_secs_f64();
        let answer_ms = 1e3 * d.total_time.as_secs_f64();
        let run = match answer {
            Ok(p) => {
                let exec = execute_trajectory(&c.world, &p.trajectory)?;
                let last = p.trajectory.points.last().map_or(&[][..], |q| &q.positions);
                let (mm, deg) = end_error(robot, last, &c.goal)?;
                let detail = serde_json::to_value(p.provenance)
                    .ok()
                    .and_then(|v| v.as_str().map(str::to_string))
                    .unwrap_or_default();
                Run {
                    size,
                    mode,
                    seed: c.seed,
                    outcome: exec.outcome,
                    detail,
                    contacts: exec.contacts,
                    entry: p.entry,
                    similarity: p.similarity,
                    swept_overlap: p.swept_overlap,
                    answer_ms,
                    retrieval_ms,
                    end_error_mm: Some(mm),
                    end_error_deg: Some(deg),
                }
            }
            Err(f) => Run {
                size,
                mode,
                seed: c.seed,
                outcome: Outcome::NoUsableSample,
                detail: f.code().to_string(),
                contacts: String::new(),
                entry: None,
                similarity: None,
                swept_overlap: None,
                answer_ms,
                retrieval_ms,
                end_error_mm: None,
                end_error_deg: None,
            },
        };
        out.push(run);
    }
    Ok(out)
}

/// The row of one mode at one size.
pub fn row(size: u64, mode: Mode, runs: &[Run]) -> Row {
    let mut counts = [0; 4];
    let mut details = BTreeMap::new();
    for r in runs {
        if let Some(i) = Outcome::ALL.iter().position(|&o| o == r.outcome) {
            counts[i] += 1;
        }
        *details.entry(r.detail.clone()).or_insert(0) += 1;
    }
    Row {
        size,
        mode,
        k: None,
        counts,
        details,
        answer_ms: Stats::of(&runs.iter().map(|r| r.answer_ms).collect::<Vec<_>>()),
        retrieval_ms: Stats::of(&runs.iter().map(|r| r.retrieval_ms).collect::<Vec<_>>()),
    }
}
