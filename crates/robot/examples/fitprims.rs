//! Development aid: fits collision boxes to the reference HIRO meshes (`../shared`) and, with
//! `--write`, puts them into `assets/hiro/hiro.urdf` (only the resulting numbers would be
//! committed: sizes and offsets we measured, nothing of the meshes themselves). Not adopted yet:
//! see "How conservative is it?" in `assets/hiro/README.md` for what it gave.
//!
//! Run: `cargo run --release -p robot --example fitprims -- [--write] [--min-gain CM3]
//! [--max-boxes N] [--samples N] [--rounds N]`.
//!
//! Stage 1, by volume: a link's bounding box is cut into cells (a k-d tree, greedily: the cell
//! whose best cut — 15 positions along each axis — removes the most box volume first) until no
//! cut removes `--min-gain` (1 cm³) or the link has `--max-boxes` (16). A cell's box is the
//! bounding box of the solid inside it: of the triangles clipped to the cell and of the cell's
//! corners inside the solid (ray parity). The boundary of solid ∩ cell is the clipped surface
//! plus the cell faces inside the solid, whose own boundary ends at surface crossings or
//! corners; so the union of the boxes encloses the whole solid, not only its vertices, and a
//! concave part (the chest's shoulder sockets) is carved out instead of filled. That holds for
//! a closed mesh; the HIRO meshes are not closed (three skewed rays disagree on parity for about
//! half of the points in a link's box, and the generalised winding number is not near 0 or 1
//! either), so "inside" is taken as "any of three rays says so" and `--surface-only` leaves the
//! corners out (boxes enclose the surface).
//!
//! Stage 2, by counterexample: `--samples` (3,000) configurations of the group (seed 11, not the
//! meshstats seed; the other joints at robot.toml's fixed pose) with the mesh contacts of every
//! non-adjacent link pair computed once. Each round, box pairs that touch where the two links'
//! meshes do not blame their larger box; the 48 most blamed cells are cut again (by their best
//! volume cut), up to 64 boxes per link (the checker's masks). Boxes are rounded outwards to
//! 0.1 mm.
//!
//! `--only A,B` refits these links and leaves the others' primitives as they are;
//! `--keep-housing` keeps an upper arm's first primitive (the padded shoulder-housing cylinder,
//! allowed against the chest) and fits boxes to its solid below z = -0.09 only. To try geometry
//! without touching the repository, copy `assets/` and set `AAD_ASSETS_DIR` (meshstats and
//! `aad-robot acm --write` read it too).

#![allow(clippy::unwrap_used)]

#[path = "common/reference.rs"]
mod reference;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let value = |flag: &str, default: f64| -> f64 {
        args.iter()
            .position(|a| a == flag)
            .map(|i| args[i + 1].parse().unwrap())
            .unwrap_or(default)
    };
    let write = args.iter().any(|a| a == "--write");
    // `--surface-only`: boxes enclose the clipped surface, not the cell corners inside it.
    let surface_only = args.iter().any(|a| a == "--surface-only");
    let min_gain = value("--min-gain", 1.0) * 1e-6;
    let max_boxes = value("--max-boxes", 16.0) as usize;
    let samples = value("--samples", 3000.0) as usize;
    let rounds = value("--rounds", 40.0) as usize;
    let urdf = reference::urdf();
    if !urdf.exists() {
        eprintln!("fitprims: {} is absent; nothing to fit", urdf.display());
        std::process::exit(2);
    }
    let reference = robot::model::RobotModel::from_urdf_file(&urdf).unwrap();
    let ours_path = reference::assets().join("hiro/hiro.urdf");
    let mut text = std::fs::read_to_string(&ours_path).unwrap();
    let config =
        robot::robot::RobotConfig::from_file(&reference::assets().join("hiro/robot.toml")).unwrap();
    let model = &reference;
    let links = model.links();
    // Stage 1: every link by volume.
    let tris: Vec<Option<Vec<[[f64; 3]; 3]>>> = links
        .iter()
        .map(|l| reference::link_triangles(model, &l.name))
        .collect();
    let solids: Vec<Option<Solid>> = tris
        .iter()
        .map(|t| {
            t.as_ref().map(|t| Solid {
                tris: t,
                corners: !surface_only,
            })
        })
        .collect();
    // `--only A,B`: refit these links and leave the others' primitives as they are.
    let only: Option<Vec<String>> = args
        .iter()
        .position(|a| a == "--only")
        .map(|i| args[i + 1].split(',').map(str::to_string).collect());
    // `--keep-housing`: an upper arm keeps its first primitive (the shoulder housing, allowed
    // against the chest) and gets boxes for its solid below the housing only.
    let keep_housing = args.iter().any(|a| a == "--keep-housing");
    let housing = |name: &str| keep_housing && name.ends_with("ARM_JOINT1_Link");
    let mut cells: Vec<Vec<Cell>> = solids
        .iter()
        .zip(links)
        .map(|(s, link)| match s {
            Some(s) if only.as_ref().is_none_or(|o| o.contains(&link.name)) => {
                let below = housing(&link.name).then_some(HOUSING_Z);
                fit(s, min_gain, max_boxes, below)
            }
            _ => Vec::new(),
        })
        .collect();
    // Stage 2: more boxes where boxes touch and the meshes do not.
    // (The samples' mesh contacts are the expensive part: only computed when refining.)
    let refiner = (rounds > 0).then(|| Refiner::new(model, &config, &tris, samples));
    for round in 0..rounds {
        let Some(refiner) = &refiner else { break };
        let report = refiner.false_contacts(&cells);
        let n: usize = cells.iter().map(Vec::len).sum();
        println!(
            "round {round}: {n} boxes, {} of {} samples with a box contact the meshes do not have",
            report.configs, samples
        );
        let mut blamed: Vec<((usize, usize), usize)> = report.blame.into_iter().collect();
        blamed.sort_by_key(|b| std::cmp::Reverse(b.1));
        // Split the most blamed cells, highest index first so that the others keep theirs.
        let mut chosen: Vec<(usize, usize)> = blamed
            .into_iter()
            .take(SPLITS_PER_ROUND)
            .map(|b| b.0)
            .filter(|&(l, _)| cells[l].len() < MAX_BOXES_PER_LINK)
            .collect();
        chosen.sort_by_key(|&(l, c)| std::cmp::Reverse((l, c)));
        let mut split = 0;
        for (l, c) in chosen {
            if cells[l].len() < MAX_BOXES_PER_LINK
                && refine(solids[l].as_ref().unwrap(), &mut cells[l], c)
            {
                split += 1;
            }
        }
        if split == 0 {
            break;
        }
    }
    let mut total = 0;
    for (l, link) in links.iter().enumerate() {
        if cells[l].is_empty() {
            continue;
        }
        let boxes: Vec<Bx> = cells[l]
            .iter()
            .filter_map(|c| c.bx.clone())
            .map(rounded)
            .collect();
        let vol: f64 = boxes.iter().map(Bx::volume).sum();
        println!(
            "{:20} {:3} boxes, {:8.1} cm³",
            link.name,
            boxes.len(),
            vol * 1e6
        );
        total += boxes.len();
        let mut xml = String::new();
        let first = usize::from(housing(&link.name));
        if first == 1 {
            xml.push_str(&first_collision(&text, &link.name));
        }
        for (k, b) in boxes.iter().enumerate() {
            let k = k + first;
            let c: Vec<String> = (0..3).map(|i| fmt((b.lo[i] + b.hi[i]) / 2.0)).collect();
            let s: Vec<String> = (0..3).map(|i| fmt(b.hi[i] - b.lo[i])).collect();
            xml.push_str(&format!(
                "    <collision name=\"part{k}\">\n      <origin xyz=\"{}\" rpy=\"0 0 0\"/>\n      \
                 <geometry><box size=\"{}\"/></geometry>\n    </collision>\n",
                c.join(" "),
                s.join(" ")
            ));
        }
        text = replace_collisions(&text, &link.name, &xml);
    }
    println!("{total} boxes in all");
    if write {
        std::fs::write(&ours_path, text).unwrap();
        println!("wrote {}", ours_path.display());
    }
}

/// Where an upper arm's shoulder housing ends (`--keep-housing`), in its link frame.
const HOUSING_Z: f64 = -0.09;

/// The first `<collision>` element of `<link name="link">`, as it is written.
fn first_collision(text: &str, link: &str) -> String {
    let head = format!("<link name=\"{link}\">");
    let start = text.find(&head).unwrap();
    let i = start + text[start..].find("    <collision").unwrap();
    let j = i + text[i..].find("</collision>").unwrap() + "</collision>".len();
    format!("{}\n", &text[i..j])
}

/// Cells split per refinement round, and the most boxes a link may have (the checker's masks
/// hold 64).
const SPLITS_PER_ROUND: usize = 48;
const MAX_BOXES_PER_LINK: usize = 64;

/// A box rounded outwards to 0.1 mm, at least 0.1 mm thick.
fn rounded(b: Bx) -> Bx {
    let lo = b.lo.map(|v| (v * 1e4).floor() / 1e4);
    let hi = b.hi.map(|v| (v * 1e4).ceil() / 1e4);
    let hi: [f64; 3] = std::array::from_fn(|i| hi[i].max(lo[i] + 1e-4));
    Bx { lo, hi }
}

/// Samples of the planning group (the other joints at robot.toml's fixed pose, seed 11: not the
/// meshstats seed) and the mesh contacts of every link pair, computed once.
struct Refiner {
    /// Per sample: link poses.
    poses: Vec<Vec<robot::math::Iso>>,
    /// Link pairs with geometry that are not adjacent; `true` when rigid (one relative pose:
    /// sample 0 only).
    pairs: Vec<(usize, usize, bool)>,
    /// Per sample and pair: the meshes intersect.
    mesh_hit: Vec<Vec<bool>>,
}

struct FalseContacts {
    configs: usize,
    blame: std::collections::BTreeMap<(usize, usize), usize>,
}

fn cuboid_at(
    p: &robot::math::Iso,
    b: &Bx,
) -> (parry3d::math::Isometry<f32>, parry3d::shape::Cuboid) {
    let h = [0, 1, 2].map(|i| ((b.hi[i] - b.lo[i]) / 2.0) as f32);
    let c = nalgebra::Vector3::new(
        (b.lo[0] + b.hi[0]) / 2.0,
        (b.lo[1] + b.hi[1]) / 2.0,
        (b.lo[2] + b.hi[2]) / 2.0,
    );
    (
        robot::math::to_parry(&(p * nalgebra::Translation3::from(c))),
        parry3d::shape::Cuboid::new(parry3d::math::Vector::new(h[0], h[1], h[2])),
    )
}

fn touch(pa: &robot::math::Iso, a: &Bx, pb: &robot::math::Iso, b: &Bx) -> bool {
    let ((ia, sa), (ib, sb)) = (cuboid_at(pa, a), cuboid_at(pb, b));
    ((ia.translation.vector - ib.translation.vector).norm() as f64) <= a.radius() + b.radius()
        && parry3d::query::intersection_test(&ia, &sa, &ib, &sb).unwrap_or(true)
}

impl Refiner {
    fn new(
        model: &robot::model::RobotModel,
        config: &robot::robot::RobotConfig,
        tris: &[Option<Vec<[[f64; 3]; 3]>>],
        samples: usize,
    ) -> Refiner {
        use rand::{Rng, SeedableRng};
        let links = model.links();
        let joints = model.joints();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        let vars_at = |rng: &mut rand_chacha::ChaCha8Rng| -> Vec<f64> {
            model
                .variables()
                .iter()
                .map(|&j| {
                    let jt = &joints[j];
                    if config.group.joints.contains(&jt.name) {
                        rng.random_range(jt.limits.lower..=jt.limits.upper)
                    } else {
                        config.fixed_pose.get(&jt.name).copied().unwrap_or(0.0)
                    }
                })
                .collect()
        };
        let poses_of = |v: &[f64]| {
            let mut p = vec![robot::math::Iso::identity(); links.len()];
            model.link_poses_into(v, &mut p);
            p
        };
        let poses: Vec<Vec<robot::math::Iso>> =
            (0..samples).map(|_| poses_of(&vars_at(&mut rng))).collect();
        let parent = |l: usize| links[l].parent_joint.map(|j| joints[j].parent);
        let mut pairs = Vec::new();
        for a in 0..links.len() {
            for b in a + 1..links.len() {
                if tris[a].is_none()
                    || tris[b].is_none()
                    || parent(a) == Some(b)
                    || parent(b) == Some(a)
                {
                    continue;
                }
                let rel = |p: &[robot::math::Iso]| (p[a].inverse() * p[b]).to_homogeneous();
                let rigid = (1..poses.len().min(20))
                    .all(|k| (rel(&poses[k]) - rel(&poses[0])).norm() < 1e-9);
                pairs.push((a, b, rigid));
            }
        }
        let meshes: Vec<Option<parry3d::shape::TriMesh>> = tris
            .iter()
            .map(|t| {
                t.as_ref().map(|t| {
                    let pts = t
                        .iter()
                        .flatten()
                        .map(|p| parry3d::math::Point::new(p[0] as f32, p[1] as f32, p[2] as f32))
                        .collect();
                    let idx = (0..t.len() as u32)
                        .map(|i| [3 * i, 3 * i + 1, 3 * i + 2])
                        .collect();
                    parry3d::shape::TriMesh::new(pts, idx).unwrap()
                })
            })
            .collect();
        let mesh_hit = poses
            .iter()
            .enumerate()
            .map(|(k, p)| {
                pairs
                    .iter()
                    .map(|&(a, b, rigid)| {
                        if rigid && k > 0 {
                            return false;
                        }
                        parry3d::query::intersection_test(
                            &robot::math::to_parry(&p[a]),
                            meshes[a].as_ref().unwrap(),
                            &robot::math::to_parry(&p[b]),
                            meshes[b].as_ref().unwrap(),
                        )
                        .unwrap_or(true)
                    })
                    .collect()
            })
            .collect();
        Refiner {
            poses,
            pairs,
            mesh_hit,
        }
    }

    /// Samples in which two boxes touch although their links' meshes do not, and per cell how
    /// often it took part.
    fn false_contacts(&self, cells: &[Vec<Cell>]) -> FalseContacts {
        let boxes: Vec<Vec<Bx>> = cells
            .iter()
            .map(|c| c.iter().map(|c| rounded(c.bx.clone().unwrap())).collect())
            .collect();
        let mut out = FalseContacts {
            configs: 0,
            blame: Default::default(),
        };
        for (k, p) in self.poses.iter().enumerate() {
            let mut bad = false;
            for (pi, &(a, b, rigid)) in self.pairs.iter().enumerate() {
                if (rigid && k > 0) || self.mesh_hit[k][pi] {
                    continue;
                }
                for (ia, ba) in boxes[a].iter().enumerate() {
                    for (ib, bb) in boxes[b].iter().enumerate() {
                        if touch(&p[a], ba, &p[b], bb) {
                            bad = true;
                            // Blame the larger box of the pair.
                            let key = if ba.volume() >= bb.volume() {
                                (a, ia)
                            } else {
                                (b, ib)
                            };
                            *out.blame.entry(key).or_default() += 1;
                        }
                    }
                }
            }
            out.configs += bad as usize;
        }
        out
    }
}

fn fmt(v: f64) -> String {
    let s = format!("{v:.5}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.into() }
}

/// Replaces every `<collision>` element of `<link name="link">` by `xml`.
fn replace_collisions(text: &str, link: &str, xml: &str) -> String {
    let head = format!("<link name=\"{link}\">");
    let start = text.find(&head).unwrap() + head.len();
    let end = start + text[start..].find("</link>").unwrap();
    let body = &text[start..end];
    let mut kept = String::new();
    let mut rest = body;
    while let Some(i) = rest.find("<collision") {
        kept.push_str(&rest[..i]);
        let j = rest[i..].find("</collision>").unwrap() + i + "</collision>".len();
        rest = &rest[j..];
    }
    kept.push_str(rest);
    let kept: String = kept
        .lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| format!("{l}\n"))
        .collect();
    format!(
        "{}\n{xml}{}{}",
        &text[..start],
        kept.trim_start_matches('\n'),
        &text[end..]
    )
    .replace(&format!("{head}\n\n"), &format!("{head}\n"))
}

/// An axis-aligned box in the link frame.
#[derive(Clone, Debug)]
struct Bx {
    lo: [f64; 3],
    hi: [f64; 3],
}

impl Bx {
    fn volume(&self) -> f64 {
        (0..3).map(|i| (self.hi[i] - self.lo[i]).max(0.0)).product()
    }

    fn radius(&self) -> f64 {
        (0..3)
            .map(|i| ((self.hi[i] - self.lo[i]) / 2.0).powi(2))
            .sum::<f64>()
            .sqrt()
    }
}

/// A cell of the cut: its bounds, the triangles that reach it, the box of the solid inside it.
struct Cell {
    lo: [f64; 3],
    hi: [f64; 3],
    tris: Vec<usize>,
    bx: Option<Bx>,
    best: Option<(f64, usize, f64)>,
}

/// The link's solid: its triangles, and a point-in-solid test by ray parity.
struct Solid<'a> {
    tris: &'a [[[f64; 3]; 3]],
    /// Count cell corners inside the solid (off: boxes enclose the surface only).
    corners: bool,
}

impl Solid<'_> {
    /// Inside when a ray in any of three skewed directions crosses the surface an odd number of
    /// times (for a mesh that is not quite closed, "inside" is the side that makes boxes larger).
    fn contains(&self, p: [f64; 3]) -> bool {
        const DIRS: [[f64; 3]; 3] = [
            [0.57735, 0.57736, 0.57734],
            [-0.2673, 0.8018, -0.5345],
            [0.8729, -0.2182, -0.4364],
        ];
        DIRS.iter()
            .any(|d| self.tris.iter().filter(|t| ray_hits(p, *d, t)).count() % 2 == 1)
    }
}

/// Möller–Trumbore: the ray `p + s d` (s > 0) crosses the triangle.
fn ray_hits(p: [f64; 3], d: [f64; 3], t: &[[f64; 3]; 3]) -> bool {
    let sub = |a: [f64; 3], b: [f64; 3]| [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let (e1, e2) = (sub(t[1], t[0]), sub(t[2], t[0]));
    let h = cross(d, e2);
    let a = dot(e1, h);
    if a.abs() < 1e-15 {
        return false;
    }
    let f = 1.0 / a;
    let s = sub(p, t[0]);
    let u = f * dot(s, h);
    if !(0.0..=1.0).contains(&u) {
        return false;
    }
    let q = cross(s, e1);
    let v = f * dot(d, q);
    if v < 0.0 || u + v > 1.0 {
        return false;
    }
    f * dot(e2, q) > 1e-12
}

/// Cuts the link's bounding box into cells (a k-d tree, greedily: the cell whose best cut removes
/// the most box volume first). A cell's box is the bounding box of the solid inside it: of the
/// triangles clipped to the cell and of the cell's corners that are inside the solid (the
/// boundary of solid ∩ cell is the clipped surface plus the cell faces inside the solid, and the
/// faces' own boundary inside the solid ends at surface crossings or at corners). So the union
/// of the boxes encloses the whole solid, and a concave part (the chest's shoulder sockets) is
/// carved out instead of filled.
/// With `below`, only the part of the solid at z ≤ `below` (one first cut there).
fn fit(solid: &Solid, min_gain: f64, max_boxes: usize, below: Option<f64>) -> Vec<Cell> {
    let tris = solid.tris;
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for t in tris {
        for p in t {
            for i in 0..3 {
                lo[i] = lo[i].min(p[i] - 1e-6);
                hi[i] = hi[i].max(p[i] + 1e-6);
            }
        }
    }
    let all: Vec<usize> = (0..tris.len()).collect();
    let mut cells = vec![cell(solid, lo, hi, all)];
    if let Some(z) = below {
        let c = cells.remove(0);
        let (a, _) = cut(solid, &c, 2, z);
        cells.extend(a.bx.is_some().then_some(a));
    }
    loop {
        for c in cells.iter_mut().filter(|c| c.best.is_none()) {
            c.best = Some(best_cut(solid, c));
        }
        let (i, (gain, axis, at)) = cells
            .iter()
            .enumerate()
            .map(|(i, c)| (i, c.best.unwrap()))
            .max_by(|a, b| a.1.0.total_cmp(&b.1.0))
            .unwrap();
        if gain < min_gain || cells.len() >= max_boxes {
            break;
        }
        let c = cells.swap_remove(i);
        let (a, b) = cut(solid, &c, axis, at);
        cells.extend([a, b].into_iter().filter(|c| c.bx.is_some()));
    }
    cells
}

/// Splits cell `i` by its best cut, whatever it gains; `false` when it cannot be cut.
fn refine(solid: &Solid, cells: &mut Vec<Cell>, i: usize) -> bool {
    let best = match cells[i].best {
        Some(b) => b,
        None => best_cut(solid, &cells[i]),
    };
    if best.0 == f64::NEG_INFINITY {
        return false;
    }
    let c = cells.swap_remove(i);
    let (a, b) = cut(solid, &c, best.1, best.2);
    cells.extend([a, b].into_iter().filter(|c| c.bx.is_some()));
    true
}

fn cell(solid: &Solid, lo: [f64; 3], hi: [f64; 3], cand: Vec<usize>) -> Cell {
    let mut pts: Vec<[f64; 3]> = Vec::new();
    let mut kept = Vec::new();
    for t in cand {
        let poly = clip(&solid.tris[t], lo, hi);
        if !poly.is_empty() {
            kept.push(t);
            pts.extend(poly);
        }
    }
    for k in (0..8).filter(|_| solid.corners) {
        let p = [0, 1, 2].map(|i| if k & (1 << i) == 0 { lo[i] } else { hi[i] });
        if solid.contains(p) {
            pts.push(p);
        }
    }
    let bx = (!pts.is_empty()).then(|| {
        let mut b = Bx {
            lo: [f64::INFINITY; 3],
            hi: [f64::NEG_INFINITY; 3],
        };
        for p in &pts {
            for (i, &v) in p.iter().enumerate() {
                b.lo[i] = b.lo[i].min(v);
                b.hi[i] = b.hi[i].max(v);
            }
        }
        b
    });
    Cell {
        lo,
        hi,
        tris: kept,
        bx,
        best: None,
    }
}

fn best_cut(solid: &Solid, c: &Cell) -> (f64, usize, f64) {
    let Some(bx) = &c.bx else {
        return (f64::NEG_INFINITY, 0, 0.0);
    };
    let mut best = (f64::NEG_INFINITY, 0, 0.0);
    for ax in 0..3 {
        let (a, b) = (bx.lo[ax], bx.hi[ax]);
        if b - a < 4e-3 {
            continue;
        }
        for s in 1..16 {
            let at = a + (b - a) * s as f64 / 16.0;
            let (x, y) = cut(solid, c, ax, at);
            let v = |c: &Cell| c.bx.as_ref().map_or(0.0, Bx::volume);
            let gain = bx.volume() - v(&x) - v(&y);
            if gain > best.0 {
                best = (gain, ax, at);
            }
        }
    }
    best
}

fn cut(solid: &Solid, c: &Cell, ax: usize, at: f64) -> (Cell, Cell) {
    let (mut hi_a, mut lo_b) = (c.hi, c.lo);
    hi_a[ax] = at;
    lo_b[ax] = at;
    (
        cell(solid, c.lo, hi_a, c.tris.clone()),
        cell(solid, lo_b, c.hi, c.tris.clone()),
    )
}

/// The triangle clipped to the box `lo ≤ p ≤ hi` (Sutherland–Hodgman).
fn clip(t: &[[f64; 3]; 3], lo: [f64; 3], hi: [f64; 3]) -> Vec<[f64; 3]> {
    let mut poly: Vec<[f64; 3]> = t.to_vec();
    for ax in 0..3 {
        for (bound, keep_below) in [(lo[ax], false), (hi[ax], true)] {
            if poly.is_empty() {
                return poly;
            }
            let inside = |p: &[f64; 3]| {
                if keep_below {
                    p[ax] <= bound
                } else {
                    p[ax] >= bound
                }
            };
            let mut out = Vec::with_capacity(poly.len() + 2);
            for j in 0..poly.len() {
                let (p, q) = (poly[j], poly[(j + 1) % poly.len()]);
                let (ip, iq) = (inside(&p), inside(&q));
                if ip {
                    out.push(p);
                }
                if ip != iq {
                    let s = (bound - p[ax]) / (q[ax] - p[ax]);
                    let mut r = [0.0; 3];
                    for m in 0..3 {
                        r[m] = p[m] + s * (q[m] - p[m]);
                    }
                    r[ax] = bound;
                    out.push(r);
                }
            }
            poly = out;
        }
    }
    poly
}
