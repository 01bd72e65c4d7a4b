//! The allowed-collision matrix (ACM): link pairs that are never tested.
//!
//! Computed by sampling, as MoveIt's setup assistant does: a pair is allowed when the links are
//! *adjacent* (joined by a joint, possibly through links without geometry), when it is in collision
//! in *every* sampled configuration (*always*, e.g. overlapping housings), or when it collided in
//! *none* of them (*never*: the kinematics keeps them apart). Every other pair is tested by the
//! checker. When a *named* primitive of one link is in collision with the other link in every
//! sample (a motor housing seated in its socket), only that primitive is allowed against that link
//! (or only that primitive pair, when both are named) and the rest of the two links is still
//! tested; likewise a pair of named primitives that never collided is allowed even where their
//! links do collide through other primitives. Samples draw every joint of the robot uniformly within its limits, so the matrix holds
//! for any fixed pose of the joints outside the planning group.
//!
//! The result is stored as TOML under `assets/hiro/` and regenerated with
//! `cargo run --release -p robot-cli -- acm` (see the file's header for the exact arguments).

use std::collections::BTreeMap;
use std::path::Path;

use nalgebra::Point3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::error::{Result, RobotError};
use crate::math::{Iso, parry_shape, to_parry};
use crate::model::{Geometry, RobotModel};

/// Why a pair is allowed to collide.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Reason {
    /// Joined by a joint.
    Adjacent,
    /// In collision in every sample.
    Always,
    /// In collision in no sample.
    Never,
    /// In contact at the fixed pose, on two links no group joint can move apart: the contact can
    /// never change, so checking it decides nothing. Only for a robot of other geometry (its
    /// convex parts fill a socket another link sits in, as HIRO's chest hull does around the
    /// shoulders); never in a committed matrix.
    #[serde(rename = "fixed_pose")]
    FixedPose,
}

/// One allowed pair in the file.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AllowedPair {
    /// First link (the smaller name).
    pub a: String,
    /// Second link.
    pub b: String,
    /// The named primitive of `a`, when only that primitive of `a` is allowed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub a_part: Option<String>,
    /// The named primitive of `b`, when only that primitive of `b` is allowed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub b_part: Option<String>,
    /// Why.
    pub reason: Reason,
}

/// The file format.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AcmFile {
    /// The robot name from the URDF.
    pub robot: String,
    /// How many random configurations were sampled.
    pub samples: usize,
    /// The seed of the sampler.
    pub seed: u64,
    /// Allowed pairs, sorted.
    pub allowed: Vec<AllowedPair>,
}

/// The allowed-collision matrix.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Acm {
    pairs: BTreeMap<(Part, Part), Reason>,
    samples: usize,
    seed: u64,
}

/// Statistics of a generation run.
#[derive(Clone, Debug, Default, Serialize)]
pub struct AcmReport {
    /// Link pairs considered (both with geometry).
    pub pairs: usize,
    /// Pairs allowed as adjacent.
    pub adjacent: usize,
    /// Pairs allowed because they always collide.
    pub always: usize,
    /// Named primitive pairs allowed because they always collide (their links are still checked).
    pub always_parts: usize,
    /// Pairs allowed because they never collided.
    pub never: usize,
    /// Named primitive pairs allowed because they never collided (their links are still checked).
    pub never_parts: usize,
    /// Pairs left for the checker, with the fraction of samples in which the two links touched
    /// (counting primitive pairs that are allowed on their own).
    pub checked: Vec<(String, String, f64)>,
}

/// A link, or one named primitive of a link.
type Part = (String, Option<String>);

fn key(a: &str, ap: Option<&str>, b: &str, bp: Option<&str>) -> (Part, Part) {
    let pa = (a.to_string(), ap.map(str::to_string));
    let pb = (b.to_string(), bp.map(str::to_string));
    if pa <= pb { (pa, pb) } else { (pb, pa) }
}

impl Acm {
    /// An empty matrix: every pair is tested.
    pub fn empty() -> Self {
        Acm::default()
    }

    /// Whether collisions between links `a` and `b` are allowed as a whole (never tested).
    pub fn allows(&self, a: &str, b: &str) -> bool {
        self.pairs.contains_key(&key(a, None, b, None))
    }

    /// Whether the primitive `ap` of link `a` may touch the primitive `bp` of link `b`: the link
    /// pair is allowed, or one named primitive against the other link, or this named pair.
    pub fn allows_parts(&self, a: &str, ap: Option<&str>, b: &str, bp: Option<&str>) -> bool {
        self.allows(a, b)
            || (ap.is_some() && self.pairs.contains_key(&key(a, ap, b, None)))
            || (bp.is_some() && self.pairs.contains_key(&key(a, None, b, bp)))
            || (ap.is_some() && bp.is_some() && self.pairs.contains_key(&key(a, ap, b, bp)))
    }

    /// Allows the link pair `a`–`b` as a whole.
    pub fn allow(&mut self, a: &str, b: &str, reason: Reason) {
        self.pairs.insert(key(a, None, b, None), reason);
    }

    /// The reason a link pair is allowed as a whole, if it is.
    pub fn reason(&self, a: &str, b: &str) -> Option<Reason> {
        self.pairs.get(&key(a, None, b, None)).copied()
    }

    /// The allowed pairs: `((link, part), (link, part), reason)`.
    pub fn entries(&self) -> impl Iterator<Item = (&Part, &Part, Reason)> {
        self.pairs.iter().map(|((a, b), r)| (a, b, *r))
    }

    /// Number of allowed pairs.
    pub fn len(&self) -> usize {
        self.pairs.len()
    }

    /// Whether no pair is allowed.
    pub fn is_empty(&self) -> bool {
        self.pairs.is_empty()
    }

    /// Samples and seed the matrix was generated with.
    pub fn provenance(&self) -> (usize, u64) {
        (self.samples, self.seed)
    }

    /// Reads a matrix file.
    pub fn from_file(path: &Path) -> Result<Self> {
        let text = std::fs::read_to_string(path).map_err(|source| RobotError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        let file: AcmFile = toml::from_str(&text).map_err(|e| RobotError::Config {
            path: path.to_path_buf(),
            message: e.to_string(),
        })?;
        let mut pairs = BTreeMap::new();
        for p in file.allowed {
            pairs.insert(
                key(&p.a, p.a_part.as_deref(), &p.b, p.b_part.as_deref()),
                p.reason,
            );
        }
        Ok(Acm {
            pairs,
            samples: file.samples,
            seed: file.seed,
        })
    }

    /// Serialises the matrix (with a header that says how to regenerate it).
    pub fn to_toml(&self, robot: &str) -> String {
        let file = AcmFile {
            robot: robot.to_string(),
            samples: self.samples,
            seed: self.seed,
            allowed: self
                .pairs
                .iter()
                .map(|((a, b), r)| AllowedPair {
                    a: a.0.clone(),
                    b: b.0.clone(),
                    a_part: a.1.clone(),
                    b_part: b.1.clone(),
                    reason: *r,
                })
                .collect(),
        };
        let body = toml::to_string(&file).unwrap_or_default();
        format!(
            "# Allowed-collision matrix, generated by sampling. Do not edit by hand; regenerate with\n\
             #   cargo run --release -p robot-cli -- acm --samples {} --seed {} --write\n\
             # reasons: adjacent (joined by a joint), always (in collision in every sample),\n\
             # never (in collision in no sample).\n{body}",
            self.samples, self.seed
        )
    }

    /// Checks that every link and named primitive the matrix names exists in `model`.
    pub fn validate(&self, model: &RobotModel) -> Result<()> {
        for (a, b) in self.pairs.keys() {
            for (link, part) in [a, b] {
                let l = model.link_id(link)?;
                if let Some(part) = part {
                    let geometry = &model.links()[l];
                    let found = geometry.collision.iter().chain(&geometry.refined).any(
                        |g| matches!(g, Geometry::Primitive { name: Some(n), .. } if n == part),
                    );
                    if !found {
                        return Err(RobotError::Model(format!(
                            "allowed-collision matrix names primitive `{part}` of link `{link}`, which has none of that name"
                        )));
                    }
                }
            }
        }
        Ok(())
    }

    /// Generates the matrix for `model` from `samples` random configurations drawn with `seed`.
    /// Deterministic: the same model, count and seed give the same matrix.
    ///
    /// A model with a refined level ([`RobotModel::refined_view`]) gets the entries of both
    /// levels, each sampled on its own (the same configurations): the refined parts' names differ
    /// from the first level's, and a link pair allowed on one level is allowed on both (the
    /// first level's reason kept) — a pair the check skips on either level can never be
    /// confirmed by both. Refined primitive pairs never seen colliding stay checked (they
    /// would be most of the matrix). A refined-level "always" entry that names a first-level
    /// primitive of a link without a refined level (that link's primitives are the same on both
    /// levels) allows that primitive on the first level too: the refined level could never
    /// confirm a contact through it. The report is the first level's.
    pub fn generate(model: &RobotModel, samples: usize, seed: u64) -> Result<(Acm, AcmReport)> {
        let (mut acm, report) = Self::generate_level(model, samples, seed)?;
        if let Some(view) = model.refined_view() {
            let (refined, _) = Self::generate_level(&view, samples, seed)?;
            for (k, r) in refined.pairs {
                // A refined pair never seen colliding is left checked: such pairs would be most
                // of the file (hundreds of small boxes), and the refined level is only checked
                // where the first level touches.
                if r == Reason::Never && (k.0.1.is_some() || k.1.1.is_some()) {
                    continue;
                }
                acm.pairs.entry(k).or_insert(r);
            }
        }
        Ok((acm, report))
    }

    fn generate_level(model: &RobotModel, samples: usize, seed: u64) -> Result<(Acm, AcmReport)> {
        struct Col {
            name: Option<String>,
            origin: Iso,
            shape: parry3d::shape::SharedShape,
            radius: f64,
        }
        let links = model.links();
        let mut cols: Vec<Vec<Col>> = Vec::with_capacity(links.len());
        for link in links {
            let mut v = Vec::new();
            for g in &link.collision {
                match g {
                    Geometry::Primitive {
                        name,
                        origin,
                        shape,
                    } => {
                        let (s, corr) = parry_shape(shape);
                        v.push(Col {
                            name: name.clone(),
                            origin: origin * corr,
                            shape: s,
                            radius: shape.bounding_radius(),
                        });
                    }
                    Geometry::Mesh { parts, .. } if parts.is_empty() => {
                        return Err(RobotError::MeshCollision(link.name.clone()));
                    }
                    Geometry::Mesh { origin, parts, .. } => {
                        for part in parts {
                            let (at, shape, radius) =
                                crate::math::convex_part_collider(part, &link.name)?;
                            v.push(Col {
                                name: None,
                                origin: origin * at,
                                shape,
                                radius,
                            });
                        }
                    }
                }
            }
            cols.push(v);
        }
        // Adjacency: the nearest ancestor link with geometry.
        let geometric_parent = |mut l: usize| -> Option<usize> {
            loop {
                let j = links[l].parent_joint?;
                l = model.joints()[j].parent;
                if !cols[l].is_empty() {
                    return Some(l);
                }
            }
        };
        let mut pairs = BTreeMap::new();
        let mut report = AcmReport::default();
        let mut candidates = Vec::new();
        for a in 0..links.len() {
            if cols[a].is_empty() {
                continue;
            }
            for b in a + 1..links.len() {
                if cols[b].is_empty() {
                    continue;
                }
                report.pairs += 1;
                if geometric_parent(a) == Some(b) || geometric_parent(b) == Some(a) {
                    pairs.insert(
                        key(&links[a].name, None, &links[b].name, None),
                        Reason::Adjacent,
                    );
                    report.adjacent += 1;
                } else {
                    candidates.push((a, b));
                }
            }
        }
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        // Per candidate: samples in which the links collided; per primitive pair (row-major); per
        // primitive of `a` against link `b` and of `b` against link `a`.
        let mut link_counts = vec![0usize; candidates.len()];
        let mut prim_counts: Vec<Vec<usize>> = candidates
            .iter()
            .map(|&(a, b)| vec![0; cols[a].len() * cols[b].len()])
            .collect();
        let mut a_counts: Vec<Vec<usize>> = candidates
            .iter()
            .map(|&(a, _)| vec![0; cols[a].len()])
            .collect();
        let mut b_counts: Vec<Vec<usize>> = candidates
            .iter()
            .map(|&(_, b)| vec![0; cols[b].len()])
            .collect();
        let mut hits: Vec<bool> = Vec::new();
        let mut vars = vec![0.0; model.variables().len()];
        let mut poses = vec![Iso::identity(); links.len()];
        let mut world: Vec<Vec<(Iso, Point3<f64>)>> =
            cols.iter().map(|c| Vec::with_capacity(c.len())).collect();
        // Each link's bounding sphere in its frame (about the mean of its primitives' centres):
        // a link pair whose spheres are apart has no primitive pair in contact in that sample.
        let link_spheres: Vec<(Point3<f64>, f64)> = cols
            .iter()
            .map(|c| {
                if c.is_empty() {
                    return (Point3::origin(), 0.0);
                }
                let centre = c
                    .iter()
                    .map(|x| x.origin.translation.vector)
                    .sum::<nalgebra::Vector3<f64>>()
                    / c.len() as f64;
                let r = c
                    .iter()
                    .map(|x| (x.origin.translation.vector - centre).norm() + x.radius)
                    .fold(0.0, f64::max);
                (Point3::from(centre), r)
            })
            .collect();
        let mut near_b: Vec<usize> = Vec::new();
        for _ in 0..samples {
            for (v, &j) in vars.iter_mut().zip(model.variables()) {
                let l = model.joints()[j].limits;
                let (lo, hi) = if l.lower.is_finite() {
                    (l.lower, l.upper)
                } else {
                    (-std::f64::consts::PI, std::f64::consts::PI)
                };
                *v = if hi > lo {
                    rng.random_range(lo..=hi)
                } else {
                    lo
                };
            }
            model.link_poses_into(&vars, &mut poses);
            for (l, w) in world.iter_mut().enumerate() {
                w.clear();
                for c in &cols[l] {
                    let p = poses[l] * c.origin;
                    w.push((p, Point3::from(p.translation.vector)));
                }
            }
            for (ci, &(a, b)) in candidates.iter().enumerate() {
                let ((ca, ra), (cb, rb)) = (link_spheres[a], link_spheres[b]);
                if ((poses[a] * ca) - (poses[b] * cb)).norm() > ra + rb {
                    continue;
                }
                let nb = cols[b].len();
                hits.clear();
                hits.resize(cols[a].len() * nb, false);
                let mut any = false;
                // Only the primitives that reach the other link's sphere.
                let (wa, wb) = (poses[a] * ca, poses[b] * cb);
                near_b.clear();
                near_b.extend(
                    (0..nb).filter(|&ib| (world[b][ib].1 - wa).norm() <= ra + cols[b][ib].radius),
                );
                for (ia, (ca, (pa, ctr_a))) in cols[a].iter().zip(&world[a]).enumerate() {
                    if (ctr_a - wb).norm() > rb + ca.radius {
                        continue;
                    }
                    for &ib in &near_b {
                        let (cb, (pb, ctr_b)) = (&cols[b][ib], &world[b][ib]);
                        let hit = (ctr_a - ctr_b).norm() <= ca.radius + cb.radius
                            && parry3d::query::intersection_test(
                                &to_parry(pa),
                                ca.shape.as_ref(),
                                &to_parry(pb),
                                cb.shape.as_ref(),
                            )
                            .unwrap_or(true);
                        if hit {
                            hits[ia * nb + ib] = true;
                            prim_counts[ci][ia * nb + ib] += 1;
                            any = true;
                        }
                    }
                }
                if any {
                    link_counts[ci] += 1;
                    for ia in 0..cols[a].len() {
                        if hits[ia * nb..(ia + 1) * nb].iter().any(|&h| h) {
                            a_counts[ci][ia] += 1;
                        }
                    }
                    for ib in 0..nb {
                        if (0..cols[a].len()).any(|ia| hits[ia * nb + ib]) {
                            b_counts[ci][ib] += 1;
                        }
                    }
                }
            }
        }
        for (ci, &(a, b)) in candidates.iter().enumerate() {
            let (n, per_prim) = (link_counts[ci], &prim_counts[ci]);
            let (an, bn) = (&links[a].name, &links[b].name);
            if n == 0 {
                pairs.insert(key(an, None, bn, None), Reason::Never);
                report.never += 1;
                continue;
            }
            let mut whole_link = false;
            let mut parts = Vec::new();
            // A named primitive that touches the other link in every sample. When two such
            // primitives always touch each other (housing in socket), only the smaller one is
            // allowed against the other link, so that the larger stays checked.
            let nb = cols[b].len();
            let always = |ia: usize, ib: usize| per_prim[ia * nb + ib] == samples;
            let a_side: Vec<usize> = (0..cols[a].len())
                .filter(|&i| cols[a][i].name.is_some() && a_counts[ci][i] == samples)
                .collect();
            let b_side: Vec<usize> = (0..nb)
                .filter(|&i| cols[b][i].name.is_some() && b_counts[ci][i] == samples)
                .collect();
            for &ia in &a_side {
                let beaten = b_side
                    .iter()
                    .any(|&ib| always(ia, ib) && cols[b][ib].radius < cols[a][ia].radius);
                if !beaten {
                    parts.push(key(an, cols[a][ia].name.as_deref(), bn, None));
                }
            }
            for &ib in &b_side {
                let beaten = a_side
                    .iter()
                    .any(|&ia| always(ia, ib) && cols[a][ia].radius <= cols[b][ib].radius);
                if !beaten {
                    parts.push(key(an, None, bn, cols[b][ib].name.as_deref()));
                }
            }
            for (ia, ca) in cols[a].iter().enumerate() {
                for (ib, cb) in cols[b].iter().enumerate() {
                    let covered = parts.iter().any(|((la, pa), (lb, pb))| {
                        let side = |l: &String, p: &Option<String>, link: &str, c: &Col| {
                            l == link && (p.is_none() || p == &c.name)
                        };
                        (side(la, pa, an, ca) && side(lb, pb, bn, cb))
                            || (side(la, pa, bn, cb) && side(lb, pb, an, ca))
                    });
                    if per_prim[ia * cols[b].len() + ib] != samples || covered {
                        continue;
                    }
                    match (&ca.name, &cb.name) {
                        (Some(pa), Some(pb)) => parts.push(key(an, Some(pa), bn, Some(pb))),
                        // An unnamed primitive pair that always collides: allow the whole pair.
                        _ => whole_link = true,
                    }
                }
            }
            // Colliding in every sample with no single named pair to blame: allow the link pair.
            whole_link |= n == samples && parts.is_empty();
            if whole_link {
                pairs.insert(key(an, None, bn, None), Reason::Always);
                report.always += 1;
                continue;
            }
            for p in parts {
                report.always_parts += 1;
                pairs.insert(p, Reason::Always);
            }
            // Named primitive pairs of two links that do collide, but never through these two.
            for (ia, ca) in cols[a].iter().enumerate() {
                for (ib, cb) in cols[b].iter().enumerate() {
                    if let (Some(pa), Some(pb), 0) = (&ca.name, &cb.name, per_prim[ia * nb + ib]) {
                        pairs.insert(key(an, Some(pa), bn, Some(pb)), Reason::Never);
                        report.never_parts += 1;
                    }
                }
            }
            let (ka, kb) = if an <= bn {
                (an.clone(), bn.clone())
            } else {
                (bn.clone(), an.clone())
            };
            report.checked.push((ka, kb, n as f64 / samples as f64));
        }
        Ok((
            Acm {
                pairs,
                samples,
                seed,
            },
            report,
        ))
    }
}
