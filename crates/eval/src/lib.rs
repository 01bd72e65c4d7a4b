//! The evaluation of the paper's Section VI, rerunnable: for a condition and a list of database
//! sizes, the success of the robot's operation against the amount of Action Data, the causes of
//! failure (Fig. 7), and the retrieval time against BiRRT planning from scratch — for each
//! retrieval mode (`paper`, `swept`, `verified`) side by side.
//!
//! One sweep ([`sweep::run`]):
//! 1. builds the condition's database with the ingest pipeline (`ingest::generate`, resumable) or
//!    reuses it; a database of `n` entries is the first `n` entries of the largest one, which is
//!    exactly what `generate --count n` builds (a run is defined by its seeds, see
//!    `ingest::generate`);
//! 2. draws the test scenes with their own seeds ([`testset`]);
//! 3. plans each test scene with BiRRT from scratch (the grasp planner), timed;
//! 4. grows one retrieval index to each size in turn and asks the engine in every mode;
//! 5. executes every returned trajectory in the simulator — a dense exact collision check against
//!    the test scene — and classifies it like Fig. 7 ([`simulate`]).
//!
//! [`output`] writes the CSV files, the JSON summary and the Markdown tables, and checks them;
//! [`plot`] draws the PNG plots. The binary `aad-eval` runs sweeps from the command line.
//!
//! **Architecture Invariant:** the evaluation only reads what the server would serve: the
//! database through `store`, the answers through `retrieval::Engine`. It never looks at a test
//! scene while building the database, and test seeds never overlap the database's.

pub mod goalgen;
pub mod output;
pub mod plot;
pub mod reach;
pub mod simulate;
pub mod sweep;
pub mod testset;

pub use simulate::{Execution, Outcome};
pub use sweep::{SweepConfig, SweepResult};

/// Errors of the evaluation.
#[derive(Debug, thiserror::Error)]
pub enum EvalError {
    /// A bad setting (sizes, counts, condition), naming it.
    #[error("{field}: {message}")]
    Invalid {
        /// The setting.
        field: String,
        /// What is wrong.
        message: String,
    },
    /// Building the database failed.
    #[error(transparent)]
    Ingest(#[from] ingest::generate::ServiceError),
    /// The database failed.
    #[error(transparent)]
    Store(#[from] store::StoreError),
    /// The scenario or a scene failed.
    #[error(transparent)]
    Scene(#[from] scene::SceneError),
    /// The robot model refused an input.
    #[error(transparent)]
    Robot(#[from] robot::RobotError),
    /// The retrieval engine refused a request.
    #[error(transparent)]
    Retrieval(#[from] retrieval::RetrievalError),
    /// The grasp planner refused a problem.
    #[error(transparent)]
    Planner(#[from] planner::GraspPlannerError),
    /// Writing or reading the output.
    #[error("{path}: {message}")]
    Output {
        /// The file.
        path: String,
        /// What went wrong.
        message: String,
    },
    /// The output does not pass its own sanity check.
    #[error("output check: {0}")]
    Check(String),
    /// A test-case generator found nothing within its bounds.
    #[error("{what}: none found in {attempts} attempts (seed {seed})")]
    Exhausted {
        /// What was sought.
        what: String,
        /// The seed it was sought with.
        seed: u64,
        /// How many attempts were made.
        attempts: usize,
    },
}

/// The robot's `home`, where every stored trajectory and every test request starts.
pub(crate) fn home(robot: &robot::Robot) -> Result<Vec<f64>, EvalError> {
    ingest::plan::home(robot).map_err(|e| EvalError::Invalid {
        field: "robot".into(),
        message: e.to_string(),
    })
}

/// The grasp planner's options with the scenario's pre-grasp stand-off (as the ingest plans).
pub(crate) fn grasp_options(sc: &scene::Scenario) -> planner::GraspOptions {
    planner::GraspOptions {
        pregrasp_distance: sc.grasp.pregrasp_distance,
        ..planner::GraspOptions::default()
    }
}

/// Parses a list of database sizes: comma-separated numbers or `first:last:step` ranges
/// (`100:1000:100,1500:7000:500`). The result is strictly increasing and positive.
pub fn parse_sizes(spec: &str) -> Result<Vec<u64>, EvalError> {
    let bad = |message: String| EvalError::Invalid {
        field: "sizes".into(),
        message,
    };
    let num = |s: &str| {
        s.trim()
            .replace('_', "")
            .parse::<u64>()
            .map_err(|_| bad(format!("`{s}` is not a whole number")))
    };
    let mut out: Vec<u64> = Vec::new();
    for part in spec.split(',').filter(|p| !p.trim().is_empty()) {
        let fields: Vec<&str> = part.split(':').collect();
        let values = match fields[..] {
            [one] => vec![num(one)?],
            [a, b, step] => {
                let (a, b, step) = (num(a)?, num(b)?, num(step)?);
                if step == 0 || b < a {
                    return Err(bad(format!(
                        "`{part}`: want first:last:step, last ≥ first, step > 0"
                    )));
                }
                (a..=b).step_by(step as usize).collect()
            }
            _ => return Err(bad(format!("`{part}`: want a number or first:last:step"))),
        };
        for v in values {
            if v == 0 {
                return Err(bad("a size must be positive".into()));
            }
            if out.last().is_some_and(|&l| v <= l) {
                return Err(bad(format!(
                    "sizes must increase ({v} after {})",
                    out[out.len() - 1]
                )));
            }
            out.push(v);
        }
    }
    if out.is_empty() {
        return Err(bad("no size given".into()));
    }
    Ok(out)
}

/// The paper's sizes (Section VI-A) for condition 1: 100 to 1,000 in steps of 100, then to 7,000
/// in steps of 500; for condition 2 (the paper: 1,000 to 100,000 in steps of 1,000) ours: 1,000 to
/// 5,000 in steps of 1,000, then to 100,000 in steps of 5,000 — dense where the curve bends.
pub fn paper_sizes(condition: &str) -> Option<&'static str> {
    match condition {
        "1" => Some("100:1000:100,1500:7000:500"),
        "2" => Some("1000:5000:1000,10000:100000:5000"),
        _ => None,
    }
}

/// The quick variant's sizes (CI: a few minutes in a debug build).
pub fn quick_sizes(condition: &str) -> Option<&'static str> {
    match condition {
        "1" => Some("10,20,40"),
        "2" => Some("20,40,80"),
        _ => None,
    }
}

/// The statistics of a sample: n, median, mean, p90, max (NaN when empty).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Stats {
    /// Sample size.
    pub n: usize,
    /// Median.
    pub median: f64,
    /// Mean.
    pub mean: f64,
    /// 90th percentile (nearest rank).
    pub p90: f64,
    /// Largest value.
    pub max: f64,
}

impl Stats {
    /// The statistics of `values`.
    pub fn of(values: &[f64]) -> Stats {
        let mut v: Vec<f64> = values.iter().copied().filter(|x| x.is_finite()).collect();
        v.sort_by(f64::total_cmp);
        let n = v.len();
        if n == 0 {
            return Stats {
                n,
                median: f64::NAN,
                mean: f64::NAN,
                p90: f64::NAN,
                max: f64::NAN,
            };
        }
        let rank = |p: f64| v[((p * n as f64).ceil() as usize).clamp(1, n) - 1];
        let median = if n % 2 == 1 {
            v[n / 2]
        } else {
            0.5 * (v[n / 2 - 1] + v[n / 2])
        };
        Stats {
            n,
            median,
            mean: v.iter().sum::<f64>() / n as f64,
            p90: rank(0.9),
            max: v[n - 1],
        }
    }
}
