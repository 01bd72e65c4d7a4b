//! Development aid: fits collision primitives to the reference HIRO meshes (`../shared`) and,
//! with `--write`, puts them into `assets/hiro/hiro.urdf` (only the resulting numbers would be
//! committed: sizes and offsets we measured, nothing of the meshes themselves). The shipped
//! geometry of the links near the body is its output: `assets/hiro/README.md`, "Collision
//! geometry", gives the command and what other settings gave.
//!
//! Run: `cargo run --release -p robot --example fitprims -- [--write] [--min-gain CM3]
//! [--max-boxes N] [--samples N] [--rounds N] [--splits N] [--max-per-link N] [--targeted]
//! [--only A,B] [--surface-only] [--keep-housing | --exact-housing] [--housing-z Z]
//! [--housing-slices] [--bosses] [--shoulder-boxes N] [--blame-both] [--check-kept]
//! [--oriented]`.
//!
//! Stage 1, by volume: a link's bounding box is cut into cells (a k-d tree, greedily: the cell
//! whose best cut — 15 positions along each axis — removes the most box volume first) until no
//! cut removes `--min-gain` (1 cm³) or the link has `--max-boxes` (16). A cell's box is the
//! bounding box of the solid inside it: of the triangles clipped to the cell and of the cell's
//! corners inside the solid (ray parity). The boundary of solid ∩ cell is the clipped surface
//! plus the cell faces inside the solid, whose own boundary ends at surface crossings or
//! corners; so the union of the boxes encloses the whole solid, not only its vertices, and a
//! concave part (the chest's shoulder sockets) is carved out instead of filled. That holds for
//! a closed mesh. Whether the HIRO meshes are closed has not been measured since their triangles
//! are read correctly (an earlier reader made them look open), so "inside" is taken as "any of
//! three rays says so", and `--surface-only` leaves the corners out (boxes enclose the surface;
//! the shipped fit uses it). With `--bosses` or `--shoulder-boxes` the chest's
//! pieces are open by construction: use `--surface-only` with them.
//!
//! Stage 2, by counterexample: `--samples` (3,000) configurations of the group (seed 11, not the
//! meshstats seed; the other joints at robot.toml's fixed pose) with the mesh contacts of every
//! non-adjacent link pair computed once. Each round, primitive pairs that touch where the two
//! links' meshes do not blame their larger box (`--blame-both`: both boxes; a fitted cylinder is
//! never blamed); the `--splits` (48) most blamed cells are cut again, up to `--max-per-link`
//! (64) primitives per link: by their best volume cut,
//! or with `--targeted` by the cut that moves their box farthest from where it touched (the
//! deepest point of the box in the other primitive, up to 64 per cell and round: summed
//! distances from those points to the two new boxes; the volume cut when no cut moves any).
//! Boxes are rounded outwards to 0.1 mm. With `--oriented`, a cell's box may be turned about an
//! axis of its piece's frame (5° steps up to ±40°) where that makes it at least 3 % smaller (the
//! cells stay axis-aligned; `assets/hiro/README.md` says what it gave).
//!
//! Shapes other than k-d boxes, for the shoulder (measured on the meshes, `meshgap`):
//! - `--bosses`: the chest's column under each shoulder-yaw link is a cylinder coaxial with that
//!   joint (its vertices lie 34.6–36.7 mm from the axis); its triangles become one cylinder.
//! - `--shoulder-boxes N`: the chest around each shoulder (±7.5 cm about the yaw axis, 14 cm
//!   below the joint) is fitted with N boxes of its own in the joint's frame, tilted 15° like the
//!   socket, instead of in the chest's frame; stage 2 refines them with the rest.
//! - `--keep-housing` keeps an upper arm's first primitive (the padded shoulder-housing
//!   cylinder, allowed against the chest) and fits boxes to its solid below `--housing-z`
//!   (z = -0.09 in its frame) only; `--exact-housing` makes the housing (the mesh above that
//!   cut, clipped) a cylinder about the pitch axis instead (with `--housing-slices`, one per 4 mm
//!   slice of its inner end and one for the rest). Above z = 0 the housing's vertices lie within
//!   36.4 mm of the axis; below, it flares into the arm (70 mm from the axis at z = -0.09), so
//!   `--housing-z 0` leaves that to boxes and the cylinder stays tight.
//!
//! `--only A,B` refits these links and leaves the others' primitives as they are; stage 2 then
//! searches only pairs of refitted links, or with `--check-kept` also their pairs with the others
//! (as they are in our URDF). To try
//! geometry without touching the repository, copy `assets/` and set `AAD_ASSETS_DIR` (meshstats,
//! pairdiag and `aad-robot acm --write` read it too).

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
    // `--oriented`: a cell's box may be turned (`orientations`) where that makes it smaller.
    let oriented = args.iter().any(|a| a == "--oriented");
    // `--refined`: the fit becomes the links' refined level (`fine/part#`), their first level kept.
    let refined = args.iter().any(|a| a == "--refined");
    let prefix = if refined {
        robot::model::REFINED_PREFIX
    } else {
        ""
    };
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
    let mut tris: Vec<Option<Vec<Tri>>> = links
        .iter()
        .map(|l| reference::link_triangles(model, &l.name))
        .collect();
    // The refiner's mesh contacts are those of the whole meshes.
    let full_tris = tris.clone();
    let only: Option<Vec<String>> = args
        .iter()
        .position(|a| a == "--only")
        .map(|i| args[i + 1].split(',').map(str::to_string).collect());
    let refit = |name: &str| only.as_ref().is_none_or(|o| o.iter().any(|x| x == name));
    // Primitives that are not boxes of a k-d cell: fitted once, never split.
    let mut fixed: Vec<Vec<Fixed>> = vec![Vec::new(); links.len()];
    // `--bosses`: the chest's two shoulder bosses become cylinders about the shoulder-yaw axes.
    if args.iter().any(|a| a == "--bosses") {
        for b in carve_bosses(model, &mut tris) {
            fixed[b.link].push(b.fixed());
        }
    }
    // `--keep-housing`: an upper arm keeps its first primitive (the shoulder housing, allowed
    // against the chest) and gets boxes for its solid below the housing only;
    // `--exact-housing`: the same cut, with the housing as cylinders fitted to the mesh above it.
    let exact_housing = args.iter().any(|a| a == "--exact-housing");
    let keep_housing = exact_housing || args.iter().any(|a| a == "--keep-housing");
    // `--housing-z`: where the housing ends, in the upper arm's frame.
    let housing_z = value("--housing-z", HOUSING_Z);
    // `--housing-slices`: the housing's flared inner end (below z = 0) in slices of its own.
    let housing_slices = args.iter().any(|a| a == "--housing-slices");
    let housing = |name: &str| keep_housing && name.ends_with("ARM_JOINT1_Link") && refit(name);
    for (l, link) in links.iter().enumerate() {
        if exact_housing && housing(&link.name) {
            fixed[l].extend(housing_cylinders(
                tris[l].as_ref().unwrap(),
                housing_z,
                if housing_slices { &HOUSING_SLICES } else { &[] },
            ));
        }
    }
    // Pieces fitted on their own: each link (in its frame), then with `--shoulder-boxes N` the
    // chest around each shoulder, in that shoulder-yaw joint's frame (tilted 15°), N boxes each.
    let shoulder_boxes = value("--shoulder-boxes", 0.0) as usize;
    let mut pieces: Vec<Piece> = (0..links.len())
        .map(|l| Piece {
            owner: l,
            frame: robot::Iso::identity(),
            tris: tris[l].clone(),
            max_boxes,
        })
        .collect();
    if shoulder_boxes > 0 {
        let chest = model.link_id("CHEST_JOINT0_Link").unwrap();
        let mut rest = pieces[chest].tris.take().unwrap();
        for (frame, inside) in split_shoulders(model, &mut rest) {
            pieces.push(Piece {
                owner: chest,
                frame,
                tris: Some(inside),
                max_boxes: shoulder_boxes,
            });
        }
        pieces[chest].tris = Some(rest);
    }
    let solids: Vec<Option<Solid>> = pieces
        .iter()
        .map(|p| {
            p.tris.as_ref().map(|t| Solid {
                tris: t,
                corners: !surface_only,
                turns: if oriented { orientations() } else { Vec::new() },
            })
        })
        .collect();
    let mut cells: Vec<Vec<Cell>> = solids
        .iter()
        .zip(&pieces)
        .map(|(s, p)| match s {
            Some(s) if refit(&links[p.owner].name) => {
                let below = (p.frame == robot::Iso::identity() && housing(&links[p.owner].name))
                    .then_some(housing_z);
                fit(s, min_gain, p.max_boxes, below)
            }
            _ => Vec::new(),
        })
        .collect();
    let owner_count = |cells: &[Vec<Cell>], owner: usize| -> usize {
        // The kept housing (`--keep-housing`) is one more.
        usize::from(housing(&links[owner].name) && !exact_housing)
            + fixed[owner].len()
            + pieces
                .iter()
                .zip(cells)
                .filter(|(p, _)| p.owner == owner)
                .map(|(_, c)| c.len())
                .sum::<usize>()
    };
    // `--targeted`: a blamed cell is cut where it moves its box's surface farthest from the
    // points of its false contacts, not where it removes the most volume.
    let targeted = args.iter().any(|a| a == "--targeted");
    let splits = value("--splits", SPLITS_PER_ROUND as f64) as usize;
    let max_per_link = value("--max-per-link", MAX_BOXES_PER_LINK as f64) as usize;
    // `--check-kept`: the links not refitted take part in the counterexample search with their
    // primitives as they are in our URDF (they are written back unchanged); without it only pairs
    // of refitted links are searched.
    let check_kept = args.iter().any(|a| a == "--check-kept");
    let checked = {
        let ours = robot::model::RobotModel::from_urdf_file(&ours_path).unwrap();
        // Refining: the other links as the refined level sees them.
        let ours = if refined {
            ours.refined_view().unwrap_or(ours)
        } else {
            ours
        };
        let mut checked = fixed.clone();
        for (l, link) in links.iter().enumerate() {
            if refit(&link.name) || !check_kept {
                continue;
            }
            for (_, pose, shape) in reference::primitives(&ours, &link.name) {
                let radius = f64::from(shape.compute_local_bounding_sphere().radius);
                checked[l].push(Fixed {
                    pose,
                    shape,
                    radius,
                    xml: String::new(),
                });
            }
        }
        checked
    };
    // Stage 2: more boxes where boxes touch and the meshes do not.
    // (The samples' mesh contacts are the expensive part: only computed when refining.)
    let refiner = (rounds > 0).then(|| Refiner {
        blame_both: args.iter().any(|a| a == "--blame-both"),
        ..Refiner::new(model, &config, &full_tris, samples)
    });
    for round in 0..rounds {
        let Some(refiner) = &refiner else { break };
        let report = refiner.false_contacts(&pieces, &cells, &checked);
        let n: usize = cells.iter().map(Vec::len).sum();
        println!(
            "round {round}: {n} boxes, {} of {} samples with a box contact the meshes do not have",
            report.configs, samples
        );
        let mut blamed: Vec<((usize, usize), usize)> = report.blame.into_iter().collect();
        blamed.sort_by_key(|b| std::cmp::Reverse(b.1));
        // Split the most blamed cells, highest index first so that the others keep theirs.
        let mut chosen: Vec<(usize, usize)> =
            blamed.into_iter().take(splits).map(|b| b.0).collect();
        chosen.sort_by_key(|&(l, c)| std::cmp::Reverse((l, c)));
        let mut split = 0;
        for (l, c) in chosen {
            let at = report.points.get(&(l, c)).filter(|_| targeted);
            if owner_count(&cells, pieces[l].owner) < max_per_link
                && refine(
                    solids[l].as_ref().unwrap(),
                    &mut cells[l],
                    c,
                    at.map(Vec::as_slice),
                )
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
        let mine: Vec<usize> = (0..pieces.len())
            .filter(|&p| pieces[p].owner == l && !cells[p].is_empty())
            .collect();
        if mine.is_empty() && fixed[l].is_empty() {
            continue;
        }
        let mut xml = String::new();
        let mut k = 0;
        if housing(&link.name) && !exact_housing {
            xml.push_str(&first_collision(&text, &link.name));
            k += 1;
        }
        for f in &fixed[l] {
            xml.push_str(&f.xml.replace("part#", &format!("{prefix}part{k}")));
            k += 1;
        }
        let mut vol = 0.0;
        for &p in &mine {
            let frame = pieces[p].frame;
            for b in cells[p].iter().filter_map(|c| c.bx.clone()).map(rounded) {
                vol += b.volume();
                let pose = frame * b.pose();
                let (r, pi, y) = pose.rotation.euler_angles();
                let c = pose.translation.vector;
                let s: Vec<String> = b.size().iter().map(|&v| fmt(v)).collect();
                xml.push_str(&format!(
                    "    <collision name=\"{prefix}part{k}\">\n      <origin xyz=\"{} {} {}\" rpy=\"{} {} {}\"/>\n      \
                     <geometry><box size=\"{}\"/></geometry>\n    </collision>\n",
                    fmt(c.x),
                    fmt(c.y),
                    fmt(c.z),
                    fmt(r),
                    fmt(pi),
                    fmt(y),
                    s.join(" ")
                ));
                k += 1;
            }
        }
        println!(
            "{:20} {:3} primitives ({} boxes, {:8.1} cm³)",
            link.name,
            k,
            k - fixed[l].len(),
            vol * 1e6
        );
        total += k;
        text = replace_collisions(&text, &link.name, &xml, refined);
    }
    println!("{total} primitives in all");
    if write {
        std::fs::write(&ours_path, text).unwrap();
        println!("wrote {}", ours_path.display());
    }
}

type Tri = [[f64; 3]; 3];

/// A part of a link fitted on its own, in its own frame (relative to the link's).
struct Piece {
    owner: usize,
    frame: robot::Iso,
    tris: Option<Vec<Tri>>,
    max_boxes: usize,
}

/// A primitive that is not a k-d cell's box: its pose in the link frame, its shape, the radius
/// of a sphere about its origin enclosing it, and its `<collision>` element (named `part#`).
#[derive(Clone)]
struct Fixed {
    pose: robot::Iso,
    shape: parry3d::shape::SharedShape,
    radius: f64,
    xml: String,
}

/// A cylinder along the z axis of `frame` (a `Fixed`).
fn fixed_cylinder(frame: robot::Iso, radius: f64, length: f64) -> Fixed {
    let o = frame.translation.vector;
    let (r, p, y) = frame.rotation.euler_angles();
    let (shape, local) =
        robot::math::parry_shape(&robot::model::Primitive::Cylinder { radius, length });
    Fixed {
        pose: frame * local,
        shape,
        radius: radius.hypot(length / 2.0),
        xml: format!(
            "    <collision name=\"part#\">\n      <origin xyz=\"{} {} {}\" rpy=\"{} {} {}\"/>\n      \
             <geometry><cylinder radius=\"{}\" length=\"{}\"/></geometry>\n    </collision>\n",
            fmt(o.x),
            fmt(o.y),
            fmt(o.z),
            fmt(r),
            fmt(p),
            fmt(y),
            fmt(radius),
            fmt(length)
        ),
    }
}

/// A shoulder boss of the chest: the round column under a shoulder-yaw link, coaxial with its
/// joint, as a cylinder whose radius and ends are those of the mesh vertices it replaces.
struct Boss {
    link: usize,
    /// The shoulder-yaw joint's origin in the chest frame (the cylinder's axis is its z).
    frame: robot::Iso,
    radius: f64,
    z: [f64; 2],
}

impl Boss {
    fn fixed(&self) -> Fixed {
        let zc = (self.z[0] + self.z[1]) / 2.0;
        fixed_cylinder(
            self.frame * nalgebra::Translation3::new(0.0, 0.0, zc),
            up(self.radius),
            up(self.z[1] - self.z[0]),
        )
    }
}

/// Boss search window, in the shoulder-yaw frame: vertices within `BOSS_R` of the axis between
/// these heights (measured: the column's vertices lie at 34.6–36.7 mm, everything else around
/// it at 40 mm or more).
const BOSS_R: f64 = 0.037;
const BOSS_Z: [f64; 2] = [-0.13, -0.04];

/// The chest's shoulder-yaw joints: (chest link, joint origin in the chest frame, child name).
fn shoulder_joints(model: &robot::model::RobotModel) -> Vec<(usize, robot::Iso, String)> {
    model
        .joints()
        .iter()
        .filter(|j| {
            model.links()[j.parent].name == "CHEST_JOINT0_Link"
                && model.links()[j.child].name.ends_with("ARM_JOINT0_Link")
        })
        .map(|j| (j.parent, j.origin, model.links()[j.child].name.clone()))
        .collect()
}

/// Takes the triangles of the chest's shoulder bosses out of its mesh (every vertex in the
/// window) and returns a cylinder for each.
fn carve_bosses(model: &robot::model::RobotModel, tris: &mut [Option<Vec<Tri>>]) -> Vec<Boss> {
    let mut out = Vec::new();
    for (chest, origin, child) in shoulder_joints(model) {
        let Some(t) = tris[chest].as_mut() else {
            continue;
        };
        let inv = origin.inverse();
        let local = |p: &[f64; 3]| inv * nalgebra::Point3::new(p[0], p[1], p[2]);
        let inside = |p: &nalgebra::Point3<f64>| {
            p.x.hypot(p.y) <= BOSS_R && p.z >= BOSS_Z[0] && p.z <= BOSS_Z[1]
        };
        let (mut radius, mut z) = (0.0f64, [f64::INFINITY, f64::NEG_INFINITY]);
        let before = t.len();
        t.retain(|tri| {
            let l: Vec<_> = tri.iter().map(local).collect();
            if !l.iter().all(inside) {
                return true;
            }
            for p in &l {
                radius = radius.max(p.x.hypot(p.y));
                z = [z[0].min(p.z), z[1].max(p.z)];
            }
            false
        });
        if t.len() == before {
            println!("boss under {child}: no triangle in the window, none fitted");
            continue;
        }
        println!(
            "boss under {child}: {} triangles, radius {radius:.4}, z {:.4}..{:.4}",
            before - t.len(),
            z[0],
            z[1]
        );
        out.push(Boss {
            link: chest,
            frame: origin,
            radius,
            z,
        });
    }
    out
}

/// The chest's shoulder regions, in each shoulder-yaw joint's frame: |x|, |y| ≤ 7.5 cm about
/// the axis, z from -14 cm to the joint.
const SHOULDER_HALF: f64 = 0.075;
const SHOULDER_Z: [f64; 2] = [-0.14, 0.0];

/// Cuts the chest's triangles at its two shoulder regions: the parts inside each region are
/// returned in that joint's frame (with the frame), the rest stay in `tris` (convex pieces of
/// each triangle, fanned back into triangles).
fn split_shoulders(
    model: &robot::model::RobotModel,
    tris: &mut Vec<Tri>,
) -> Vec<(robot::Iso, Vec<Tri>)> {
    let fan = |poly: &[[f64; 3]], to: &mut Vec<Tri>| {
        for k in 1..poly.len().saturating_sub(1) {
            to.push([poly[0], poly[k], poly[k + 1]]);
        }
    };
    let planes = [
        (0, -SHOULDER_HALF, true),
        (0, SHOULDER_HALF, false),
        (1, -SHOULDER_HALF, true),
        (1, SHOULDER_HALF, false),
        (2, SHOULDER_Z[0], true),
        (2, SHOULDER_Z[1], false),
    ];
    let mut out = Vec::new();
    for (_, origin, child) in shoulder_joints(model) {
        let inv = origin.inverse();
        let map = |f: &robot::Iso, p: &[f64; 3]| {
            let q = f * nalgebra::Point3::new(p[0], p[1], p[2]);
            [q.x, q.y, q.z]
        };
        let (mut inside, mut rest) = (Vec::new(), Vec::new());
        for tri in tris.iter() {
            // Piece k: inside planes 0..k and outside plane k; what is left is inside them all.
            let mut poly: Vec<[f64; 3]> = tri.iter().map(|p| map(&inv, p)).collect();
            for &(axis, at, keep_above) in &planes {
                let outside: Vec<[f64; 3]> = clip_half(&poly, axis, at, !keep_above)
                    .iter()
                    .map(|p| map(&origin, p))
                    .collect();
                fan(&outside, &mut rest);
                poly = clip_half(&poly, axis, at, keep_above);
                if poly.is_empty() {
                    break;
                }
            }
            fan(&poly, &mut inside);
        }
        println!(
            "shoulder under {child}: {} triangles inside, {} outside",
            inside.len(),
            rest.len()
        );
        *tris = rest;
        out.push((origin, inside));
    }
    out
}

/// The shoulder housing (an upper arm's mesh above `housing_z`, clipped there) as cylinders
/// along the link's y (the pitch axis): one per slice of `slices` from the chest outwards and
/// one for the rest, each about the centre that needs the smallest radius. Every
/// clipped piece of a triangle lies inside one of them (a cylinder is convex), so their union
/// encloses the housing's surface.
fn housing_cylinders(tris: &[Tri], housing_z: f64, slices: &[f64]) -> Vec<Fixed> {
    let n = slices.len();
    let mut groups: Vec<Vec<[f64; 3]>> = vec![Vec::new(); n + 1];
    for t in tris {
        let mut poly = clip_half(t, 2, housing_z, true);
        let side = if t.iter().map(|p| p[1]).sum::<f64>() < 0.0 {
            -1.0
        } else {
            1.0
        };
        for (g, &y) in slices.iter().enumerate() {
            groups[g].extend(clip_half(&poly, 1, side * y, side < 0.0));
            poly = clip_half(&poly, 1, side * y, side > 0.0);
        }
        groups[n].extend(poly);
    }
    let mut out = Vec::new();
    for pts in groups.iter().filter(|g| !g.is_empty()) {
        let r_about = |cx: f64, cz: f64| {
            pts.iter()
                .map(|p| (p[0] - cx).hypot(p[2] - cz))
                .fold(0.0, f64::max)
        };
        // A grid search of the centre, 0.5 mm steps over ±4 cm.
        let mut best = (f64::INFINITY, 0.0, 0.0);
        for i in -80..=80 {
            for k in -80..=80 {
                let (x, z) = (f64::from(i) * 5e-4, f64::from(k) * 5e-4);
                let r = r_about(x, z);
                if r < best.0 {
                    best = (r, x, z);
                }
            }
        }
        let (r, cx, cz) = best;
        let r = up(r);
        let y0 = down(pts.iter().map(|p| p[1]).fold(f64::INFINITY, f64::min));
        let y1 = up(pts.iter().map(|p| p[1]).fold(f64::NEG_INFINITY, f64::max));
        println!("housing cylinder: centre ({cx:.4}, {cz:.4}), radius {r:.4}, y {y0:.4}..{y1:.4}");
        // Our cylinders are along z: turn z onto the link's y.
        let frame = robot::Iso::from_parts(
            nalgebra::Translation3::new(cx, (y0 + y1) / 2.0, cz),
            nalgebra::UnitQuaternion::from_euler_angles(std::f64::consts::FRAC_PI_2, 0.0, 0.0),
        );
        out.push(fixed_cylinder(frame, r, y1 - y0));
    }
    out
}

/// Where the housing's slices end (|y| in the upper arm's frame): its inner end is a 37 mm face
/// 40 mm from the shoulder-yaw axis and flares to about 70 mm within 2 cm.
const HOUSING_SLICES: [f64; 5] = [0.044, 0.048, 0.052, 0.056, 0.060];

/// The part of a convex polygon on one side of the plane `p[axis] = at` (`above`: ≥, else ≤;
/// both sides keep points on the plane), as the vertices of the clipped polygon
/// (Sutherland–Hodgman; new vertices lie exactly on the plane).
fn clip_half(poly: &[[f64; 3]], axis: usize, at: f64, above: bool) -> Vec<[f64; 3]> {
    let keep = |p: &[f64; 3]| if above { p[axis] >= at } else { p[axis] <= at };
    let mut out = Vec::with_capacity(poly.len() + 2);
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        if keep(&a) {
            out.push(a);
        }
        if keep(&a) != keep(&b) {
            let f = (at - a[axis]) / (b[axis] - a[axis]);
            let mut r: [f64; 3] = std::array::from_fn(|k| a[k] + f * (b[k] - a[k]));
            r[axis] = at;
            out.push(r);
        }
    }
    out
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
/// How many false-contact points a cell keeps for `--targeted` cuts.
const POINTS_PER_CELL: usize = 64;
const MAX_BOXES_PER_LINK: usize = 64;

/// `v` rounded down (`down`) or up (`up`) to 0.1 mm, by at least `ROUNDING_SLACK`: the URDF's
/// numbers are printed to 0.01 mm, and a tilted box's centre moves by that much when printed.
fn down(v: f64) -> f64 {
    ((v - ROUNDING_SLACK) * 1e4).floor() / 1e4
}
fn up(v: f64) -> f64 {
    ((v + ROUNDING_SLACK) * 1e4).ceil() / 1e4
}
const ROUNDING_SLACK: f64 = 2e-5;

/// A box rounded outwards to 0.1 mm, at least 0.1 mm thick.
fn rounded(b: Bx) -> Bx {
    let blo = b.blo.map(down);
    let bhi = b.bhi.map(up);
    let bhi: [f64; 3] = std::array::from_fn(|i| bhi[i].max(blo[i] + 1e-4));
    Bx { blo, bhi, ..b }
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
    /// Blame both boxes of a false contact (`--blame-both`), not only the larger.
    blame_both: bool,
}

struct FalseContacts {
    configs: usize,
    /// (piece, cell) → samples in which its box took part in a false contact.
    blame: std::collections::BTreeMap<(usize, usize), usize>,
    /// (piece, cell) → where its box was in a false contact: the deepest point of its box in the
    /// other primitive, in the piece's frame (at most `POINTS_PER_CELL`).
    points: std::collections::BTreeMap<(usize, usize), Vec<[f64; 3]>>,
}

/// A primitive of a piece, posed in its link's frame: its cell (`None` for a fixed one), pose,
/// shape, enclosing radius and volume.
struct Item {
    cell: Option<usize>,
    pose: robot::Iso,
    shape: parry3d::shape::SharedShape,
    radius: f64,
    volume: f64,
}

/// Every primitive of every piece (a link's fixed primitives go with its own piece).
fn items(pieces: &[Piece], cells: &[Vec<Cell>], fixed: &[Vec<Fixed>]) -> Vec<Vec<Item>> {
    pieces
        .iter()
        .enumerate()
        .map(|(p, piece)| {
            let mut out: Vec<Item> = cells[p]
                .iter()
                .enumerate()
                .filter_map(|(c, cell)| {
                    let b = rounded(cell.bx.clone()?);
                    let h = b.size().map(|v| (v / 2.0) as f32);
                    Some(Item {
                        cell: Some(c),
                        pose: piece.frame * b.pose(),
                        shape: parry3d::shape::SharedShape::cuboid(h[0], h[1], h[2]),
                        radius: b.radius(),
                        volume: b.volume(),
                    })
                })
                .collect();
            if piece.frame == robot::Iso::identity() {
                out.extend(fixed[piece.owner].iter().map(|f| Item {
                    cell: None,
                    pose: f.pose,
                    shape: f.shape.clone(),
                    radius: f.radius,
                    volume: 0.0,
                }));
            }
            out
        })
        .collect()
}

impl Refiner {
    fn new(
        model: &robot::model::RobotModel,
        config: &robot::robot::RobotConfig,
        tris: &[Option<Vec<Tri>>],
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
            .map(|t| t.as_ref().map(|t| robot::mesh::parry_trimesh(t).unwrap()))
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
            blame_both: false,
        }
    }

    /// Samples in which two primitives touch although their links' meshes do not, and per cell
    /// how often it took part (of a pair of boxes, the larger is blamed; of a box and a fixed
    /// primitive, the box).
    fn false_contacts(
        &self,
        pieces: &[Piece],
        cells: &[Vec<Cell>],
        fixed: &[Vec<Fixed>],
    ) -> FalseContacts {
        let items = items(pieces, cells, fixed);
        let mut out = FalseContacts {
            configs: 0,
            blame: Default::default(),
            points: Default::default(),
        };
        for (k, p) in self.poses.iter().enumerate() {
            let mut bad = false;
            for (pi, &(a, b, rigid)) in self.pairs.iter().enumerate() {
                if (rigid && k > 0) || self.mesh_hit[k][pi] {
                    continue;
                }
                for (qa, _) in pieces.iter().enumerate().filter(|x| x.1.owner == a) {
                    for (qb, _) in pieces.iter().enumerate().filter(|x| x.1.owner == b) {
                        for ia in &items[qa] {
                            let wa = p[a] * ia.pose;
                            for ib in &items[qb] {
                                let wb = p[b] * ib.pose;
                                if (wa.translation.vector - wb.translation.vector).norm()
                                    > ia.radius + ib.radius
                                    || !parry3d::query::intersection_test(
                                        &robot::math::to_parry(&wa),
                                        ia.shape.as_ref(),
                                        &robot::math::to_parry(&wb),
                                        ib.shape.as_ref(),
                                    )
                                    .unwrap_or(true)
                                {
                                    continue;
                                }
                                bad = true;
                                let blamed: &[(usize, usize)] = match (ia.cell, ib.cell) {
                                    (Some(ca), Some(cb)) if self.blame_both => {
                                        &[(qa, ca), (qb, cb)]
                                    }
                                    (Some(ca), Some(_)) if ia.volume >= ib.volume => &[(qa, ca)],
                                    (_, Some(cb)) => &[(qb, cb)],
                                    (Some(ca), None) => &[(qa, ca)],
                                    (None, None) => &[],
                                };
                                let (pa_, pb_) =
                                    (robot::math::to_parry(&wa), robot::math::to_parry(&wb));
                                let deepest = parry3d::query::contact(
                                    &pa_,
                                    ia.shape.as_ref(),
                                    &pb_,
                                    ib.shape.as_ref(),
                                    0.0,
                                )
                                .ok()
                                .flatten();
                                for &key in blamed {
                                    *out.blame.entry(key).or_default() += 1;
                                    let Some(c) = &deepest else { continue };
                                    let (owner, at) = if key.0 == qa {
                                        (a, c.point1)
                                    } else {
                                        (b, c.point2)
                                    };
                                    let at = nalgebra::Point3::new(
                                        f64::from(at.x),
                                        f64::from(at.y),
                                        f64::from(at.z),
                                    );
                                    let local = (p[owner] * pieces[key.0].frame)
                                        .inverse_transform_point(&at);
                                    let v = out.points.entry(key).or_default();
                                    if v.len() < POINTS_PER_CELL {
                                        v.push([local.x, local.y, local.z]);
                                    }
                                }
                            }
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

/// Replaces the `<collision>` elements of `<link name="link">` of one level by `xml`: the refined
/// level's (`fine/…`) with `refined`, else the others.
fn replace_collisions(text: &str, link: &str, xml: &str, refined: bool) -> String {
    let head = format!("<link name=\"{link}\">");
    let start = text.find(&head).unwrap() + head.len();
    let end = start + text[start..].find("</link>").unwrap();
    let body = &text[start..end];
    let mut kept = String::new();
    let mut rest = body;
    while let Some(i) = rest.find("<collision") {
        let j = rest[i..].find("</collision>").unwrap() + i + "</collision>".len();
        let fine = rest[i..j].contains(&format!("name=\"{}", robot::model::REFINED_PREFIX));
        // The other level's elements stay where they are.
        let end = if fine == refined { i } else { j };
        kept.push_str(&rest[..end]);
        rest = &rest[j..];
    }
    kept.push_str(rest);
    let kept: String = kept
        .lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| format!("{l}\n"))
        .collect();
    let kept = kept.trim_start_matches('\n');
    // A refined level goes after the first level's elements, a first level before the rest.
    let body = if refined {
        format!("{kept}{xml}")
    } else {
        format!("{xml}{kept}")
    };
    format!("{}\n{body}{}", &text[..start], &text[end..])
        .replace(&format!("{head}\n\n"), &format!("{head}\n"))
}

/// A box enclosing a cell's points: `lo`/`hi` is their axis-aligned box in the piece's frame
/// (where cuts go); the box itself is `blo`/`bhi` in its own axes, turned by `rot` from the
/// piece's frame (the identity unless `--oriented` found a smaller turned one).
#[derive(Clone, Debug)]
struct Bx {
    lo: [f64; 3],
    hi: [f64; 3],
    rot: nalgebra::UnitQuaternion<f64>,
    blo: [f64; 3],
    bhi: [f64; 3],
}

impl Bx {
    /// The box's centre in the piece's frame.
    fn centre(&self) -> [f64; 3] {
        let c = self.rot
            * nalgebra::Vector3::from(std::array::from_fn::<f64, 3, _>(|i| {
                (self.blo[i] + self.bhi[i]) / 2.0
            }));
        [c.x, c.y, c.z]
    }

    fn size(&self) -> [f64; 3] {
        std::array::from_fn(|i| self.bhi[i] - self.blo[i])
    }

    fn volume(&self) -> f64 {
        self.size().iter().map(|v| v.max(0.0)).product()
    }

    fn radius(&self) -> f64 {
        self.size()
            .iter()
            .map(|v| (v / 2.0).powi(2))
            .sum::<f64>()
            .sqrt()
    }

    /// The box's pose in the piece's frame (of a cuboid centred at its origin).
    fn pose(&self) -> robot::Iso {
        robot::Iso::from_parts(
            nalgebra::Translation3::from(nalgebra::Vector3::from(self.centre())),
            self.rot,
        )
    }

    /// Distance from `p` (piece frame) to the box.
    fn distance(&self, p: &[f64; 3]) -> f64 {
        let q = self.rot.inverse() * nalgebra::Vector3::from(*p);
        (0..3)
            .map(|i| {
                (self.blo[i] - q[i])
                    .max(q[i] - self.bhi[i])
                    .max(0.0)
                    .powi(2)
            })
            .sum::<f64>()
            .sqrt()
    }
}

/// The turns `--oriented` tries for a cell's box: about each axis of the piece's frame, in 5°
/// steps up to ±40° (a box is the same after 90°).
fn orientations() -> Vec<nalgebra::UnitQuaternion<f64>> {
    let mut out = Vec::new();
    for axis in [
        nalgebra::Vector3::x_axis(),
        nalgebra::Vector3::y_axis(),
        nalgebra::Vector3::z_axis(),
    ] {
        for k in (-8..=8).filter(|&k| k != 0) {
            out.push(nalgebra::UnitQuaternion::from_axis_angle(
                &axis,
                f64::from(k) * 5f64.to_radians(),
            ));
        }
    }
    out
}

/// The smallest box about `pts` (piece frame): axis-aligned, or with `turns` turned by one of
/// them when that is at least 3 % smaller.
fn enclosing(pts: &[[f64; 3]], turns: &[nalgebra::UnitQuaternion<f64>]) -> Bx {
    let aabb = |f: &dyn Fn(&[f64; 3]) -> [f64; 3]| {
        let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
        for p in pts {
            let q = f(p);
            for i in 0..3 {
                lo[i] = lo[i].min(q[i]);
                hi[i] = hi[i].max(q[i]);
            }
        }
        (lo, hi)
    };
    let (lo, hi) = aabb(&|p| *p);
    let mut best = Bx {
        lo,
        hi,
        rot: nalgebra::UnitQuaternion::identity(),
        blo: lo,
        bhi: hi,
    };
    let straight = best.volume();
    for rot in turns {
        let inv = rot.inverse().to_rotation_matrix();
        let (blo, bhi) = aabb(&|p| {
            let q = inv * nalgebra::Vector3::from(*p);
            [q.x, q.y, q.z]
        });
        let b = Bx {
            lo,
            hi,
            rot: *rot,
            blo,
            bhi,
        };
        if b.volume() < 0.97 * straight && b.volume() < best.volume() {
            best = b;
        }
    }
    best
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
    /// The turns a cell's box may take (`--oriented`; none: axis-aligned).
    turns: Vec<nalgebra::UnitQuaternion<f64>>,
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

/// Splits cell `i` by its best cut, whatever it gains; `false` when it cannot be cut. With
/// `points` (where its box touched what the mesh does not), the best cut is the one that moves
/// the two new boxes farthest from them (summed), the volume cut when no cut moves any.
fn refine(solid: &Solid, cells: &mut Vec<Cell>, i: usize, points: Option<&[[f64; 3]]>) -> bool {
    let best = match (
        points.and_then(|p| cut_away_from(solid, &cells[i], p)),
        cells[i].best,
    ) {
        (Some(b), _) | (None, Some(b)) => b,
        (None, None) => best_cut(solid, &cells[i]),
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
    let bx = (!pts.is_empty()).then(|| enclosing(&pts, &solid.turns));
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
    for (ax, at) in cut_positions(bx) {
        let (x, y) = cut(solid, c, ax, at);
        let v = |c: &Cell| c.bx.as_ref().map_or(0.0, Bx::volume);
        let gain = bx.volume() - v(&x) - v(&y);
        if gain > best.0 {
            best = (gain, ax, at);
        }
    }
    best
}

/// Where a box may be cut: 15 positions along each axis at least 4 mm long.
fn cut_positions(bx: &Bx) -> impl Iterator<Item = (usize, f64)> + '_ {
    (0..3)
        .filter(|&ax| bx.hi[ax] - bx.lo[ax] >= 4e-3)
        .flat_map(move |ax| {
            (1..16).map(move |s| (ax, bx.lo[ax] + (bx.hi[ax] - bx.lo[ax]) * s as f64 / 16.0))
        })
}

/// The cut of `c` (15 positions along each axis) after which the points are farthest (summed)
/// from the union of the two new boxes, as `(gain, axis, at)`; `None` when no cut moves any
/// point off the boxes.
fn cut_away_from(solid: &Solid, c: &Cell, points: &[[f64; 3]]) -> Option<(f64, usize, f64)> {
    let bx = c.bx.as_ref()?;
    let mut best: Option<(f64, usize, f64)> = None;
    for (ax, at) in cut_positions(bx) {
        let (x, y) = cut(solid, c, ax, at);
        let boxes: Vec<Bx> = [x, y]
            .into_iter()
            .filter_map(|c| c.bx.map(rounded))
            .collect();
        let moved: f64 = points
            .iter()
            .map(|p| {
                boxes
                    .iter()
                    .map(|b| b.distance(p))
                    .fold(f64::INFINITY, f64::min)
            })
            .sum();
        if moved > 1e-6 && best.is_none_or(|b| moved > b.0) {
            best = Some((moved, ax, at));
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
        for (bound, above) in [(lo[ax], true), (hi[ax], false)] {
            if poly.is_empty() {
                return poly;
            }
            poly = clip_half(&poly, ax, bound, above);
        }
    }
    poly
}
