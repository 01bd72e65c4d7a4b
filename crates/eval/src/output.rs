//! A sweep's files, and their sanity check.
//!
//! In the output directory, for a prefix `p` (`condition-1` by default):
//! - `p.csv` — one row per size and mode: the four outcome counts, the provenance of `verified`
//!   answers, answer and retrieval times, BiRRT's times and the speed-up;
//! - `p-runs.csv` — every run (size, mode, seed, outcome, detail, entry, similarity, swept overlap, times, end error, contacts);
//! - `p-birrt.csv` — BiRRT from scratch on every test scene;
//! - `p.json` — the settings, seeds, machine, database and BiRRT summary, and the rows;
//! - `p.md` — the tables for `docs/EVALUATION.md`;
//! - `p-{mode}.png` (outcomes against entries, Fig. 7) and `p-time.png` (see [`crate::plot`]).
//!
//! [`check`] reads the files back: every run classified once, every row adding up to the number
//! of test scenes, every size and mode present, the plots readable PNG files.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use retrieval::Mode;
use serde_json::{Value, json};

use crate::simulate::Outcome;
use crate::sweep::{Row, SweepResult};
use crate::{EvalError, Stats};

/// The provenance columns of the summary (mode `verified`; the other modes only `retrieved`).
const PROVENANCE: [&str; 4] = ["retrieved", "refined", "repaired", "planned"];

fn io(path: &Path, e: impl std::fmt::Display) -> EvalError {
    EvalError::Output {
        path: path.display().to_string(),
        message: e.to_string(),
    }
}

fn write(path: &Path, text: &str) -> Result<(), EvalError> {
    std::fs::write(path, text).map_err(|e| io(path, e))
}

/// A CSV field: no commas or line breaks in our values, but make sure.
fn field(s: &str) -> String {
    s.replace([',', '\n', '\r'], " ")
}

fn opt(v: Option<f64>) -> String {
    v.map_or(String::new(), |x| format!("{x:.4}"))
}

/// The speed-up of a mode against BiRRT: BiRRT's time over the answer's (means and medians).
pub fn speedup(birrt: &Stats, answer: &Stats) -> (f64, f64) {
    (birrt.mean / answer.mean, birrt.median / answer.median)
}

/// The failures of a row other than the provenances (`code:count;…`).
fn failures(row: &Row) -> String {
    row.details
        .iter()
        .filter(|(k, _)| !PROVENANCE.contains(&k.as_str()))
        .map(|(k, v)| format!("{k}:{v}"))
        .collect::<Vec<_>>()
        .join(";")
}

/// The header of the summary CSV.
pub const SUMMARY_HEADER: &str = "condition,size,mode,k,runs,success,bump_obstacle,bump_goal,no_usable_sample,success_rate,retrieved,refined,repaired,planned,failures,answer_ms_median,answer_ms_mean,answer_ms_p90,answer_ms_max,retrieval_ms_median,retrieval_ms_mean,birrt_ms_median,birrt_ms_mean,speedup_mean,speedup_median";

/// Writes every file of `result` into `dir` with `prefix`; `meta` (machine, command, commit) goes
/// into the JSON. Returns the paths written.
pub fn write_all(
    dir: &Path,
    prefix: &str,
    result: &SweepResult,
    meta: &Value,
) -> Result<Vec<PathBuf>, EvalError> {
    std::fs::create_dir_all(dir).map_err(|e| io(dir, e))?;
    let mut written = Vec::new();
    let c = &result.config.condition;
    // Summary.
    let mut s = String::from(SUMMARY_HEADER);
    s.push('\n');
    for r in &result.rows {
        let runs: usize = r.counts.iter().sum();
        let (sp_mean, sp_median) = speedup(&result.birrt_ms, &r.answer_ms);
        let _ = write!(
            s,
            "{c},{},{},{},{runs},{},{},{},{},{:.4}",
            r.size,
            r.mode.name(),
            r.k.map_or("all".to_string(), |k| k.to_string()),
            r.counts[0],
            r.counts[1],
            r.counts[2],
            r.counts[3],
            r.counts[0] as f64 / runs.max(1) as f64
        );
        for p in PROVENANCE {
            let _ = write!(s, ",{}", r.details.get(p).copied().unwrap_or(0));
        }
        let _ = writeln!(
            s,
            ",{},{:.4},{:.4},{:.4},{:.4},{:.4},{:.4},{:.4},{:.4},{:.1},{:.1}",
            field(&failures(r)),
            r.answer_ms.median,
            r.answer_ms.mean,
            r.answer_ms.p90,
            r.answer_ms.max,
            r.retrieval_ms.median,
            r.retrieval_ms.mean,
            result.birrt_ms.median,
            result.birrt_ms.mean,
            sp_mean,
            sp_median
        );
    }
    let p = dir.join(format!("{prefix}.csv"));
    write(&p, &s)?;
    written.push(p);
    // Runs.
    let mut s = String::from(
        "size,mode,seed,outcome,detail,entry,similarity,swept_overlap,answer_ms,retrieval_ms,end_error_mm,end_error_deg,contacts\n",
    );
    for r in &result.runs {
        let _ = writeln!(
            s,
            "{},{},{},{},{},{},{},{},{:.4},{:.4},{},{},{}",
            r.size,
            r.mode.name(),
            r.seed,
            r.outcome.name(),
            field(&r.detail),
            r.entry.map_or(String::new(), |e| e.to_string()),
            opt(r.similarity),
            r.swept_overlap.map_or(String::new(), |o| o.to_string()),
            r.answer_ms,
            r.retrieval_ms,
            opt(r.end_error_mm),
            opt(r.end_error_deg),
            field(&r.contacts)
        );
    }
    let p = dir.join(format!("{prefix}-runs.csv"));
    write(&p, &s)?;
    written.push(p);
    // BiRRT.
    let mut s = String::from("seed,result,outcome,total_ms,rrt_ms,collision_checks,contacts\n");
    for b in &result.birrt {
        let _ = writeln!(
            s,
            "{},{},{},{:.4},{:.4},{},{}",
            b.seed,
            b.result,
            b.outcome.name(),
            b.total_ms,
            b.rrt_ms,
            b.collision_checks,
            field(&b.contacts)
        );
    }
    let p = dir.join(format!("{prefix}-birrt.csv"));
    write(&p, &s)?;
    written.push(p);
    // JSON summary.
    let birrt_success = result
        .birrt
        .iter()
        .filter(|b| b.outcome == Outcome::Success)
        .count();
    let summary = json!({
        "meta": meta,
        "config": result.config,
        "run": result.run,
        "database": result.config.database(),
        "database_scenes_tried": result.database_scenes_tried,
        "database_build_s": result.database_build_s,
        "test_scenes": result.birrt.len(),
        "first_test_seed": result.config.test_seed,
        "last_test_seed": result.last_test_seed,
        "skipped_test_seeds": result.skipped_test_seeds,
        "birrt": {
            "success": birrt_success,
            "total_ms": result.birrt_ms,
            "solved_total_ms": result.birrt_solved_ms,
        },
        "rows": result.rows,
        "elapsed_s": result.elapsed_s,
    });
    let p = dir.join(format!("{prefix}.json"));
    write(
        &p,
        &serde_json::to_string_pretty(&summary).map_err(|e| io(&p, e))?,
    )?;
    written.push(p);
    // Markdown.
    let p = dir.join(format!("{prefix}.md"));
    write(&p, &markdown(result))?;
    written.push(p);
    // Plots.
    written.extend(crate::plot::draw_all(dir, prefix, result)?);
    Ok(written)
}

/// The tables of a sweep in Markdown: per mode, the outcomes against the number of entries; then
/// the times.
pub fn markdown(result: &SweepResult) -> String {
    let mut s = String::new();
    let c = &result.config.condition;
    let n = result.birrt.len();
    let modes: Vec<Mode> = result.config.modes.clone();
    for &mode in &modes {
        let _ = writeln!(
            s,
            "\n**Condition {c}, mode `{}`** ({n} test scenes per size)\n",
            mode.name()
        );
        let verified = mode == Mode::Verified;
        s.push_str("| entries | k | success | bump obstacle | bump goal | no usable sample |");
        if verified {
            s.push_str(" retrieved / refined / repaired / planned | unsolved |");
        }
        s.push('\n');
        s.push_str("|---:|---:|---:|---:|---:|---:|");
        if verified {
            s.push_str("---|---|");
        }
        s.push('\n');
        for r in result.rows.iter().filter(|r| r.mode == mode) {
            let _ = write!(
                s,
                "| {} | {} | {} ({:.1} %) | {} | {} | {} |",
                r.size,
                r.k.map_or("all".to_string(), |k| k.to_string()),
                r.counts[0],
                100.0 * r.counts[0] as f64 / n.max(1) as f64,
                r.counts[1],
                r.counts[2],
                r.counts[3]
            );
            if verified {
                let g = |k: &str| r.details.get(k).copied().unwrap_or(0);
                let f = failures(r);
                let _ = write!(
                    s,
                    " {} / {} / {} / {} | {} |",
                    g("retrieved"),
                    g("refined"),
                    g("repaired"),
                    g("planned"),
                    if f.is_empty() { "–".into() } else { f }
                );
            }
            s.push('\n');
        }
    }
    let _ = writeln!(
        s,
        "\n**Condition {c}, time per request** (milliseconds; BiRRT from scratch on the same {n} scenes: median {:.2}, mean {:.2}, p90 {:.2}, max {:.1}; speed-up = BiRRT's mean / the mode's mean)\n",
        result.birrt_ms.median, result.birrt_ms.mean, result.birrt_ms.p90, result.birrt_ms.max
    );
    s.push_str("| entries |");
    for m in &modes {
        let _ = write!(s, " `{}` median / mean | speed-up |", m.name());
    }
    s.push('\n');
    s.push_str("|---:|");
    for _ in &modes {
        s.push_str("---:|---:|");
    }
    s.push('\n');
    for &size in &result.config.sizes {
        let _ = write!(s, "| {size} |");
        for &m in &modes {
            if let Some(r) = result.rows.iter().find(|r| r.size == size && r.mode == m) {
                let (sp, _) = speedup(&result.birrt_ms, &r.answer_ms);
                let _ = write!(
                    s,
                    " {:.3} / {:.3} | {:.0}× |",
                    r.answer_ms.median, r.answer_ms.mean, sp
                );
            }
        }
        s.push('\n');
    }
    s
}

/// Reads the files of a sweep back and checks them: `sizes` × `modes` rows, each adding up to
/// `scenes` runs; every run classified once; BiRRT on every scene; the plots readable PNGs.
pub fn check(
    dir: &Path,
    prefix: &str,
    sizes: &[u64],
    modes: &[Mode],
    scenes: usize,
) -> Result<(), EvalError> {
    let fail = |m: String| Err(EvalError::Check(m));
    let read = |name: String| {
        let p = dir.join(&name);
        std::fs::read_to_string(&p).map_err(|e| io(&p, e))
    };
    // Summary rows.
    let text = read(format!("{prefix}.csv"))?;
    let mut lines = text.lines();
    if lines.next() != Some(SUMMARY_HEADER) {
        return fail(format!("{prefix}.csv: unexpected header"));
    }
    let mut seen = Vec::new();
    for (i, l) in lines.enumerate() {
        let f: Vec<&str> = l.split(',').collect();
        if f.len() != SUMMARY_HEADER.split(',').count() {
            return fail(format!("{prefix}.csv line {}: {} fields", i + 2, f.len()));
        }
        let num = |k: usize| {
            f[k].parse::<usize>().map_err(|_| {
                EvalError::Check(format!(
                    "{prefix}.csv line {}: `{}` is not a count",
                    i + 2,
                    f[k]
                ))
            })
        };
        let size: u64 = f[1]
            .parse()
            .map_err(|_| EvalError::Check(format!("{prefix}.csv line {}: size", i + 2)))?;
        let (runs, counts) = (num(4)?, [num(5)?, num(6)?, num(7)?, num(8)?]);
        if runs != scenes || counts.iter().sum::<usize>() != scenes {
            return fail(format!(
                "{prefix}.csv line {}: {} entries, mode {}: outcomes {counts:?} do not add up to {scenes}",
                i + 2,
                size,
                f[2]
            ));
        }
        seen.push((size, f[2].to_string()));
    }
    let want: Vec<(u64, String)> = sizes
        .iter()
        .flat_map(|&s| modes.iter().map(move |m| (s, m.name().to_string())))
        .collect();
    if seen != want {
        return fail(format!(
            "{prefix}.csv: rows {seen:?}, want every size and mode {want:?}"
        ));
    }
    // Runs: every (size, mode, seed) once, with a known outcome.
    let text = read(format!("{prefix}-runs.csv"))?;
    let mut keys = std::collections::BTreeSet::new();
    let names: Vec<&str> = Outcome::ALL.iter().map(|o| o.name()).collect();
    for (i, l) in text.lines().skip(1).enumerate() {
        let f: Vec<&str> = l.split(',').collect();
        if f.len() < 4 || !names.contains(&f[3]) {
            return fail(format!(
                "{prefix}-runs.csv line {}: unclassified run",
                i + 2
            ));
        }
        if !keys.insert((f[0].to_string(), f[1].to_string(), f[2].to_string())) {
            return fail(format!(
                "{prefix}-runs.csv line {}: run listed twice",
                i + 2
            ));
        }
    }
    if keys.len() != want.len() * scenes {
        return fail(format!(
            "{prefix}-runs.csv: {} runs, want {}",
            keys.len(),
            want.len() * scenes
        ));
    }
    // BiRRT: every scene once.
    let text = read(format!("{prefix}-birrt.csv"))?;
    let n = text.lines().skip(1).filter(|l| !l.is_empty()).count();
    if n != scenes {
        return fail(format!("{prefix}-birrt.csv: {n} scenes, want {scenes}"));
    }
    // Plots.
    let pngs = modes
        .iter()
        .map(|m| format!("{prefix}-{}.png", m.name()))
        .chain([format!("{prefix}-time.png")]);
    for name in pngs {
        let p = dir.join(&name);
        let bytes = std::fs::read(&p).map_err(|e| io(&p, e))?;
        let ok = bytes.len() > 24
            && bytes.starts_with(b"\x89PNG\r\n\x1a\n")
            && &bytes[12..16] == b"IHDR"
            && u32::from_be_bytes([bytes[16], bytes[17], bytes[18], bytes[19]]) > 0
            && u32::from_be_bytes([bytes[20], bytes[21], bytes[22], bytes[23]]) > 0;
        if !ok {
            return fail(format!("{name}: not a PNG image"));
        }
    }
    Ok(())
}
